#pragma once
// safepath: internal (the exact GP's own calls into OpenBLAS; not installed)
// The dense linear algebra of the exact GP on the system's BLAS/LAPACK
// (Debian's OpenBLAS, which picks its CPU kernels at run time: AVX2 or
// AVX-512 where the processor has them, without -march). Eigen matrices are
// column-major, so their storage is handed over as it is (leading dimension =
// outer stride). Only the lower triangles are read or written.
//
// Threads: OpenBLAS keeps one process-wide pool; gp::set_threads sets its size
// too. For a fixed thread count the routines are deterministic (the same
// inputs give the same bits); another thread count may change the last bits,
// because the blocking of the parallel factorisation follows the count.
#include <Eigen/Core>
#include <string>

namespace safepath::gp::lapack {

// A = L L' in place (dpotrf, lower). False if A is not positive definite.
bool cholesky_lower(Eigen::Ref<Eigen::MatrixXd> A);
// From L (lower) to the lower triangle of (L L')^-1, in place (dpotri).
// Throws std::runtime_error if L is singular.
void inverse_from_cholesky_lower(Eigen::Ref<Eigen::MatrixXd> L);
// B := L^-1 B for a lower-triangular L (dtrsm).
void solve_lower_in_place(const Eigen::Ref<const Eigen::MatrixXd>& L, Eigen::Ref<Eigen::MatrixXd> B);
// B := L B for a lower-triangular L (dtrmm; L's upper triangle is not read).
void multiply_lower_in_place(const Eigen::Ref<const Eigen::MatrixXd>& L, Eigen::Ref<Eigen::MatrixXd> B);
// C := C - A' A on the lower triangle of C (dsyrk; A is k x m, C is m x m).
void subtract_gram_lower(const Eigen::Ref<const Eigen::MatrixXd>& A, Eigen::Ref<Eigen::MatrixXd> C);
// C := A B (dgemm), for the machine's GEMM rate in the benchmarks.
void multiply(const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::MatrixXd>& B,
              Eigen::Ref<Eigen::MatrixXd> C);

// The BLAS's own thread count (set through gp::set_threads).
void set_blas_threads(int threads);
int blas_threads();
// What runs: e.g. "OpenBLAS 0.3.21 DYNAMIC_ARCH ... Haswell" and the kernel
// family it picked for this processor ("Haswell", "SkylakeX", ...).
std::string blas_config();
std::string blas_kernel();

}  // namespace safepath::gp::lapack
