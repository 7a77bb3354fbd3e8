#include "sweep_table.h"

#include "sixmat/table_sidecar.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace sixmat::sweep {

namespace {

std::string number_text(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

const double* field(const RunResult& r, const std::string& name) {
  for (const auto& [n, v] : r.fields) {
    if (n == name) return &v;
  }
  return nullptr;
}

}  // namespace

std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

Table::Table(const SweepSpec& spec, std::vector<std::string> recorded) : spec_(spec), recorded_(std::move(recorded)) {
  columns_.push_back("run");
  for (const Vary& v : spec.vary) columns_.push_back(v.key);
  for (const char* c : {"end", "end_step", "steps", "entity", "particle"}) columns_.emplace_back(c);
  columns_.insert(columns_.end(), recorded_.begin(), recorded_.end());
  if (spec.wall_time) columns_.emplace_back("wall_s");
  columns_.emplace_back("message");
}

bool Table::has(const std::string& column) const {
  for (const std::string& c : columns_) {
    if (c == column) return true;
  }
  return false;
}

std::string Table::header() const {
  std::string s;
  for (const std::string& c : columns_) s += (s.empty() ? "" : ",") + csv_cell(c);
  return s + "\n";
}

std::string Table::text(const RunResult& r, const std::string& column) const {
  if (column == "run") return std::to_string(r.index);
  for (std::size_t k = 0; k < spec_.vary.size(); ++k) {
    if (column == spec_.vary[k].key) return run_values(spec_, r.index)[k];
  }
  if (column == "end") return end_name(r.end);
  if (column == "end_step") return r.end_step >= 0 ? std::to_string(r.end_step) : "";
  if (column == "steps") return r.end == End::Failed && r.steps == 0 ? "" : std::to_string(r.steps);
  if (column == "entity") return r.entity;
  if (column == "particle") return r.particle >= 0 ? std::to_string(r.particle) : "";
  if (column == "wall_s") return number_text(r.wall_seconds);
  if (column == "message") return r.message;
  if (const double* v = field(r, column)) return number_text(*v);
  return "";
}

std::string Table::row(const RunResult& r) const {
  std::string s;
  const std::vector<std::string> values = run_values(spec_, r.index);
  for (std::size_t c = 0; c < columns_.size(); ++c) {
    std::string cell;
    if (c >= 1 && c <= values.size()) cell = values[c - 1];  // the varied keys, as given
    else cell = text(r, columns_[c]);
    s += (c ? "," : "") + csv_cell(cell);
  }
  return s + "\n";
}

std::string Table::sidecar(const std::string& table, const std::string& world_text, double time_step) const {
  TableSidecar s;
  s.table = table;
  s.layout = "wide";
  s.world_file = spec_.world.string();
  s.world_text = world_text;
  s.time_step = time_step;
  for (const std::string& c : columns_) s.columns.push_back({c, column_unit(c)});
  return sidecar_json(s);
}

double Table::number(const RunResult& r, const std::string& column) const {
  const std::string t = text(r, column);
  if (t.empty()) return std::numeric_limits<double>::quiet_NaN();
  char* end = nullptr;
  const double x = std::strtod(t.c_str(), &end);
  return *end == '\0' ? x : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace sixmat::sweep
