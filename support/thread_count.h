// The one check of a thread count, for every door that takes one: the world
// file's [simulation] threads, `--threads` of run, resume, serve, view and
// sweep, Python's World.load(threads=) and w.threads. 1 to kMaxThreads
// threads, 0 for automatic (the machine's cores); a negative count or one
// past the limit is bad input, never clamped nor taken as automatic.
#pragma once

#include <string>

#include "sixmat/world_limits.h"

namespace sixmat {

/// Why `threads` is refused ("" when it is taken), in the words of the
/// world file's own check: "'threads' = 1000 is out of range: it must be
/// between 0 and 256 (0: automatic)".
std::string thread_count_problem(long long threads);

/// `threads` as an int when taken; otherwise throws InputError
/// "<where>: <problem>" (`where` names the door: "--threads",
/// "World.load(threads=...)").
int checked_thread_count(long long threads, const std::string& where);

}  // namespace sixmat
