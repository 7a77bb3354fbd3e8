#include "conform.h"

#include <map>

#include "call_checks.h"
#include "declaration_checks.h"
#include "isolated.h"
#include "placement_checks.h"
#include "rule_checks.h"
#include "run_checks.h"
#include "terrain_checks.h"

namespace sixmat::conform {

namespace {

PluginInfo find(const Options& o) {
  if (o.plugin == "formula") {  // an entity written as formulas: its file key names it
    for (const auto& [key, value] : o.set) {
      if (key != "file" || value.size() < 2 || value.front() != '"' || value.back() != '"') continue;
      return formula_plugin_info(value.substr(1, value.size() - 2));
    }
    throw InputError({"plugin 'formula' needs --set file=\"FILE.formula\" (or the file as the name)"});
  }
  std::string names;
  for (PluginInfo& p : find_plugins(o.plugin_path)) {
    if (p.name == o.plugin) return p;
    names += " " + p.name;
  }
  std::string folders;
  for (const auto& dir : plugin_search_path(o.plugin_path)) folders += " " + dir.string();
  throw InputError({"no plugin '" + o.plugin + "' (looked in:" + folders + "; plugins found:" +
                    (names.empty() ? " none" : names) + ")"});
}

void check_set_keys(const Subject& s) {
  for (const auto& [key, value] : s.options.set) {
    bool known = false;
    std::string keys;
    for (const PluginParam& p : s.info.params) {
      known = known || p.key == key;
      keys += (keys.empty() ? "" : ", ") + p.key;
    }
    if (!known) {
      throw InputError({"--set " + key + "=" + value + ": plugin '" + s.info.name + "' declares no key '" + key +
                        "' (its keys: " + (keys.empty() ? "none" : keys) + ")"});
    }
  }
}

std::vector<Check> plan(const Subject& s) {
  std::vector<Check> checks;
  add_declaration_checks(s, checks);
  if (!s.info.refused.empty()) return checks;
  if (s.is_entity()) {
    add_rule_checks(s, checks);
    add_placement_checks(s, checks);
    add_call_checks(s, checks);
    add_run_checks(s, checks);
  } else {
    add_terrain_checks(s, checks);
  }
  return checks;
}

}  // namespace

std::string format(const Result& r) {
  const char* tag = r.verdict == Verdict::Pass ? "PASS" : r.verdict == Verdict::Fail ? "FAIL" : "SKIP";
  return std::string(tag) + " " + r.check + ": " + r.detail;
}

std::vector<Result> run_checks(const Options& options, const std::function<void(const Result&)>& report) {
  Subject s{options, find(options)};
  check_set_keys(s);
  std::vector<Result> results;
  std::map<std::string, Verdict> verdict;
  for (const Check& c : plan(s)) {
    Result r{c.name, Verdict::Pass, ""};
    for (const std::string& need : c.needs) {
      auto it = verdict.find(need);
      if (it == verdict.end() || it->second != Verdict::Pass) {
        r.verdict = Verdict::Skip;
        r.detail = "not run: needs " + need + (it == verdict.end() ? "" : it->second == Verdict::Fail ? ", which failed" : ", which was not run");
        break;
      }
    }
    if (r.verdict != Verdict::Skip) {
      const Outcome o = run_isolated(c.run, options.seconds_per_check);
      r.verdict = o.pass ? Verdict::Pass : Verdict::Fail;
      r.detail = o.detail;
    }
    verdict[c.name] = r.verdict;
    if (report) report(r);
    results.push_back(std::move(r));
  }
  return results;
}

}  // namespace sixmat::conform
