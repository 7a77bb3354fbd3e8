#include "step/pieces.h"

#include <algorithm>

namespace sixmat {

namespace {

// Each part cut into pieces of about kRowsPerPiece rows (at least
// kMinPieces): a thread runs its own part's pieces, then what is left of the
// other's. The parts' cut follows the cores' speed only every kProfileEvery
// steps, and a core slowed down (another tenant on its physical core) in
// between would leave the other waiting. Measured on 2 threads: crowd_100
// (3,100 rows a part) ran best at 4 pieces a part (8 or 16: 4 - 9% slower),
// crowd_1000 (35,000) at 32 (4 - 5% faster than 4: the wait for the last
// piece is shorter).
constexpr int kRowsPerPiece = 800;
constexpr int kMinPieces = 4;
constexpr int kMaxPieces = 64;

}  // namespace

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

void run_pieces(World& world, const RowParts& parts, const std::vector<Piece>& pieces,
                const std::vector<int>& first, bool timed, double weight,
                const std::function<void(int, const Piece&, PhaseLaps&)>& work) {
  using Clock = PhaseLaps::Clock;
  PhaseLaps first_piece(false);
  std::vector<double> piece_seconds(timed ? pieces.size() : 0, 0.0);
  const Clock::time_point start = timed ? Clock::now() : Clock::time_point{};
  // One reference captured: the job's std::function keeps it inline (a
  // lambda of several references would be allocated every step).
  struct Job {
    const std::vector<Piece>& pieces;
    const std::function<void(int, const Piece&, PhaseLaps&)>& work;
    bool timed;
    PhaseLaps& first_piece;
    std::vector<double>& piece_seconds;
  } job{pieces, work, timed, first_piece, piece_seconds};
  world.pool().parallel_items(first, [&job](int k) {
    const Clock::time_point piece_start = job.timed ? Clock::now() : Clock::time_point{};
    PhaseLaps laps(job.timed && k == 0);
    job.work(k, job.pieces[k], laps);
    if (job.timed && k == 0) job.first_piece = laps;
    if (job.timed) job.piece_seconds[k] = std::chrono::duration<double>(Clock::now() - piece_start).count();
  });
  if (!timed) return;
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();
  double sum = 0.0;
  for (const double s : first_piece.seconds) sum += s;
  const double scale = sum > 0.0 ? weight * wall / sum : 0.0;
  for (int ph = 0; ph < static_cast<int>(Phase::kCount); ++ph) {
    if (first_piece.seconds[ph] > 0.0) world.profile.add(static_cast<Phase>(ph), scale * first_piece.seconds[ph]);
  }
  std::vector<double> part_seconds(parts.parts, 0.0);
  for (std::size_t k = 0; k < pieces.size(); ++k) part_seconds[pieces[k].home] += piece_seconds[k];
  world.rebalance_row_parts(part_seconds);
}

}  // namespace sixmat
