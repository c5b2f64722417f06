// The battery model on hand-computed profiles (hover, climb, descent, flat), and the call home
// exactly at the threshold: energy left below the way home's energy plus the reserve.
#include "sim/battery.h"

#include <gtest/gtest.h>

#include "sim/sortie_flight.h"
#include "testing/errors.h"

namespace asip {
namespace {

TEST(Battery, DrainsHoverTimeAndMoreWhileClimbing) {
  // 10 s of hover, 2 s climbing at 0.5 m/s, 3 s descending at 1 m/s, in physics steps of
  // 0.02 s, with k = 0.1 s/m: 10 + 2 (1 + 0.1 x 0.5) + 3 = 15.1 s of hover.
  Battery b(100.0, 0.1);
  for (int i = 0; i < 500; ++i) b.Drain(0.02, 0.0);
  EXPECT_NEAR(b.used_s(), 10.0, 1e-9);
  for (int i = 0; i < 100; ++i) b.Drain(0.02, 0.5);
  EXPECT_NEAR(b.used_s(), 12.1, 1e-9);
  for (int i = 0; i < 150; ++i) b.Drain(0.02, -1.0);
  EXPECT_NEAR(b.used_s(), 15.1, 1e-9);
  EXPECT_NEAR(b.energy_s(), 84.9, 1e-9);
  EXPECT_FALSE(b.empty());
  b.Swap();
  EXPECT_EQ(b.energy_s(), 100.0);
}

TEST(Battery, StopsAtZero) {
  Battery b(1.0, 0.1);
  b.Drain(0.6, 0.0);
  EXPECT_FALSE(b.empty());
  b.Drain(0.6, 0.0);
  EXPECT_TRUE(b.empty());
  EXPECT_EQ(b.energy_s(), 0.0);
  EXPECT_EQ(b.used_s(), 1.0);
}

TEST(Battery, RatesAndHomeEnergy) {
  EXPECT_EQ(DrainRate(0.0, true, 0.1), 1.0);
  EXPECT_DOUBLE_EQ(DrainRate(2.0, true, 0.1), 1.2);
  EXPECT_EQ(DrainRate(-2.0, true, 0.1), 1.0);  // descending costs hover
  EXPECT_EQ(DrainRate(2.0, false, 0.1), 0.0);  // on the ground: nothing
  // 1.25 x (8 s + 0.1 s/m x 2 m climbed) = 10.25; a descent adds nothing.
  EXPECT_DOUBLE_EQ(HomeEnergy(8.0, 2.0, 0.1, 1.25), 10.25);
  EXPECT_DOUBLE_EQ(HomeEnergy(8.0, -2.0, 0.1, 1.25), 10.0);
  EXPECT_FALSE(MustReturnHome(30.0, 10.0, 20.0));  // not below: goes on
  EXPECT_TRUE(MustReturnHome(29.999, 10.0, 20.0));
  EXPECT_EQ(test::ErrorText<std::invalid_argument>([] { Battery(0.0, 0.1); }),
            "battery: the capacity must be positive, the climb factor >= 0");
}

TEST(SortieWatch, CallsHomeExactlyBelowTheWayHomePlusTheReserve) {
  // The way home: 10 m straight and level under v_max = a_max = 1 (1 s up to speed over 0.5 m,
  // 9 m at 1 m/s, 1 s braking): 11 s; margin 1, reserve 20 s: the call comes below 31 s left.
  BatteryOptions o;
  o.home_margin = 1.0;
  UavLimits uav;
  uav.v_max_m_s = 1.0;
  uav.a_max_m_s2 = 1.0;
  sim_internal::SortieWatch w(100.0, 20.0, o, uav);
  const Vec3 land(0, 0, 1), p(10, 0, 1);
  w.Begin(0, land, 0.0);
  EXPECT_TRUE(w.CheckDue(0.0));
  w.Drain(68.99, 68.99, p, 0.0);  // 31.01 s left
  w.Check(68.99, p, 0.0, {p, land});
  EXPECT_FALSE(w.returning());
  EXPECT_FALSE(w.CheckDue(69.5));  // once a second
  EXPECT_TRUE(w.CheckDue(69.99));
  w.Drain(0.02, 69.01, p, 0.0);  // 30.99 s left
  w.Check(69.01, p, 0.0, {p, land});
  EXPECT_TRUE(w.returning());
  EXPECT_TRUE(w.stop().empty());
  // Home 2 m up along the diagonal of length L = sqrt(104): L + 1 = 11.198 s, plus the climb's
  // 0.1 x 2 = 0.2 s: 31.398 s with the reserve. 31.35 s left calls the UAV home (the time
  // alone, 31.198 s, would not).
  sim_internal::SortieWatch climb(100.0, 20.0, o, uav);
  const Vec3 up(0, 0, 3);
  climb.Begin(0, up, 0.0);
  climb.Drain(68.65, 68.65, p, 0.0);
  climb.Check(68.65, p, 0.0, {p, up});
  EXPECT_TRUE(climb.returning());
  sim_internal::SortieWatch level(100.0, 20.0, o, uav);
  level.Begin(0, up, 0.0);
  level.Drain(68.55, 68.55, p, 0.0);  // 31.45 s left
  level.Check(68.55, p, 0.0, {p, up});
  EXPECT_FALSE(level.returning());
}

TEST(SortieWatch, TheWayHomeStartsWithBraking) {
  // At 1 m/s along +x under a_max = 1: at rest 0.5 m further after 1 s.
  UavLimits uav;
  uav.a_max_m_s2 = 1.0;
  EXPECT_TRUE(
      sim_internal::StoppingPoint(Vec3(2, 0, 1), Vec3(1, 0, 0), uav).isApprox(Vec3(2.5, 0, 1)));
  EXPECT_DOUBLE_EQ(sim_internal::StoppingTime(Vec3(0, 1, 0), uav), 1.0);
  // The braking second counts: 11 s + 1 s + 20 s reserve: called home below 32 s left.
  BatteryOptions o;
  o.home_margin = 1.0;
  sim_internal::SortieWatch w(100.0, 20.0, o, uav);
  const Vec3 land(0, 0, 1), p(10, 0, 1);
  w.Begin(0, land, 0.0);
  w.Drain(68.5, 68.5, p, 0.0);  // 31.5 s left
  w.Check(68.5, p, 1.0, {p, land});
  EXPECT_TRUE(w.returning());
}

TEST(SortieWatch, AFlatBatteryStopsTheMissionWithItsReason) {
  sim_internal::SortieWatch w(5.0, 1.0, BatteryOptions{}, UavLimits{});
  w.Begin(2, Vec3::Zero(), 100.0);
  w.Drain(4.0, 104.0, Vec3(1, 2, 1.5), 0.0);
  EXPECT_FALSE(w.dead());
  w.Drain(1.5, 105.5, Vec3(1, 2, 1.5), 0.0);
  EXPECT_TRUE(w.dead());
  EXPECT_EQ(w.stop(), "battery empty in flight at (1.00, 2.00, 1.50), 5.5 s into sortie 2");
  w.Fail("the way home failed");  // the first reason stays
  EXPECT_EQ(w.stop(), "battery empty in flight at (1.00, 2.00, 1.50), 5.5 s into sortie 2");
}

}  // namespace
}  // namespace asip
