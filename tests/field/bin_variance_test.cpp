#include "safepath/field/bin_variance.hpp"

#include <gtest/gtest.h>

#include "safepath/io/error.hpp"

namespace safepath::field {
namespace {

TEST(SubBinVariance, ZeroForAFieldConstantWithinBinsPartialOnesIncluded) {
  // 7 m with 5 m bins: a full bin and a 2 m one per axis.
  Field f(7, 7, 1.0);
  for (int r = 0; r < 7; ++r)
    for (int c = 0; c < 7; ++c) f.at(c, r) = (c < 5 ? 0.2 : 0.7) + (r < 5 ? 0.0 : 0.1);
  EXPECT_NEAR(sub_bin_variance_share(f, 5.0), 0.0, 1e-15);
}

TEST(SubBinVariance, OneCellByHand) {
  // 10 × 10 cells of 1 m, value 1 in cell (0, 0), 0 elsewhere. The mean is
  // 0.01, so Σ(f − mean)² = 0.99² + 99 · 0.01² = 0.99. Its 5 m bin has mean
  // 1/25 = 0.04, so Σ(f − bin mean)² = 0.96² + 24 · 0.04² = 0.96 (the other
  // bins are 0). Share 0.96 / 0.99.
  Field f(10, 10, 1.0);
  f.at(0, 0) = 1.0;
  EXPECT_NEAR(sub_bin_variance_share(f, 5.0), 0.96 / 0.99, 1e-14);
}

TEST(SubBinVariance, ZeroForAConstantFieldAndRefusesBadBins) {
  EXPECT_EQ(sub_bin_variance_share(Field(6, 6, 1.0, 0, 0, 0.4), 5.0), 0.0);
  EXPECT_THROW(sub_bin_variance_share(Field(6, 6, 1.0), 0.0), io::InputError);
}

}  // namespace
}  // namespace safepath::field
