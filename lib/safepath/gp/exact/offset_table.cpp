#include "safepath/gp/exact/offset_table.hpp"

#include <stdexcept>

namespace safepath::gp {

OffsetTable::OffsetTable(const Kernel& kernel, double spacing, int radius, bool with_gradient)
    : radius_(radius),
      side_(2 * static_cast<std::size_t>(radius) + 1),
      stride_(1 + (with_gradient ? static_cast<std::size_t>(kernel.num_hyper()) : 0)) {
  if (!kernel.stationary()) throw std::invalid_argument("OffsetTable: kernel '" + kernel.name() + "' is not stationary");
  if (radius < 0) throw std::invalid_argument("OffsetTable: radius must be >= 0");
  values_.resize(side_ * side_ * stride_);
  const Point origin(0.0, 0.0);
  for (int dy = -radius; dy <= radius; ++dy)
    for (int dx = -radius; dx <= radius; ++dx) {
      double* t = const_cast<double*>(at(dx, dy));
      const Point d(dx * spacing, dy * spacing);
      t[0] = with_gradient ? kernel.value_grad(d, origin, t + 1) : kernel.value(d, origin);
    }
}

}  // namespace safepath::gp
