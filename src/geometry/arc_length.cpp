// Arc-length parametrised polylines (see arc_length.h).
#include "geometry/arc_length.h"

#include <algorithm>

namespace asip {

std::vector<double> ArcLengths(const std::vector<Vec3>& pts) {
  std::vector<double> arc(pts.size(), 0.0);
  for (size_t i = 1; i < pts.size(); ++i) arc[i] = arc[i - 1] + (pts[i] - pts[i - 1]).norm();
  return arc;
}

int SegmentAt(const std::vector<double>& arc, double s) {
  const auto it = std::upper_bound(arc.begin(), arc.end(), s);
  const int i = static_cast<int>(it - arc.begin()) - 1;
  return std::clamp(i, 0, std::max(0, static_cast<int>(arc.size()) - 2));
}

Vec3 PointAtArc(const std::vector<Vec3>& pts, const std::vector<double>& arc, double s) {
  if (pts.size() == 1) return pts.front();
  s = std::clamp(s, 0.0, arc.back());
  const int i = SegmentAt(arc, s);
  const double len = arc[i + 1] - arc[i];
  const double u = len > 0 ? (s - arc[i]) / len : 0.0;
  return pts[i] + u * (pts[i + 1] - pts[i]);
}

double ProjectForward(const std::vector<Vec3>& pts, const std::vector<double>& arc, const Vec3& p,
                      double s_from, double s_max) {
  if (pts.size() < 2) return s_from;
  double best_d = (PointAtArc(pts, arc, s_from) - p).squaredNorm();
  double best_s = s_from;
  for (int i = SegmentAt(arc, s_from); i + 1 < static_cast<int>(pts.size()) && arc[i] <= s_max;
       ++i) {
    const Vec3 ab = pts[i + 1] - pts[i];
    const double len2 = ab.squaredNorm();
    const double u = len2 > 0 ? std::clamp((p - pts[i]).dot(ab) / len2, 0.0, 1.0) : 0.0;
    const double s = std::min(arc[i] + u * std::sqrt(len2), s_max);
    if (s < s_from) continue;
    const double d = (PointAtArc(pts, arc, s) - p).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best_s = s;
    }
  }
  return best_s;
}

}  // namespace asip
