// follow: runs the vessel simulator along a planned polyline.
//   follow --path planned.csv --out executed.csv [--metrics metrics.csv]
//   follow --print-turning-radius
// The path CSV has a header x_m,y_m; the executed trajectory is written with
// t_s,x_m,y_m,psi_rad,u_mps,v_mps,r_radps,delta_rad,thrust_N, and one metrics row
// (length_m,time_s,max_cross_track_m,mean_cross_track_m,status) goes to stdout
// and, with --metrics, to a file.
#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>
#include <sstream>

#include "safepath/core/math.hpp"
#include "safepath/field/angles.hpp"
#include "safepath/app/cli.hpp"
#include "safepath/io/csv.hpp"
#include "safepath/core/error.hpp"
#include "safepath/plan/path_csv.hpp"
#include "safepath/vessel/model.hpp"
#include "safepath/vessel/simulator.hpp"
#include "safepath/vessel/turning_circle.hpp"

using namespace safepath;

namespace {

// The fuzzed path reader (plan/path_csv.hpp), then the follower's own checks.
std::vector<field::Point> read_path(const std::string& file) {
  return vessel::clean_waypoints(plan::read_path_csv(file), file);
}

}  // namespace

int main(int argc, char** argv) {
  return app::guarded_main("follow", [&]() -> int {
    CLI::App app{
        "Follow a planned path with the 3-DOF vessel simulator (LOS guidance, feedback-linearising "
        "heading control, RK4). Writes the executed trajectory and prints one metrics row."};
    std::string path_file, out_file, metrics_file;
    double length = vessel::default_vessel().length_m;
    double start_heading_deg = kNaN;
    bool print_radius = false;
    vessel::FollowOptions opt;
    app.add_option("--path", path_file, "planned path polyline CSV with header x_m,y_m (metres)");
    app.add_option("--out", out_file, "executed trajectory CSV to write (atomically)");
    app.add_option("--metrics", metrics_file, "also write the metrics row to this CSV");
    app.add_option("--length", length, "hull length L (m); the Mariner is Froude-scaled to it")
        ->capture_default_str()
        ->check(app::hull_length());
    app.add_option("--lookahead", opt.lookahead_m, "LOS look-ahead distance Delta (m)")
        ->capture_default_str()
        ->check(app::metres(false));
    app.add_option("--switch-distance", opt.switch_distance_m,
                   "acceptance distance R (m): leave a segment once the along-track distance left on it is <= R; 0 = when the progress passes its end")
        ->capture_default_str()
        ->check(app::metres());
    app.add_option("--goal-tolerance", opt.goal_tolerance_m, "reached if the goal line (through the goal, normal to the last segment) is crossed within this distance of the goal (m)")
        ->capture_default_str()
        ->check(app::metres(false));
    app.add_option("--dt", opt.dt_s, "RK4 time step (s)")
        ->capture_default_str()
        ->check(app::above_at_most(0.0, vessel::kMaxStepS));
    app.add_option("--sample-interval", opt.sample_interval_s, "trajectory sample spacing (s), at least the time step")
        ->capture_default_str()
        ->check(app::above_at_most(0, 3600));
    app.add_option("--time-limit", opt.time_limit_s,
                   "simulated time limit (s); 0 = 60 s + 3 x path length / cruise speed")
        ->capture_default_str()
        ->check(app::number_in(0, app::kMaxSeconds));
    app.add_option("--speed", opt.cruise_speed_mps, "cruise speed (m/s); 0 = the model's Froude-scaled 15 kn")
        ->capture_default_str()
        ->check(app::number_in(0, 100));
    app.add_option("--start-heading", start_heading_deg,
                   "start heading (deg from +x, counter-clockwise); default: along the first segment");
    app.add_flag("--print-turning-radius", print_radius,
                 "print the measured minimum turning radius and the Dubins radius (m), then exit");
    SAFEPATH_CLI_PARSE(app, argc, argv);
    const vessel::VesselModel model = vessel::default_vessel(length);
    if (print_radius) {
      const double r = vessel::minimum_turning_radius(model);
      std::cout << "length_m,cruise_speed_mps,min_turning_radius_m,dubins_radius_m\n"
                << io::format_number(model.length_m) << ',' << io::format_number(model.cruise_speed_mps)
                << ',' << io::format_number(r) << ','
                << io::format_number(r * vessel::kDubinsRadiusMargin) << '\n';
      return 0;
    }
    if (path_file.empty()) throw core::InputError("--path", "value", "a path CSV file (x_m,y_m)");
    if (out_file.empty()) throw core::InputError("--out", "value", "an output CSV file name");
    const std::vector<field::Point> path = read_path(path_file);
    if (!std::isnan(start_heading_deg) && !std::isfinite(start_heading_deg))
      throw core::InputError("--start-heading", "value", "a finite angle in degrees");
    const vessel::FollowResult res =
        std::isnan(start_heading_deg)
            ? vessel::follow_path(model, path, opt)
            : vessel::follow_path(model, path, radians(start_heading_deg), opt);

    io::CsvWriter traj(out_file, {"t_s", "x_m", "y_m", "psi_rad", "u_mps", "v_mps", "r_radps",
                                  "delta_rad", "thrust_N"});
    for (const auto& s : res.trajectory)
      traj.row(s.t, s.state.x, s.state.y, s.state.psi, s.state.u, s.state.v, s.state.r, s.delta,
               s.thrust);
    const std::vector<std::string> header{"length_m", "time_s", "max_cross_track_m",
                                          "mean_cross_track_m", "status"};
    const std::vector<std::string> row{io::format_number(res.length_m), io::format_number(res.time_s),
                                       io::format_number(res.max_cross_track_m),
                                       io::format_number(res.mean_cross_track_m),
                                       vessel::to_string(res.status)};
    if (!metrics_file.empty()) {
      io::CsvWriter m(metrics_file, header);
      m.write_row(row);
      m.commit();
    }
    traj.commit();
    for (std::size_t i = 0; i < header.size(); ++i) std::cout << header[i] << (i + 1 < header.size() ? ',' : '\n');
    for (std::size_t i = 0; i < row.size(); ++i) std::cout << row[i] << (i + 1 < row.size() ? ',' : '\n');
    return 0;
  });
}
