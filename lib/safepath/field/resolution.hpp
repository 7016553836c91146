#pragma once
// What a survey's bins can resolve of a field (docs/design.md §4.1).
#include "safepath/field/field.hpp"

namespace safepath::field {

// The share of the field's variance that the means of square bins of `bin_m`
// metres cannot represent: var(f − mean of f over its bin) / var(f), over
// the whole bins of the grid (0 for a flat field). Features with a wavelength
// under two bins live almost wholly in this share.
double sub_bin_variance_share(const Field& f, double bin_m);

}  // namespace safepath::field
