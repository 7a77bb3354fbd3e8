#include "python_path.h"

#include <cstdio>
#include <filesystem>
#include <system_error>

#include "cli.h"

namespace sixmat::cli {

namespace fs = std::filesystem;

int python_path_command() {
#if defined(SIXMAT_PYTHON_INSTALL_DIR) && defined(SIXMAT_PYTHON_BUILD_DIR)
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) {
    std::fprintf(stderr, "sixmat: error: cannot find this program's own file: %s\n", ec.message().c_str());
    return kRuntimeFailure;
  }
  // In the build tree the module lies in its python/ folder; installed, in
  // the prefix's site folder (bin/.. is the prefix).
  const fs::path build_bin = fs::path(SIXMAT_PYTHON_BUILD_DIR).parent_path() / "bin";
  const bool in_build_tree = fs::equivalent(exe.parent_path(), build_bin, ec);
  const fs::path folder = in_build_tree ? fs::path(SIXMAT_PYTHON_BUILD_DIR)
                                        : (exe.parent_path().parent_path() / SIXMAT_PYTHON_INSTALL_DIR).lexically_normal();
  if (!fs::exists(folder / "sixmat" / "__init__.py", ec)) {
    std::fprintf(stderr, "sixmat: error: no sixmat Python module in %s (%s)\n", folder.c_str(),
                 in_build_tree ? "build the sixmat_python target" : "it was not installed with this program");
    return kRuntimeFailure;
  }
  std::printf("%s\n", folder.c_str());
  return kOk;
#else
  std::fprintf(stderr, "sixmat: error: this program was built without the Python module (pybind11 was not found)\n");
  return kRuntimeFailure;
#endif
}

}  // namespace sixmat::cli
