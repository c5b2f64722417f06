// The safety guard over the MPC's input (see safety_guard.h).
#include "sim/safety_guard.h"

#include <algorithm>

#include "local/mpc.h"

namespace asip {
namespace {

// Speed of the slide along the reference direction while recovering clearance [m/s].
constexpr double kGuardSlideSpeed = 0.3;
// Speed away from the obstacle, along the distance gradient, while recovering clearance [m/s].
constexpr double kGuardPushSpeed = 0.2;
// In a narrow gap a move may lose this much of the clearance the UAV has, and must keep this
// much beyond the radius [m].
constexpr double kGuardGapSlack = 0.02;
// Gradients and reference velocities shorter than this give no direction [1].
constexpr double kGuardMinDirection = 1e-6;

}  // namespace

GuardDecision GuardInput(const CollisionField& field, const GuardState& x, const Vec3& a,
                         bool mpc_stuck, const UavLimits& uav, double map_resolution_m) {
  const double tc = x.dt;
  const double a_max = uav.a_max_m_s2;
  const double keep = uav.radius_m + map_resolution_m;
  Vec3 grad;
  const double d_now = field.Distance(x.p, &grad);
  const double recover_below = mpc_stuck ? keep + map_resolution_m : keep;
  if (d_now < recover_below && grad.norm() > kGuardMinDirection) {
    const Vec3 g = grad.normalized();
    Vec3 along = x.ref_velocity;
    if (along.dot(g) < 0) along -= along.dot(g) * g;
    const Vec3 slide = along.norm() > kGuardMinDirection
                           ? Vec3(kGuardSlideSpeed * along.normalized())
                           : Vec3::Zero();
    const Vec3 v_des = slide + kGuardPushSpeed * g;
    return {((v_des - x.v) / tc).cwiseMax(-a_max).cwiseMin(a_max), true};
  }
  const Vec3 next = x.p + x.v * tc + 0.5 * a * tc * tc;
  const double need =
      std::max(uav.radius_m + kGuardGapSlack, std::min(keep, d_now - kGuardGapSlack));
  if (field.SegmentFree(x.p, next, need)) return {a, false};
  return {BrakingInputs(x.v, 1, tc, a_max).front(), true};
}

}  // namespace asip
