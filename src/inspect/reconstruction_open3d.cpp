// The Open3D stages of the reconstruction (see reconstruction.h): the only file that includes
// Open3D, so that no Open3D type reaches a header of ours.
#include <open3d/geometry/KDTreeSearchParam.h>
#include <open3d/geometry/PointCloud.h>
#include <open3d/geometry/TriangleMesh.h>
#include <open3d/utility/Logging.h>

#include <algorithm>
#include <chrono>
#include <memory>

#include "inspect/reconstruction.h"

namespace asip {
namespace {

// Points and their unit directions towards the sensor as Open3D normals: the voxel grid
// averages them with the points, and the normal estimation then orients each normal to agree
// with its point's averaged direction, so that every normal faces the sensors that saw it.
open3d::geometry::PointCloud ToOpen3d(const LidarCloud& c) {
  open3d::geometry::PointCloud pc;
  pc.points_ = c.points;
  pc.normals_.resize(c.points.size());
  for (size_t i = 0; i < c.points.size(); ++i) {
    const Vec3 d = c.origins[i] - c.points[i];
    const double n = d.norm();
    pc.normals_[i] = n > 0 ? Vec3(d / n) : Vec3(0, 0, 1);
  }
  return pc;
}

ColouredGeometry CloudOf(const open3d::geometry::PointCloud& pc) {
  ColouredGeometry g;
  g.points = pc.points_;
  g.normals = pc.normals_;
  return g;
}

ColouredGeometry MeshOf(const open3d::geometry::TriangleMesh& m) {
  ColouredGeometry g;
  g.points = m.vertices_;
  g.triangles.reserve(m.triangles_.size());
  for (const Eigen::Vector3i& t : m.triangles_) g.triangles.push_back({t.x(), t.y(), t.z()});
  return g;
}

// Removes the share `trim` of the vertices of lowest Poisson density (the surface the
// reconstruction invents where no point supports it) and the triangles that use them.
void TrimByDensity(const std::vector<double>& density, double trim,
                   open3d::geometry::TriangleMesh* mesh) {
  if (trim <= 0 || density.empty()) return;
  std::vector<double> sorted = density;
  const size_t k = std::min(sorted.size() - 1, static_cast<size_t>(trim * sorted.size()));
  std::nth_element(sorted.begin(), sorted.begin() + k, sorted.end());
  const double threshold = sorted[k];
  std::vector<bool> remove(density.size());
  for (size_t i = 0; i < density.size(); ++i) remove[i] = density[i] < threshold;
  mesh->RemoveVerticesByMask(remove);
}

// Milliseconds since *t, and *t set to now.
double Lap(std::chrono::steady_clock::time_point* t) {
  const auto now = std::chrono::steady_clock::now();
  const double ms = std::chrono::duration<double, std::milli>(now - *t).count();
  *t = now;
  return ms;
}

}  // namespace

Reconstruction BuildReconstruction(const LidarCloud& cloud, const ReconstructionOptions& o) {
  CheckReconstructionOptions(o);
  open3d::utility::SetVerbosityLevel(open3d::utility::VerbosityLevel::Error);
  Reconstruction r;
  r.raw_points = static_cast<int>(cloud.points.size());
  if (cloud.points.empty()) return r;
  auto t = std::chrono::steady_clock::now();
  const open3d::geometry::PointCloud raw = ToOpen3d(cloud);
  const std::shared_ptr<open3d::geometry::PointCloud> down = raw.VoxelDownSample(o.voxel_m);
  auto [clean, kept] = down->RemoveStatisticalOutliers(static_cast<size_t>(o.outlier_neighbours),
                                                       o.outlier_std_ratio);
  r.stage_ms.emplace_back("clean", Lap(&t));
  clean->EstimateNormals(
      open3d::geometry::KDTreeSearchParamHybrid(o.normal_radius_m, o.normal_neighbours), true);
  r.cloud = CloudOf(*clean);
  r.stage_ms.emplace_back("normals", Lap(&t));
  if (clean->points_.size() < 4) return r;
  auto [mesh, density] = open3d::geometry::TriangleMesh::CreateFromPointCloudPoisson(
      *clean, static_cast<size_t>(o.poisson_depth), 0.0f, 1.1f, false, 1);
  TrimByDensity(density, o.density_trim, mesh.get());
  mesh->RemoveUnreferencedVertices();
  r.mesh = MeshOf(*mesh);
  r.stage_ms.emplace_back("poisson", Lap(&t));
  r.viewer_mesh = r.mesh;
  // The viewer's copy: vertex clustering (linear time) on cells grown until the triangle
  // count fits; each cell's vertices are pooled into their mean.
  for (double cell = 2 * o.voxel_m;
       static_cast<int>(r.viewer_mesh.triangles.size()) > o.viewer_triangles; cell *= 1.5) {
    const auto small = mesh->SimplifyVertexClustering(cell);
    small->RemoveUnreferencedVertices();
    r.viewer_mesh = MeshOf(*small);
  }
  r.stage_ms.emplace_back("decimate", Lap(&t));
  return r;
}

}  // namespace asip
