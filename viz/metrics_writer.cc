#include "metrics_writer.h"

#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "file_write.h"
#include "sixmat/table_sidecar.h"


namespace sixmat::viz {

namespace {

const Terrain* progress_terrain(const Simulation& sim) {
  for (std::size_t k = 0; k < sim.terrains().size(); ++k) {
    const Terrain& t = sim.terrain_object(static_cast<int>(k));
    if (t.has_progress()) return &t;
  }
  return nullptr;
}

/// A CSV field: quoted when it holds a comma, quote or newline.
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

void append_number(std::string& out, double x) {
  char buf[40];
  // to_chars with a precision writes what printf's %.10g does, faster.
  out.append(buf, std::to_chars(buf, buf + sizeof buf, x, std::chars_format::general, 10).ptr);
}

std::string number(double x) {
  std::string s;
  append_number(s, x);
  return s;
}

}  // namespace

MetricsWriter::MetricsWriter(const std::filesystem::path& file, const Simulation& sim, bool append,
                             Layout layout)
    : file_(file), layout_(layout) {
  wide_ = {"step",     "time",    "entity",        "cx",         "cy",
           "cz",       "progress", "lateral",      "progress_unit", "on_terrain",
           "left_terrain_step", "max_bond_stretch"};
  for (std::size_t e = 0; e < sim.entities().size(); ++e) {
    std::vector<int> map;
    for (const std::string& name : sim.observable_names(static_cast<int>(e))) {
      int c = -1;
      for (std::size_t j = 0; j < observables_.size(); ++j) {
        if (observables_[j] == name) c = static_cast<int>(j);
      }
      if (c < 0) {
        observables_.push_back(name);
        c = static_cast<int>(observables_.size()) - 1;
      }
      map.push_back(c);
    }
    obs_column_.push_back(std::move(map));
  }
  wide_.insert(wide_.end(), observables_.begin(), observables_.end());
  columns_ = layout_ == Layout::Wide ? wide_ : std::vector<std::string>{"step", "time", "entity", "name", "value"};
  // Opened as every output is (support/file_write.h): never through a link, never into a FIFO.
  const int fd = open_file_for_writing(file, append);
  out_ = ::fdopen(fd, append ? "ab" : "wb");
  if (!out_) {
    const int err = errno;
    ::close(fd);
    throw std::runtime_error(file.string() + ": cannot write metrics: " + std::strerror(err));
  }
  if (append) return;
  write_sidecar(sim);
  std::string header;
  for (const std::string& c : columns_) header += (header.empty() ? "" : ",") + csv_field(c);
  header += '\n';
  if (std::fwrite(header.data(), 1, header.size(), out_) != header.size() ||
      std::fflush(out_) != 0) {
    throw std::runtime_error(file.string() + ": writing metrics failed: " + std::strerror(errno));
  }
}

MetricsWriter::~MetricsWriter() {
  if (out_) std::fclose(out_);
}

void MetricsWriter::write_sidecar(const Simulation& sim) const {
  TableSidecar s;
  s.table = file_.filename().string();
  s.layout = layout_ == Layout::Wide ? "wide" : "long";
  s.world_file = sim.file();
  s.world_text = sim.text();
  s.time_step = sim.time_step();
  const Terrain* road = progress_terrain(sim);
  const std::string progress = road && road->progress_unit() ? road->progress_unit() : "";
  // The long layout's value column holds the wide layout's quantities: the
  // sidecar lists those, with their units, after its own columns.
  if (layout_ == Layout::Long) {
    for (const char* c : {"step", "time", "entity", "name", "value"}) s.columns.push_back({c, column_unit(c)});
  }
  for (const std::string& c : wide_) {
    std::string unit = column_unit(c);
    if (c == "progress") unit = progress;
    s.columns.push_back({c, unit});
  }
  const std::filesystem::path f = sidecar_file(file_);
  write_file_durably(f, sidecar_json(s));  // whole and atomic, never through a link
}

void MetricsWriter::write(const Simulation& sim, const TerrainContact* contact) {
  const Terrain* road = progress_terrain(sim);
  const std::string unit = road && road->progress_unit() ? road->progress_unit() : "";
  const double time = sim.step_count() * sim.time_step();
  const auto p = sim.positions();
  buffer_.clear();
  const std::string step = std::to_string(sim.step_count());
  const std::string time_text = number(time);
  cells_.assign(wide_.size(), std::string());
  for (std::size_t e = 0; e < sim.entities().size(); ++e) {
    const ComponentInfo& slot = sim.entities()[e];
    const Eigen::Vector3d c =
        slot.count > 0 ? Eigen::Vector3d(p.middleCols(slot.first, slot.count).rowwise().mean())
                       : Eigen::Vector3d::Zero();
    for (auto& cell : cells_) cell.clear();
    cells_[0] = step;
    cells_[1] = time_text;
    cells_[2] = csv_field(slot.name);
    for (int d = 0; d < 3; ++d) append_number(cells_[3 + static_cast<std::size_t>(d)], c[d]);
    if (road) {
      const Progress pr = road->progress(c);
      append_number(cells_[6], pr.along);
      append_number(cells_[7], pr.lateral);
      cells_[8] = csv_field(unit);
    }
    if (contact && contact->has_terrain() && e < contact->state().size()) {
      const EntityContact& ec = contact->entity(e);
      cells_[9] = ec.on ? "1" : "0";
      if (!ec.on && ec.left_step >= 0) cells_[10] = std::to_string(ec.left_step);
    }
    append_number(cells_[11], sim.max_bond_stretch(static_cast<int>(e)));
    if (e < obs_column_.size()) {
      for (std::size_t k = 0; k < obs_column_[e].size(); ++k) {
        append_number(cells_[12 + static_cast<std::size_t>(obs_column_[e][k])],
                      sim.observable(static_cast<int>(e), static_cast<int>(k)));
      }
    }
    if (layout_ == Layout::Wide) {
      for (std::size_t k = 0; k < cells_.size(); ++k) {
        if (k) buffer_ += ',';
        buffer_ += cells_[k];
      }
      buffer_ += '\n';
      ++rows_;
      continue;
    }
    for (std::size_t k = 3; k < cells_.size(); ++k) {
      if (k == 8 || cells_[k].empty()) continue;  // progress_unit is a label: the sidecar has it
      buffer_ += cells_[0] + ',' + cells_[1] + ',' + cells_[2] + ',' + csv_field(wide_[k]) + ',' + cells_[k] + '\n';
      ++rows_;
    }
  }
  if (std::fwrite(buffer_.data(), 1, buffer_.size(), out_) != buffer_.size() ||
      std::fflush(out_) != 0) {
    throw std::runtime_error(file_.string() + ": writing metrics failed: " + std::strerror(errno));
  }
}

}  // namespace sixmat::viz
