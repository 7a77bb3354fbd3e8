#include "fused_phases.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>
#include <vector>

#include "divergence.h"
#include "entity_faults.h"
#include "step.h"

namespace sixmat {

bool integrate_rows(State& st, double t, int begin, int end) {
  bool finite = true;
  for (int i = begin; i < end; ++i) {
    const double d = st.d[i];
    for (int a = 0; a < 3; ++a) {
      const double v = ((d * st.v(a, i) + st.bond(a, i)) + st.contact(a, i)) + st.r(a, i);
      const double p = st.p(a, i) + t * v;
      st.v_next(a, i) = v;
      st.p_next(a, i) = p;
      finite = finite && std::isfinite(p) && std::isfinite(v);
    }
  }
  return finite;
}

namespace {

using Clock = std::chrono::steady_clock;

// The phases of a part, in the order they run, and the profile's name for each.
// kPrescan is the next update's work on the new positions (ContactCandidates::ahead).
enum Stage { kReact, kRemember, kBonds, kContacts, kIntegrate, kPrescan, kStages };
constexpr std::array<Phase, kStages> kStagePhase = {Phase::React,     Phase::Remember,  Phase::Bonds,
                                                     Phase::Contacts,  Phase::Integrate, Phase::BroadPhase};

// Adds the time since the last lap to a stage (only when active).
class Laps {
 public:
  explicit Laps(bool active) : active_(active) {
    if (active_) last_ = Clock::now();
  }
  void lap(double& seconds) {
    if (!active_) return;
    const Clock::time_point now = Clock::now();
    seconds += std::chrono::duration<double>(now - last_).count();
    last_ = now;
  }

 private:
  bool active_;
  Clock::time_point last_{};
};

// A part's share of the job: entities [e0, e1), rows [r0, r1), of part `home`.
struct Piece {
  int e0, e1, r0, r1, home;
};

// Each part cut into pieces of about kRowsPerPiece rows (at least
// kMinPieces), at entity boundaries, in row order; first[k] is part k's
// first piece. A thread runs its own part's pieces, then what is left of the
// other's: the parts' cut follows the cores' speed only every kProfileEvery
// steps, and a core slowed down (another tenant on its physical core) in
// between would leave the other waiting. Measured on 2 threads: crowd_100
// (3,100 rows a part) ran best at 4 pieces a part (8 or 16: 4 - 9% slower),
// crowd_1000 (35,000) at 32 (4 - 5% faster than 4: the wait for the last
// piece is shorter).
constexpr int kRowsPerPiece = 800;
constexpr int kMinPieces = 4;
constexpr int kMaxPieces = 64;
void cut_pieces(const BlockLayout& layout, const RowParts& parts, std::vector<Piece>& pieces,
                std::vector<int>& first) {
  pieces.clear();
  first.assign(static_cast<std::size_t>(parts.parts) + 1, 0);
  for (int k = 0; k < parts.parts; ++k) {
    first[k] = static_cast<int>(pieces.size());
    const int e_end = parts.entity_begin[k + 1], rows = parts.row_begin[k + 1] - parts.row_begin[k];
    // One thread keeps kMinPieces: the pieces only balance threads, and 64
    // pieces of crowd_1000 ran 1 - 3% slower on one thread than 4.
    const int count = parts.parts == 1 ? kMinPieces : std::clamp(rows / kRowsPerPiece, kMinPieces, kMaxPieces);
    int e = parts.entity_begin[k];
    for (int q = 0; q < count && e < e_end; ++q) {
      // Entities until the piece's share of rows is reached (the last takes the rest).
      const int goal = parts.row_begin[k] + static_cast<int>(static_cast<long long>(rows) * (q + 1) / count);
      const int e_start = e;
      while (e < e_end && (q == count - 1 || layout.entities[e].block.first < goal || e == e_start)) ++e;
      if (q < count - 1) e = parts.snap_to_group(layout, e, e_start, e_end, goal);
      const int r0 = layout.entities[e_start].block.first;
      const int r1 = e < e_end ? layout.entities[e].block.first : parts.row_begin[k + 1];
      pieces.push_back({e_start, e, r0, r1, k});
    }
  }
  first[parts.parts] = static_cast<int>(pieces.size());
}

}  // namespace

int run_fused_phases(World& world, const RowParts& parts, bool timed, double weight,
                     const std::vector<double>* runaway_limits) {
  State& st = world.state;
  const int entities = static_cast<int>(world.layout.entities.size());
  EntityFaults react(entities), remember(entities);
  std::vector<Piece> pieces;
  std::vector<int> first_piece;
  cut_pieces(world.layout, parts, pieces, first_piece);
  std::vector<std::uint8_t> finite(pieces.size(), 1);  // a word per piece: no sharing
  std::vector<int> runaway(runaway_limits ? pieces.size() : 0, st.moving);  // lowest row per piece
  std::array<double, kStages> first_part{};
  std::vector<double> piece_seconds(timed ? pieces.size() : 0, 0.0);
  ContactCandidates& contacts = world.contacts;
  const bool ahead = contacts.wants_ahead();
  if (ahead) contacts.begin_ahead(static_cast<int>(pieces.size()));
  const Clock::time_point start = timed ? Clock::now() : Clock::time_point{};
  world.pool().parallel_items(first_piece, [&](int k) {
    const Clock::time_point piece_start = timed ? Clock::now() : Clock::time_point{};
    Laps laps(timed && k == 0);
    const int e0 = pieces[k].e0, e1 = pieces[k].e1;
    const int r0 = pieces[k].r0, r1 = pieces[k].r1;
    react.run(world.layout, e0, e1, st.r, [&](int e) { react_entity(world, e); });
    laps.lap(first_part[kReact]);
    remember.run(world.layout, e0, e1, st.m_next, [&](int e) { remember_entity(world, e); });
    laps.lap(first_part[kRemember]);
    compute_entity_bonds(world.bonds, st, world.layout, e0, e1, st.bond);
    laps.lap(first_part[kBonds]);
    compute_contact_forces(world.contacts, st, r0, r1, st.contact);
    laps.lap(first_part[kContacts]);
    finite[k] = integrate_rows(st, world.settings.time_step, r0, r1);
    if (runaway_limits) {
      const int i = first_runaway_row(world, st.p_next, *runaway_limits, r0, r1);
      if (i < r1) runaway[k] = i;
    }
    laps.lap(first_part[kIntegrate]);
    if (ahead) contacts.ahead(st, st.p_next.data(), world.collisions, k, r0, r1);
    laps.lap(first_part[kPrescan]);
    if (timed) piece_seconds[k] = std::chrono::duration<double>(Clock::now() - piece_start).count();
  });
  if (timed) {
    // The first piece's stages, scaled so that they add up to the job's wall
    // time (the wait for the slowest part included).
    const double wall = std::chrono::duration<double>(Clock::now() - start).count();
    double sum = 0.0;
    for (const double s : first_part) sum += s;
    const double scale = sum > 0.0 ? weight * wall / sum : 0.0;
    for (int s = 0; s < kStages; ++s) world.profile.add(kStagePhase[s], scale * first_part[s]);
  }
  // Before anything can throw: the parts' times (their pieces' sums) steer the next cuts.
  if (timed) {
    std::vector<double> part_seconds(parts.parts, 0.0);
    for (std::size_t k = 0; k < pieces.size(); ++k) part_seconds[pieces[k].home] += piece_seconds[k];
    world.rebalance_row_parts(part_seconds);
  }
  react.raise(world, "React", "R (from the plugin's React)");
  if (std::find(finite.begin(), finite.end(), 0) != finite.end()) {
    for (int i = 0; i < st.moving; ++i) {
      if (!st.v_next.col(i).allFinite()) fail_diverged(world, i, "velocity is not finite");
      if (!st.p_next.col(i).allFinite()) fail_diverged(world, i, "position is not finite");
    }
  }
  remember.raise(world, "Remember", "memory (from the plugin's Remember)");
  return runaway.empty() ? st.moving : *std::min_element(runaway.begin(), runaway.end());
}

}  // namespace sixmat
