// Uniform B-spline evaluation (de Boor on uniform knots), derivatives, sampling, the cubic
// interpolation fit, and the trapezoidal time allocation along a polyline.
#include "local/bspline.h"

#include <fmt/format.h>

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace asip {

UniformBSpline::UniformBSpline(Eigen::Matrix3Xd control_points, double interval, int degree)
    : ctrl_(std::move(control_points)), dt_(interval), degree_(degree) {
  if (degree_ < 0 || degree_ > 7) {
    throw std::invalid_argument(fmt::format("UniformBSpline: degree {} must be in 0..7", degree_));
  }
  if (ctrl_.cols() < degree_ + 1) {
    throw std::invalid_argument(
        fmt::format("UniformBSpline: {} control points, a degree-{} spline needs at least {}",
                    ctrl_.cols(), degree_, degree_ + 1));
  }
  if (!(interval > 0.0) || !std::isfinite(interval)) {
    throw std::invalid_argument(fmt::format("UniformBSpline: interval {} must be > 0", interval));
  }
  if (!ctrl_.allFinite()) {
    throw std::invalid_argument("UniformBSpline: a control point is not finite");
  }
}

void UniformBSpline::set_interval(double interval) {
  if (!(interval > 0.0) || !std::isfinite(interval)) {
    throw std::invalid_argument(fmt::format("UniformBSpline: interval {} must be > 0", interval));
  }
  dt_ = interval;
}

Vec3 UniformBSpline::Evaluate(double t) const {
  const int p = degree_;
  const double s = std::clamp(t / dt_, 0.0, static_cast<double>(num_segments()));
  const int i = std::min(static_cast<int>(std::floor(s)), num_segments() - 1);
  const double u = s - i;
  // de Boor's recursion on the uniform knots t_m = (m - p) dt, span [i dt, (i + 1) dt).
  Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, 8> d(3, p + 1);
  d = ctrl_.middleCols(i, p + 1);
  for (int r = 1; r <= p; ++r) {
    for (int j = p; j >= r; --j) {
      const double alpha = (u + p - j) / (p + 1 - r);
      d.col(j) = (1.0 - alpha) * d.col(j - 1) + alpha * d.col(j);
    }
  }
  return d.col(p);
}

UniformBSpline UniformBSpline::Derivative() const {
  if (degree_ < 1) {
    throw std::logic_error(
        "UniformBSpline::Derivative: the derivative of a piecewise constant "
        "(degree-0) spline is not a spline");
  }
  const auto n = ctrl_.cols();
  Eigen::Matrix3Xd q = (ctrl_.rightCols(n - 1) - ctrl_.leftCols(n - 1)) / dt_;
  return UniformBSpline(std::move(q), dt_, degree_ - 1);
}

std::vector<Vec3> UniformBSpline::Sample(double step) const {
  if (!(step > 0.0)) {
    throw std::invalid_argument(fmt::format("UniformBSpline::Sample: step {} must be > 0", step));
  }
  const double T = duration();
  const int n = std::max(1, static_cast<int>(std::ceil(T / step - 1e-9)));
  std::vector<Vec3> out;
  out.reserve(n + 1);
  for (int k = 0; k < n; ++k) out.push_back(Evaluate(k * step));
  out.push_back(Evaluate(T));
  return out;
}

std::vector<Vec3> UniformBSpline::KnotSamples() const {
  std::vector<Vec3> out;
  for (int k = 0; k <= num_segments(); ++k) out.push_back(Evaluate(k * dt_));
  return out;
}

double UniformBSpline::MaxDerivativeBound(int order) const {
  const auto n = ctrl_.cols();
  if (order < 0 || order >= n) return 0.0;
  // Control points of the order-th derivative are scaled finite differences of order `order`.
  Eigen::Matrix3Xd d = ctrl_;
  for (int r = 0; r < order; ++r) {
    const auto m = d.cols();
    d = ((d.rightCols(m - 1) - d.leftCols(m - 1)) / dt_).eval();
  }
  return d.colwise().norm().maxCoeff();
}

Eigen::Matrix4d CubicBasisMatrix() {
  Eigen::Matrix4d m;
  m << 1, 4, 1, 0,  //
      -3, 0, 3, 0,  //
      3, -6, 3, 0,  //
      -1, 3, -3, 1;
  return m / 6.0;
}

Eigen::Matrix3Xd CubicControlPointsFromSamples(const std::vector<Vec3>& samples, double interval,
                                               const Vec3& start_velocity, const Vec3& end_velocity,
                                               const Vec3& start_acceleration,
                                               const Vec3& end_acceleration) {
  if (samples.size() < 2) {
    throw std::invalid_argument(
        fmt::format("CubicControlPointsFromSamples: {} samples, need at least 2", samples.size()));
  }
  if (!(interval > 0.0)) {
    throw std::invalid_argument(
        fmt::format("CubicControlPointsFromSamples: interval {} must be > 0", interval));
  }
  const int k = static_cast<int>(samples.size()) - 1;
  const int n = k + 3;
  const double dt = interval;
  // Rows: K + 1 positions, then the end velocities and accelerations (scaled by dt, dt^2).
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(k + 5, n);
  Eigen::MatrixXd b(k + 5, 3);
  for (int j = 0; j <= k; ++j) {
    a(j, j) = 1.0 / 6.0;
    a(j, j + 1) = 4.0 / 6.0;
    a(j, j + 2) = 1.0 / 6.0;
    b.row(j) = samples[j].transpose();
  }
  const int ends[2] = {0, k};
  const Vec3 vel[2] = {start_velocity, end_velocity};
  const Vec3 acc[2] = {start_acceleration, end_acceleration};
  for (int e = 0; e < 2; ++e) {
    const int j = ends[e];
    const int rv = k + 1 + 2 * e;
    a(rv, j) = -0.5;
    a(rv, j + 2) = 0.5;
    b.row(rv) = vel[e].transpose() * dt;
    a(rv + 1, j) = 1.0;
    a(rv + 1, j + 1) = -2.0;
    a(rv + 1, j + 2) = 1.0;
    b.row(rv + 1) = acc[e].transpose() * dt * dt;
  }
  const Eigen::MatrixXd x = a.colPivHouseholderQr().solve(b);
  return x.transpose();
}

std::vector<Vec3> PointsAtArcLengths(const std::vector<Vec3>& polyline,
                                     const std::vector<double>& arc_lengths) {
  if (polyline.empty()) throw std::invalid_argument("PointsAtArcLengths: empty polyline");
  std::vector<Vec3> out;
  out.reserve(arc_lengths.size());
  size_t seg = 0;
  double seg_start = 0.0;  // arc length at polyline[seg]
  for (double s : arc_lengths) {
    if (s < seg_start) {  // not sorted: restart from the beginning
      seg = 0;
      seg_start = 0.0;
    }
    while (seg + 1 < polyline.size()) {
      const double len = (polyline[seg + 1] - polyline[seg]).norm();
      if (s <= seg_start + len) break;
      seg_start += len;
      ++seg;
    }
    if (seg + 1 >= polyline.size()) {
      out.push_back(polyline.back());
      continue;
    }
    const double len = (polyline[seg + 1] - polyline[seg]).norm();
    const double f = len > 1e-12 ? std::clamp((s - seg_start) / len, 0.0, 1.0) : 0.0;
    out.push_back(polyline[seg] + f * (polyline[seg + 1] - polyline[seg]));
  }
  return out;
}

namespace {

void CheckProfile(double length, double v_max, double a_max) {
  if (!(length >= 0.0) || !(v_max > 0.0) || !(a_max > 0.0)) {
    throw std::invalid_argument(
        fmt::format("trapezoidal profile: length {} must be >= 0, v_max {} and a_max {} > 0",
                    length, v_max, a_max));
  }
}

}  // namespace

double TrapezoidalDuration(double length, double v_max, double a_max) {
  CheckProfile(length, v_max, a_max);
  const double ramp = v_max * v_max / a_max;  // distance of accelerating plus braking
  if (length >= ramp) return 2.0 * v_max / a_max + (length - ramp) / v_max;
  return 2.0 * std::sqrt(length / a_max);
}

std::vector<double> TrapezoidalArcLengths(double length, double v_max, double a_max,
                                          double interval) {
  CheckProfile(length, v_max, a_max);
  if (!(interval > 0.0)) {
    throw std::invalid_argument(
        fmt::format("TrapezoidalArcLengths: interval {} must be > 0", interval));
  }
  const double total = TrapezoidalDuration(length, v_max, a_max);
  const double v_peak = std::min(v_max, std::sqrt(length * a_max));
  const double t_ramp = v_peak / a_max;
  const double d_ramp = 0.5 * v_peak * t_ramp;
  const int n = std::max(1, static_cast<int>(std::ceil(total / interval - 1e-9)));
  std::vector<double> s(n + 1);
  for (int j = 0; j <= n; ++j) {
    const double t = std::min(j * interval, total);
    if (t < t_ramp) {
      s[j] = 0.5 * a_max * t * t;
    } else if (t <= total - t_ramp) {
      s[j] = d_ramp + v_peak * (t - t_ramp);
    } else {
      const double r = total - t;
      s[j] = length - 0.5 * a_max * r * r;
    }
  }
  s[n] = length;
  return s;
}

}  // namespace asip
