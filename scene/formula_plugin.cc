// [[entity]] plugin = "formula": the entity written in a formula file
// (docs/formulas.md) named by the table's `file`, resolved against the
// world file's folder. The one place that reads formula files.
#include "formula_plugin.h"

#include "formula_factory.h"
#include "bounded_read.h"

namespace sixmat {

namespace fs = std::filesystem;

namespace {

// The text of a formula file, or the reason it cannot be read.
std::string read_formula_text(const fs::path& file) {
  try {
    return read_bounded_file(file, formula::kMaxFormulaBytes, "the formula file");
  } catch (const FileReadError& e) {
    if (!e.too_large()) throw;
    throw FileReadError(file.string() + ": the formula file has " + std::to_string(e.size()) +
                            " bytes; the limit is " + std::to_string(formula::kMaxFormulaBytes),
                        true, e.size());
  }
}

}  // namespace

const LoadedPlugin& load_formula_file(const fs::path& file, PluginRegistry& registry, const std::string& entity) {
  std::string text;
  try {
    text = read_formula_text(file);
  } catch (const FileReadError& e) {
    throw InputError({e.what()});
  }
  EntityFactory factory;
  std::vector<std::string> errors;
  if (!formula::make_formula_factory(file.lexically_normal().string(), text, factory, errors)) {
    throw InputError(std::move(errors));
  }
  try {
    return registry.load_formula(entity, factory);
  } catch (const PluginLoadError& e) {
    throw InputError({e.what()});
  }
}

const LoadedPlugin* read_formula_plugin(TomlReader& in, const toml::table& t, const SourcePlace& table_at,
                                        PluginRegistry& registry, const std::string& entity) {
  const toml::node* n = t.get("file");
  if (!n) {
    in.errors().add(table_at, "plugin 'formula' needs 'file', the formula file (docs/formulas.md)");
    return nullptr;
  }
  auto name = in.string(*n, "file");
  if (!name) return nullptr;
  if (name->empty() || name->size() > 4096) {
    in.errors().add(in.place(*n), "'file' must name a formula file");
    return nullptr;
  }
  fs::path file(*name);
  if (file.is_relative()) file = fs::path(in.file()).parent_path() / file;
  std::string text;
  try {
    text = read_formula_text(file);
  } catch (const FileReadError& e) {
    in.errors().add(in.place(*n), e.what());
    return nullptr;
  }
  EntityFactory factory;
  std::vector<std::string> errors;
  if (!formula::make_formula_factory(file.lexically_normal().string(), text, factory, errors)) {
    for (const std::string& m : errors) in.errors().add_plain(m);
    return nullptr;
  }
  try {
    return &registry.load_formula(entity, factory);
  } catch (const PluginLoadError& e) {
    in.errors().add(in.place(*n), e.what());
    return nullptr;
  }
}

}  // namespace sixmat
