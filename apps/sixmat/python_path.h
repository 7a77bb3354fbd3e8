// `sixmat --python-path`: the folder to put on PYTHONPATH so that a user's
// python3 imports the sixmat module installed with this program.
#pragma once

namespace sixmat::cli {

/// Prints the folder holding the `sixmat` package (installed: the prefix's
/// site folder beside bin/; in the build tree: its python/ folder) and
/// returns 0, or says that no module is there and returns 1.
int python_path_command();

}  // namespace sixmat::cli
