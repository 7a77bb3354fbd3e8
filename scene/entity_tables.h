// [[entity]] tables and their `replicate` grids (docs/world_format.md): read
// first, counted over the whole file, and only then expanded into copies, so
// that a file asking for too many entities makes none.
#pragma once

#include <cstdint>
#include <vector>

#include "toml_values.h"
#include "world_definition.h"

namespace sixmat {

/// One [[entity]] table as written: the entity and its `replicate` grid, kept
/// unexpanded until the whole file's count of copies is known.
struct EntityTable {
  ComponentDef c;
  long long counts[3] = {1, 1, 1};
  double offset[3] = {0, 0, 0};
  bool replicated = false;
  SourcePlace replicate_at;
  long long copies() const { return counts[0] * counts[1] * counts[2]; }  // each <= kMaxReplicas
};

/// The jitter stream of copy `copy` of a replicate whose `jitter.seed` is
/// `seed`: h(h(seed) xor copy), h(x) being SplitMix64's first draw from state
/// x. Mixing both (not seed + copy) keeps one seed's copies off the streams
/// of the next seed's copies (docs/world_format.md section 2).
std::uint64_t replica_jitter_seed(std::uint64_t seed, long long copy);

/// Reads `replicate = { count = [nx, ny, nz], offset = [dx, dy, dz] }` into `e`.
void read_replicate(TomlReader& in, const toml::node& n, EntityTable& e);

/// Appends every entity of `tables` to `out`, copies of a replicate named
/// <name>_<k>, k = (ix ny + iy) nz + iz. Nothing when the entities or their
/// moving particles would be more than `limits` allows: then one error, at
/// the table that crosses the limit, and no copy made.
void expand_entities(TomlReader& in, const std::vector<EntityTable>& tables, const LoadLimits& limits,
                     std::vector<ComponentDef>& out);

}  // namespace sixmat
