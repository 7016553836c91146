#pragma once
// Aggregation of sonar samples into square bins before the GP sees them: the
// bin mean at the bin centre. Binning bounds the exact GP's size (a 256 m
// field at 5 m bins has at most 52 × 52 observations).
#include <Eigen/Core>
#include <vector>

#include "safepath/field/field.hpp"

namespace safepath::survey {

// GP training data: one row of X (easting, northing in metres) per value in y.
struct Observations {
  Eigen::MatrixXd X;  // n × 2
  Eigen::VectorXd y;  // n
  std::vector<int> count;  // samples behind each observation
  Eigen::Index size() const { return y.size(); }
};

class BinGrid {
 public:
  // Bins tile the field from its lower-left corner; the last row/column may be
  // partial, and its centre is the centre of the part inside the field.
  BinGrid(const field::Field& extent, double bin_size);
  void add(double x, double y, double value);
  // Non-empty bins in row-major order (south to north, west to east).
  Observations observations() const;
  int cols() const { return cols_; }
  int rows() const { return rows_; }

 private:
  double x0_, y0_, size_, x1_, y1_;
  int cols_, rows_;
  std::vector<double> sum_;
  std::vector<int> count_;
};

}  // namespace safepath::survey
