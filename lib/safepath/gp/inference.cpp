#include "safepath/gp/inference.hpp"

#include <stdexcept>

#include "safepath/gp/exact/gaussian_process.hpp"

namespace safepath::gp {

std::string to_string(InferenceMethod method) { return method == InferenceMethod::Exact ? "exact" : "vecchia"; }

InferenceMethod parse_inference(const std::string& text, const std::string& what) {
  if (text == "exact") return InferenceMethod::Exact;
  if (text == "vecchia") return InferenceMethod::Vecchia;
  throw std::invalid_argument(what + ": 'exact' or 'vecchia', found '" + text + "'");
}

std::unique_ptr<Regression> make_regression(std::unique_ptr<Kernel> kernel, double log_sn,
                                            const InferenceOptions& options) {
  if (options.method == InferenceMethod::Vecchia)
    return std::make_unique<VecchiaGp>(std::move(kernel), log_sn, options.vecchia);
  auto gp = std::make_unique<GaussianProcess>(std::move(kernel), log_sn);
  gp->set_local_neighbours(options.local_neighbours);
  return gp;
}

}  // namespace safepath::gp
