// Coverage so far and the RViz markers (see live_view.h).
#include "live_view.h"

#include <cmath>

#include "sensing/lidar.h"

namespace asip::ros1 {

namespace {

// Frustum depth drawn for a viewpoint [m].
constexpr double kFrustumDepth = 0.5;

std_msgs::ColorRGBA Rgba(float r, float g, float b, float a = 1.0f) {
  std_msgs::ColorRGBA c;
  c.r = r;
  c.g = g;
  c.b = b;
  c.a = a;
  return c;
}

geometry_msgs::Point Pt(const Vec3& p) {
  geometry_msgs::Point q;
  q.x = p.x();
  q.y = p.y();
  q.z = p.z();
  return q;
}

visualization_msgs::Marker List(int type, const std::string& ns, double size,
                                const std::string& frame, double stamp_s) {
  visualization_msgs::Marker m;
  m.header.frame_id = frame;
  m.header.stamp = ros::Time(stamp_s);
  m.ns = ns;
  m.id = 0;
  m.type = type;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  m.scale.x = m.scale.y = m.scale.z = size;
  return m;
}

visualization_msgs::Marker CoverageCells(const CoverageSoFar& cov, const std::string& frame,
                                         double stamp_s) {
  const TargetSurface& s = cov.surface();
  visualization_msgs::Marker m =
      List(visualization_msgs::Marker::CUBE_LIST, "coverage", 0.8 * s.cell_size, frame, stamp_s);
  for (size_t c = 0; c < s.cell_count(); ++c) {
    const Vec2 n = s.CellNormal(c);
    const Vec3 at = s.CellCentre(c) + 0.5 * s.cell_size * Vec3(n.x(), n.y(), 0.0);
    m.points.push_back(Pt(at));
    m.colors.push_back(cov.seen()[c] ? Rgba(0.1f, 0.75f, 0.2f, 0.8f)
                                     : Rgba(0.85f, 0.15f, 0.1f, 0.8f));
  }
  return m;
}

void AddViewpoints(const Plan& plan, const CameraModel& camera, const std::set<int>& visited,
                   const std::set<int>& skipped, const std::string& frame, double stamp_s,
                   visualization_msgs::MarkerArray* out) {
  visualization_msgs::Marker dots =
      List(visualization_msgs::Marker::SPHERE_LIST, "viewpoints", 0.12, frame, stamp_s);
  visualization_msgs::Marker lines =
      List(visualization_msgs::Marker::LINE_LIST, "frustums", 0.01, frame, stamp_s);
  const double th = std::tan(0.5 * DegToRad(camera.hfov_deg));
  const double tv = std::tan(0.5 * DegToRad(camera.vfov_deg));
  for (const Viewpoint& vp : plan.viewpoints) {
    const std_msgs::ColorRGBA c = visited.count(vp.id)   ? Rgba(0.1f, 0.75f, 0.2f)
                                  : skipped.count(vp.id) ? Rgba(1.0f, 0.55f, 0.0f)
                                                         : Rgba(0.6f, 0.6f, 0.6f);
    dots.points.push_back(Pt(vp.p));
    dots.colors.push_back(c);
    const CameraPose pose{vp.p, vp.yaw, 0.0};
    Vec3 corner[4];
    const double su[4] = {1, -1, -1, 1}, sv[4] = {1, 1, -1, -1};
    for (int k = 0; k < 4; ++k) {
      corner[k] = vp.p + BodyToWorld(pose, kFrustumDepth * Vec3(1.0, su[k] * th, sv[k] * tv));
    }
    for (int k = 0; k < 4; ++k) {
      for (const Vec3& q : {vp.p, corner[k], corner[k], corner[(k + 1) % 4]}) {
        lines.points.push_back(Pt(q));
        lines.colors.push_back(c);
      }
    }
  }
  out->markers.push_back(dots);
  out->markers.push_back(lines);
}

}  // namespace

CoverageSoFar::CoverageSoFar(const Scene& reference, const EvalOptions& options)
    : reference_(reference),
      options_(options),
      surface_(BuildTargetSurface(reference, options.cell_size_m)),
      seen_(surface_.cell_count(), 0) {}

void CoverageSoFar::Add(const std::vector<CameraPose>& poses) {
  if (poses.empty()) return;
  const CoverageMap m = ComputeCoverage(reference_, poses, false, options_);
  for (size_t c = 0; c < seen_.size() && c < m.seen.size(); ++c) seen_[c] |= m.seen[c];
}

double CoverageSoFar::coverage() const {
  const double total = surface_.TotalArea();
  return total > 0 ? surface_.FlaggedArea(seen_) / total : 0.0;
}

visualization_msgs::MarkerArray LiveMarkers(const CoverageSoFar& coverage, const Plan& plan,
                                            const CameraModel& camera, const std::set<int>& visited,
                                            const std::set<int>& skipped,
                                            const std::vector<VoxelMark>& voxels, double voxel_size,
                                            const std::string& frame, double stamp_s) {
  visualization_msgs::MarkerArray out;
  out.markers.push_back(CoverageCells(coverage, frame, stamp_s));
  AddViewpoints(plan, camera, visited, skipped, frame, stamp_s, &out);
  visualization_msgs::Marker vox =
      List(visualization_msgs::Marker::CUBE_LIST, "voxels", voxel_size, frame, stamp_s);
  for (const VoxelMark& v : voxels) {
    vox.points.push_back(Pt(v.centre));
    vox.colors.push_back(v.unexplained ? Rgba(1.0f, 0.5f, 0.0f, 0.9f)
                                       : Rgba(0.5f, 0.5f, 0.55f, 0.35f));
  }
  out.markers.push_back(vox);
  return out;
}

}  // namespace asip::ros1
