// The UAV as every planner, controller, simulator and metric sees it: its body radius and its
// speed, acceleration and yaw-rate limits (SPEC section 6 defaults), one value for all of them.
#pragma once

namespace asip {

struct UavLimits {
  double radius_m = 0.3;            ///< body radius; a clearance below it is a collision [m]
  double v_max_m_s = 1.0;           ///< speed limit [m/s]
  double a_max_m_s2 = 1.0;          ///< acceleration limit per axis [m/s^2]
  double yaw_rate_max_rad_s = 0.8;  ///< yaw rate limit [rad/s]
};

}  // namespace asip
