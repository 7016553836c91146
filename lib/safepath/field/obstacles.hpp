#pragma once
// What makes a complexity field hazardous, as the paper's planners see it
// (§A*): a cell whose complexity, after dilation by a disc of 5 m, is above
// 0.9 is an obstacle. Defined here, below both the planners (plan/cost_field.hpp,
// whose defaults these are) and the scenario generator (which keeps only the
// realisations that are a safe-path problem under them).

namespace safepath::field {

inline constexpr double kDilationRadiusM = 5.0;
inline constexpr double kObstacleThreshold = 0.9;

}  // namespace safepath::field
