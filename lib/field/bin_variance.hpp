#pragma once
// How much of a field the survey's bins cannot see: the GP is trained on bin
// means (lib/survey/binning.hpp), so variation inside a bin is lost to it.
#include "safepath/field/field.hpp"

namespace safepath::field {

// var(f − mean of f over its bin) / var(f), over every cell, with square bins
// of `bin_m` metres tiling the field from its lower-left corner as the
// survey's do (the last row and column of bins partial); each cell belongs to
// the bin holding its centre. 0 for a field constant within bins, 1 for a
// field whose bin means are all equal; 0 for a constant field.
double sub_bin_variance_share(const Field& f, double bin_m);

}  // namespace safepath::field
