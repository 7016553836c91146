#include "safepath/plan/ompl/space.hpp"

#include "safepath/plan/path_objective.hpp"

namespace safepath::plan::ompl_adapters {

double RobustDubinsSpace::distance(const ob::State* a, const ob::State* b) const {
  return dubins_shortest(pose_of(a), pose_of(b), rho_).length();
}

void RobustDubinsSpace::interpolate(const ob::State* from, const ob::State* to, double t, ob::State* state) const {
  const DubinsCurve c = dubins_shortest(pose_of(from), pose_of(to), rho_);
  set_pose(state, c.at(t * c.length()));
}

void RobustDubinsSpace::interpolate(const ob::State* from, const ob::State* to, double t, bool& /*firstTime*/,
                                    DubinsPath& /*path*/, ob::State* state) const {
  interpolate(from, to, t, state);
}

unsigned int RobustDubinsSpace::validSegmentCount(const ob::State* a, const ob::State* b) const {
  return static_cast<unsigned int>(segment_steps(distance(a, b), check_spacing_));
}

void RobustDubinsSpace::interpolate(const ob::State* from, const DubinsPath& path, double t, ob::State* state) const {
  DubinsCurve c;
  c.start = pose_of(from);
  c.turning_radius = rho_;
  const auto* ty = path.type_;
  const auto L = DUBINS_LEFT, S = DUBINS_STRAIGHT, R = DUBINS_RIGHT;
  if (ty[0] == L && ty[1] == S && ty[2] == L) c.word = DubinsWord::LSL;
  else if (ty[0] == R && ty[1] == S && ty[2] == R) c.word = DubinsWord::RSR;
  else if (ty[0] == L && ty[1] == S && ty[2] == R) c.word = DubinsWord::LSR;
  else if (ty[0] == R && ty[1] == S && ty[2] == L) c.word = DubinsWord::RSL;
  else if (ty[0] == R && ty[1] == L && ty[2] == R) c.word = DubinsWord::RLR;
  else c.word = DubinsWord::LRL;
  c.segment = {path.length_[0], path.length_[1], path.length_[2]};
  set_pose(state, c.at(t * c.length()));
}

}  // namespace safepath::plan::ompl_adapters
