#pragma once
// The covariance-function interface of the GP (GPML conventions: every
// hyperparameter is stored and differentiated on the log scale, in GPML order).
//
// A kernel is defined by two pair-level functions, its value k(x, z) and the
// gradient of that value with respect to its log hyperparameters; everything
// the GP needs over point sets (covariance matrices, the diagonal, and the
// contraction sum_ij W_ij dK_ij/dtheta used by the NLML gradient) is derived
// from them here, once, with the pairwise loops parallelised. So a new kernel
// is one small file (see kernels/matern1.cpp) plus one line in kernels.def.
// Sums, products and signal-variance scaling are generic compositions
// (composite.hpp), also written on the command line (registry.hpp).
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

namespace safepath::gp {

using Point = Eigen::Vector2d;  // metres
// Per-pair hyperparameter derivatives, a pair per row (lower_triangle_grad).
using PairGradients =
    Eigen::Ref<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>, 0, Eigen::OuterStride<>>;

class Kernel {
 public:
  virtual ~Kernel() = default;

  virtual std::string name() const = 0;
  // What the kernel is built of, in the registry's expression language: a
  // leaf's name, "scale(se)", "sum(scale(matern3),scale(matern5))". Leaf names
  // here are the unit-variance leaves, so make_kernel(expression()) rebuilds
  // the same function (README "Add a kernel").
  virtual std::string expression() const { return name(); }
  virtual int num_hyper() const = 0;
  // Log hyperparameters in GPML order, and their names ("log_ell", "log_sf").
  virtual Eigen::VectorXd hyper() const = 0;
  virtual std::vector<std::string> hyper_names() const = 0;
  // Throws std::invalid_argument (naming the kernel) on a wrong count or a
  // non-finite value.
  virtual void set_hyper(const Eigen::VectorXd& log_hyper) = 0;
  virtual std::unique_ptr<Kernel> clone() const = 0;
  // True if k(x, z) depends on x - z only. Stationary kernels can predict a
  // whole grid from one table of k over grid offsets (grid_prediction.hpp).
  virtual bool stationary() const { return false; }

  // k(x, z).
  virtual double value(const Point& x, const Point& z) const = 0;
  // k(x, z), and dk/dtheta_k for every log hyperparameter into grad[0..num_hyper()).
  virtual double value_grad(const Point& x, const Point& z, double* grad) const = 0;

  // k(X_i, z) for every row i of X (n x 2) into out (n). The default calls
  // value() row by row; a kernel may override it with a vectorised version
  // (equal to value() up to round-off). Covariance matrices and predictions
  // are built from columns, so this is where speed comes from.
  virtual void column(const Eigen::Ref<const Eigen::MatrixXd>& X, const Point& z, Eigen::Ref<Eigen::VectorXd> out) const;
  // The same with derivatives: k(X_i, z) into values (n) and dk/dtheta_k into
  // grads(i, k) (n x num_hyper()). The default calls value_grad() row by row;
  // a vectorised override (equal up to round-off) is what makes the NLML
  // gradient's contraction fast, since it runs over all n^2/2 pairs.
  virtual void column_grad(const Eigen::Ref<const Eigen::MatrixXd>& X, const Point& z,
                           Eigen::Ref<Eigen::VectorXd> values, Eigen::Ref<Eigen::MatrixXd> grads) const;

  // The lower triangle of K over a small point set X (q x 2), k(X_r, X_j)
  // into C(r, j) for r >= j; the Vecchia GP builds its conditioning blocks
  // with it. The _grad form also writes dk/dtheta_k of every pair into
  // grads(p, k), pairs numbered column by column (column j's rows j..q-1
  // follow the earlier columns'), q(q+1)/2 rows. The defaults call column() /
  // column_grad() per column; a kernel with per-point work (nn) overrides
  // them to do that work once per point instead of once per pair.
  virtual void lower_triangle(const Eigen::Ref<const Eigen::MatrixXd>& X, Eigen::Ref<Eigen::MatrixXd> C) const;
  virtual void lower_triangle_grad(const Eigen::Ref<const Eigen::MatrixXd>& X, Eigen::Ref<Eigen::MatrixXd> C,
                                   PairGradients grads) const;

  // Derived point-set operations; X rows are points (n x 2, metres).
  Eigen::MatrixXd K(const Eigen::MatrixXd& X1, const Eigen::MatrixXd& X2) const;
  Eigen::MatrixXd K(const Eigen::MatrixXd& X) const;  // symmetric, n x n
  // The same into caller-owned storage (n x n, both triangles written).
  void K_into(const Eigen::MatrixXd& X, Eigen::Ref<Eigen::MatrixXd> out) const;
  Eigen::VectorXd diag(const Eigen::MatrixXd& X) const;
  // g_k = sum_ij W_ij dK_ij/dtheta_k for a symmetric W (only its lower
  // triangle is read), without forming any dK matrix.
  Eigen::VectorXd grad_contract(const Eigen::MatrixXd& X, const Eigen::MatrixXd& W) const;
  // The full derivative matrix dK/dtheta_k (for tests and diagnostics).
  Eigen::MatrixXd dK(const Eigen::MatrixXd& X, int k) const;

 protected:
  // Common checks for set_hyper implementations.
  void check_hyper(const Eigen::VectorXd& log_hyper) const;
};

// Convenience base for a kernel that owns its hyperparameters (leaf kernels).
class LeafKernel : public Kernel {
 public:
  LeafKernel(std::string name, std::vector<std::string> hyper_names, Eigen::VectorXd initial);
  std::string name() const override { return name_; }
  int num_hyper() const override { return static_cast<int>(hyp_.size()); }
  Eigen::VectorXd hyper() const override { return hyp_; }
  std::vector<std::string> hyper_names() const override { return names_; }
  void set_hyper(const Eigen::VectorXd& log_hyper) override;

 protected:
  // Called after the hyperparameters change, to refresh cached derived values.
  virtual void on_hyper_changed() {}
  const Eigen::VectorXd& hyp() const { return hyp_; }

 private:
  std::string name_;
  std::vector<std::string> names_;
  Eigen::VectorXd hyp_;
};

// Rows of an n x 2 matrix as points (checks the column count).
std::vector<Point> to_points(const Eigen::MatrixXd& X, const char* what = "points");

}  // namespace safepath::gp
