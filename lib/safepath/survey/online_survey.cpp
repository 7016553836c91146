#include "safepath/survey/online_survey.hpp"

#include <cmath>

#include "safepath/core/error.hpp"
#include "safepath/core/text.hpp"

namespace safepath::survey {

namespace {

void check_inside(const field::Field& f, const field::Point& p, const char* what) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !f.contains(p.x, p.y))
    throw core::InputError("survey leg", std::string(what) + " (" + core::format_number(p.x) + ", " +
                                           core::format_number(p.y) + ")",
                         "a point inside the field");
}

}  // namespace

OnlineSurvey::OnlineSurvey(const field::Field& truth, const SurveyConfig& config, const field::Point& launch)
    : record_(truth, config),
      extent_(truth.cols(), truth.rows(), truth.cell_size(), truth.x0(), truth.y0(), 0.0),
      position_(launch) {
  check_inside(truth, launch, "launch");
}

void OnlineSurvey::fly(const Leg& leg) {
  check_inside(extent_, leg.from, "leg start");
  check_inside(extent_, leg.to, "leg end");
  transit_m_ += std::hypot(leg.from.x - position_.x, leg.from.y - position_.y);
  record_.sense(leg, legs_flown());
  sensed_m_ += leg.length();
  legs_.push_back(leg);
  position_ = leg.to;
}

}  // namespace safepath::survey
