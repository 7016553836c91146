#pragma once
// safepath: internal (the Vecchia GP's lattice table; not installed)
// A stationary kernel on lattice data: when every input sits on one square
// lattice (sonar samples at cell centres, bin centres), k(x_a, x_b) is a
// function of the integer offset between the two lattice points, so a table
// of k and its gradient over offsets replaces every kernel evaluation of a
// likelihood pass with a lookup. Offsets beyond the table's radius fall back
// to the kernel itself (the caller checks contains()). The caller finds the
// lattice and its integer coordinates (the Vecchia GP, with the internal
// detector of gp/exact/lattice.hpp).
#include <cstddef>
#include <vector>

#include "safepath/gp/kernel.hpp"

namespace safepath::gp {

class OffsetTable {
 public:
  // k at every offset (dx, dy) * spacing with |dx|, |dy| <= radius, and with
  // `with_gradient` its derivatives w.r.t. the kernel's log hyperparameters.
  // Requires kernel.stationary().
  OffsetTable(const Kernel& kernel, double spacing, int radius, bool with_gradient);

  // The lookup, as a small value: a hot loop holds it in registers, where
  // the table's members would be reloaded after every store the loop makes.
  struct View {
    const double* values;
    std::ptrdiff_t side, stride;
    int radius;
    bool contains(int dx, int dy) const {
      const auto width = static_cast<unsigned>(2 * radius);
      return static_cast<unsigned>(dx + radius) <= width && static_cast<unsigned>(dy + radius) <= width;
    }
    // [k, dk/dtheta_0, ...] at offset (dx, dy); contains(dx, dy) must hold.
    const double* at(int dx, int dy) const { return values + ((dy + radius) * side + (dx + radius)) * stride; }
  };
  View view() const {
    return {values_.data(), static_cast<std::ptrdiff_t>(side_), static_cast<std::ptrdiff_t>(stride_), radius_};
  }
  bool contains(int dx, int dy) const { return view().contains(dx, dy); }
  const double* at(int dx, int dy) const { return view().at(dx, dy); }
  int stride() const { return static_cast<int>(stride_); }

 private:
  int radius_;
  std::size_t side_, stride_;
  std::vector<double> values_;
};

}  // namespace safepath::gp
