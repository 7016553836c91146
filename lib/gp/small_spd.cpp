#include "safepath/gp/small_spd.hpp"

#include <cmath>

#include "safepath/gp/vector_clones.hpp"

namespace safepath::gp::small_spd {

// Left-looking, so that every inner loop runs down a contiguous column; four
// earlier columns per sweep down column j, a quarter of the stores. For the
// small blocks here this is faster than a library routine's dispatch.
bool cholesky(double* A, Eigen::Index q, Eigen::Index lda) {
  for (Eigen::Index j = 0; j < q; ++j) {
    double* cj = A + j * lda;
    Eigen::Index k = 0;
    for (; k + 4 <= j; k += 4) {
      const double l0 = A[k * lda + j], l1 = A[(k + 1) * lda + j], l2 = A[(k + 2) * lda + j], l3 = A[(k + 3) * lda + j];
      const double *c0 = A + k * lda, *c1 = c0 + lda, *c2 = c1 + lda, *c3 = c2 + lda;
      for (Eigen::Index i = j; i < q; ++i) cj[i] -= (l0 * c0[i] + l1 * c1[i]) + (l2 * c2[i] + l3 * c3[i]);
    }
    for (; k < j; ++k) {
      const double ljk = A[k * lda + j];
      const double* ck = A + k * lda;
      for (Eigen::Index i = j; i < q; ++i) cj[i] -= ljk * ck[i];
    }
    if (!(cj[j] > 0.0)) return false;
    const double s = std::sqrt(cj[j]);
    cj[j] = s;
    const double inv = 1.0 / s;
    for (Eigen::Index i = j + 1; i < q; ++i) cj[i] *= inv;
  }
  return true;
}

void forward_solve(const double* L, Eigen::Index q, Eigen::Index lda, double* x) {
  for (Eigen::Index j = 0; j < q; ++j) {
    const double* cj = L + j * lda;
    const double xj = x[j] /= cj[j];
    for (Eigen::Index i = j + 1; i < q; ++i) x[i] -= cj[i] * xj;
  }
}

void backward_solve(const double* L, Eigen::Index rows, Eigen::Index lda, double* x) {
  for (Eigen::Index j = rows - 1; j >= 0; --j) {
    const double* cj = L + j * lda;
    double s = x[j];
    for (Eigen::Index i = j + 1; i < rows; ++i) s -= cj[i] * x[i];
    x[j] = s / cj[j];
  }
}

namespace {

// kLanes doubles as one GCC/Clang vector: arithmetic on it is element-wise
// IEEE arithmetic, compiled to whatever vector width the clone targets. It
// never crosses a function boundary by value (that would tie the ABI to the
// vector width). Aligned as a double, so any double buffer can hold lanes.
typedef double Lane __attribute__((vector_size(kLanes * sizeof(double)), aligned(alignof(double))));

// Column j of a lanes triangle, indexed by row: column(A, j, q)[i] is entry
// (i, j) for i >= j (the offset lane_entry(j, j, q) - j is never negative).
template <typename T>
T* column(T* A, Eigen::Index j, Eigen::Index q) {
  return A + (lane_entry(j, j, q) - j);
}

}  // namespace

SAFEPATH_VECTOR_CLONES bool cholesky_lanes(double* data, Eigen::Index q) {
  Lane* A = reinterpret_cast<Lane*>(data);
  for (Eigen::Index j = 0; j < q; ++j) {
    Lane* cj = column(A, j, q);
    Eigen::Index k = 0;
    for (; k + 4 <= j; k += 4) {
      const Lane *c0 = column(A, k, q), *c1 = column(A, k + 1, q), *c2 = column(A, k + 2, q), *c3 = column(A, k + 3, q);
      const Lane l0 = c0[j], l1 = c1[j], l2 = c2[j], l3 = c3[j];
      for (Eigen::Index i = j; i < q; ++i) cj[i] -= (l0 * c0[i] + l1 * c1[i]) + (l2 * c2[i] + l3 * c3[i]);
    }
    for (; k < j; ++k) {
      const Lane* ck = column(A, k, q);
      const Lane ljk = ck[j];
      for (Eigen::Index i = j; i < q; ++i) cj[i] -= ljk * ck[i];
    }
    Lane s = cj[j];
    for (int l = 0; l < kLanes; ++l) {
      if (!(s[l] > 0.0)) return false;
      s[l] = std::sqrt(s[l]);
    }
    cj[j] = s;
    const Lane inv = 1.0 / s;
    for (Eigen::Index i = j + 1; i < q; ++i) cj[i] *= inv;
  }
  return true;
}

SAFEPATH_VECTOR_CLONES void forward_solve_lanes(const double* data, Eigen::Index q, double* xdata) {
  const Lane* L = reinterpret_cast<const Lane*>(data);
  Lane* x = reinterpret_cast<Lane*>(xdata);
  for (Eigen::Index j = 0; j < q; ++j) {
    const Lane* cj = column(L, j, q);
    const Lane xj = x[j] /= cj[j];
    for (Eigen::Index i = j + 1; i < q; ++i) x[i] -= cj[i] * xj;
  }
}

SAFEPATH_VECTOR_CLONES void backward_solve_lanes(const double* data, Eigen::Index q, Eigen::Index rows,
                                                 double* xdata) {
  const Lane* L = reinterpret_cast<const Lane*>(data);
  Lane* x = reinterpret_cast<Lane*>(xdata);
  for (Eigen::Index j = rows - 1; j >= 0; --j) {
    const Lane* cj = column(L, j, q);
    Lane s = x[j];
    for (Eigen::Index i = j + 1; i < rows; ++i) s -= cj[i] * x[i];
    x[j] = s / cj[j];
  }
}

}  // namespace safepath::gp::small_spd
