#include "sixmat/table_sidecar.h"

#include <cstdio>
#include <map>

#include "checkpoint_bytes.h"

namespace sixmat {

namespace {

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

}  // namespace

std::filesystem::path sidecar_file(const std::filesystem::path& table) {
  return table.parent_path() / (table.filename().string() + ".json");
}

std::string column_unit(const std::string& column) {
  static const std::map<std::string, std::string> units = {
      {"step", "steps"},
      {"end_step", "steps"},
      {"steps", "steps"},
      {"left_terrain_step", "steps"},
      {"time", "model time unit"},
      {"cx", "particle radius"},
      {"cy", "particle radius"},
      {"cz", "particle radius"},
      {"lateral", "particle radius"},
      {"max_bond_stretch", "particle radius"},
      {"progress", "progress_unit"},
      {"wall_s", "seconds"},
  };
  const auto it = units.find(column);
  return it == units.end() ? std::string() : it->second;
}

std::string sidecar_json(const TableSidecar& s) {
  char hash[24];
  std::snprintf(hash, sizeof hash, "%016llx",
                static_cast<unsigned long long>(fnv1a(s.world_text.data(), s.world_text.size())));
  char step[40];
  std::snprintf(step, sizeof step, "%.17g", s.time_step);
  std::string out = "{\n  \"table\": " + json_string(s.table) +
                    ",\n  \"layout\": " + json_string(s.layout) +
                    ",\n  \"sixmat_version\": " + json_string(SIXMAT_VERSION) +
                    ",\n  \"world_file\": " + json_string(s.world_file) +
                    ",\n  \"world_fnv1a\": \"" + hash + "\",\n  \"time_step\": " + step +
                    ",\n  \"units\": \"model units (docs/model.md 1.6): "
                    "length = particle radius, time = model time unit\",\n  \"columns\": [";
  for (std::size_t k = 0; k < s.columns.size(); ++k) {
    out += (k ? ",\n    " : "\n    ");
    out += "{\"name\": " + json_string(s.columns[k].name) +
           ", \"unit\": " + json_string(s.columns[k].unit) + "}";
  }
  out += s.columns.empty() ? "]\n}\n" : "\n  ]\n}\n";
  return out;
}

}  // namespace sixmat
