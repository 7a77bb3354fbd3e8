// Writing a whole file so that nothing but a regular file is ever replaced
// and a crash leaves the old file or the new one, never half of either: the
// bytes go to a temporary FILE.tmp.<16 random hex digits> beside the target,
// created (never opened) with O_EXCL | O_NOFOLLOW, then fsync, rename over
// the target, fsync of the folder. A target that exists and is not a regular
// file (a FIFO, a device node, a socket, a folder, a symbolic link, among
// them /dev/stdout and /dev/null) is refused with its kind named, before any
// byte is written, and left as it is: it is never replaced, and never
// written through.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

#include "sixmat/export.h"

namespace sixmat {

/// An output that cannot be written where it is asked for: a link, a missing
/// or unwritable folder, a name too long, a FIFO or device where a file
/// belongs. Bad input: found before the first step where it can be (exit 2).
class SIXMAT_API OutputPathError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// What `leaf` in the folder open as `dirfd` is when it exists and is no
/// regular file: "a FIFO", "a device node", "a socket", "a folder", "a
/// symbolic link"; "" for a regular file or nothing there.
std::string special_file_kind(int dirfd, const std::string& leaf);

/// Writes `bytes` as `leaf` of the folder open as `dirfd`, atomically (see
/// above); `shown` names the file in messages. Throws OutputPathError for a
/// target that is not a regular file, std::runtime_error naming the file
/// for a failing write.
void write_file_at(int dirfd, const std::string& leaf, const std::string& shown,
                   std::string_view bytes);

/// The same for a path as the user gave it: its folder is reached as
/// written (links and all: the user named it), the file itself is never a
/// link followed or a special file replaced.
void write_file_durably(const std::filesystem::path& file, std::string_view bytes);

/// Opens `file` for writing in place, a frame at a time (a trajectory a
/// script writes): truncated, or with `append` added to. The folder is
/// reached as written; the file itself must be a regular file or absent: a
/// link, FIFO, device node, socket or folder there is refused (OutputPathError)
/// before a byte is written, and never blocks the open. Returns the
/// descriptor; the caller closes it.
int open_file_for_writing(const std::filesystem::path& file, bool append);

}  // namespace sixmat
