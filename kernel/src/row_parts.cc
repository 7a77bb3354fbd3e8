#include "row_parts.h"

#include <algorithm>
#include <cstdint>

namespace sixmat {

namespace {
// Work of a row besides its bond entries (R, C, integration), in entries.
constexpr double kRowWork = 8.0;
}  // namespace

void RowParts::build(const BlockLayout& layout, const BondRows& bonds, int part_count) {
  parts = std::max(1, part_count);
  const int entities = static_cast<int>(layout.entities.size());
  std::vector<double> work(static_cast<std::size_t>(entities) + 1, 0.0);  // prefix sums
  for (int e = 0; e < entities; ++e) {
    const Block b = layout.entities[e].block;
    double w = kRowWork * b.count;
    if (bonds.row_start.size() > static_cast<std::size_t>(b.first + b.count)) {
      w += bonds.row_start[b.first + b.count] - bonds.row_start[b.first];
    }
    work[e + 1] = work[e] + w;
  }
  const double total = work[entities];
  entity_begin.assign(parts + 1, entities);
  row_begin.assign(parts + 1, layout.moving);
  entity_begin[0] = 0;
  row_begin[0] = 0;
  // Cut k at the entity boundary nearest to an even share k / parts.
  for (int k = 1; k < parts; ++k) {
    const double goal = total * k / parts;
    const int lo = entity_begin[k - 1];
    int cut = static_cast<int>(std::lower_bound(work.begin() + lo, work.end(), goal) - work.begin());
    if (cut > lo && goal - work[cut - 1] < work[std::min(cut, entities)] - goal) --cut;
    cut = std::clamp(cut, lo, entities);
    entity_begin[k] = cut;
    row_begin[k] = cut < entities ? layout.entities[cut].block.first : layout.moving;
  }
  double largest = 0.0;
  for (int k = 0; k < parts; ++k) largest = std::max(largest, work[entity_begin[k + 1]] - work[entity_begin[k]]);
  aligned = parts == 1 || total == 0.0 || largest <= kImbalance * total / parts;
}

}  // namespace sixmat
