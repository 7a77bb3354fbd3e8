// What dlopen said about a plugin library it could not load, made readable:
// C++ symbols demangled, the file name (said once by the caller) dropped.
#pragma once

#include <string>

namespace sixmat {

/// "undefined symbol: Eigen::Quaternion<double, 0>::toRotationMatrix() const"
/// of dlerror's "/p/libsixmat_x.so: undefined symbol: _ZNK5Eigen...", for the file `file`.
std::string load_failure_text(const std::string& dlerror_text, const std::string& file);

}  // namespace sixmat
