// The dynamic planner: a linear MPC on a double integrator (x = [p, v], u = a) that tracks the
// static planner's reference, with input and speed bounds and collision half-spaces.
#pragma once

#include <string>
#include <vector>

#include "local/bspline.h"
#include "local/collision_field.h"
#include "local/qp_admm.h"
#include "world/uav.h"

namespace asip {

struct MpcOptions {
  int horizon = 20;                   ///< N, prediction steps [-]
  double dt = 0.1;                    ///< step [s]
  double position_weight = 1.0;       ///< weight of ||p_k - p_ref_k||^2 [1/m^2]
  double velocity_weight = 1.0;       ///< weight of ||v_k - v_ref_k||^2 [s^2/m^2]
  double input_weight = 0.1;          ///< lambda_u, weight of ||u_k||^2 [s^4/m^2]
  double safety_margin = 0.1;         ///< the half-spaces keep the radius + this + half a voxel [m]
  double map_resolution_m = 0.1;      ///< side of the occupied voxels the field reports [m]
  double obstacle_radius = 1.5;       ///< occupied voxels within this of a horizon point count [m]
  int max_planes_per_step = 4;        ///< separating half-spaces per horizon point [-]
  int max_relinearisations = 2;       ///< extra QPs when the solution strays from the linearisation
  QpOptions qp = DefaultQpOptions();  ///< ADMM settings (warm-started every solve)

  static QpOptions DefaultQpOptions() {
    QpOptions q;
    q.eps_abs = 1e-3;
    q.eps_rel = 1e-3;
    q.max_iterations = 1000;
    return q;
  }
};

/// State of the double integrator.
struct MpcState {
  Vec3 p = Vec3::Zero();  ///< position [m]
  Vec3 v = Vec3::Zero();  ///< velocity [m/s]
};

enum class MpcStatus {
  kSolved,        ///< the QP was solved: a new trajectory
  kKeptPrevious,  ///< the QP failed; the previous inputs, shifted, still give a free trajectory
  kBraking,       ///< the QP failed and nothing free was kept: full braking
};
std::string ToString(MpcStatus status);

struct MpcSolution {
  MpcStatus status = MpcStatus::kBraking;
  QpStatus qp_status = QpStatus::kMaxIterations;
  std::vector<Vec3> p;  ///< predicted positions p_0..p_N [m]
  std::vector<Vec3> v;  ///< predicted velocities v_0..v_N [m/s]
  std::vector<Vec3> a;  ///< inputs u_0..u_{N-1} [m/s^2]; apply a.front() now
  int qp_iterations = 0;
  int num_planes = 0;  ///< collision half-spaces in the QP
  double solve_time_s = 0.0;
};

/// Re-solved at every control step (10 Hz). Condensed: the QP variables are the 3N inputs, the
/// states are affine in them. Constraints: the input box |u| <= a_max per axis, the speed ball
/// |v_k| <= v_max (exact, the ADMM projects onto it), and per horizon point up to
/// max_planes_per_step half-spaces separating it from the nearest occupied voxels, built around
/// the previous solution shifted by one step (which also warm-starts the QP); the first solve
/// linearises around the reference, cut where it first meets an obstacle. A solution that
/// strays further from the linearisation than the voxel query reached is re-linearised around
/// itself. A failed QP, or a solution whose rollout comes closer than the UAV's radius to the
/// field, keeps the previous inputs if their rollout is free, else brakes.
class MpcController {
 public:
  /// Tracks with the limits and radius of `uav`.
  /// @throws std::invalid_argument for a non-positive horizon, step, limit or weight.
  explicit MpcController(const UavLimits& uav = {}, const MpcOptions& options = {});

  const MpcOptions& options() const { return opts_; }
  const UavLimits& uav() const { return uav_; }

  /// One MPC step from state x0. `reference` holds the N + 1 states of k = 0..N (the first is
  /// ignored). @throws std::invalid_argument when the reference has the wrong size.
  MpcSolution Solve(const MpcState& x0, const std::vector<MpcState>& reference,
                    const CollisionField& field);

  /// Forgets the previous solution (the next solve starts cold).
  void Reset();

 private:
  // Rows of the same meaning in every solve: the input box and the speed balls (see BuildQp).
  int FixedRows() const { return 6 * opts_.horizon; }
  // The previous inputs shifted by one step, braking appended; empty when there are none.
  std::vector<Vec3> ShiftedInputs(const MpcState& x0) const;
  // Positions k = 0..N to linearise around: the shifted inputs' rollout, else the reference.
  std::vector<Vec3> Linearisation(const MpcState& x0, const std::vector<Vec3>& shifted,
                                  const std::vector<MpcState>& reference) const;
  // The QP's warm start from the shifted inputs and the previous duals shifted by one step.
  QpWarmStart WarmStart(const std::vector<Vec3>& shifted) const;
  // Solves the QP around *lin_p, re-linearising around the solution while it strays beyond
  // the voxels looked at; fills the inputs and rollout of *sol. True when the last QP solved.
  bool SolveAround(const MpcState& x0, const std::vector<MpcState>& reference,
                   const CollisionField& field, std::vector<Vec3>* lin_p, QpWarmStart* warm,
                   MpcSolution* sol, QpResult* res) const;
  // Keeps a solved, collision-free *sol, else the shifted inputs if their rollout is free,
  // else braking; sets its status and the duals kept for the next warm start.
  void Accept(const MpcState& x0, const std::vector<Vec3>& shifted, const CollisionField& field,
              bool solved, const QpResult& res, MpcSolution* sol);

  UavLimits uav_;
  MpcOptions opts_;
  Eigen::MatrixXd sp_;        // 3N x 3N: positions p_1..p_N = free response + sp_ * U
  Eigen::MatrixXd sv_;        // 3N x 3N: velocities v_1..v_N = free response + sv_ * U
  Eigen::MatrixXd hessian_;   // P of the QP (constant)
  std::vector<Vec3> prev_a_;  // previous inputs u_0..u_{N-1}, empty when none
  Eigen::VectorXd prev_y_;    // previous duals of the fixed rows
};

/// Reference states of k = 0..horizon from a trajectory spline, starting at time t0 [s] (times
/// beyond the end repeat the end at rest).
std::vector<MpcState> SampleReference(const UniformBSpline& trajectory, double t0, int horizon,
                                      double dt);

/// Rolls the double integrator forward from x0 with the given inputs: positions and velocities
/// of k = 0..inputs.size().
void Rollout(const MpcState& x0, const std::vector<Vec3>& inputs, double dt, std::vector<Vec3>* p,
             std::vector<Vec3>* v);

/// The braking inputs: per axis, the largest deceleration within a_max that does not reverse
/// the velocity, for `horizon` steps.
std::vector<Vec3> BrakingInputs(const Vec3& v0, int horizon, double dt, double a_max);

}  // namespace asip
