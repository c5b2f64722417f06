// Lifting and fusion of crack detections (see defect_fusion.h).
#include "inspect/defect_fusion.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <opencv2/imgproc.hpp>

#include "sensing/camera.h"
#include "world/defects.h"

namespace asip {
namespace {

// Depth at pixel (u, v), or the nearest valid one within 3 px; 0 when none.
double DepthNear(const std::vector<float>& depth, const Intrinsics& k, double u, double v) {
  const int cx = static_cast<int>(std::floor(u)), cy = static_cast<int>(std::floor(v));
  for (int r = 0; r <= 3; ++r) {
    for (int dy = -r; dy <= r; ++dy) {
      for (int dx = -r; dx <= r; ++dx) {
        if (std::max(std::abs(dx), std::abs(dy)) != r) continue;
        const int x = cx + dx, y = cy + dy;
        if (x < 0 || y < 0 || x >= k.width || y >= k.height) continue;
        const float d = depth[static_cast<size_t>(y) * k.width + x];
        if (d > 0) return d;
      }
    }
  }
  return 0.0;
}

Vec3 OntoFace(const Face& f, const Vec3& q) {
  const double off = (Xy(q) - f.a).dot(f.normal);
  return {q.x() - off * f.normal.x(), q.y() - off * f.normal.y(), q.z()};
}

int Find(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

// Smallest distance between two sample sets, with an early exit below `stop`.
double SetDistance(const std::vector<Vec3>& a, const std::vector<Vec3>& b, double stop) {
  double best = 1e30;
  for (const Vec3& p : a) {
    for (const Vec3& q : b) {
      best = std::min(best, (p - q).squaredNorm());
      if (best < stop * stop) return std::sqrt(best);
    }
  }
  return std::sqrt(best);
}

// One fused group: its detections traced on a raster of the face and skeletonised.
void TraceGroup(const std::vector<const FrameCrack*>& group, const FaceIndex& faces,
                const FusionOptions& o, std::vector<Defect>* out) {
  const int face_index = group.front()->face;
  const Face& face = faces.faces()[face_index];
  Vec2 lo(1e30, 1e30), hi(-1e30, -1e30);
  std::vector<std::vector<Vec2>> lines;
  for (const FrameCrack* c : group) {
    std::vector<Vec2> l;
    for (const Vec3& p : c->points) {
      l.push_back(FaceCoordinates(face, p));
      lo = lo.cwiseMin(l.back());
      hi = hi.cwiseMax(l.back());
    }
    lines.push_back(std::move(l));
  }
  const double cell = o.raster_m;
  const Vec2 origin = lo - Vec2::Constant(4 * cell);
  const int w = static_cast<int>((hi.x() - origin.x()) / cell) + 5;
  const int h = static_cast<int>((hi.y() - origin.y()) / cell) + 5;
  cv::Mat img = cv::Mat::zeros(h, w, CV_8U);
  for (const auto& l : lines) {
    for (size_t i = 1; i < l.size(); ++i) {
      const Vec2 a = (l[i - 1] - origin) / cell, b = (l[i] - origin) / cell;
      cv::line(img, cv::Point(static_cast<int>(a.x()), static_cast<int>(a.y())),
               cv::Point(static_cast<int>(b.x()), static_cast<int>(b.y())), 1, 3);
    }
  }
  std::vector<uint8_t> bits(img.data, img.data + static_cast<size_t>(w) * h);
  ThinBinary(&bits, w, h);
  double width_sum = 0.0, weight = 0.0, keep = 1.0;
  std::vector<int> frames;
  for (const FrameCrack* c : group) {
    const double len = PolylineLength3(c->points);
    width_sum += c->width_mm * len;
    weight += len;
    frames.push_back(c->frame);
    keep *= 1.0 - std::min(0.9, c->contrast / 0.2);
  }
  std::sort(frames.begin(), frames.end());
  frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
  for (const auto& l : SkeletonPolylines(bits, w, h, o.min_length_m / cell, 1.0)) {
    Defect d;
    d.face = face_index;
    for (const Vec2& p : l) d.points.push_back(FacePoint(face, origin + cell * p));
    d.length_m = PolylineLength3(d.points);
    d.width_mm = weight > 0 ? width_sum / weight : 0.0;
    d.frames = frames;
    d.confidence = 1.0 - keep;
    out->push_back(std::move(d));
  }
}

}  // namespace

nlohmann::ordered_json FusionOptionsToJson(const FusionOptions& o) {
  return {{"fuse_distance_m", o.fuse_distance_m},
          {"raster_m", o.raster_m},
          {"min_length_m", o.min_length_m},
          {"region_tolerance_m", o.region_tolerance_m}};
}

FusionOptions FusionOptionsFromJson(const nlohmann::json& j, const FusionOptions& base) {
  FusionOptions o = base;
  sensing_internal::ReadJsonNumber(j, "fuse_distance_m", 1e-4, 10, &o.fuse_distance_m);
  sensing_internal::ReadJsonNumber(j, "raster_m", 1e-4, 0.1, &o.raster_m);
  sensing_internal::ReadJsonNumber(j, "min_length_m", 0, 100, &o.min_length_m);
  sensing_internal::ReadJsonNumber(j, "region_tolerance_m", 1e-4, 1, &o.region_tolerance_m);
  return o;
}

double PolylineLength3(const std::vector<Vec3>& p) {
  double len = 0.0;
  for (size_t i = 1; i < p.size(); ++i) len += (p[i] - p[i - 1]).norm();
  return len;
}

std::vector<Vec3> SamplePolyline(const std::vector<Vec3>& p, double step) {
  std::vector<Vec3> out;
  if (p.empty()) return out;
  out.push_back(p.front());
  for (size_t i = 1; i < p.size(); ++i) {
    const double len = (p[i] - p[i - 1]).norm();
    const int n = std::max(1, static_cast<int>(std::ceil(len / step)));
    for (int k = 1; k <= n; ++k) out.push_back(p[i - 1] + (p[i] - p[i - 1]) * (double(k) / n));
  }
  return out;
}

std::vector<FrameCrack> LiftCracks(const DetectionResult& det, const std::vector<float>& depth,
                                   const Intrinsics& k, const CameraPose& pose,
                                   const FaceIndex& faces, int frame) {
  std::vector<FrameCrack> out;
  for (const CrackDetection& c : det.cracks) {
    const int f = c.region - 1;
    if (f < 0 || f >= static_cast<int>(faces.faces().size())) continue;
    FrameCrack fc;
    fc.frame = frame;
    fc.face = f;
    fc.contrast = c.contrast;
    std::vector<double> depths;
    for (const Vec2& px : c.polyline) {
      const double d = DepthNear(depth, k, px.x(), px.y());
      if (d <= 0) continue;
      depths.push_back(d);
      fc.points.push_back(OntoFace(faces.faces()[f], LiftPixel(k, pose, px.x(), px.y(), d)));
    }
    if (fc.points.size() < 2) continue;
    std::nth_element(depths.begin(), depths.begin() + depths.size() / 2, depths.end());
    fc.width_mm = 1000.0 * c.width_px * GroundSampling(k, depths[depths.size() / 2]);
    out.push_back(std::move(fc));
  }
  return out;
}

std::vector<Defect> FuseCracks(const std::vector<FrameCrack>& cracks, const FaceIndex& faces,
                               const FusionOptions& o) {
  const int n = static_cast<int>(cracks.size());
  std::vector<std::vector<Vec3>> samples(n);
  for (int i = 0; i < n; ++i) samples[i] = SamplePolyline(cracks[i].points, 0.01);
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      if (cracks[i].face != cracks[j].face || Find(parent, i) == Find(parent, j)) continue;
      if (SetDistance(samples[i], samples[j], o.fuse_distance_m) <= o.fuse_distance_m) {
        parent[Find(parent, i)] = Find(parent, j);
      }
    }
  }
  std::map<int, std::vector<const FrameCrack*>> groups;  // by the group's first detection
  std::vector<int> first(n, -1);
  for (int i = 0; i < n; ++i) {
    const int r = Find(parent, i);
    if (first[r] < 0) first[r] = i;
    groups[first[r]].push_back(&cracks[i]);
  }
  std::vector<Defect> out;
  for (const auto& [key, group] : groups) {
    TraceGroup(group, faces, o, &out);
  }
  for (size_t i = 0; i < out.size(); ++i) out[i].id = static_cast<int>(i);
  return out;
}

nlohmann::ordered_json DefectsToJson(const std::vector<Defect>& defects) {
  nlohmann::ordered_json arr = nlohmann::ordered_json::array();
  for (const Defect& d : defects) {
    nlohmann::ordered_json pts = nlohmann::ordered_json::array();
    for (const Vec3& p : d.points) pts.push_back({p.x(), p.y(), p.z()});
    arr.push_back({{"id", d.id},
                   {"points", pts},
                   {"length_m", d.length_m},
                   {"width_mm", d.width_mm},
                   {"frames", d.frames},
                   {"confidence", d.confidence}});
  }
  return {{"format", "asip-defects/1"}, {"defects", arr}};
}

}  // namespace asip
