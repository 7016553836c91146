#pragma once
// How close the Vecchia GP comes to the exact one as m grows (docs/design.md
// §4.10): on the complete binned survey of one scenario, per kernel, the
// exact GP's hyperparameters are estimated as the study's first refit does
// (a seeded random half, the ±200 % box), then at those values the NLML and
// the RMSE of the predicted grid against the truth are computed exactly and
// with Vecchia for each m, with the time of one NLML + gradient each.
#include <cstdint>
#include <string>
#include <vector>

#include "safepath/field/field.hpp"
#include "safepath/gp/vecchia/vecchia.hpp"
#include "safepath/survey/lawnmower.hpp"
#include "safepath/study/paper.hpp"

namespace safepath::study {

struct ConvergenceConfig {
  std::vector<std::string> kernels = paper::names(paper::kKernels);
  std::vector<int> neighbours{5, 10, 20, 30, 50};
  gp::VecchiaOrdering ordering = gp::VecchiaOrdering::MaxMin;
  survey::SurveyConfig survey;  // 5 m bins: about 2 700 observations over 256 m
  std::uint64_t seed = 1;       // sensor noise and the random half
};

struct ConvergenceRow {
  std::string kernel;
  long n = 0;
  int m = 0;  // 0: the exact GP itself
  double nlml = 0, nlml_rel_err = 0;  // |Vecchia - exact| / |exact|
  double rmse = 0, rmse_rel_diff = 0;  // (Vecchia - exact) / exact, signed
  double nlml_grad_s = 0;              // one NLML + gradient evaluation
  double jitter = 0;                   // the exact GP's diagonal jitter (its NLML is of Ky + jitter I)
};

// Rows per kernel: the exact GP (m = 0), then each m.
std::vector<ConvergenceRow> vecchia_convergence(const field::Field& truth, const ConvergenceConfig& config);

// <dir>/vecchia_convergence.csv and a markdown table, both written atomically.
void write_convergence(const std::vector<ConvergenceRow>& rows, const std::string& csv_path, const std::string& md_path);

}  // namespace safepath::study
