#pragma once
// A scalar field on a regular grid of square cells: seabed complexity, the
// GP's prediction of it, or a cost derived from it. Coordinates are metres with
// the origin at the lower-left corner of the lower-left cell; row 0 is the
// southernmost row (the .asc file stores north first; see esri_ascii.hpp).
#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

namespace safepath::field {

struct Point {
  double x = 0.0;
  double y = 0.0;
};

// The length of a polyline in metres: the sum of its segments (0 for fewer
// than two points). Planned and executed paths are measured with it alike.
double polyline_length(const std::vector<Point>& polyline);

class Field {
 public:
  Field() = default;
  // cols × rows cells of `cell_size` metres, lower-left corner at (x0, y0).
  Field(int cols, int rows, double cell_size, double x0 = 0.0, double y0 = 0.0, double fill = 0.0);

  int cols() const { return cols_; }
  int rows() const { return rows_; }
  std::size_t size() const { return values_.size(); }
  double cell_size() const { return cell_; }
  double x0() const { return x0_; }
  double y0() const { return y0_; }
  double width() const { return cols_ * cell_; }
  double height() const { return rows_ * cell_; }

  // Cell (col, row); row 0 is south.
  double& at(int col, int row) { return values_[index(col, row)]; }
  double at(int col, int row) const { return values_[index(col, row)]; }
  std::size_t index(int col, int row) const { return static_cast<std::size_t>(row) * cols_ + col; }
  const std::vector<double>& values() const { return values_; }
  std::vector<double>& values() { return values_; }

  Point cell_center(int col, int row) const { return {x0_ + (col + 0.5) * cell_, y0_ + (row + 0.5) * cell_}; }
  // All cell centres in index order, as an n × 2 matrix (GP query points).
  Eigen::MatrixXd cell_centers() const;
  // Cell containing a point (clamped to the grid).
  int col_of(double x) const;
  int row_of(double y) const;

  bool contains(double x, double y) const {
    return x >= x0_ && x <= x0_ + width() && y >= y0_ && y <= y0_ + height();
  }
  // Bilinear interpolation between cell centres; beyond the outermost centres
  // the edge value is held (no extrapolation).
  double sample(double x, double y) const;
  double sample(Point p) const { return sample(p.x, p.y); }

  // Eight hex digits naming the values (FNV-1a): a changed grid gets a new name.
  std::string content_hash() const;

  double min_value() const;
  double max_value() const;

 private:
  int cols_ = 0;
  int rows_ = 0;
  double cell_ = 1.0;
  double x0_ = 0.0;
  double y0_ = 0.0;
  std::vector<double> values_;
};

}  // namespace safepath::field
