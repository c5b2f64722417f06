// Scoring the reconstruction against the true world (see recon_scoring.h).
#include "inspect/recon_scoring.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "geometry/polygon.h"
#include "world/solids.h"
#include "world/target_surface.h"

namespace asip {
namespace {

// Distance from p to the surface of box b (inside: to its nearest side), m.
double BoxDistance(const Vec3& p, const Box& b) {
  const Vec3 out = (b.min - p).cwiseMax(p - b.max).cwiseMax(Vec3::Zero());
  if (out.squaredNorm() > 0) return out.norm();
  return std::min((p - b.min).minCoeff(), (b.max - p).minCoeff());
}

// Points hashed into cubes of `cell` m, for the neighbours within one cell.
class PointHash {
 public:
  PointHash(const std::vector<Vec3>& points, double cell) : points_(points), cell_(cell) {
    for (size_t i = 0; i < points.size(); ++i) cells_[Key(Cell(points[i]))].push_back(i);
  }
  // Whether some point lies within r (<= cell) of q.
  bool AnyWithin(const Vec3& q, double r) const {
    const Eigen::Vector3i c = Cell(q);
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = cells_.find(Key(c + Eigen::Vector3i(dx, dy, dz)));
          if (it == cells_.end()) continue;
          for (size_t i : it->second) {
            if ((points_[i] - q).squaredNorm() <= r * r) return true;
          }
        }
      }
    }
    return false;
  }

 private:
  Eigen::Vector3i Cell(const Vec3& p) const {
    return {static_cast<int>(std::floor(p.x() / cell_)),
            static_cast<int>(std::floor(p.y() / cell_)),
            static_cast<int>(std::floor(p.z() / cell_))};
  }
  static uint64_t Key(const Eigen::Vector3i& c) {
    return (static_cast<uint64_t>(static_cast<uint32_t>(c.x()) & 0x1FFFFF) << 42) |
           (static_cast<uint64_t>(static_cast<uint32_t>(c.y()) & 0x1FFFFF) << 21) |
           (static_cast<uint64_t>(static_cast<uint32_t>(c.z()) & 0x1FFFFF));
  }
  const std::vector<Vec3>& points_;
  double cell_;
  std::unordered_map<uint64_t, std::vector<size_t>> cells_;
};

nlohmann::ordered_json SetToJson(const PointSetScore& s, const char* count_key) {
  nlohmann::ordered_json j;
  j[count_key] = s.points;
  if (std::string(count_key) == "vertices") j["triangles"] = s.triangles;
  j["accuracy_median_m"] = QuantileOf(s.distance_m, 0.5);
  j["accuracy_p95_m"] = QuantileOf(s.distance_m, 0.95);
  j["completeness"] = s.target_m2 > 0 ? s.complete_m2 / s.target_m2 : 0.0;
  return j;
}

void MergeSet(PointSetScore* a, const PointSetScore& b) {
  a->points += b.points;
  a->triangles += b.triangles;
  a->distance_m.insert(a->distance_m.end(), b.distance_m.begin(), b.distance_m.end());
  a->complete_m2 += b.complete_m2;
  a->target_m2 += b.target_m2;
}

}  // namespace

TrueSurfaces::TrueSurfaces(const Scene& scene)
    : boxes_(scene.obstacles), wall_height_(scene.wall_height) {
  const Solids solids(scene);
  auto add = [&](const Polyline2& poly) {
    for (size_t i = 0; i < poly.size(); ++i)
      edges_.push_back({poly[i], poly[(i + 1) % poly.size()]});
  };
  add(solids.boundary());
  for (const SolidOutline& o : solids.outlines()) add(o.polygon);
}

double TrueSurfaces::Distance(const Vec3& p) const {
  double best = std::min(std::abs(p.z()), std::abs(p.z() - wall_height_));
  const double dz = std::max({0.0, -p.z(), p.z() - wall_height_});
  const Vec2 q = Xy(p);
  for (const Edge& e : edges_) {
    const double d = PointSegmentDistance(q, e.a, e.b);
    if (d < best) best = std::min(best, std::hypot(d, dz));
  }
  for (const Box& b : boxes_) best = std::min(best, BoxDistance(p, b));
  return best;
}

std::pair<double, double> CompleteArea(const Scene& scene, const std::vector<Vec3>& points,
                                       double radius_m, double cell_m) {
  const TargetSurface target = BuildTargetSurface(scene, cell_m);
  const PointHash hash(points, radius_m);
  double complete = 0.0, total = 0.0;
  for (size_t c = 0; c < target.cell_count(); ++c) {
    const double area = target.CellArea(c);
    total += area;
    if (hash.AnyWithin(target.CellCentre(c), radius_m)) complete += area;
  }
  return {complete, total};
}

PointSetScore ScorePointSet(const Scene& scene, const std::vector<Vec3>& points, int triangles,
                            double completeness_m, double cell_m) {
  PointSetScore s;
  s.points = static_cast<int>(points.size());
  s.triangles = triangles;
  const TrueSurfaces truth(scene);
  s.distance_m.reserve(points.size());
  for (const Vec3& p : points) s.distance_m.push_back(static_cast<float>(truth.Distance(p)));
  std::tie(s.complete_m2, s.target_m2) = CompleteArea(scene, points, completeness_m, cell_m);
  return s;
}

ReconstructionScore ScoreReconstruction(const Scene& scene, const Reconstruction& r,
                                        const ReconstructionOptions& o) {
  ReconstructionScore s;
  s.present = true;
  s.mesh = ScorePointSet(scene, r.mesh.points, static_cast<int>(r.mesh.triangles.size()),
                         o.completeness_m, o.completeness_cell_m);
  s.cloud = ScorePointSet(scene, r.cloud.points, 0, o.completeness_m, o.completeness_cell_m);
  return s;
}

void MergeReconstructionScores(ReconstructionScore* a, const ReconstructionScore& b) {
  if (!b.present) return;
  a->present = true;
  MergeSet(&a->mesh, b.mesh);
  MergeSet(&a->cloud, b.cloud);
}

nlohmann::ordered_json ReconstructionScoreToJson(const ReconstructionScore& s) {
  if (!s.present) return nullptr;
  return {{"mesh", SetToJson(s.mesh, "vertices")},
          {"cloud", SetToJson(s.cloud, "points")},
          {"target_area_m2", s.mesh.target_m2}};
}

std::string ReconstructionScoreToText(const ReconstructionScore& s) {
  if (!s.present) return "";
  auto line = [](const char* name, const PointSetScore& p) {
    return fmt::format(
        "reconstruction {}: {} points, accuracy median {:.4f} m, p95 {:.4f} m, completeness "
        "{:.1f} %\n",
        name, p.points, QuantileOf(p.distance_m, 0.5), QuantileOf(p.distance_m, 0.95),
        p.target_m2 > 0 ? 100.0 * p.complete_m2 / p.target_m2 : 0.0);
  };
  return line("mesh", s.mesh) + line("cloud", s.cloud);
}

double QuantileOf(std::vector<float> v, double q) {
  if (v.empty()) return 0.0;
  const double rank = std::ceil(q * static_cast<double>(v.size()));  // 1-based
  const size_t k = rank < 1 ? 0 : std::min(v.size() - 1, static_cast<size_t>(rank) - 1);
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[k];
}

}  // namespace asip
