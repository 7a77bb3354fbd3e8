#include "output_checks.h"

#include <fcntl.h>
#include <unistd.h>

namespace sixmat::cli {

namespace fs = std::filesystem;

void check_output_locations(const OutputDef& out, const std::string& world_file, bool allow_any) {
  if (allow_any) return;
  ErrorList errors;
  for (const auto& [key, name] : {std::pair<const char*, const std::string*>{"trajectory", &out.trajectory},
                                  {"image", &out.image},
                                  {"animation", &out.animation},
                                  {"metrics", &out.metrics},
                                  {"plots", &out.plots},
                                  {"viewer", &out.viewer}}) {
    if (name->empty()) continue;
    const SourcePlace at = out.places.count(key) ? out.places.at(key) : SourcePlace{world_file, 1, 1};
    const fs::path p(*name);
    if (p.is_absolute()) {
      errors.add(at, "output path '" + *name + "' is absolute; outputs go under --out (use --allow-any-path to permit)");
      continue;
    }
    for (const auto& part : p) {
      if (part == "..") {
        errors.add(at, "output path '" + *name +
                           "' leaves the output folder with '..' (use --allow-any-path to permit)");
        break;
      }
    }
  }
  errors.throw_if_any();
}

void check_outputs_writable(const OutputFolder& folder, const OutputDef& out) {
  for (const auto& [key, name] : output_files(out)) {
    const bool frames_folder = key == "animation" && name != out.animation;
    folder.check_writable(name, frames_folder);
  }
}

void check_user_file(const fs::path& file, const std::string& what) {
  if (file.empty()) return;
  const fs::path parent = file.parent_path().empty() ? fs::path(".") : file.parent_path();
  std::error_code ec;
  const fs::path shown_parent = fs::absolute(parent, ec).lexically_normal();
  if (!fs::is_directory(parent, ec)) {
    throw OutputPathError(file.string() + ": the " + what + "'s folder " + shown_parent.string() +
                          " does not exist");
  }
  if (::access(parent.c_str(), W_OK | X_OK) != 0) {
    throw OutputPathError(file.string() + ": the " + what + "'s folder " + shown_parent.string() +
                          " is not writable");
  }
  if (fs::is_directory(file, ec)) throw OutputPathError(file.string() + ": the " + what + " names a folder, not a file");
  // A FIFO, a device node or a link there is neither written through nor replaced (support/file_write.h).
  const std::string kind = special_file_kind(AT_FDCWD, file.string());
  if (!kind.empty()) {
    throw OutputPathError(file.string() + ": the " + what + " is " + kind +
                          ", not a regular file; it is neither written nor replaced");
  }
  if (file.filename().native().size() > 255) {
    throw OutputPathError(file.string() + ": the " + what + "'s name is longer than 255 bytes");
  }
}

}  // namespace sixmat::cli
