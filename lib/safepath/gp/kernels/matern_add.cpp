// Additive Matern (the paper's best kernel): alpha k3 + beta k5 with separate
// length scales, alpha = sf3^2, beta = sf5^2. Purely a composition: GPML
// covSum of two scaled Materns, hyp [log ell3, log sf3, log ell5, log sf5].
#include "safepath/gp/composite.hpp"
#include "safepath/gp/registry.hpp"

namespace safepath::gp::kernels {

// The parts keep their leaves' names, so the hyperparameters are named
// matern3.log_ell, matern3.log_sf, matern5.log_ell, matern5.log_sf.
std::unique_ptr<Kernel> make_matern_add() {
  return sum(scaled(make_unit_matern3()), scaled(make_unit_matern5()), "matern_add");
}

}  // namespace safepath::gp::kernels
