// Condensed double-integrator MPC: prediction matrices, tracking cost, input / speed bounds and
// separating half-spaces against the occupied voxels, solved by the ADMM QP with warm start.
#include "local/mpc.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <stdexcept>

namespace asip {

std::string ToString(MpcStatus status) {
  switch (status) {
    case MpcStatus::kSolved:
      return "solved";
    case MpcStatus::kKeptPrevious:
      return "kept previous";
    case MpcStatus::kBraking:
      return "braking";
  }
  return "unknown";
}

void Rollout(const MpcState& x0, const std::vector<Vec3>& inputs, double dt, std::vector<Vec3>* p,
             std::vector<Vec3>* v) {
  p->assign(1, x0.p);
  v->assign(1, x0.v);
  for (const Vec3& a : inputs) {
    p->push_back(p->back() + dt * v->back() + 0.5 * dt * dt * a);
    v->push_back(v->back() + dt * a);
  }
}

std::vector<Vec3> BrakingInputs(const Vec3& v0, int horizon, double dt, double a_max) {
  std::vector<Vec3> out;
  Vec3 v = v0;
  for (int k = 0; k < horizon; ++k) {
    const Vec3 a = (-v / dt).cwiseMax(-a_max).cwiseMin(a_max);
    out.push_back(a);
    v += dt * a;
  }
  return out;
}

std::vector<MpcState> SampleReference(const UniformBSpline& trajectory, double t0, int horizon,
                                      double dt) {
  const UniformBSpline vel = trajectory.Derivative();
  std::vector<MpcState> ref(horizon + 1);
  for (int k = 0; k <= horizon; ++k) {
    const double t = t0 + k * dt;
    ref[k].p = trajectory.Evaluate(t);
    ref[k].v = t >= trajectory.duration() ? Vec3(Vec3::Zero()) : vel.Evaluate(t);
  }
  return ref;
}

MpcController::MpcController(const UavLimits& uav, const MpcOptions& o) : uav_(uav), opts_(o) {
  if (o.horizon < 1 || !(o.dt > 0) || !(uav.v_max_m_s > 0) || !(uav.a_max_m_s2 > 0) ||
      !(o.position_weight >= 0) || !(o.velocity_weight >= 0) || !(o.input_weight > 0) ||
      !(uav.radius_m >= 0) || !(o.safety_margin >= 0) || !(o.map_resolution_m >= 0) ||
      o.max_planes_per_step < 0 || o.max_relinearisations < 0) {
    throw std::invalid_argument(
        "MpcOptions: horizon >= 1, dt, v_max, a_max and input_weight > 0, other weights, "
        "radius, margin, voxel size, planes per step and relinearisations >= 0");
  }
  const int n = opts_.horizon;
  const double dt = opts_.dt;
  sp_ = Eigen::MatrixXd::Zero(3 * n, 3 * n);
  sv_ = Eigen::MatrixXd::Zero(3 * n, 3 * n);
  for (int k = 1; k <= n; ++k) {
    for (int j = 0; j < k; ++j) {
      for (int a = 0; a < 3; ++a) {
        sp_(3 * (k - 1) + a, 3 * j + a) = (k - j - 0.5) * dt * dt;
        sv_(3 * (k - 1) + a, 3 * j + a) = dt;
      }
    }
  }
  hessian_ = 2.0 * (opts_.position_weight * sp_.transpose() * sp_ +
                    opts_.velocity_weight * sv_.transpose() * sv_);
  hessian_.diagonal().array() += 2.0 * opts_.input_weight;
}

void MpcController::Reset() {
  prev_a_.clear();
  prev_y_.resize(0);
}

namespace {

// Unit normals n and offsets c of half-spaces n'p >= c that keep p at least `clearance` from
// the voxels near the linearisation point `lin` (the nearest first; a voxel behind an earlier
// plane needs none). Where `lin` is closer than that, the plane asks for its own distance plus
// `escape` only, so that a point already too close may recover without making the QP
// infeasible. `anchor` is a free point giving the normal when `lin` sits on a voxel.
void SeparatingPlanes(const Vec3& lin, const Vec3& anchor, const std::vector<Vec3>& voxels,
                      double clearance, double escape, int max_planes, std::vector<Vec3>* normals,
                      std::vector<double>* offsets) {
  std::vector<std::pair<double, int>> order;
  order.reserve(voxels.size());
  for (int i = 0; i < static_cast<int>(voxels.size()); ++i) {
    order.push_back({(voxels[i] - lin).squaredNorm(), i});
  }
  // Nearest first, popped from a heap: usually only a few are looked at.
  std::make_heap(order.begin(), order.end(), std::greater<>());
  std::vector<Vec3> origins, own;  // this point's planes only
  while (!order.empty()) {
    std::pop_heap(order.begin(), order.end(), std::greater<>());
    const int i = order.back().second;
    order.pop_back();
    if (static_cast<int>(own.size()) >= max_planes) break;
    const Vec3& o = voxels[i];
    bool covered = false;
    for (size_t j = 0; j < origins.size() && !covered; ++j) {
      covered = own[j].dot(o - origins[j]) <= 0.0;
    }
    if (covered) continue;
    Vec3 dir = lin - o;
    double dist = dir.norm();
    if (dist < 1e-6) {
      dir = anchor - o;
      if (dir.norm() < 1e-6) continue;
      dist = 0.0;
    }
    const Vec3 n = dir.normalized();
    own.push_back(n);
    normals->push_back(n);
    offsets->push_back(n.dot(o) + std::min(clearance, dist + escape));
    origins.push_back(o);
  }
}

// The QP of one MPC step around the linearisation positions lin_p, k = 0..N.
struct MpcQp {
  QpProblem qp;
  int num_planes = 0;
};

MpcQp BuildQp(const UavLimits& uav, const MpcOptions& o, const Eigen::MatrixXd& sp,
              const Eigen::MatrixXd& sv, const Eigen::MatrixXd& hessian, const MpcState& x0,
              const std::vector<MpcState>& reference, const std::vector<Vec3>& lin_p,
              const CollisionField& field) {
  const int n = o.horizon;
  const double dt = o.dt;
  // Free response (U = 0) and the reference, stacked for k = 1..N.
  Eigen::VectorXd p_free(3 * n), v_free(3 * n), p_ref(3 * n), v_ref(3 * n);
  for (int k = 1; k <= n; ++k) {
    p_free.segment<3>(3 * (k - 1)) = x0.p + k * dt * x0.v;
    v_free.segment<3>(3 * (k - 1)) = x0.v;
    p_ref.segment<3>(3 * (k - 1)) = reference[k].p;
    v_ref.segment<3>(3 * (k - 1)) = reference[k].v;
  }
  MpcQp out;
  QpProblem& qp = out.qp;
  qp.P = hessian;
  qp.q = 2.0 * (o.position_weight * sp.transpose() * (p_free - p_ref) +
                o.velocity_weight * sv.transpose() * (v_free - v_ref));

  const double clearance = uav.radius_m + o.safety_margin + 0.5 * o.map_resolution_m;
  std::vector<int> plane_step;
  std::vector<Vec3> plane_n;
  std::vector<double> plane_c;
  for (int k = 1; k <= n; ++k) {
    const double escape = 0.5 * uav.a_max_m_s2 * (k * dt) * (k * dt);
    SeparatingPlanes(lin_p[k], x0.p, field.OccupiedNear(lin_p[k], o.obstacle_radius), clearance,
                     escape, o.max_planes_per_step, &plane_n, &plane_c);
    plane_step.resize(plane_n.size(), k);
  }
  // Rows: u box (3N); Sv_k U in the ball of radius v_max around -v_free_k, i.e. |v_k| <= v_max
  // (3N); the half-spaces.
  const int fixed_rows = 6 * n;
  const int m = fixed_rows + static_cast<int>(plane_n.size());
  qp.A = Eigen::MatrixXd::Zero(m, 3 * n);
  qp.l.resize(m);
  qp.u.resize(m);
  qp.A.topRows(3 * n).setIdentity();
  qp.l.head(3 * n).setConstant(-uav.a_max_m_s2);
  qp.u.head(3 * n).setConstant(uav.a_max_m_s2);
  qp.A.middleRows(3 * n, 3 * n) = sv;
  qp.l.segment(3 * n, 3 * n).setConstant(-kQpInfinity);
  qp.u.segment(3 * n, 3 * n).setConstant(kQpInfinity);
  for (int k = 0; k < n; ++k) {
    qp.balls.push_back({3 * n + 3 * k, 3, uav.v_max_m_s, -v_free.segment<3>(3 * k)});
  }
  int row = fixed_rows;
  for (size_t i = 0; i < plane_n.size(); ++i, ++row) {
    const int k = plane_step[i];
    qp.A.row(row) = plane_n[i].transpose() * sp.middleRows(3 * (k - 1), 3);
    qp.l[row] = plane_c[i] - plane_n[i].dot(p_free.segment<3>(3 * (k - 1)));
    qp.u[row] = kQpInfinity;
  }
  out.num_planes = static_cast<int>(plane_n.size());
  return out;
}

}  // namespace

MpcSolution MpcController::Solve(const MpcState& x0, const std::vector<MpcState>& reference,
                                 const CollisionField& field) {
  const auto t0 = std::chrono::steady_clock::now();
  const int n = opts_.horizon;
  if (static_cast<int>(reference.size()) != n + 1) {
    throw std::invalid_argument(
        fmt::format("MpcController::Solve: reference has {} states, expected horizon + 1 = {}",
                    reference.size(), n + 1));
  }
  const std::vector<Vec3> shifted = ShiftedInputs(x0);
  std::vector<Vec3> lin_p = Linearisation(x0, shifted, reference);
  QpWarmStart warm = WarmStart(shifted);
  MpcSolution sol;
  QpResult res;
  const bool solved = SolveAround(x0, reference, field, &lin_p, &warm, &sol, &res);
  Accept(x0, shifted, field, solved, res, &sol);
  prev_a_ = sol.a;
  sol.solve_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return sol;
}

std::vector<Vec3> MpcController::ShiftedInputs(const MpcState& x0) const {
  const int n = opts_.horizon;
  const double dt = opts_.dt;
  std::vector<Vec3> shifted;
  if (static_cast<int>(prev_a_.size()) != n) return shifted;
  shifted.assign(prev_a_.begin() + 1, prev_a_.end());
  std::vector<Vec3> p_tmp, v_tmp;
  Rollout(x0, shifted, dt, &p_tmp, &v_tmp);
  shifted.push_back(BrakingInputs(v_tmp.back(), 1, dt, uav_.a_max_m_s2).front());
  return shifted;
}

std::vector<Vec3> MpcController::Linearisation(const MpcState& x0, const std::vector<Vec3>& shifted,
                                               const std::vector<MpcState>& reference) const {
  std::vector<Vec3> lin_p, lin_v;
  if (!shifted.empty()) {
    Rollout(x0, shifted, opts_.dt, &lin_p, &lin_v);
  } else {
    for (const MpcState& s : reference) lin_p.push_back(s.p);
    lin_p.front() = x0.p;
  }
  return lin_p;
}

QpWarmStart MpcController::WarmStart(const std::vector<Vec3>& shifted) const {
  const int n = opts_.horizon;
  const int fixed_rows = FixedRows();
  QpWarmStart warm;
  if (shifted.empty()) return warm;
  warm.x.resize(3 * n);
  for (int k = 0; k < n; ++k) warm.x.segment<3>(3 * k) = shifted[k];
  if (prev_y_.size() == fixed_rows) {
    warm.y = Eigen::VectorXd::Zero(fixed_rows);
    for (int b = 0; b < 2; ++b) {  // shift the duals of the fixed blocks by one step
      const int base = 3 * n * b;
      warm.y.segment(base, 3 * (n - 1)) = prev_y_.segment(base + 3, 3 * (n - 1));
    }
  }
  return warm;
}

bool MpcController::SolveAround(const MpcState& x0, const std::vector<MpcState>& reference,
                                const CollisionField& field, std::vector<Vec3>* lin_p,
                                QpWarmStart* warm, MpcSolution* sol, QpResult* res) const {
  const int n = opts_.horizon;
  const int fixed_rows = FixedRows();
  const double clearance = uav_.radius_m + opts_.safety_margin + 0.5 * opts_.map_resolution_m;
  // Voxels farther than obstacle_radius from a linearisation point were not looked at: a
  // solution that strays further than this from it is re-linearised around itself.
  const double reach = std::max(0.0, opts_.obstacle_radius - clearance);
  bool solved = false;
  for (int pass = 0; pass <= opts_.max_relinearisations; ++pass) {
    // Normals must start in free space on this side of every obstacle: cut the linearisation
    // trajectory where it first meets one (a reference may pass through a wall).
    for (int k = 1; k <= n; ++k) {
      if (!field.SegmentFree((*lin_p)[k - 1], (*lin_p)[k], uav_.radius_m)) {
        (*lin_p)[k] = (*lin_p)[k - 1];
      }
    }
    MpcQp built = BuildQp(uav_, opts_, sp_, sv_, hessian_, x0, reference, *lin_p, field);
    if (warm->y.size() > 0) warm->y.conservativeResize(built.qp.A.rows());
    if (warm->y.size() > fixed_rows) warm->y.tail(warm->y.size() - fixed_rows).setZero();
    *res = SolveQp(built.qp, opts_.qp, *warm);
    sol->qp_status = res->status;
    sol->qp_iterations += res->iterations;
    sol->num_planes = built.num_planes;
    solved = res->status == QpStatus::kSolved;
    if (!solved) break;
    sol->a.resize(n);
    for (int k = 0; k < n; ++k) {
      sol->a[k] = res->x.segment<3>(3 * k).cwiseMax(-uav_.a_max_m_s2).cwiseMin(uav_.a_max_m_s2);
    }
    Rollout(x0, sol->a, opts_.dt, &sol->p, &sol->v);
    // Done unless the solution left the region whose voxels were looked at.
    double stray = 0.0;
    for (int k = 1; k <= n; ++k) stray = std::max(stray, (sol->p[k] - (*lin_p)[k]).norm());
    if (stray <= reach) break;
    *lin_p = sol->p;
    warm->x = res->x;
    warm->y = res->y;
  }
  return solved;
}

void MpcController::Accept(const MpcState& x0, const std::vector<Vec3>& shifted,
                           const CollisionField& field, bool solved, const QpResult& res,
                           MpcSolution* sol) {
  const int n = opts_.horizon;
  const double dt = opts_.dt;
  auto trajectory_free = [&](const std::vector<Vec3>& p) {
    for (size_t k = 1; k < p.size(); ++k) {
      if (field.Distance(p[k]) < uav_.radius_m) return false;
    }
    return true;
  };
  bool ok = solved && trajectory_free(sol->p);
  if (ok) {
    sol->status = MpcStatus::kSolved;
    prev_y_ = res.y.head(FixedRows());
  }
  if (!ok && !shifted.empty()) {
    sol->a = shifted;
    Rollout(x0, sol->a, dt, &sol->p, &sol->v);
    ok = trajectory_free(sol->p);
    if (ok) sol->status = MpcStatus::kKeptPrevious;
  }
  if (!ok) {
    sol->a = BrakingInputs(x0.v, n, dt, uav_.a_max_m_s2);
    Rollout(x0, sol->a, dt, &sol->p, &sol->v);
    sol->status = MpcStatus::kBraking;
  }
  if (sol->status != MpcStatus::kSolved) prev_y_.resize(0);
}

}  // namespace asip
