// The shared library's one export (design.md section 3). No semicolon after
// the macro: it ends with a namespace's closing brace (-pedantic: extra ';').
#include "terrain_plugin.h"

SIXMAT_EXPORT_PLUGIN(kTerrainDescriptor)
