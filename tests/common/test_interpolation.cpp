// common/interpolation.hpp: linear between the grid points, the end values (clamped) or zero
// (or_zero) outside, exact at the nodes, a single-point grid, repeated nodes.
#include "seakeep/common/interpolation.hpp"

#include <gtest/gtest.h>

using namespace seakeep;

TEST(Interpolation, LinearInsideEndsOrZeroOutside) {
  const std::vector<double> x{1.0, 2.0, 4.0}, y{10.0, 20.0, 0.0};
  EXPECT_DOUBLE_EQ(interpolate_clamped(x, y, 1.5), 15.0);
  EXPECT_DOUBLE_EQ(interpolate_clamped(x, y, 3.0), 10.0);
  for (std::size_t i = 0; i < x.size(); ++i) {
    EXPECT_DOUBLE_EQ(interpolate_clamped(x, y, x[i]), y[i]);
    EXPECT_DOUBLE_EQ(interpolate_or_zero(x, y, x[i]), y[i]);
  }
  EXPECT_DOUBLE_EQ(interpolate_clamped(x, y, 0.0), 10.0);
  EXPECT_DOUBLE_EQ(interpolate_clamped(x, y, 9.0), 0.0);
  EXPECT_DOUBLE_EQ(interpolate_or_zero(x, y, 0.999), 0.0);
  EXPECT_DOUBLE_EQ(interpolate_or_zero(x, y, 4.001), 0.0);
  EXPECT_DOUBLE_EQ(interpolate_or_zero(x, y, 3.0), 10.0);
  // One point: that value everywhere (clamped), there only (or_zero).
  EXPECT_DOUBLE_EQ(interpolate_clamped({2.0}, {7.0}, 5.0), 7.0);
  EXPECT_DOUBLE_EQ(interpolate_or_zero({2.0}, {7.0}, 2.0), 7.0);
  EXPECT_DOUBLE_EQ(interpolate_or_zero({2.0}, {7.0}, 2.5), 0.0);
  // A repeated node (two headings with one encounter frequency): finite, between the two values.
  const std::vector<double> xr{1.0, 2.0, 2.0, 3.0}, yr{0.0, 1.0, 3.0, 3.0};
  const double at = interpolate_clamped(xr, yr, 2.0);
  EXPECT_TRUE(at == 1.0 || at == 3.0) << at;
  EXPECT_DOUBLE_EQ(interpolate_clamped(xr, yr, 1.5), 0.5);
  EXPECT_DOUBLE_EQ(interpolate_clamped(xr, yr, 2.5), 3.0);
}
