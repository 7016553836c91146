#pragma once
// What an online survey believes about the field (docs/design.md §4.11): the
// GP fitted to everything sensed (GpBelief, the study's), or a field known
// exactly (KnownField: a belief that is the truth, what the tests hand a
// strategy to show it stops at once). The runner plans on the mean and
// reads the plan's posterior; strategies read the bins' variances.
#include <memory>
#include <string>
#include <vector>

#include "safepath/field/field.hpp"
#include "safepath/gp/exact/local_gp.hpp"
#include "safepath/gp/fit/survey_model.hpp"
#include "safepath/online/candidates.hpp"
#include "safepath/online/path_posterior.hpp"
#include "safepath/survey/online_survey.hpp"

namespace safepath::online {

class FieldBelief {
 public:
  virtual ~FieldBelief() = default;
  // After a leg: conditions on everything `survey` has sensed. Returns
  // whether hyperparameters were re-estimated.
  virtual bool update(const survey::OnlineSurvey& survey) = 0;
  // Whether it can be planned on already (a known field can; a GP without data cannot).
  virtual bool ready() const = 0;
  // The mean on the grid of `extent`.
  virtual field::Field mean(const field::Field& extent) const = 0;
  // The latent posterior sd on the grid of `extent` (gp::local_grid_sd for
  // the GP): what the risk-aware plans add to the mean (plan/risk.hpp).
  virtual field::Field sd(const field::Field& extent) const = 0;
  virtual PathPosterior posterior(const plan::Path& path, const field::Field& extent,
                                  const plan::CostSettings& planning, const PosteriorOptions& options) const = 0;
  // Each bin's latent variance, and the prior's (ready() false: the prior everywhere).
  virtual std::vector<double> bin_variance(const BinMap& bins, const survey::OnlineSurvey& survey) const = 0;
  virtual double prior_variance() const = 0;
};

// The GP of the study's kernel, refitted after the first leg and whenever
// refit_every_m more metres have been flown (OnlineOptions).
class GpBelief final : public FieldBelief {
 public:
  GpBelief(const std::string& kernel, gp::SurveyModelOptions options, double refit_every_m);
  bool update(const survey::OnlineSurvey& survey) override;
  bool ready() const override { return fitted_; }
  field::Field mean(const field::Field& extent) const override;
  field::Field sd(const field::Field& extent) const override;  // the prior's before any data
  PathPosterior posterior(const plan::Path& path, const field::Field& extent, const plan::CostSettings& planning,
                          const PosteriorOptions& options) const override;
  // From each bin's gp::kVarianceNeighbours nearest observations (a local
  // GP, at a fraction of the exact variance's n^2 per bin); the bins no new
  // observation reaches keep their last value (gp::LocalVarianceMemo), so one
  // thread at a time per belief.
  std::vector<double> bin_variance(const BinMap& bins, const survey::OnlineSurvey& survey) const override;
  double prior_variance() const override;
  const gp::SurveyModel& model() const { return model_; }

 private:
  class Schedule;
  std::shared_ptr<Schedule> schedule_;
  gp::SurveyModel model_;
  double refit_every_m_;
  double last_refit_m_;
  bool fitted_ = false;
  survey::Observations data_;
  mutable gp::LocalVarianceMemo variance_memo_;
};

// A field known exactly: its values as the mean, no variance anywhere.
class KnownField final : public FieldBelief {
 public:
  explicit KnownField(field::Field values) : values_(std::move(values)) {}
  bool update(const survey::OnlineSurvey&) override { return false; }
  bool ready() const override { return true; }
  field::Field mean(const field::Field&) const override { return values_; }
  field::Field sd(const field::Field& extent) const override {
    return field::Field(extent.cols(), extent.rows(), extent.cell_size(), extent.x0(), extent.y0());
  }
  PathPosterior posterior(const plan::Path& path, const field::Field& extent, const plan::CostSettings& planning,
                          const PosteriorOptions& options) const override;
  std::vector<double> bin_variance(const BinMap& bins, const survey::OnlineSurvey&) const override {
    return std::vector<double>(static_cast<std::size_t>(bins.size()), 0.0);
  }
  double prior_variance() const override { return 1.0; }

 private:
  field::Field values_;
};

}  // namespace safepath::online
