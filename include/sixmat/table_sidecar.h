// The JSON file beside a CSV table (a run's metrics, a sweep's table) that
// says what its columns are measured in, and which sixmat and world made it:
//
//   {"table": "worm_metrics.csv", "layout": "wide", "sixmat_version": "..",
//    "world_file": "..", "world_fnv1a": "<16 hex digits>", "time_step": 0.01,
//    "columns": [{"name": "step", "unit": "steps"}, ...]}
//
// The units are the model's (docs/model.md section 1.6): length is the
// particle radius, time the model's time unit.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "sixmat/export.h"

namespace sixmat {

struct ColumnUnit {
  std::string name;
  std::string unit;  // "" for a label or a count without a unit
};

struct TableSidecar {
  std::string table;   // the table's file name
  std::string layout;  // "wide" (a column per quantity) or "long" (name,value rows)
  std::string world_file;
  std::string world_text;  // hashed (FNV-1a) into world_fnv1a
  double time_step = 0.0;
  std::vector<ColumnUnit> columns;
};

/// The sidecar's name: <table>.json beside it.
SIXMAT_API std::filesystem::path sidecar_file(const std::filesystem::path& table);

/// The sidecar's JSON text (with a newline).
SIXMAT_API std::string sidecar_json(const TableSidecar& s);

/// The unit of a metrics or sweep column by its name ("" when it has none
/// or is a plugin's own quantity).
SIXMAT_API std::string column_unit(const std::string& column);

}  // namespace sixmat
