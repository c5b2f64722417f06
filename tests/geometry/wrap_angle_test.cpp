// WrapAngle: into [-pi, pi), and bit for bit the fmod formula it shortcuts (so runs and plans
// do not change with it), on hand-picked edges and a fixed-seed sample of angles.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "geometry/types.h"

namespace asip {
namespace {

double ByFmod(double a) {
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a < 0) a += 2.0 * kPi;
  return a - kPi;
}

bool SameBits(double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; }

TEST(WrapAngle, HandPickedValues) {
  EXPECT_DOUBLE_EQ(WrapAngle(0.0), 0.0);
  EXPECT_DOUBLE_EQ(WrapAngle(3 * kPi / 2), -kPi / 2);
  EXPECT_DOUBLE_EQ(WrapAngle(-3 * kPi / 2), kPi / 2);
  EXPECT_NEAR(WrapAngle(7.0), 7.0 - 2 * kPi, 1e-15);
  EXPECT_NEAR(WrapAngle(-100.0), -100.0 + 32 * kPi, 1e-13);  // 16 turns
  EXPECT_TRUE(std::isnan(WrapAngle(std::numeric_limits<double>::quiet_NaN())));
}

TEST(WrapAngle, TheSameBitsAsTheFmodFormula) {
  const double edges[] = {kPi,
                          -kPi,
                          3 * kPi,
                          -3 * kPi,
                          2 * kPi,
                          -2 * kPi,
                          std::nextafter(kPi, 0.0),
                          std::nextafter(3 * kPi, 0.0),
                          4 * kPi,
                          -4 * kPi,
                          1e-300,
                          -1e-300,
                          1e6};
  for (double a : edges) EXPECT_TRUE(SameBits(WrapAngle(a), ByFmod(a))) << a;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> near(-4 * kPi, 4 * kPi), far(-1e4, 1e4);
  for (int k = 0; k < 200000; ++k) {
    const double a = k % 2 ? near(rng) : far(rng);
    ASSERT_TRUE(SameBits(WrapAngle(a), ByFmod(a))) << a;
  }
}

}  // namespace
}  // namespace asip
