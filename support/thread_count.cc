#include "thread_count.h"

#include "sixmat/errors.h"

namespace sixmat {

std::string thread_count_problem(long long threads) {
  if (threads >= 0 && threads <= kMaxThreads) return "";
  return "'threads' = " + std::to_string(threads) + " is out of range: it must be between 0 and " +
         std::to_string(kMaxThreads) + " (0: automatic)";
}

int checked_thread_count(long long threads, const std::string& where) {
  const std::string problem = thread_count_problem(threads);
  if (!problem.empty()) throw InputError({where + ": " + problem});
  return static_cast<int>(threads);
}

}  // namespace sixmat
