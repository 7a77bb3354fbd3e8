// Reading files whose size the user (or someone who handed them a file)
// controls: world files, checkpoints, plugin libraries. The size is checked
// before anything is allocated, the read is capped in case the file grows,
// and what is not a regular file (a directory, a FIFO, /dev/zero) is
// refused without blocking on it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>

#include "sixmat/export.h"

namespace sixmat {

/// A file that cannot be read within its limits; the message is
/// "FILE: ..." and says why (missing, a directory, a FIFO, too large).
class SIXMAT_API FileReadError : public std::runtime_error {
 public:
  FileReadError(const std::string& message, bool too_large, std::uint64_t size)
      : std::runtime_error(message), too_large_(too_large), size_(size) {}
  /// True when the only problem is the size (size() holds it).
  bool too_large() const { return too_large_; }
  std::uint64_t size() const { return size_; }

 private:
  bool too_large_;
  std::uint64_t size_;
};

/// The whole of `file`, at most `max_bytes`. `what` names it in messages
/// ("the world file": "FILE: cannot open the world file (...)").
std::string read_bounded_file(const std::filesystem::path& file, std::uint64_t max_bytes,
                              const std::string& what);

/// The size of `file` after checking, without blocking, that it is a
/// regular file (a FIFO, a device or a folder: FileReadError); for readers
/// that stream a file of any size (a trajectory) and bound what they
/// allocate by it.
std::uint64_t regular_file_size(const std::filesystem::path& file, const std::string& what);

/// Hands `file` to `chunk` piece by piece (no whole copy in memory), with the
/// same refusals as read_bounded_file.
void read_file_chunks(const std::filesystem::path& file, std::uint64_t max_bytes,
                      const std::string& what,
                      const std::function<void(const char*, std::size_t)>& chunk);

}  // namespace sixmat
