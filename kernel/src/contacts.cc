#include "contacts.h"

#include <algorithm>
#include <cmath>

namespace sixmat {

namespace {

constexpr double kRange = 2.0;  // contact range: unit balls overlap below distance 2
// Stale moving rows are rebuilt in chunks of this many, each with its own edit
// list, so that the work split never depends on the thread count.
constexpr std::size_t kChunk = 16;
// Rows scanned for stale rows per block (each block lists its own), and stale
// terrain rows rebuilt per chunk (fixed, like kChunk).
constexpr int kListBlock = 512;
constexpr std::size_t kTerrainChunk = 32;

double sq_dist(const double* a, const double* b) {
  const double dx = b[0] - a[0], dy = b[1] - a[1], dz = b[2] - a[2];
  return dx * dx + dy * dy + dz * dz;
}

// Lists the rows [0, n) that `pick(first, last, list)` puts into the list of
// their block of kListBlock rows, blocks in parallel, then joins the lists in
// block order into `out`: ascending, whatever the thread count.
template <class Pick>
void list_rows(ThreadPool& pool, int n, std::vector<std::vector<std::uint32_t>>& lists,
               std::vector<std::uint32_t>& out, Pick&& pick) {
  const int blocks = (n + kListBlock - 1) / kListBlock;
  if (static_cast<int>(lists.size()) < blocks) lists.resize(blocks);
  pool.parallel_for(blocks, [&](int b0, int b1) {
    for (int b = b0; b < b1; ++b) {
      lists[b].clear();
      pick(b * kListBlock, std::min(n, (b + 1) * kListBlock), lists[b]);
    }
  }, 1);
  out.clear();
  for (int b = 0; b < blocks; ++b) out.insert(out.end(), lists[b].begin(), lists[b].end());
}

// True when x has moved at least sqrt(limit2) from ref, or is not finite: the
// comparison is written so that NaN counts as moved.
bool moved(const double* x, const double* ref, double limit2) { return !(sq_dist(x, ref) <= limit2); }

}  // namespace

void ContactCandidates::init(const State& state, double skin) {
  skin_ = skin;
  first_ = true;
  terrain_ref_.setZero(3, state.moving);
  moving_ref_.setZero(3, state.moving);
  terrain_rows_.assign(state.moving, {});
  moving_rows_.assign(state.moving, {});
  terrain_lists_.clear();
  moving_lists_.clear();
  terrain_stale_.clear();
  chunk_delta_.clear();
  moving_stale_.assign(state.moving, 0);
  stale_list_.clear();
  edits_.clear();
  // A reference position is within kMovingFraction skin of its particle, so
  // every partner of a search (radius 2 + skin) is binned within a cell of it.
  grid_.reset(state.moving, kRange + skin * (1.0 + kMovingFraction));
  nearness_.init(0);
  entries_ = 0;
  terrain_rebuilds_ = moving_rebuilds_ = 0;
}

void ContactCandidates::update(const State& state, const CollisionRules& rules,
                               const TerrainGrid& grid, ThreadPool& pool) {
  rebuild_terrain(state, rules, grid, pool);
  if (rules.any_may_hit_moving()) rebuild_moving(state, rules, pool);
  first_ = false;
}

void ContactCandidates::rebuild_terrain(const State& state, const CollisionRules& rules,
                                        const TerrainGrid& grid, ThreadPool& pool) {
  if (grid.count() == 0) return;
  const int n = state.moving;
  const double* p = state.p.data();
  const double radius = kRange + skin_;
  const double limit2 = (0.9 * skin_) * (0.9 * skin_);
  // Which rows are stale (terrain does not move, so each particle on its
  // own), listed per block of rows so that the list's order is fixed...
  list_rows(pool, n, terrain_lists_, terrain_stale_, [&](int first, int last, std::vector<std::uint32_t>& list) {
    for (int i = first; i < last; ++i) {
      if (!rules.with_terrain(i)) continue;
      if (first_ || moved(p + 3 * i, terrain_ref_.col(i).data(), limit2)) list.push_back(static_cast<std::uint32_t>(i));
    }
  });
  if (terrain_stale_.empty()) return;
  // ...then rebuilt in chunks of the list, which balances the threads
  // however the stale rows lie (fast entities rebuild often, slow ones rarely).
  const std::size_t chunks = (terrain_stale_.size() + kTerrainChunk - 1) / kTerrainChunk;
  chunk_delta_.assign(chunks, 0);
  pool.parallel_for(static_cast<int>(chunks), [&](int c0, int c1) {
    for (int c = c0; c < c1; ++c) {
      std::int64_t delta = 0;
      const std::size_t last = std::min(terrain_stale_.size(), (c + 1) * kTerrainChunk);
      for (std::size_t k = c * kTerrainChunk; k < last; ++k) {
        const std::uint32_t i = terrain_stale_[k];
        std::vector<std::uint32_t>& row = terrain_rows_[i];
        delta -= static_cast<std::int64_t>(row.size());
        terrain_ref_.col(i) = state.p.col(i);
        row.clear();
        grid.gather_within(state.p.col(i), radius, row);
        delta += static_cast<std::int64_t>(row.size());
      }
      chunk_delta_[c] = delta;
    }
  }, 1);
  terrain_rebuilds_ += static_cast<std::int64_t>(terrain_stale_.size());
  std::int64_t delta = 0;
  for (const std::int64_t d : chunk_delta_) delta += d;
  entries_ = static_cast<std::size_t>(static_cast<std::int64_t>(entries_) + delta);
}

void ContactCandidates::rebuild_row(const State& state, const CollisionRules& rules, std::uint32_t i,
                                    std::vector<RowEdit>& edits) {
  const double* p = state.p.data();
  const double* x = p + 3 * static_cast<std::size_t>(i);
  const double r2 = (kRange + skin_) * (kRange + skin_);
  std::vector<std::uint32_t>& row = moving_rows_[i];
  // Partners that kept their row and no longer are within 2 + skin drop i.
  for (const std::uint32_t j : row) {
    if (moving_stale_[j]) continue;
    if (!(sq_dist(x, p + 3 * static_cast<std::size_t>(j)) < r2)) edits.push_back({j, i, false});
  }
  row.clear();
  const bool source = rules.may_hit_moving(static_cast<int>(i));
  auto consider = [&](std::uint32_t j) {
    if (!(sq_dist(x, p + 3 * static_cast<std::size_t>(j)) < r2)) return;
    if (source && rules.moving_pair(state, static_cast<int>(i), static_cast<int>(j))) row.push_back(j);
    // A partner that kept its row takes i now; one rebuilding finds i itself.
    if (!moving_stale_[j] && rules.moving_pair(state, static_cast<int>(j), static_cast<int>(i))) {
      edits.push_back({j, i, true});
    }
  };
  const BlockLayout& layout = rules.layout();
  const int e = layout.owner[i];
  const bool scan = rules.scans_own(e);
  if (scan && rules.has_own(e)) {
    const Block b = layout.entities[e].block;
    for (int j = b.first; j < b.first + b.count; ++j) {
      if (j != static_cast<int>(i)) consider(static_cast<std::uint32_t>(j));
    }
  }
  if (gridded(rules, e)) {
    grid_.visit_near(x, [&](std::uint32_t j) {
      if (j == i || (scan && layout.owner[j] == e)) return;  // own pairs: scanned above
      consider(j);
    });
  }
  std::sort(row.begin(), row.end());
}

void ContactCandidates::rebuild_moving(const State& state, const CollisionRules& rules,
                                       ThreadPool& pool) {
  const int n = state.moving;
  const double* p = state.p.data();
  const double limit = kMovingFraction * skin_;
  const double limit2 = limit * limit;
  const BlockLayout& layout = rules.layout();
  const int entities = static_cast<int>(layout.entities.size());
  if (first_) nearness_.init(entities);
  nearness_.update(state, rules, kRange + skin_, kRange + 2.0 * skin_, pool);
  // An entity that left the grid is taken out (its rows keep their entries:
  // extra candidates are harmless and go at the particles' next rebuilds).
  for (int e = 0; e < entities; ++e) {
    if (!nearness_.left(e) || !rules.scans_own(e)) continue;
    const Block b = layout.entities[e].block;
    for (int i = b.first; i < b.first + b.count; ++i) grid_.remove(static_cast<std::uint32_t>(i));
  }
  // Which rows are stale: particles in the moving broad phase (they may hit,
  // or be hit by, a moving particle; their entity has own pairs or is in the
  // grid) that moved kMovingFraction skin, or whose entity joined the grid.
  // Listed per block of rows (as in rebuild_terrain); what depends on the
  // entity only is looked up once per entity.
  list_rows(pool, n, moving_lists_, stale_list_, [&](int first, int last, std::vector<std::uint32_t>& list) {
    int e = -1;
    bool in_grid = false, own = false, entered = false;
    for (int i = first; i < last; ++i) {
      if (layout.owner[i] != e) {
        e = layout.owner[i];
        in_grid = gridded(rules, e);
        own = rules.has_own(e);
        entered = in_grid && nearness_.entered(e);
      }
      const bool involved = (rules.may_hit_moving(i) || rules.may_be_hit(i)) && (in_grid || own);
      const bool stale = involved && (first_ || entered || moved(p + 3 * i, moving_ref_.col(i).data(), limit2));
      moving_stale_[i] = stale;
      if (stale) list.push_back(static_cast<std::uint32_t>(i));
    }
  });
  if (stale_list_.empty()) return;
  moving_rebuilds_ += static_cast<std::int64_t>(stale_list_.size());
  // Re-bin the stale particles at their new reference positions (serial: the
  // grid is shared), then rebuild their rows in parallel chunks.
  for (const std::uint32_t i : stale_list_) {
    moving_ref_.col(i) = state.p.col(i);
    if (gridded(rules, layout.owner[i])) grid_.place(i, p + 3 * static_cast<std::size_t>(i));
  }
  const std::size_t chunks = (stale_list_.size() + kChunk - 1) / kChunk;
  if (edits_.size() < chunks) edits_.resize(chunks);
  std::size_t old_entries = 0, new_entries = 0;
  for (const std::uint32_t i : stale_list_) old_entries += moving_rows_[i].size();
  pool.parallel_for(static_cast<int>(chunks), [&](int begin, int end) {
    for (int c = begin; c < end; ++c) {
      std::vector<RowEdit>& edits = edits_[c];
      edits.clear();
      const std::size_t last = std::min(stale_list_.size(), (c + 1) * kChunk);
      for (std::size_t k = c * kChunk; k < last; ++k) rebuild_row(state, rules, stale_list_[k], edits);
    }
  }, 1);
  for (const std::uint32_t i : stale_list_) new_entries += moving_rows_[i].size();
  // The edits touch rows that were not rebuilt: each row's set, kept sorted,
  // is the same whatever order the edits come in.
  for (std::size_t c = 0; c < chunks; ++c) {
    for (const RowEdit& ed : edits_[c]) {
      std::vector<std::uint32_t>& row = moving_rows_[ed.row];
      const auto it = std::lower_bound(row.begin(), row.end(), ed.j);
      const bool present = it != row.end() && *it == ed.j;
      if (ed.add && !present) {
        row.insert(it, ed.j);
        ++new_entries;
      } else if (!ed.add && present) {
        row.erase(it);
        ++old_entries;
      }
    }
  }
  entries_ = entries_ + new_entries - old_entries;
}

std::size_t ContactCandidates::bytes() const {
  std::size_t b = static_cast<std::size_t>(terrain_ref_.size() + moving_ref_.size()) * sizeof(double);
  for (const auto& r : terrain_rows_) b += r.capacity() * sizeof(std::uint32_t) + sizeof(r);
  for (const auto& r : moving_rows_) b += r.capacity() * sizeof(std::uint32_t) + sizeof(r);
  b += (terrain_stale_.capacity() + stale_list_.capacity()) * sizeof(std::uint32_t) + moving_stale_.capacity();
  for (const auto* lists : {&terrain_lists_, &moving_lists_}) {
    for (const auto& l : *lists) b += sizeof(l) + l.capacity() * sizeof(std::uint32_t);
  }
  b += chunk_delta_.capacity() * sizeof(std::int64_t);
  for (const auto& e : edits_) b += sizeof(e) + e.capacity() * sizeof(RowEdit);
  return b + grid_.bytes() + nearness_.bytes();
}

namespace {
inline void add_contacts(const std::vector<std::uint32_t>& row, const double* p, double xi,
                         double yi, double zi, double& cx, double& cy, double& cz) {
  for (const std::uint32_t j : row) {
    const double* q = p + 3 * static_cast<std::size_t>(j);
    const double dx = q[0] - xi, dy = q[1] - yi, dz = q[2] - zi;
    const double r2 = dx * dx + dy * dy + dz * dz;
    // min(0, 1 - 4/r2) is zero from r2 >= 4 on; a coincident pair contributes zero.
    if (!(r2 < 4.0) || r2 == 0.0) continue;
    const double f = 1.0 - 4.0 / r2;
    cx += dx * f;
    cy += dy * f;
    cz += dz * f;
  }
}
}  // namespace

void compute_contact_forces(const ContactCandidates& contacts, const State& state, int begin,
                            int end, Eigen::Matrix3Xd& contact) {
  const double* p = state.p.data();
  for (int i = begin; i < end; ++i) {
    const double xi = p[3 * i], yi = p[3 * i + 1], zi = p[3 * i + 2];
    double cx = 0.0, cy = 0.0, cz = 0.0;
    add_contacts(contacts.moving_row(i), p, xi, yi, zi, cx, cy, cz);
    add_contacts(contacts.terrain_row(i), p, xi, yi, zi, cx, cy, cz);
    contact(0, i) = cx;
    contact(1, i) = cy;
    contact(2, i) = cz;
  }
}

}  // namespace sixmat
