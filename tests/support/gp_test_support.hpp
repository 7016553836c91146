#pragma once
// Shared by the GP tests: the GPML oracle files and small random data sets.
#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "safepath/gp/regression.hpp"

namespace safepath::gp::testing {

// A CSV of numbers without a header, as a matrix.
Eigen::MatrixXd read_matrix(const std::string& path);
// A key,value CSV (the oracle's _fixed / _opt files); rows with a non-numeric value are skipped.
std::map<std::string, double> read_key_values(const std::string& path);
std::string oracle(const std::string& file);

// extra_kernel_test.cpp registers this kernel inside the test executable only,
// so the command-line tools the tests drive do not know it.
inline constexpr const char* kTestOnlyKernel = "rq_test_only";
// The registry's kernels that the built tools know too.
std::vector<std::string> shipped_kernel_names();
// What the generic kernel suites run over: every registered kernel, then a
// few expressions (a product, nesting, a non-stationary part, a repeated leaf).
std::vector<std::string> kernel_specs_under_test();
// A spec as a test-name suffix ([A-Za-z0-9_]).
std::string spec_test_name(const std::string& spec);

// n points uniform in [0, side]^2 and a smooth-plus-step target, seeded.
Eigen::MatrixXd random_points(Eigen::Index n, std::uint64_t seed, double side = 100.0);
Eigen::VectorXd step_field(const Eigen::MatrixXd& X, std::uint64_t seed, double noise = 0.05);

// A 40 x 40 m .asc of 1 m cells: 0.2 west of x = 20 m, 0.7 east (a small
// scenario with one sharp edge for kernel-study runs).
std::string step_asc();

// A fitted model's analytic NLML gradient at log hyperparameters h against
// central differences of its NLML (step 1e-5, tolerance 1e-6 relative, at
// least absolute); `what` labels failures. Leaves the model at h.
void expect_gradient_matches_central_differences(Regression& model, const Eigen::VectorXd& h, const std::string& what);

// Largest |a - b| / max(|b|, floor) over entries.
double max_rel_diff(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double floor = 1e-300);

}  // namespace safepath::gp::testing
