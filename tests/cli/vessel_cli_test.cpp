// Physics and behaviour of the vessel simulator (lib/safepath/vessel/).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include "safepath/core/error.hpp"
#include "safepath/vessel/component_form.hpp"
#include "safepath/vessel/controller.hpp"
#include "safepath/vessel/guidance.hpp"
#include "safepath/vessel/model.hpp"
#include "safepath/vessel/simulator.hpp"
#include "safepath/vessel/turning_circle.hpp"
#include "support/temp_dir.hpp"

using namespace safepath;
using namespace safepath::vessel;

namespace {

using safepath::kPi;

// A scratch path of this process, removed when it exits: ctest runs tests as
// parallel processes, so fixed names in the shared temp folder would collide.
std::string scratch(const std::string& name) {
  return (safepath::testing::process_scratch_dir() / ("vessel_" + name)).string();
}

std::string run(const std::string& args, std::string* err_text = nullptr) {
  const std::string err = scratch("cli_err.txt");
  const std::string cmd = std::string(SAFEPATH_BINARY_DIR "/bench/follow ") + args + " > /dev/null 2> " + err;
  const int rc = std::system(cmd.c_str());
  std::ifstream in(err);
  std::stringstream ss;
  ss << in.rdbuf();
  if (err_text) *err_text = ss.str();
  return std::to_string(WIFEXITED(rc) ? WEXITSTATUS(rc) : -1);
}

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = scratch(name);
  std::ofstream(path) << text;
  return path;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

TEST(FollowCli, BadInputExitsWithMessage) {
  const std::string out = scratch("bad_out.csv");
  struct Case {
    std::string name, text, expect;
  };
  const std::vector<Case> cases{
      {"vessel_empty.csv", "", "x_m"},
      {"vessel_header_only.csv", "x_m,y_m\n", "at least 2 waypoints"},  // the shared path reader's words
      {"vessel_one_point.csv", "x_m,y_m\n3,4\n", "at least 2 waypoints"},
      {"vessel_same_point.csv", "x_m,y_m\n3,4\n3,4\n", "at least two distinct points"},  // the follower's own check
      {"vessel_nan.csv", "x_m,y_m\n0,0\nnan,5\n10,10\n", "finite"},
      {"vessel_text.csv", "x_m,y_m\n0,0\nabc,5\n", "vessel_text.csv"},
      {"vessel_no_column.csv", "a,b\n0,0\n1,1\n", "x_m"},
  };
  for (const auto& c : cases) {
    const std::string file = write_temp(c.name, c.text);
    std::remove(out.c_str());
    std::string err;
    EXPECT_EQ(run("--path " + file + " --out " + out, &err), "2") << c.name;
    EXPECT_NE(err.find(c.name), std::string::npos) << err;
    EXPECT_NE(err.find(c.expect), std::string::npos) << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    EXPECT_FALSE(std::ifstream(out).good()) << "no output on error: " << c.name;
  }
  std::string err;
  EXPECT_EQ(run("--path /nonexistent/vessel_path.csv --out " + out, &err), "2");
  EXPECT_NE(err.find("/nonexistent/vessel_path.csv"), std::string::npos) << err;
  const std::string good = write_temp("vessel_good.csv", "x_m,y_m\n0,0\n30,0\n");
  for (const std::string flag : {"--dt 0.2", "--dt 0", "--length -3", "--lookahead 0", "--speed -1"}) {
    EXPECT_NE(run("--path " + good + " --out " + out + " " + flag, &err), "0") << flag;
    EXPECT_NE(err.find(flag.substr(0, flag.find(' '))), std::string::npos) << err;
    EXPECT_FALSE(std::ifstream(out).good()) << flag;
  }
  // Sample interval below the step: rejected by the library, named in the message.
  EXPECT_EQ(run("--path " + good + " --out " + out + " --sample-interval 0.01", &err), "2");
  EXPECT_NE(err.find("sample_interval"), std::string::npos) << err;
  EXPECT_NE(run("--path " + good, &err), "0");  // --out missing
  EXPECT_NE(err.find("--out"), std::string::npos) << err;
}

TEST(FollowCli, DeterministicOutput) {
  const std::string path = write_temp("vessel_det.csv", "x_m,y_m\n10,10\n80,10\n80,60\n20,90\n");
  const std::string a = scratch("det_a.csv"), b = scratch("det_b.csv");
  const std::string ma = scratch("det_ma.csv");
  ASSERT_EQ(run("--path " + path + " --out " + a + " --metrics " + ma), "0");
  ASSERT_EQ(run("--path " + path + " --out " + b), "0");
  const std::string ta = slurp(a);
  EXPECT_EQ(ta, slurp(b));
  EXPECT_EQ(ta.substr(0, ta.find('\n')), "t_s,x_m,y_m,psi_rad,u_mps,v_mps,r_radps,delta_rad,thrust_N");
  const std::string metrics = slurp(ma);
  EXPECT_EQ(metrics.substr(0, metrics.find('\n')), "length_m,time_s,max_cross_track_m,mean_cross_track_m,status");
  EXPECT_NE(metrics.find(",reached"), std::string::npos) << metrics;
}

TEST(TurningCircleCli, PrintsTheLibraryRadius) {
  const std::string out = scratch("tc.txt");
  const std::string cmd = std::string(SAFEPATH_BINARY_DIR "/bench/turning_circle > ") + out;
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  std::istringstream in(slurp(out));
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  EXPECT_EQ(header.substr(0, 59), "length_m,cruise_speed_mps,rudder_deg,min_turning_radius_m,d");
  std::vector<double> v;
  std::stringstream ss(row);
  for (std::string cell; std::getline(ss, cell, ',');) v.push_back(std::stod(cell));
  ASSERT_GE(v.size(), 5u);
  const VesselModel m = default_vessel();
  EXPECT_DOUBLE_EQ(v[3], minimum_turning_radius(m));
  EXPECT_DOUBLE_EQ(v[4], dubins_turning_radius(m));
}

TEST(PlotScript, DrawsPlannedVsExecuted) {
  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0) GTEST_SKIP() << "gnuplot not installed";
  const std::string path = write_temp("vessel_plot_path.csv", "x_m,y_m\n10,10\n80,10\n80,60\n");
  const std::string traj = scratch("plot_traj.csv");
  const std::string png = scratch("plot.png");
  ASSERT_EQ(run("--path " + path + " --out " + traj), "0");
  std::remove(png.c_str());
  const std::string cmd = "gnuplot -e \"planned='" + path + "'; executed='" + traj + "'; out='" + png +
                          "'\" " SAFEPATH_SOURCE_DIR "/scripts/plot_follow.gp";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_EQ(slurp(png).substr(1, 3), "PNG");
}
