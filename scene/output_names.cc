#include "output_names.h"

#include <filesystem>
#include <map>

namespace sixmat {

namespace {

namespace fs = std::filesystem;

// The name as a message shows it: control characters as \xNN.
std::string visible(const std::string& s) {
  std::string out;
  for (char ch : shown(s)) {
    const auto u = static_cast<unsigned char>(ch);
    if (u < 0x20 || u == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", u);
      out += buf;
    } else {
      out += ch;
    }
  }
  return out;
}

// Why `name` cannot be an output file's name, or "".
std::string name_problem(const std::string& key, const std::string& name) {
  for (char ch : name) {
    const auto u = static_cast<unsigned char>(ch);
    if (u < 0x20 || u == 0x7f) {
      return "holds a control character" + std::string(u == 0 ? " (a NUL byte would cut the name short)" : "");
    }
  }
  if (name.size() > kMaxOutputPath) return "is longer than " + std::to_string(kMaxOutputPath) + " bytes";
  if (name.back() == '/') return "ends in '/': it names a folder, and " + key + " is a file";
  for (const fs::path& part : fs::path(name)) {
    if (part.native().size() > kMaxOutputNamePart) {
      return "has a part longer than " + std::to_string(kMaxOutputNamePart) + " bytes";
    }
  }
  const fs::path leaf = fs::path(name).filename();
  if (leaf == "." || leaf == "..") return "names a folder, and " + key + " is a file";
  if (key == "animation" && fs::path(name).extension() != ".mp4" && fs::path(name).extension() != ".gif") {
    return "must end in .mp4 or .gif";
  }
  return "";
}

}  // namespace

std::vector<std::pair<std::string, std::string>> output_files(const OutputDef& out) {
  std::vector<std::pair<std::string, std::string>> files;
  auto add = [&](const char* key, const std::string& name) {
    if (!name.empty()) files.emplace_back(key, name);
  };
  add("trajectory", out.trajectory);
  add("image", out.image);
  add("metrics", out.metrics);
  if (!out.metrics.empty()) add("metrics", out.metrics + ".json");  // its units (table_sidecar.h)
  add("animation", out.animation);
  add("viewer", out.viewer);
  if (!out.animation.empty()) {
    const fs::path a(out.animation);
    add("animation", (a.parent_path() / (a.stem().string() + "_frames")).string());
  }
  if (!out.plots.empty() && !out.metrics.empty()) {
    add("plots", out.plots + "_progress.png");
    add("plots", out.plots + "_speed.png");
  }
  return files;
}

void check_output_names(TomlReader& in, const toml::table& t, OutputDef& out) {
  bool named_well = true;
  for (const char* key : {"trajectory", "image", "animation", "metrics", "plots", "viewer"}) {
    const toml::node* n = t.get(key);
    if (!n || !n->is_string()) continue;
    out.places[key] = in.place(*n);
    const std::string name = n->value<std::string>().value_or("");
    if (name.empty()) continue;
    const std::string why = name_problem(key, name);
    if (!why.empty()) {
      in.errors().add(in.place(*n), "'" + std::string(key) + "' = \"" + visible(name) + "\" " + why);
      named_well = false;
    }
  }
  if (!named_well) return;
  // Two outputs that are one file would overwrite each other.
  std::map<std::string, std::string> seen;  // normalised name -> key
  for (const auto& [key, name] : output_files(out)) {
    const std::string norm = fs::path(name).lexically_normal().string();
    auto [it, fresh] = seen.emplace(norm, key);
    if (fresh) continue;
    const SourcePlace at = out.places.count(key) ? out.places.at(key) : SourcePlace{in.file(), 1, 1};
    const SourcePlace first = out.places.count(it->second) ? out.places.at(it->second) : at;
    in.errors().add(at, "'" + key + "' writes \"" + visible(name) + "\", which '" + it->second +
                            "' (at " + std::to_string(first.line) + ":" + std::to_string(first.column) +
                            ") writes too: two outputs cannot share a file");
  }
}

}  // namespace sixmat
