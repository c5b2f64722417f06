// The flight's labelled reconstruction: the LiDAR points of the run regenerated from its
// trajectory and the true world with the simulator's LiDAR model, accumulated in the world
// frame, down-sampled, cleaned, given normals towards the sensor, meshed by Poisson surface
// reconstruction (Open3D) with its low-density vertices trimmed, and coloured where a fused
// defect lies on the surface.
#pragma once

#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "inspect/defect_fusion.h"
#include "world/plan.h"
#include "world/scene.h"

namespace asip {

/// Every setting of the reconstruction (the `reconstruction` section of the inspect options).
struct ReconstructionOptions {
  bool enabled = true;   ///< build and write the reconstruction
  int sample_every = 2;  ///< a LiDAR scan at every N-th trajectory sample
  /// Also the depth camera's returns at those samples (the simulator's depth_width x
  /// depth_height rays over the camera's field of view, level): they see the bottom of the
  /// walls that the LiDAR's lowest ring (7 deg below the horizon) reaches only from afar.
  bool depth_camera = true;
  double noise_std_m = -1;         ///< range noise std, m; < 0: the run's (settings.sim), else 0.02
  uint64_t seed = 1;               ///< the range noise stream
  double voxel_m = 0.05;           ///< voxel grid of the down-sampling, m
  int outlier_neighbours = 20;     ///< neighbours of the statistical outlier removal
  double outlier_std_ratio = 2.0;  ///< points this many stds beyond the mean distance go
  double normal_radius_m = 0.15;   ///< search radius of the normals, m
  int normal_neighbours = 30;      ///< at most this many neighbours per normal
  int poisson_depth = 9;           ///< octree depth of the Poisson reconstruction
  double density_trim = 0.05;      ///< share of the lowest-density mesh vertices removed
  double defect_radius_m = 0.02;   ///< points this near a fused defect are coloured red, m
  int viewer_triangles = 60000;    ///< the viewer's copy of the mesh is decimated to this many
  double completeness_m = 0.05;    ///< true surface this near a reconstructed point is complete, m
  double completeness_cell_m = 0.05;  ///< cell of the true target surface sampled, m
};

nlohmann::ordered_json ReconstructionOptionsToJson(const ReconstructionOptions& o);
/// Reads the keys present; throws std::runtime_error "key: what is wrong", also for an unknown
/// key.
ReconstructionOptions ReconstructionOptionsFromJson(const nlohmann::json& j,
                                                    const ReconstructionOptions& base = {});

/// The LiDAR returns of a flight in the world frame, with the sensor position of each.
struct LidarCloud {
  std::vector<Vec3> points;   ///< m
  std::vector<Vec3> origins;  ///< the sensor position of each point's scan, m
  int scans = 0;
  double noise_std_m = 0.0;  ///< the range noise the scans were drawn with, m
  int horizontal_beams = 0, vertical_beams = 0;
  int depth_frames = 0;  ///< depth camera frames among the scans
};

/// The run's LiDAR (settings.sim: lidar_horizontal_beams, lidar_vertical_beams,
/// lidar_noise_std_m; the simulator's defaults where absent) scanned from every sample_every-th
/// trajectory sample (position and yaw, sensor level) against the true world (walls,
/// obstacles, floor, ceiling), and with depth_camera the run's depth camera (settings.camera,
/// settings.sim depth_width x depth_height) from the same poses. Deterministic: the noise is
/// drawn from options.seed.
LidarCloud RegenerateLidar(const Scene& scene, const Run& run, const ReconstructionOptions& o);

/// A coloured point set or triangle mesh (points only when triangles is empty).
struct ColouredGeometry {
  std::vector<Vec3> points;                 ///< m
  std::vector<Vec3> normals;                ///< unit, per point, or empty
  std::vector<std::array<uint8_t, 3>> rgb;  ///< per point, or empty
  std::vector<std::array<int, 3>> triangles;
};

/// The cleaned cloud (voxel grid, statistical outliers removed, normals towards the sensors)
/// and the trimmed Poisson mesh (Open3D, one thread); viewer_mesh is the mesh decimated to
/// viewer_triangles.
struct Reconstruction {
  ColouredGeometry cloud, mesh, viewer_mesh;
  int scans = 0;                         ///< LiDAR scans regenerated
  int raw_points = 0;                    ///< their returns
  double noise_std_m = 0.0;              ///< their range noise, m
  int red_points = 0, red_vertices = 0;  ///< cloud points and mesh vertices on a defect
  /// Wall-clock time of each stage, ms: lidar, clean (voxel grid and outliers), normals,
  /// poisson (meshing and trimming), decimate (the viewer's copy), colour.
  std::vector<std::pair<std::string, double>> stage_ms;
};

/// Throws std::invalid_argument naming the option when a value cannot be used.
void CheckReconstructionOptions(const ReconstructionOptions& o);

/// Down-samples, cleans, meshes (reconstruction_open3d.cpp); no colours.
Reconstruction BuildReconstruction(const LidarCloud& cloud, const ReconstructionOptions& o);

/// The whole reconstruction of a run: RegenerateLidar, BuildReconstruction, and the cloud, the
/// mesh and the viewer's mesh coloured by the fused defects (defect_radius_m).
Reconstruction Reconstruct(const Scene& scene, const Run& run, const std::vector<Defect>& defects,
                           const ReconstructionOptions& o);

/// Colours every point grey (180) and those within radius_m of a defect's polyline red.
/// Returns how many are red.
int ColourByDefects(const std::vector<Defect>& defects, double radius_m, ColouredGeometry* g);

}  // namespace asip
