#include "sweep_outputs.h"

#include <unistd.h>

#include <cmath>
#include <stdexcept>

#include "cli.h"
#include "interrupt.h"

namespace sixmat::cli {

namespace fs = std::filesystem;

SweepOutputs::SweepOutputs(const sweep::Table& table, const OutputFolder& out, const std::string& table_name,
                           const OutputFolder* dumps, long long total, bool progress)
    : table_(table), table_file_(out.join(table_name)), dumps_(dumps), total_(total),
      progress_(progress && ::isatty(STDERR_FILENO)) {
  const int fd = out.open_for_writing(table_name, false);
  out_ = ::fdopen(fd, "wb");
  if (!out_) {
    ::close(fd);
    throw std::runtime_error(table_file_.string() + ": cannot write the table");
  }
  const std::string header = table_.header();
  std::fwrite(header.data(), 1, header.size(), out_);
  std::fflush(out_);
}

SweepOutputs::~SweepOutputs() {
  if (out_) std::fclose(out_);
}

std::string SweepOutputs::dump_name(long long index) const {
  const int width = static_cast<int>(std::to_string(std::max<long long>(total_ - 1, 0)).size());
  std::string k = std::to_string(index);
  if (static_cast<int>(k.size()) < width) k.insert(0, static_cast<std::size_t>(width) - k.size(), '0');
  return "run_" + k + ".csv";
}

fs::path SweepOutputs::dump_file(long long index) const { return dumps_ ? dumps_->join(dump_name(index)) : fs::path(); }

void SweepOutputs::put(sweep::RunResult r) {
  ++resolved_;
  if (dumps_ && !r.dump.empty()) {
    dumps_->write_file(dump_name(r.index), r.dump);  // as `sixmat run --dump-state` writes it
  }
  r.dump.clear();
  pending_.emplace(r.index, std::move(r));
  flush();
}

void SweepOutputs::flush() {
  for (auto it = pending_.find(next_); it != pending_.end(); it = pending_.find(next_)) {
    if (it->second.end != sweep::End::NotRun) {
      const std::string row = table_.row(it->second);
      SignalsHeld held;  // a second Ctrl-C waits for the row's end
      std::fwrite(row.data(), 1, row.size(), out_);
      std::fflush(out_);
      rows_.push_back(std::move(it->second));
    }
    pending_.erase(it);
    ++next_;
  }
}

double SweepOutputs::seconds() const {
  const auto end = end_ == std::chrono::steady_clock::time_point{} ? std::chrono::steady_clock::now() : end_;
  return std::chrono::duration<double>(end - start_).count();
}

void SweepOutputs::tick() {
  if (!progress_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_tick_ < std::chrono::milliseconds(250)) return;
  last_tick_ = now;
  const double s = seconds(), rate = s > 0 ? resolved_ / s : 0.0;
  std::fprintf(stderr, "\rsweep: %lld/%lld runs  %.2f runs/s  %.0f s left   ", resolved_, total_, rate,
               rate > 0 ? (total_ - resolved_) / rate : 0.0);
}

const std::vector<sweep::RunResult>& SweepOutputs::finish() {
  end_ = std::chrono::steady_clock::now();
  // After an interrupt the runs handed back leave gaps: the rest is written in order.
  while (!pending_.empty()) {
    next_ = pending_.begin()->first;
    flush();
  }
  if (progress_) std::fprintf(stderr, "\r%70s\r", "");
  if (out_ && (std::fclose(out_) != 0)) {
    out_ = nullptr;
    throw std::runtime_error(table_file_.string() + ": cannot write the table");
  }
  out_ = nullptr;
  return rows_;
}

long long SweepOutputs::count(sweep::End end) const {
  long long n = 0;
  for (const sweep::RunResult& r : rows_) n += r.end == end;
  return n;
}

std::string share_line(const sweep::ShareSpec& s, const sweep::Table& table, const std::vector<sweep::RunResult>& rows) {
  long long hits = 0;
  for (const sweep::RunResult& r : rows) {
    const double x = table.number(r, s.column);
    hits += std::isfinite(x) && (!s.above || x > *s.above) && (!s.below || x < *s.below);
  }
  std::string bound;
  char buf[96];
  if (s.above) {
    std::snprintf(buf, sizeof buf, " > %g", *s.above);
    bound += s.column + buf;
  }
  if (s.below) {
    std::snprintf(buf, sizeof buf, " < %g", *s.below);
    bound += (bound.empty() ? s.column : " and") + std::string(buf);
  }
  const double share = rows.empty() ? 0.0 : 100.0 * static_cast<double>(hits) / static_cast<double>(rows.size());
  std::snprintf(buf, sizeof buf, "%lld of %zu runs (%.1f%%)", hits, rows.size(), share);
  return s.name + ": " + buf + " have " + bound;
}

}  // namespace sixmat::cli
