#pragma once
// A lawnmower survey over the truth and the GP model fed by it (what the
// kernel and path studies run per unit), both driven by the unit's seed (sensor noise and the random
// halves of the refits), plus the truth's grid as the GP's prediction grid.
#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <string>

#include "safepath/field/field.hpp"
#include "safepath/gp/fit/survey_model.hpp"
#include "safepath/survey/lawnmower.hpp"

namespace safepath::gp {

struct SurveyedGp {
  // `options` beyond the seed (inference, schedule, ...): the seed is the unit's.
  SurveyedGp(const field::Field& truth, survey::SurveyConfig config, std::uint64_t seed, const std::string& kernel,
             SurveyModelOptions options = {})
      : survey(truth, with_seed(config, seed)), model(kernel, with_seed(std::move(options), seed)) {}

  survey::LawnmowerSurvey survey;
  SurveyModel model;

 private:
  static survey::SurveyConfig with_seed(survey::SurveyConfig c, std::uint64_t seed) {
    c.seed = seed;
    return c;
  }
  static SurveyModelOptions with_seed(SurveyModelOptions o, std::uint64_t seed) {
    o.seed = seed;
    return o;
  }
};

inline GridGeometry grid_of(const field::Field& f) { return {f.cols(), f.rows(), f.cell_size(), f.x0(), f.y0()}; }

// RMSE of a predicted mean over every cell of grid_of(truth) against the truth.
inline double field_rmse(const Eigen::VectorXd& predicted, const field::Field& truth) {
  const Eigen::Map<const Eigen::VectorXd> t(truth.values().data(), static_cast<Eigen::Index>(truth.size()));
  return std::sqrt((predicted - t).squaredNorm() / static_cast<double>(truth.size()));
}

}  // namespace safepath::gp
