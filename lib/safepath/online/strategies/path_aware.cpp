// Survey where the GP's uncertainty matters to the safe path (docs/design.md
// §4.11). The current best plan's corridor points carry a risk
//   rho_j = p_j / epsilon  (+ alpha * w_j * sd_j / (delta * C) on the centre line),
// p_j = P(f_j > threshold) a point's marginal chance of lying in an obstacle,
// sd_j its posterior sd, w_j its share of the path's length and C the plan's
// mean cost: a point's share of the union bound on the crossing probability
// and of the bound alpha * sum_j w_j sd_j on the cost's sd, each relative to
// the stopping rule's threshold, so the risks sum to about 1 where the rule
// would just be met. Each bin within 1.5 bins of a point gets the point's
// risk, times the bin's share of the prior variance still left (a bin seen
// has nothing left to teach, however risky its point), and the next leg is
// the candidate whose swath reaches the most of it per metre flown. Without a
// plan (the model blocks every path) or with nothing left at risk it falls
// back to the variance strategy's choice.
#include <cmath>

#include "safepath/online/strategy.hpp"

namespace safepath::online {

namespace {

double normal_upper_tail(double z) { return 0.5 * std::erfc(z / std::sqrt(2.0)); }

class PathAware final : public SurveyStrategy {
 public:
  std::optional<survey::Leg> next_leg(const SurveyView& view) override {
    const BinMap& map = view.candidates.map;
    const std::vector<double> variance = bin_variance(view);
    std::vector<double> risk(variance.size(), 0.0);
    const double reach = 1.5 * map.bin_size();
    const int span = static_cast<int>(std::ceil(reach / map.bin_size()));
    const Eigen::MatrixXd centres = map.centres();
    const auto spread = [&](double x, double y, double rho) {
      const int c0 = map.bin_of(x, y);
      if (c0 < 0 || !(rho > 0)) return;
      const int q0 = c0 % map.cols(), r0 = c0 / map.cols();
      for (int r = std::max(0, r0 - span); r <= std::min(map.rows() - 1, r0 + span); ++r)
        for (int q = std::max(0, q0 - span); q <= std::min(map.cols() - 1, q0 + span); ++q) {
          const int b = r * map.cols() + q;
          const double dx = centres(b, 0) - x, dy = centres(b, 1) - y;
          if (dx * dx + dy * dy <= reach * reach) risk[static_cast<std::size_t>(b)] += rho;
        }
    };
    if (view.plan && view.plan->points.xy.rows() > 0) {
      const PathPosterior& p = *view.plan;
      const Eigen::Index m = p.points.xy.rows();
      const double cost = std::max(p.cost_mean, 1e-12), threshold = view.planning.obstacle_threshold;
      for (Eigen::Index j = 0; j < p.mean.size(); ++j) {
        const double sd = p.sd[j];
        const double tail = sd > 0 ? normal_upper_tail((threshold - p.mean[j]) / sd) : (p.mean[j] > threshold ? 1.0 : 0.0);
        double rho = tail / view.rule.epsilon;
        if (j < m) rho += view.planning.alpha * p.points.weight[j] * sd / (view.rule.delta * cost);
        const double x = j < m ? p.points.xy(j, 0) : p.corridor(j - m, 0), y = j < m ? p.points.xy(j, 1) : p.corridor(j - m, 1);
        spread(x, y, rho);
      }
    } else if (view.path && !view.belief.ready()) {
      // No data yet: every point of the prior's plan is equally at risk.
      const PathPoints pts = path_points(*view.path, view.posterior.spacing_m);
      for (Eigen::Index i = 0; i < pts.xy.rows(); ++i) spread(pts.xy(i, 0), pts.xy(i, 1), 1.0);
    }
    const double prior = view.belief.prior_variance();
    for (std::size_t b = 0; b < risk.size(); ++b) risk[b] *= std::min(1.0, variance[b] / prior);
    if (auto leg = view.candidates.best_gain_per_metre(risk, view.survey.position())) return leg;
    return view.candidates.best_gain_per_metre(variance, view.survey.position());
  }
};

}  // namespace

std::unique_ptr<SurveyStrategy> strategies::make_path_aware() { return std::make_unique<PathAware>(); }

}  // namespace safepath::online
