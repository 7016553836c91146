// The classic informative-path-planning baseline: greedy reduction of the
// GP's predictive variance over the field. The next leg is the candidate
// whose swath reaches the most latent posterior variance per metre flown
// (its bins' variances summed: the bin means are nearly noise-free, so a bin
// seen loses about all of its variance).
#include "safepath/online/strategy.hpp"

namespace safepath::online {

namespace {

class Variance final : public SurveyStrategy {
 public:
  std::optional<survey::Leg> next_leg(const SurveyView& view) override {
    return view.candidates.best_gain_per_metre(bin_variance(view), view.survey.position());
  }
};

}  // namespace

std::unique_ptr<SurveyStrategy> strategies::make_variance() { return std::make_unique<Variance>(); }

}  // namespace safepath::online
