#pragma once
// Survey strategies (docs/design.md §4.11): what the AUV flies next, given
// what it has seen. Each is a small class behind one interface, made by name
// from strategies.def (a new strategy is one file in strategies/ and one line
// there). A strategy sees the survey so far, the belief fitted to it (the
// GP) and the current best plan with its posterior, never the truth.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "safepath/online/belief.hpp"
#include "safepath/online/candidates.hpp"
#include "safepath/online/path_posterior.hpp"
#include "safepath/online/stopping_rule.hpp"
#include "safepath/plan/path.hpp"
#include "safepath/survey/online_survey.hpp"

namespace safepath::online {

// What a strategy may look at when it chooses the next leg.
struct SurveyView {
  const survey::OnlineSurvey& survey;
  const CandidateSet& candidates;
  const FieldBelief& belief;
  const field::Field* mean = nullptr;        // the belief's mean on the field's grid, unclamped (zeros before any data)
  const PathPosterior* plan = nullptr;       // the current best plan's posterior; null without a plan or a belief ready
  const plan::Path* path = nullptr;          // that plan (before any data: the plan on an empty field)
  StoppingRule rule;                         // the thresholds, for strategies that weigh by them
  plan::CostSettings planning;               // alpha and the obstacle threshold
  PosteriorOptions posterior;                // the path points' spacing
};

class SurveyStrategy {
 public:
  virtual ~SurveyStrategy() = default;
  // The next leg, or none when the strategy has nothing left to fly.
  virtual std::optional<survey::Leg> next_leg(const SurveyView& view) = 0;
};

struct StrategyInfo {
  std::string name, description;
  bool stops = false;  // obeys the stopping rule (else it runs to its end or the budget)
};

// A strategy by registry name; unknown names throw core::InputError naming `flag`.
std::unique_ptr<SurveyStrategy> make_strategy(const std::string& name, const std::string& flag = "--strategies");
const StrategyInfo& strategy_info(const std::string& name, const std::string& flag = "--strategies");
std::vector<std::string> strategy_names();

// Each bin's latent variance under the view's belief (FieldBelief::bin_variance).
std::vector<double> bin_variance(const SurveyView& view);

namespace strategies {
// The factories, one per strategies.def line's `factory` (strategies/<factory>.cpp).
#define SAFEPATH_STRATEGY(id, factory, stops, description) std::unique_ptr<SurveyStrategy> make_##factory();
#include "safepath/online/strategies.def"
#undef SAFEPATH_STRATEGY
}  // namespace strategies

}  // namespace safepath::online
