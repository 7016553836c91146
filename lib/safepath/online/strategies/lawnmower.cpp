// The paper's lawnmower as a strategy: north-south legs 5 m apart from the
// west edge, alternately north- and south-bound, the legs of
// survey::LawnmowerSurvey (so the same samples), then nothing.
#include "safepath/online/strategy.hpp"
#include "safepath/survey/lawnmower.hpp"

namespace safepath::online {

namespace {

class Lawnmower final : public SurveyStrategy {
 public:
  std::optional<survey::Leg> next_leg(const SurveyView& view) override {
    const survey::LawnmowerSurvey plan(view.survey.extent(), view.survey.config());
    const int k = view.survey.legs_flown();
    if (k >= plan.num_legs()) return std::nullopt;
    return plan.leg(k);
  }
};

}  // namespace

std::unique_ptr<SurveyStrategy> strategies::make_lawnmower() { return std::make_unique<Lawnmower>(); }

}  // namespace safepath::online
