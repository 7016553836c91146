#pragma once
// The study tests' small fields, written as scenarios into a test's folder.
#include <cmath>
#include <string>

#include "safepath/field/esri_ascii.hpp"
#include "support/temp_dir.hpp"

namespace safepath::study::test {

// A smooth 48 m field a GP can learn: a tilted plane plus one broad bump.
inline std::string tiny_field(const safepath::testing::TempDir& dir) {
  field::Field f(48, 48, 1.0);
  for (int r = 0; r < f.rows(); ++r)
    for (int c = 0; c < f.cols(); ++c) {
      const auto p = f.cell_center(c, r);
      f.at(c, r) = std::round((0.2 + 0.004 * p.x + 0.4 * std::exp(-((p.x - 30) * (p.x - 30) + (p.y - 20) * (p.y - 20)) / 200)) * 1e6) / 1e6;
    }
  field::write_asc(dir.file("tiny.asc"), f);
  return dir.file("tiny.asc");
}

}  // namespace safepath::study::test
