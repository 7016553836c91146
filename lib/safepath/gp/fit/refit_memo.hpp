#pragma once
// Re-estimations remembered by their inputs. The path study re-runs the
// kernel study's refits of its kernel (the same survey, seed, turns and
// start), the costliest part of its GP; with a memo both share, the second
// study reads what the first computed. A key covers everything a fit depends
// on (the kernel and its start, the data, the options) and the version of
// the numerics, so a hit is, bit for bit, the fit that would be computed.
#include <Eigen/Core>
#include <atomic>
#include <memory>
#include <optional>
#include <string>

#include "safepath/gp/fit/hyper_fit.hpp"
#include "safepath/gp/regression.hpp"
#include "safepath/core/unit_store.hpp"

namespace safepath::gp {

// Bump when a change to the exact GP, the kernels or the solver changes any
// bit of a fit, so that remembered fits of the old code are not read.
inline constexpr const char* kFitNumerics = "exact GP v2: K and gradient by offset table on bins";

// fit_hyperparameters(model, X, y, options)'s inputs, and what else changes
// its last bits (thread counts, the BLAS kernel, a host-tuned build), as 32
// hex digits.
std::string refit_key(const Regression& model, const Eigen::MatrixXd& X, const Eigen::VectorXd& y,
                      const FitOptions& options);

// A FitResult as text (hex floats, so exact) and back; `where` names the
// source in the core::InputError a malformed text throws.
std::string fit_to_text(const FitResult& fit);
FitResult fit_from_text(const std::string& text, const std::string& where);

// The memo: one file per fit in a folder (core::UnitStore: atomic, so several
// processes may share it).
class RefitMemo {
 public:
  explicit RefitMemo(const std::string& dir);
  std::optional<FitResult> find(const std::string& key) const;
  // False if the fit could not be written (said once on stderr): the memo
  // only saves work, so a study goes on without it.
  bool remember(const std::string& key, const FitResult& fit) const;

 private:
  core::UnitStore store_;
  mutable std::atomic<bool> warned_{false};
};

// How a SurveyModel uses a memo: a study whose timings must be real (the kernel
// study) only writes; others read what is there and write what is not.
struct RefitMemoUse {
  std::shared_ptr<const RefitMemo> memo;
  bool read = true;
};

}  // namespace safepath::gp
