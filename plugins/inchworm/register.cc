// The one exported symbol of libsixmat_inchworm.so (design.md section 3).
#include "inchworm.h"

SIXMAT_EXPORT_PLUGIN(kInchwormDescriptor)
