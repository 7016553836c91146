#pragma once
// The studies run planners through the registry (plan/planner.hpp); these
// names keep the studies' spelling.
#include "safepath/plan/planner.hpp"

namespace safepath::study {

using plan::check_planners;
using plan::plan_path;
using plan::planner_title;
using plan::PlannerSettings;

}  // namespace safepath::study
