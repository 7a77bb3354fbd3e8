// Chemical symbols as trajectory species: readers such as ASE take only
// element symbols, so each part type of a world gets one (type 1 is H,
// type 2 He, ...; beyond the 118 elements they repeat).
#pragma once

namespace sixmat {

/// The symbol of part type `type` (from 1).
const char* element_symbol(int type);

}  // namespace sixmat
