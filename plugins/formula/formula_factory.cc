#include "formula_factory.h"

#include <memory>

#include "compiler.h"
#include "formula_entity.h"
#include "parser.h"

namespace sixmat::formula {

namespace {

std::vector<std::string> all_messages(const Diagnostics& diag) {
  std::vector<std::string> out = diag.messages();
  if (diag.dropped() > 0 && !out.empty()) {
    out.back() += "\n(and " + std::to_string(diag.dropped()) + " more errors after this one)";
  }
  return out;
}

EntityKey entity_key(const KeyDecl& d) {
  EntityKey k;
  k.key = d.name;
  k.unit = d.unit;
  k.help = d.help;
  if (d.type == "number" || d.type == "integer") {
    k.type = d.type == "number" ? ParamType::Number : ParamType::Integer;
    k.default_number = d.default_number;
    k.min = d.min;
    k.max = d.max;
  } else if (d.type == "boolean") {
    k.type = ParamType::Boolean;
    k.default_number = d.default_number;
    k.min = 0;
    k.max = 1;
  } else {
    k.type = ParamType::String;
    k.default_string = d.default_string;
    k.choices = d.choices;
  }
  return k;
}

}  // namespace

bool make_formula_factory(const std::string& file, const std::string& text, EntityFactory& out,
                          std::vector<std::string>& errors) {
  Diagnostics diag(file, text);
  auto ast = std::make_shared<Ast>(parse_formula(text, diag, ParseLimits{kMaxFormulaBytes}));
  if (diag.empty()) check_key_declarations(*ast, diag);
  Program checked;
  if (diag.empty()) compile_formula(*ast, default_key_values(*ast), diag, checked);
  if (!diag.empty()) {
    errors = all_messages(diag);
    return false;
  }
  EntityFactory f;
  EntityKey file_key;
  file_key.key = "file";
  file_key.type = ParamType::String;
  file_key.default_string = file;
  file_key.help = "the formula file (docs/formulas.md), relative to the world file";
  f.keys.push_back(file_key);
  for (const KeyDecl& d : ast->keys) f.keys.push_back(entity_key(d));
  f.version = ast->version;
  f.code = text;
  const std::string shown = file;
  f.create = [ast, shown, text](const ParamSet& params, PluginError& err) -> std::shared_ptr<Entity> {
    KeyValues values = default_key_values(*ast);
    for (const KeyDecl& d : ast->keys) {
      if (!params.has(d.name)) continue;
      if (d.type == "string") values.texts[d.name] = params.text(d.name);
      else values.numbers[d.name] = params.number(d.name);
    }
    Diagnostics diag(shown, text);
    auto prog = std::make_shared<Program>();
    if (!compile_formula(*ast, values, diag, *prog)) {
      std::string message;
      for (const std::string& m : all_messages(diag)) message += (message.empty() ? "" : "\n") + m;
      err.message = "the formulas do not hold for these key values:\n" + message;
      return nullptr;
    }
    return std::make_shared<FormulaEntity>(std::move(prog));
  };
  out = std::move(f);
  return true;
}

}  // namespace sixmat::formula
