// Opening a run's outputs under its output folder (--out) without following
// symbolic links: the folder is opened once, and every output is reached
// from it with openat, O_NOFOLLOW on each part of its name. A link planted
// inside the folder (out/victim.csv -> ../precious, out/escape -> ../outside)
// is refused with a message that names it, instead of being written through.
// Names that are absolute or climb out with '..' are refused before this
// (apps: output_checks.h); with --allow-any-path they, and links, are
// followed as the user wrote them.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

#include "file_write.h"

namespace sixmat {

class OutputFolder {
 public:
  /// Creates `dir` (and its parents) when missing and opens it. The folder
  /// itself may be reached through links: the user named it.
  OutputFolder(const std::filesystem::path& dir, bool allow_any_path);
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  const std::filesystem::path& path() const { return dir_; }
  int fd() const { return fd_; }
  /// The path writers and messages use for `name` (dir / name; an absolute
  /// name as it is, with --allow-any-path).
  std::filesystem::path join(const std::string& name) const;

  /// Before the run: `name` can be created or rewritten as a file (`folder`:
  /// as a folder of frames), its folders exist and none of it is a link.
  void check_writable(const std::string& name, bool folder = false) const;
  /// Opens `name` for writing: truncated, or (append) added to. Returns the
  /// descriptor (the caller closes it).
  int open_for_writing(const std::string& name, bool append) const;
  /// Writes `bytes` as `name` whole and atomically (file_write.h): a
  /// temporary file beside it, renamed over it; what is not a regular file
  /// there is refused and left as it is.
  void write_file(const std::string& name, std::string_view bytes) const;
  /// Opens an existing file for reading (and, with `write`, cutting);
  /// returns -1 when it does not exist. A link is refused.
  int open_existing(const std::string& name, bool write) const;

 private:
  bool follows(const std::string& name) const;
  // Opens the folder that holds `name`'s last part; returns its descriptor
  // and puts the last part in `leaf`.
  int parent_of(const std::string& name, std::string& leaf) const;
  [[noreturn]] void refuse_link(int dirfd, const std::string& leaf, const std::string& shown) const;

  std::filesystem::path dir_;
  int fd_ = -1;
  bool allow_any_;
};

}  // namespace sixmat
