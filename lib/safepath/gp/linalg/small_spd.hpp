#pragma once
// safepath: internal (the Vecchia GP's block arithmetic; not installed)
// Cholesky factors and triangular solves of the small symmetric positive
// definite blocks a Vecchia GP conditions on (a few dozen rows), in two forms
// with the same arithmetic:
//  - one block, column-major with leading dimension lda;
//  - kLanes blocks of one size side by side ("lanes"), each entry (i, j) of
//    the lower triangle stored as kLanes consecutive doubles, one per block,
//    at lane_entry(i, j, q) * kLanes (packed column by column).
// Each operation of the one-block form becomes one vector operation across
// the lanes: both are one algorithm, written once for either element type,
// and small_spd.cpp is compiled without FMA contraction, so a block's factor
// and solutions are bit-identical whichever form computed them. The lanes
// form exists for speed: a backward solve is one dependent chain of
// subtractions per row, and a 31-row block's columns are too short to fill
// vector registers; kLanes independent blocks keep both busy.
#include <Eigen/Core>

namespace safepath::gp::small_spd {

// One block. A's lower triangle is read and replaced by the factor L (the
// strict upper triangle is not touched). False if a pivot is not positive
// (the test LAPACK's dpotrf makes); A is then partly overwritten.
bool cholesky(double* A, Eigen::Index q, Eigen::Index lda);
// x := L^-1 x, with x of length q.
void forward_solve(const double* L, Eigen::Index q, Eigen::Index lda, double* x);
// x := L_r^-T x for the leading rows x rows of L (rows <= q), x of length rows.
void backward_solve(const double* L, Eigen::Index rows, Eigen::Index lda, double* x);

// Lanes: kLanes blocks of q rows.
constexpr int kLanes = 4;
// Position of entry (i, j), i >= j, of a packed lower triangle of q rows.
constexpr Eigen::Index lane_entry(Eigen::Index i, Eigen::Index j, Eigen::Index q) {
  return j * (2 * q - j + 1) / 2 + (i - j);
}
// Doubles a lanes triangle of q rows takes.
constexpr Eigen::Index lane_triangle_size(Eigen::Index q) { return q * (q + 1) / 2 * kLanes; }

// As cholesky(), for every lane; false if any lane has a pivot that is not
// positive (the lanes are then partly overwritten).
bool cholesky_lanes(double* A, Eigen::Index q);
// As forward_solve() and backward_solve(), for every lane, with L a lanes
// triangle of q rows and its vectors side by side (element i of lane l at
// x[i * kLanes + l]); the backward solve uses the leading rows x rows of L.
void forward_solve_lanes(const double* L, Eigen::Index q, double* x);
void backward_solve_lanes(const double* L, Eigen::Index q, Eigen::Index rows, double* x);

}  // namespace safepath::gp::small_spd
