// An entity's start state read from a `sixmat run --dump-state` file
// (index,entity,local,x,y,z,vx,vy,vz,mx,my,mz). The file is untrusted: its
// size and lines are bounded, every field is parsed and checked, and each
// problem is reported as file:line.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "core/initial_motion.h"

namespace sixmat {

/// Longest file and line read: a dump holds at most 2 x 10^7 moving
/// particles (world_limits.h) of about 230 bytes each at %.17g, but one
/// entity's start is read from it, so files past this are refused unread.
inline constexpr std::uintmax_t kMaxStateFileBytes = std::uintmax_t{1} << 30;
inline constexpr std::size_t kMaxStateLineBytes = 1024;

/// The rows of entity `entity` (locals 0 .. n-1, in order) of `file`. Throws
/// InputError, its messages "file:line: ..." (up to ErrorList's count), when
/// the file cannot be read, a line is malformed or not finite, or the
/// entity's rows are not exactly n in order. `named_at` says where the file
/// was named ("world.toml:7:9"), for the message of a file that is missing.
StartState read_state_file(const std::string& file, const std::string& entity, int n,
                           const std::string& named_at);

/// A state file read once, its rows of `entities` kept: the copies of a
/// `replicate` that start from one dump read it once, not once each.
struct StateFile {
  struct Row {
    long long line = 0, local = 0;
    std::array<double, 9> values{};  // x y z vx vy vz mx my mz
  };
  std::string file;
  long long lines = 0;
  std::map<std::string, std::vector<Row>> rows;  // by entity, in file order
  std::set<std::string> others;                  // some other entities' names, for messages
  std::vector<std::string> errors;               // the file's own problems (up to ErrorList's count)
};
/// Reads `file` (regular files only, at most kMaxStateFileBytes) for the
/// rows of `entities`; problems are kept in `errors`, for each entity that
/// asks.
StateFile read_state_rows(const std::string& file, const std::set<std::string>& entities, const std::string& named_at);
/// Entity `entity`'s start (n particles, locals 0 .. n-1 in order) from a
/// file read by read_state_rows; throws InputError as read_state_file.
StartState state_of(const StateFile& file, const std::string& entity, int n);

}  // namespace sixmat
