// Planning (the cost field, planners by registry name, the straight and
// prior baselines), scoring on the truth against the oracle, and the vessel.
#include <cmath>
#include <memory>
#include <optional>

#include "common.hpp"
#include "scoring.hpp"
#include "safepath/core/error.hpp"
#include "safepath/core/math.hpp"
#include "safepath/metrics/path_metrics.hpp"
#include "safepath/plan/astar.hpp"
#include "safepath/plan/cost_field.hpp"
#include "safepath/plan/planner.hpp"
#include "safepath/plan/risk.hpp"
#include "safepath/problem/truth_score.hpp"
#include "safepath/vessel/model.hpp"
#include "safepath/vessel/simulator.hpp"
#include "safepath/vessel/turning_circle.hpp"

namespace safepath::python {

namespace {

// The field a planner searches: a CostField as given, or one made from a
// Field with the dilation and threshold (their defaults the planners').
std::shared_ptr<const plan::CostField> cost_of(const py::object& field, const py::object& dilation,
                                               const py::object& threshold) {
  if (py::isinstance<plan::CostField>(field)) {
    if (!dilation.is_none() || !threshold.is_none())
      throw core::InputError("dilation, threshold", "given with a CostField",
                             "None (a CostField carries its own dilation and threshold)");
    return field.cast<std::shared_ptr<plan::CostField>>();
  }
  if (!py::isinstance<field::Field>(field))
    throw core::InputError("field", "type " + py::str(py::type::of(field)).cast<std::string>(),
                           "a Field (complexity in [0, 1]) or a CostField");
  const double d = dilation.is_none() ? plan::kDilationRadiusM : dilation.cast<double>();
  const double t = threshold.is_none() ? plan::kObstacleThreshold : threshold.cast<double>();
  const field::Field& f = field.cast<const field::Field&>();
  py::gil_scoped_release free;
  return std::make_shared<const plan::CostField>(f, d, t);
}

}  // namespace

void init_plan(py::module_& m) {
  py::class_<plan::CostField, std::shared_ptr<plan::CostField>>(
      m, "CostField",
      "The field the planners search: complexity dilated by a disc (each cell takes the largest complexity\n"
      "within `dilation` metres of its centre) and the obstacle mask where that exceeds `threshold`.\n"
      "Make it once to plan many times on one field.")
      .def(py::init([](const field::Field& f, double dilation, double threshold) {
             py::gil_scoped_release free;
             return std::make_shared<plan::CostField>(f, dilation, threshold);
           }),
           py::arg("field"), py::arg("dilation") = plan::kDilationRadiusM,
           py::arg("threshold") = plan::kObstacleThreshold,
           "ValueError for values outside [0, 1] or NaN, a negative radius, or a threshold outside [0, 1].")
      .def_property_readonly(
          "dilated", [](const plan::CostField& c) { return field::Field(c.dilated()); },
          "the dilated complexity, a Field on the same grid (a copy: the obstacle mask is made from it)")
      .def_property_readonly(
          "obstacles",
          [](py::object self) {
            const auto& c = self.cast<const plan::CostField&>();
            const auto rows = static_cast<py::ssize_t>(c.rows()), cols = static_cast<py::ssize_t>(c.cols());
            py::array_t<std::uint8_t> a({rows, cols}, {cols, py::ssize_t(1)}, c.obstacle_mask().data(), self);
            py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
            return a;
          },
          "the obstacle mask (rows, cols) as a read-only uint8 view (1 = obstacle), row 0 south")
      .def_property_readonly("dilation", &plan::CostField::dilation_radius)
      .def_property_readonly("threshold", &plan::CostField::obstacle_threshold)
      .def("is_blocked", &plan::CostField::is_blocked, py::arg("x"), py::arg("y"),
           "outside the field or in an obstacle cell");

  py::class_<plan::PlanResult>(m, "PlanResult", "What a planner returns.")
      .def_property_readonly("path", [](const plan::PlanResult& r) { return path_to_array(r.path); },
                             "(n, 2) waypoints from the start to the goal; empty unless solved")
      .def_property_readonly("status", [](const plan::PlanResult& r) { return plan::to_string(r.status); },
                             "'solved', 'no_path' (A*: no path exists) or 'budget_exhausted' (RRT*)")
      .def_property_readonly("solved", [](const plan::PlanResult& r) { return r.status == plan::PlanStatus::Solved; })
      .def_readonly("cost", &plan::PlanResult::cost,
                    "the planner's own objective l + alpha*chi on the dilated field (inf if unsolved)")
      .def_readonly("iterations", &plan::PlanResult::iterations, "A*: nodes expanded; RRT*: iterations run")
      .def_readonly("plan_s", &plan::PlanResult::plan_s, "wall-clock planning time, seconds")
      .def("__repr__", [](const plan::PlanResult& r) {
        return "PlanResult(status='" + plan::to_string(r.status) + "', cost=" +
               py::repr(py::float_(r.cost)).cast<std::string>() + ", waypoints=" + std::to_string(r.path.size()) + ")";
      });

  m.def("planner_names", &plan::planner_names, "The registered planners (planners.def first).");
  m.def("planner_title", &plan::planner_title, py::arg("name"));
  m.def("planner_description", &plan::planner_description, py::arg("name"));
  m.def(
      "plan",
      [](const py::object& field, const py::object& start, const py::object& goal, const std::string& planner,
         double alpha, const py::object& dilation, const py::object& threshold, std::uint64_t seed,
         unsigned iterations, double turning_radius, int connectivity, double goal_radius, double range,
         double rewire_factor) {
        const std::shared_ptr<const plan::CostField> cost = cost_of(field, dilation, threshold);
        const double b = bearing(start, goal);
        const field::Pose s = pose_from_object(start, "start", b), g = pose_from_object(goal, "goal", b);
        plan::PlannerSettings settings;
        settings.seed = seed, settings.iterations = iterations, settings.turning_radius = turning_radius;
        settings.connectivity = connectivity, settings.goal_radius = goal_radius, settings.range = range;
        settings.rewire_factor = rewire_factor;
        py::gil_scoped_release free;
        plan::check_planners({planner}, "planner");
        return plan::plan_path(planner, *cost, s, g, alpha, settings);
      },
      py::arg("field"), py::arg("start"), py::arg("goal"), py::arg("planner") = "astar",
      py::arg("alpha") = plan::kHeadlineAlpha, py::kw_only(), py::arg("dilation") = py::none(),
      py::arg("threshold") = py::none(), py::arg("seed") = 1, py::arg("iterations") = plan::kSamplingIterations,
      py::arg("turning_radius") = plan::kTurningRadiusM, py::arg("connectivity") = 8,
      py::arg("goal_radius") = plan::kGoalRadiusM, py::arg("range") = plan::kRangeM,
      py::arg("rewire_factor") = plan::kRewireFactor,
      R"(Plans a safe path with a registered planner (planner_names(): 'astar', 'rrtstar', 'informed_rrtstar').

Every planner minimises the paper's cost g = l + alpha * chi (length plus alpha times the complexity
accumulated along the path) on the complexity dilated by a disc of `dilation` metres (default 5), and treats
dilated complexity above `threshold` (default 0.9) as an obstacle.

field      a Field of complexity in [0, 1] (a GP's predicted mean: clip it to [0, 1] first), or a CostField
           (made once, reused; then leave dilation and threshold None).
start,     Pose, or (x, y) / (x, y, heading) in metres and radians; without a heading both take the
goal       bearing from start to goal (as the plan driver). Solved paths start at start's position and
           end at goal's.
alpha      weight of accumulated complexity against length (>= 0; the paper's headline 0.75).
seed       every random draw of the sampling planners derives from it: the same seed gives the same path.
iterations iteration budget of the sampling planners (never a time budget).
turning_radius  Dubins radius of the sampling planners, metres (the plan driver's default, 0, asks for the
           vessel model's: dubins_turning_radius()).
connectivity    A*: 8 or 16 neighbours.
goal_radius, range, rewire_factor   the sampling planners' goal disc, longest extension and rewiring factor.

Returns a PlanResult (path, status, cost, iterations, plan_s). A search that finds nothing is a status, not
an exception; impossible requests (an endpoint outside the field or in an obstacle, a negative alpha, an
unknown planner) raise ValueError with the library's one-line message. Releases the GIL while planning.)");
  m.def(
      "prior_plan",
      [](const field::Field& grid, const py::object& start, const py::object& goal, double alpha, double dilation,
         double threshold) {
        const double b = bearing(start, goal);
        const field::Pose s = pose_from_object(start, "start", b), g = pose_from_object(goal, "goal", b);
        py::gil_scoped_release free;
        return problem::prior_plan(grid, s, g, alpha, dilation, threshold);
      },
      py::arg("grid"), py::arg("start"), py::arg("goal"), py::arg("alpha") = plan::kHeadlineAlpha,
      py::arg("dilation") = plan::kDilationRadiusM, py::arg("threshold") = plan::kObstacleThreshold,
      "The `prior` baseline: the plan on the GP before any data. Its mean is 0 everywhere, so every cell of\n"
      "`grid`'s extent is free and cheapest: A* (8-connected) gives the shortest grid path.");
  m.def(
      "straight_plan",
      [](const py::object& start, const py::object& goal) {
        const field::Pose s = pose_from_object(start, "start", 0), g = pose_from_object(goal, "goal", 0);
        return path_to_array({s.position(), g.position()});
      },
      py::arg("start"), py::arg("goal"),
      "The `straight` baseline: the start-goal line, no survey and no model, as a (2, 2) path.");
  m.def(
      "astar_path_cost",
      [](const plan::CostField& cost, const py::object& path, double alpha, int connectivity) {
        return plan::astar_path_cost(cost, path_from_object(path, "path"), {alpha, connectivity});
      },
      py::arg("cost"), py::arg("path"), py::arg("alpha") = plan::kHeadlineAlpha, py::arg("connectivity") = 8,
      "What A* minimises, for any path of its shape (consecutive vertices in neighbouring cells) on `cost`:\n"
      "infinite through an obstacle or a cut corner.");
  m.def(
      "polyline_search_cost",
      [](const plan::CostField& cost, const py::object& path, double alpha) {
        return plan::polyline_search_cost(cost, path_from_object(path, "path"), alpha);
      },
      py::arg("cost"), py::arg("path"), py::arg("alpha") = plan::kHeadlineAlpha,
      "The polyline form of l + alpha*chi on `cost`'s dilated field, infinite if the path enters an obstacle.");
  m.def(
      "path_metrics",
      [](const py::object& path, const field::Field& complexity, double alpha) {
        const metrics::PathMetrics p = metrics::evaluate(path_from_object(path, "path"), complexity, alpha);
        return py::dict(py::arg("length_m") = p.length_m, py::arg("complexity") = p.accumulated_complexity,
                        py::arg("mean_c") = p.mean_complexity, py::arg("max_c") = p.max_complexity,
                        py::arg("cost") = p.cost);
      },
      py::arg("path"), py::arg("field"), py::arg("alpha") = plan::kHeadlineAlpha,
      "Length, accumulated complexity chi, its mean and max and the cost l + alpha*chi of a path on a field (the\n"
      "plan driver's metrics columns).");
  m.def(
      "upper_quantile",
      [](const field::Field& mean, const field::Field& sd, double kappa) {
        return plan::upper_quantile(mean, sd, kappa);
      },
      py::arg("mean"), py::arg("sd"), py::arg("kappa") = plan::kRiskKappa,
      "clamp(mean + kappa*sd, 0, 1) cell by cell: the risk-aware planners' field (kappa 1.645: a cell is avoided\n"
      "once the GP gives it a 5 % chance of exceeding the threshold).");

  py::class_<Score>(m, "Score",
                    "A path held to the ground truth, safety first (docs/design.md §4.8). safety: 'unsafe' (crosses\n"
                    "a truth cell above the threshold), 'margin' (enters the dilated truth's obstacles only),\n"
                    "'safe', 'unsolved' (no path) or 'no_oracle' (the truth joins no path); cost on the dilated\n"
                    "truth (inf through its obstacles); relative_regret = (cost - oracle) / oracle.")
      .def_readonly("safety", &Score::safety)
      .def_readonly("cost", &Score::cost)
      .def_readonly("oracle_cost", &Score::oracle_cost)
      .def_readonly("relative_regret", &Score::relative_regret)
      .def_readonly("unsafe_m", &Score::unsafe_m)
      .def_readonly("margin_m", &Score::margin_m)
      .def_property_readonly("good", &Score::good, "safe and within 2 % of the oracle's cost")
      .def("as_dict", [](const Score& s) {
        return py::dict(py::arg("safety") = s.safety, py::arg("cost") = s.cost, py::arg("oracle_cost") = s.oracle_cost,
                        py::arg("relative_regret") = s.relative_regret, py::arg("unsafe_m") = s.unsafe_m,
                        py::arg("margin_m") = s.margin_m, py::arg("good") = s.good());
      })
      .def("__repr__", [](const Score& s) {
        return "Score(safety='" + s.safety + "', relative_regret=" + py::repr(py::float_(s.relative_regret)).cast<std::string>() + ")";
      });
  py::class_<TruthScorer>(m, "TruthScorer",
                          "The truth, its dilated cost field and the oracle (A* on the dilated truth at alpha),\n"
                          "computed once, to score any number of paths on it as the studies do.")
      .def(py::init([](const field::Field& truth, const py::object& start, const py::object& goal, double alpha,
                       double dilation, double threshold) {
             const double b = bearing(start, goal);
             const field::Pose s = pose_from_object(start, "start", b), g = pose_from_object(goal, "goal", b);
             py::gil_scoped_release free;
             return std::make_unique<TruthScorer>(truth, s, g, alpha, dilation, threshold);
           }),
           py::arg("truth"), py::arg("start"), py::arg("goal"), py::arg("alpha") = plan::kHeadlineAlpha,
           py::arg("dilation") = plan::kDilationRadiusM, py::arg("threshold") = plan::kObstacleThreshold)
      .def(
          "score",
          [](const TruthScorer& t, const py::object& path) {
            if (path.is_none()) return t.score(nullptr);
            const plan::Path p = path_from_object(path, "path");
            return p.empty() ? t.score(nullptr) : t.score(&p);
          },
          py::arg("path"),
          "A plan scored as the survey study scores its plans: A*'s grid cost on the dilated truth against the\n"
          "oracle's. None or an empty path: 'unsolved'.")
      .def(
          "score_polyline",
          [](const TruthScorer& t, const py::object& path) { return t.score_polyline(path_from_object(path, "path")); },
          py::arg("path"),
          "Any polyline (a straight line, an executed track) in the polyline form of l + alpha*chi on the\n"
          "dilated truth, against the oracle's path in that form (the queries' difficulty).")
      .def_property_readonly("oracle_cost", &TruthScorer::oracle_cost, "the oracle's A* cost (nan without one)")
      .def_property_readonly("oracle_path", [](const TruthScorer& t) { return path_to_array(t.oracle_path()); })
      .def_property_readonly(
          "truth_cost", [](const TruthScorer& t) { return std::make_shared<plan::CostField>(t.truth_cost()); },
          "the dilated truth as a CostField (a copy)");
  m.def("is_good", &problem::is_good, py::arg("safety"), py::arg("relative_regret"),
        "Safe, and relative regret at most 2 % (the survey goal's measure; what makes a query hard).");
  m.attr("REGRET_GOAL") = problem::kRegretGoal;
  m.attr("HEADLINE_ALPHA") = plan::kHeadlineAlpha;
  m.attr("DILATION_M") = plan::kDilationRadiusM;
  m.attr("OBSTACLE_THRESHOLD") = plan::kObstacleThreshold;

  // The vessel (vessel/simulator.hpp).
  py::class_<vessel::FollowResult>(m, "FollowResult", "A vessel's run along a path.")
      .def_property_readonly("executed", [](const vessel::FollowResult& r) { return path_to_array(r.executed); },
                             "the executed track (n, 2); an arriving run's closed by the line to the goal")
      .def_property_readonly(
          "trajectory",
          [](const vessel::FollowResult& r) {
            py::array_t<double> a({static_cast<py::ssize_t>(r.trajectory.size()), py::ssize_t(9)});
            auto v = a.mutable_unchecked<2>();
            for (std::size_t i = 0; i < r.trajectory.size(); ++i) {
              const auto& s = r.trajectory[i];
              const double row[9] = {s.t, s.state.x, s.state.y, s.state.psi, s.state.u, s.state.v, s.state.r, s.delta, s.thrust};
              for (int k = 0; k < 9; ++k) v(i, k) = row[k];
            }
            return a;
          },
          "samples (n, 9): t s, x m, y m, psi rad, u m/s, v m/s, r rad/s, rudder delta rad, thrust N")
      .def_property_readonly("status", [](const vessel::FollowResult& r) { return vessel::to_string(r.status); },
                             "'reached', 'missed_goal', 'time_limit' or 'captured'")
      .def_property_readonly("arrived", [](const vessel::FollowResult& r) { return vessel::arrived(r.status); })
      .def_readonly("time_s", &vessel::FollowResult::time_s)
      .def_readonly("closest_approach_m", &vessel::FollowResult::closest_approach_m)
      .def_readonly("length_m", &vessel::FollowResult::length_m)
      .def_readonly("max_cross_track_m", &vessel::FollowResult::max_cross_track_m)
      .def_readonly("mean_cross_track_m", &vessel::FollowResult::mean_cross_track_m)
      .def_readonly("captures", &vessel::FollowResult::captures)
      .def_readonly("capture_length_m", &vessel::FollowResult::capture_length_m);
  m.def(
      "follow",
      [](const py::object& path, std::optional<double> start_heading, double length_m, double lookahead,
         double switch_distance, double goal_tolerance, double dt, double sample_interval, double time_limit,
         double cruise_speed, bool goal_capture) {
        const plan::Path waypoints = path_from_object(path, "path");
        if (start_heading && !std::isfinite(*start_heading))
          throw core::InputError("start_heading", "value", "a finite angle in radians");
        vessel::FollowOptions o;
        o.lookahead_m = lookahead, o.switch_distance_m = switch_distance, o.goal_tolerance_m = goal_tolerance;
        o.dt_s = dt, o.sample_interval_s = sample_interval, o.time_limit_s = time_limit;
        o.cruise_speed_mps = cruise_speed, o.goal_capture = goal_capture;
        py::gil_scoped_release free;
        const vessel::VesselModel model = vessel::default_vessel(length_m);
        return start_heading ? vessel::follow_path(model, waypoints, *start_heading, o)
                             : vessel::follow_path(model, waypoints, o);
      },
      py::arg("path"), py::arg("start_heading") = py::none(), py::kw_only(), py::arg("length_m") = 6.0,
      py::arg("lookahead") = 20.0, py::arg("switch_distance") = 0.0, py::arg("goal_tolerance") = 5.0,
      py::arg("dt") = 0.05, py::arg("sample_interval") = 0.5, py::arg("time_limit") = 0.0,
      py::arg("cruise_speed") = 0.0, py::arg("goal_capture") = true,
      "The 3-DOF vessel (the scaled Mariner of `length_m` metres) follows `path` with line-of-sight guidance\n"
      "(look-ahead `lookahead` m, switch distance R), heading and speed control and RK4 steps of `dt` s, from\n"
      "its first waypoint at cruise speed (heading along the first segment unless start_heading, radians),\n"
      "until within goal_tolerance of the goal; a vessel that misses comes round and tries again\n"
      "(goal_capture). time_limit 0: 60 s + 3 x length / speed. Returns a FollowResult (executed track, status).");
  m.def(
      "dubins_turning_radius", [](double length_m) { return vessel::dubins_turning_radius(vessel::default_vessel(length_m)); },
      py::arg("length_m") = 6.0, "The vessel's Dubins radius (turning circle plus margin), metres.");
}

}  // namespace safepath::python
