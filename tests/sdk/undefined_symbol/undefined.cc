// A plugin library that uses a function nobody defines (as one that calls
// code of a header it did not include): the build with sixmat_add_plugin
// fails, naming it; built without the check, the loader names it demangled.
namespace probe {
double missing_piece(const double& x);
}  // namespace probe

extern "C" __attribute__((visibility("default"))) double sixmat_probe_uses_missing(double x) {
  return probe::missing_piece(x);
}
