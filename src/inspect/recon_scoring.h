// Scoring the reconstruction against the true world. Accuracy: the distance of each
// reconstructed point (mesh vertices, cloud points) to the nearest true surface (every solid
// edge extruded to wall height: target faces and end caps; the obstacle boxes; the floor and
// the ceiling), computed with the project's own geometry. Completeness: the share of the true
// target surface (the target cells of the coverage definition at a fine cell size, by area)
// whose cell centre lies within a distance of a reconstructed point.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "geometry/types.h"
#include "inspect/reconstruction.h"
#include "world/scene.h"

namespace asip {

/// The true surfaces of a scene as distance queries.
class TrueSurfaces {
 public:
  explicit TrueSurfaces(const Scene& scene);
  /// Distance from p to the nearest true surface, m.
  double Distance(const Vec3& p) const;

 private:
  struct Edge {
    Vec2 a, b;
  };
  std::vector<Edge> edges_;
  std::vector<Box> boxes_;
  double wall_height_ = 3.0;
};

/// Share of the target surface (cells of cell_m, area-weighted) whose cell centre has a point
/// of `points` within radius_m; with the total target area. Returns {complete_m2, total_m2}.
std::pair<double, double> CompleteArea(const Scene& scene, const std::vector<Vec3>& points,
                                       double radius_m, double cell_m);

/// The figures of one point set (mesh vertices or cloud), or of several concatenated.
struct PointSetScore {
  int points = 0;
  int triangles = 0;              ///< mesh only
  std::vector<float> distance_m;  ///< per point: to the nearest true surface
  double complete_m2 = 0.0;       ///< target area within the radius of a point
  double target_m2 = 0.0;         ///< the whole target area
};

struct ReconstructionScore {
  PointSetScore mesh, cloud;
  bool present = false;  ///< false: no reconstruction was made
};

/// Scores a point set of the scene.
PointSetScore ScorePointSet(const Scene& scene, const std::vector<Vec3>& points, int triangles,
                            double completeness_m, double cell_m);

/// Scores the mesh vertices and the cloud points of r (completeness_m, completeness_cell_m).
ReconstructionScore ScoreReconstruction(const Scene& scene, const Reconstruction& r,
                                        const ReconstructionOptions& o);

/// Appends b's points and areas to a.
void MergeReconstructionScores(ReconstructionScore* a, const ReconstructionScore& b);

/// {"mesh": {"vertices", "triangles", "accuracy_median_m", "accuracy_p95_m", "completeness"},
///  "cloud": {"points", "accuracy_median_m", "accuracy_p95_m", "completeness"},
///  "target_area_m2"}; null when not present.
nlohmann::ordered_json ReconstructionScoreToJson(const ReconstructionScore& s);
/// Two lines of text (mesh, cloud); empty when not present.
std::string ReconstructionScoreToText(const ReconstructionScore& s);

/// The q-quantile (0..1) of the values by the nearest rank (0 for none).
double QuantileOf(std::vector<float> v, double q);

}  // namespace asip
