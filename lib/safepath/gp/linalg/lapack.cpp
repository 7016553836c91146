#include "safepath/gp/linalg/lapack.hpp"

#include <cstddef>
#include <stdexcept>

// The Fortran interface of LAPACK/BLAS as OpenBLAS exports it, with the hidden
// string-length arguments gfortran's calling convention appends (passing them
// keeps a Fortran-compiled routine from reading garbage).
extern "C" {
void dpotrf_(const char* uplo, const int* n, double* a, const int* lda, int* info, std::size_t uplo_len);
void dpotri_(const char* uplo, const int* n, double* a, const int* lda, int* info, std::size_t uplo_len);
void dtrsm_(const char* side, const char* uplo, const char* transa, const char* diag, const int* m, const int* n,
            const double* alpha, const double* a, const int* lda, double* b, const int* ldb, std::size_t,
            std::size_t, std::size_t, std::size_t);
void dtrmm_(const char* side, const char* uplo, const char* transa, const char* diag, const int* m, const int* n,
            const double* alpha, const double* a, const int* lda, double* b, const int* ldb, std::size_t,
            std::size_t, std::size_t, std::size_t);
void dsyrk_(const char* uplo, const char* trans, const int* n, const int* k, const double* alpha, const double* a,
            const int* lda, const double* beta, double* c, const int* ldc, std::size_t, std::size_t);
void dgemm_(const char* transa, const char* transb, const int* m, const int* n, const int* k, const double* alpha,
            const double* a, const int* lda, const double* b, const int* ldb, const double* beta, double* c,
            const int* ldc, std::size_t, std::size_t);
void openblas_set_num_threads(int threads);
int openblas_get_num_threads(void);
char* openblas_get_config(void);
char* openblas_get_corename(void);
}

namespace safepath::gp::lapack {
namespace {

int as_int(Eigen::Index v) { return static_cast<int>(v); }

}  // namespace

bool cholesky_lower(Eigen::Ref<Eigen::MatrixXd> A) {
  if (A.rows() != A.cols()) throw std::invalid_argument("lapack::cholesky_lower: matrix is not square");
  if (A.rows() == 0) return true;
  const int n = as_int(A.rows()), lda = as_int(A.outerStride());
  int info = 0;
  dpotrf_("L", &n, A.data(), &lda, &info, 1);
  if (info < 0) throw std::logic_error("dpotrf: argument " + std::to_string(-info) + " is invalid");
  return info == 0;
}

void inverse_from_cholesky_lower(Eigen::Ref<Eigen::MatrixXd> L) {
  if (L.rows() == 0) return;
  const int n = as_int(L.rows()), lda = as_int(L.outerStride());
  int info = 0;
  dpotri_("L", &n, L.data(), &lda, &info, 1);
  if (info != 0) throw std::runtime_error("dpotri: the Cholesky factor is singular (info " + std::to_string(info) + ")");
}

void solve_lower_in_place(const Eigen::Ref<const Eigen::MatrixXd>& L, Eigen::Ref<Eigen::MatrixXd> B) {
  if (B.size() == 0) return;
  const int m = as_int(B.rows()), n = as_int(B.cols()), lda = as_int(L.outerStride()), ldb = as_int(B.outerStride());
  const double one = 1.0;
  dtrsm_("L", "L", "N", "N", &m, &n, &one, L.data(), &lda, B.data(), &ldb, 1, 1, 1, 1);
}

void multiply_lower_in_place(const Eigen::Ref<const Eigen::MatrixXd>& L, Eigen::Ref<Eigen::MatrixXd> B) {
  if (B.size() == 0) return;
  const int m = as_int(B.rows()), n = as_int(B.cols()), lda = as_int(L.outerStride()), ldb = as_int(B.outerStride());
  const double one = 1.0;
  dtrmm_("L", "L", "N", "N", &m, &n, &one, L.data(), &lda, B.data(), &ldb, 1, 1, 1, 1);
}

void subtract_gram_lower(const Eigen::Ref<const Eigen::MatrixXd>& A, Eigen::Ref<Eigen::MatrixXd> C) {
  if (C.size() == 0 || A.rows() == 0) return;
  const int n = as_int(C.rows()), k = as_int(A.rows()), lda = as_int(A.outerStride()), ldc = as_int(C.outerStride());
  const double minus_one = -1.0, one = 1.0;
  dsyrk_("L", "T", &n, &k, &minus_one, A.data(), &lda, &one, C.data(), &ldc, 1, 1);
}

void multiply(const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::MatrixXd>& B,
              Eigen::Ref<Eigen::MatrixXd> C) {
  const int m = as_int(A.rows()), n = as_int(B.cols()), k = as_int(A.cols());
  const int lda = as_int(A.outerStride()), ldb = as_int(B.outerStride()), ldc = as_int(C.outerStride());
  const double one = 1.0, zero = 0.0;
  dgemm_("N", "N", &m, &n, &k, &one, A.data(), &lda, B.data(), &ldb, &zero, C.data(), &ldc, 1, 1);
}

void set_blas_threads(int threads) { openblas_set_num_threads(threads < 1 ? 1 : threads); }
int blas_threads() { return openblas_get_num_threads(); }
std::string blas_config() { return openblas_get_config(); }
std::string blas_kernel() { return openblas_get_corename(); }

}  // namespace safepath::gp::lapack
