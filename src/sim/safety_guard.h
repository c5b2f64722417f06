// The safety layer between the tracking MPC and the UAV: keeps the body radius (plus a voxel)
// from what the live map knows, whatever the MPC asked for.
#pragma once

#include "local/collision_field.h"
#include "world/uav.h"

namespace asip {

/// The UAV's state and the control period the guard judges an input over.
struct GuardState {
  Vec3 p = Vec3::Zero();             ///< position [m]
  Vec3 v = Vec3::Zero();             ///< velocity [m/s]
  Vec3 ref_velocity = Vec3::Zero();  ///< the reference's velocity one period ahead [m/s]
  double dt = 0.1;                   ///< control period [s]
};

/// The acceleration to apply instead of `a`, and whether the guard overrode it.
struct GuardDecision {
  Vec3 a = Vec3::Zero();  ///< [m/s^2]
  bool overridden = false;
};

/// Within the radius plus a voxel of `field` (plus another voxel when `mpc_stuck`: the MPC
/// found nothing feasible or makes no progress): slide out along the reference direction with
/// its component into the obstacle removed, pushed away along the distance gradient. Otherwise
/// `a` unless the next period's motion would come that close, then full braking. Where the UAV
/// already stands closer (a narrow gap), a move that keeps what clearance it has is allowed.
GuardDecision GuardInput(const CollisionField& field, const GuardState& x, const Vec3& a,
                         bool mpc_stuck, const UavLimits& uav, double map_resolution_m);

}  // namespace asip
