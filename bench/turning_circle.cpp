// turning_circle: the turning-circle manoeuvre of the default vessel at the
// rudder limit and cruise speed; prints the fitted radius, the Dubins radius
// the planners use, and the steady-turn speed, yaw rate and drift angle.
// With --out, writes the manoeuvre's track (t_s,x_m,y_m,psi_rad,u_mps,v_mps,r_radps).
#include <CLI/CLI.hpp>
#include <iostream>

#include "safepath/field/angles.hpp"
#include "safepath/app/cli.hpp"
#include "safepath/io/csv.hpp"
#include "safepath/vessel/model.hpp"
#include "safepath/vessel/turning_circle.hpp"

using namespace safepath;

int main(int argc, char** argv) {
  return app::guarded_main("turning_circle", [&]() -> int {
    CLI::App app{"Turning-circle manoeuvre of the vessel model (rudder hard over at cruise speed)."};
    double length = vessel::default_vessel().length_m;
    double dt = vessel::kMaxStepS;
    std::string out_file;
    app.add_option("--length", length, "hull length L (m); the Mariner is Froude-scaled to it")
        ->capture_default_str()
        ->check(app::hull_length());
    app.add_option("--dt", dt, "RK4 time step (s)")->capture_default_str()
        ->check(app::above_at_most(0.0, vessel::kMaxStepS));
    app.add_option("--out", out_file, "write the manoeuvre's track to this CSV");
    SAFEPATH_CLI_PARSE(app, argc, argv);
    const vessel::VesselModel model = vessel::default_vessel(length);
    const vessel::TurningCircleResult tc = vessel::turning_circle(model, dt);
    std::cout << "length_m,cruise_speed_mps,rudder_deg,min_turning_radius_m,dubins_radius_m,"
                 "fit_rms_m,steady_speed_mps,steady_yaw_rate_radps,steady_drift_deg\n"
              << io::format_number(model.length_m) << ',' << io::format_number(model.cruise_speed_mps)
              << ',' << io::format_number(degrees(model.rudder_max_rad)) << ','
              << io::format_number(tc.radius_m) << ','
              << io::format_number(tc.radius_m * vessel::kDubinsRadiusMargin) << ','
              << io::format_number(tc.fit_rms_m) << ',' << io::format_number(tc.steady_speed_mps) << ','
              << io::format_number(tc.steady_yaw_rate_radps) << ','
              << io::format_number(degrees(tc.steady_drift_rad)) << '\n';
    if (!out_file.empty()) {
      io::CsvWriter w(out_file, {"t_s", "x_m", "y_m", "psi_rad", "u_mps", "v_mps", "r_radps"});
      for (std::size_t i = 0; i < tc.states.size(); ++i) {
        const auto& s = tc.states[i];
        w.row(static_cast<double>(i) * dt, s.x, s.y, s.psi, s.u, s.v, s.r);
      }
      w.commit();
    }
    return 0;
  });
}
