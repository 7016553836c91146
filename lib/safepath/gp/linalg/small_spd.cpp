#include "safepath/gp/linalg/small_spd.hpp"

#include <cmath>

#include "safepath/gp/linalg/vector_clones.hpp"

namespace safepath::gp::small_spd {
namespace {

// The element of the two forms: a double for one block, and for kLanes blocks
// kLanes doubles as one GCC/Clang vector, on which arithmetic is element-wise
// IEEE arithmetic, compiled to whatever vector width the clone targets. The
// vector never crosses a function boundary by value (that would tie the ABI
// to the vector width); it is aligned as a double and may alias doubles, so
// any double buffer can hold lanes. The algorithms below take these structs,
// not the element types, as template arguments: GCC drops a typedef's
// attributes (here the lowered alignment) from a template argument.
struct OneBlock {
  typedef double type;
};
struct Lanes {
  typedef double type
      __attribute__((vector_size(kLanes * sizeof(double)), aligned(alignof(double)), may_alias));
};
using Lane = Lanes::type;
static_assert(alignof(Lane) == alignof(double) && sizeof(Lane) == kLanes * sizeof(double));

// Where column j starts, indexed by row (entry (i, j) at [i] for i >= j):
// column-major with a leading dimension, or a packed lanes triangle.
struct Strided {
  Eigen::Index lda;
  Eigen::Index operator()(Eigen::Index j) const { return j * lda; }
};
struct Packed {
  Eigen::Index q;
  Eigen::Index operator()(Eigen::Index j) const { return lane_entry(j, j, q) - j; }  // never negative
};

// A pivot replaced by its square root; false if it is not positive (the test
// LAPACK's dpotrf makes, NaN included).
inline bool take_sqrt(double& d) {
  if (!(d > 0.0)) return false;
  d = std::sqrt(d);
  return true;
}
inline bool take_sqrt(Lane& d) {
  for (int l = 0; l < kLanes; ++l)
    if (!(d[l] > 0.0)) return false;
  for (int l = 0; l < kLanes; ++l) d[l] = std::sqrt(d[l]);
  return true;
}

// The algorithms, written once for either element: the same operations in
// the same order for both, so the same bits. Always inlined, so that each
// clone of a caller compiles them for its target.
//
// Left-looking Cholesky, so that every inner loop runs down a contiguous
// column; four earlier columns per sweep down column j, a quarter of the
// stores. For blocks this small it is faster than a library routine's dispatch.
template <typename E, typename Columns>
__attribute__((always_inline)) inline bool factor(typename E::type* A, Eigen::Index q, Columns start) {
  using T = typename E::type;
  static_assert(alignof(T) == alignof(double), "an element must keep a double's alignment");
  for (Eigen::Index j = 0; j < q; ++j) {
    T* cj = A + start(j);
    Eigen::Index k = 0;
    for (; k + 4 <= j; k += 4) {
      const T *c0 = A + start(k), *c1 = A + start(k + 1), *c2 = A + start(k + 2), *c3 = A + start(k + 3);
      const T l0 = c0[j], l1 = c1[j], l2 = c2[j], l3 = c3[j];
      for (Eigen::Index i = j; i < q; ++i) cj[i] -= (l0 * c0[i] + l1 * c1[i]) + (l2 * c2[i] + l3 * c3[i]);
    }
    for (; k < j; ++k) {
      const T* ck = A + start(k);
      const T ljk = ck[j];
      for (Eigen::Index i = j; i < q; ++i) cj[i] -= ljk * ck[i];
    }
    if (!take_sqrt(cj[j])) return false;
    const T inv = 1.0 / cj[j];
    for (Eigen::Index i = j + 1; i < q; ++i) cj[i] *= inv;
  }
  return true;
}

template <typename E, typename Columns>
__attribute__((always_inline)) inline void forward(const typename E::type* L, Eigen::Index q, Columns start,
                                                   typename E::type* x) {
  using T = typename E::type;
  static_assert(alignof(T) == alignof(double), "an element must keep a double's alignment");
  for (Eigen::Index j = 0; j < q; ++j) {
    const T* cj = L + start(j);
    const T xj = x[j] /= cj[j];
    for (Eigen::Index i = j + 1; i < q; ++i) x[i] -= cj[i] * xj;
  }
}

template <typename E, typename Columns>
__attribute__((always_inline)) inline void backward(const typename E::type* L, Eigen::Index rows, Columns start,
                                                    typename E::type* x) {
  using T = typename E::type;
  static_assert(alignof(T) == alignof(double), "an element must keep a double's alignment");
  for (Eigen::Index j = rows - 1; j >= 0; --j) {
    const T* cj = L + start(j);
    T s = x[j];
    for (Eigen::Index i = j + 1; i < rows; ++i) s -= cj[i] * x[i];
    x[j] = s / cj[j];
  }
}

Lane* lanes(double* p) { return reinterpret_cast<Lane*>(p); }
const Lane* lanes(const double* p) { return reinterpret_cast<const Lane*>(p); }

}  // namespace

bool cholesky(double* A, Eigen::Index q, Eigen::Index lda) { return factor<OneBlock>(A, q, Strided{lda}); }

void forward_solve(const double* L, Eigen::Index q, Eigen::Index lda, double* x) { forward<OneBlock>(L, q, Strided{lda}, x); }

void backward_solve(const double* L, Eigen::Index rows, Eigen::Index lda, double* x) {
  backward<OneBlock>(L, rows, Strided{lda}, x);
}

SAFEPATH_VECTOR_CLONES bool cholesky_lanes(double* A, Eigen::Index q) { return factor<Lanes>(lanes(A), q, Packed{q}); }

SAFEPATH_VECTOR_CLONES void forward_solve_lanes(const double* L, Eigen::Index q, double* x) {
  forward<Lanes>(lanes(L), q, Packed{q}, lanes(x));
}

SAFEPATH_VECTOR_CLONES void backward_solve_lanes(const double* L, Eigen::Index q, Eigen::Index rows, double* x) {
  backward<Lanes>(lanes(L), rows, Packed{q}, lanes(x));
}

}  // namespace safepath::gp::small_spd
