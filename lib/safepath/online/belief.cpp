#include "safepath/online/belief.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "safepath/core/math.hpp"
#include "safepath/gp/exact/local_gp.hpp"
#include "safepath/gp/fit/refit_schedule.hpp"
#include "safepath/core/error.hpp"

namespace safepath::online {

// GpBelief decides each refit (by distance flown) and tells the model.
class GpBelief::Schedule final : public gp::RefitSchedule {
 public:
  bool should_refit(int) const override { return next; }
  std::string name() const override { return "after the first leg and every refit_every_m metres flown"; }
  bool next = false;
};

namespace {

gp::SurveyModelOptions with_schedule(gp::SurveyModelOptions o, std::shared_ptr<gp::RefitSchedule> schedule) {
  o.schedule = std::move(schedule);
  return o;
}

}  // namespace

GpBelief::GpBelief(const std::string& kernel, gp::SurveyModelOptions options, double refit_every_m)
    : schedule_(std::make_shared<Schedule>()),
      model_(kernel, with_schedule(std::move(options), schedule_)),
      refit_every_m_(refit_every_m),
      last_refit_m_(-kInf) {
  if (!(refit_every_m > 0) || !std::isfinite(refit_every_m))
    throw core::InputError("--refit-every", std::to_string(refit_every_m), "a distance > 0");
}

bool GpBelief::update(const survey::OnlineSurvey& survey) {
  data_ = survey.observations();
  if (data_.size() == 0) return false;  // a leg that saw nothing inside the field
  schedule_->next = !fitted_ || survey.distance_m() - last_refit_m_ >= refit_every_m_;
  if (schedule_->next) last_refit_m_ = survey.distance_m();
  const gp::TurnUpdate u = model_.update(survey.legs_flown(), data_.X, data_.y);
  fitted_ = true;
  return u.refitted;
}

field::Field GpBelief::mean(const field::Field& e) const {
  field::Field out(e.cols(), e.rows(), e.cell_size(), e.x0(), e.y0());
  if (!fitted_) return out;
  const Eigen::VectorXd m = model_.predict_grid_mean({e.cols(), e.rows(), e.cell_size(), e.x0(), e.y0()});
  std::copy(m.data(), m.data() + m.size(), out.values().begin());
  return out;
}

field::Field GpBelief::sd(const field::Field& e) const {
  field::Field out(e.cols(), e.rows(), e.cell_size(), e.x0(), e.y0(), std::sqrt(prior_variance()));
  if (!fitted_) return out;
  const Eigen::VectorXd s =
      gp::local_grid_sd(model_.regression(), data_.X, data_.y, {e.cols(), e.rows(), e.cell_size(), e.x0(), e.y0()});
  std::copy(s.data(), s.data() + s.size(), out.values().begin());
  return out;
}

PathPosterior GpBelief::posterior(const plan::Path& path, const field::Field& extent,
                                  const plan::CostSettings& planning, const PosteriorOptions& o) const {
  return path_posterior(model_.regression(), data_, extent, path, planning, o);
}

std::vector<double> GpBelief::bin_variance(const BinMap& bins, const survey::OnlineSurvey&) const {
  if (!fitted_) return std::vector<double>(static_cast<std::size_t>(bins.size()), prior_variance());
  const Eigen::VectorXd v = variance_memo_.variance(model_.regression(), data_.X, bins.centres());
  return {v.data(), v.data() + v.size()};
}

double GpBelief::prior_variance() const { return model_.regression().kernel().value({0, 0}, {0, 0}); }

PathPosterior KnownField::posterior(const plan::Path& path, const field::Field& extent,
                                    const plan::CostSettings& planning, const PosteriorOptions& o) const {
  PathPosterior out = corridor_of(path, extent, planning, o);
  const Eigen::Index m = out.points.xy.rows(), k = out.corridor.rows();
  if (m == 0) return out;
  out.mean.resize(m + k);
  for (Eigen::Index i = 0; i < m + k; ++i) {
    const double x = i < m ? out.points.xy(i, 0) : out.corridor(i - m, 0), y = i < m ? out.points.xy(i, 1) : out.corridor(i - m, 1);
    out.mean[i] = values_.sample(x, y);
  }
  draw_statistics(out, Eigen::MatrixXd::Zero(m + k, m + k), planning, o);
  return out;
}

}  // namespace safepath::online
