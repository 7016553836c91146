#pragma once
// How a GP conditions on its data: the paper's exact GP or the Vecchia
// approximation (the drivers' --inference, --neighbours, --ordering). One
// place makes the model, so every study and driver offers the same choice.
#include <memory>
#include <string>

#include "safepath/gp/regression.hpp"
#include "safepath/gp/vecchia/vecchia.hpp"
#include "safepath/core/settings.hpp"

namespace safepath::gp {

enum class InferenceMethod { Exact, Vecchia };

struct InferenceOptions {
  InferenceMethod method = InferenceMethod::Exact;
  VecchiaOptions vecchia;    // with InferenceMethod::Vecchia
  int local_neighbours = 0;  // exact only: predict from the k nearest (0 = all observations)
};

template <class V, class S>
core::if_settings<S, InferenceOptions> describe(V& v, S& c) {
  v.setting("method", c.method, "exact or vecchia");
  v.group("vecchia", c.vecchia);
  v.setting("local_neighbours", c.local_neighbours, "exact: predict from the k nearest (0: all)");
}

// "exact" / "vecchia", and back (std::invalid_argument naming `what` otherwise).
std::string to_string(InferenceMethod method);
InferenceMethod parse_inference(const std::string& text, const std::string& what = "inference");

// Throws std::invalid_argument on bad options (neighbours < 1, local_neighbours < 0).
std::unique_ptr<Regression> make_regression(std::unique_ptr<Kernel> kernel, double log_sn,
                                            const InferenceOptions& options);

}  // namespace safepath::gp
