// The one exported symbol of libsixmat_roller.so (design.md section 3).
#include "descriptor.h"

SIXMAT_EXPORT_PLUGIN(kRollerDescriptor)
