// The ray to a target cell, by hand in a 6 x 4 m room: the margin in front of the face keeps
// the face's own wall voxels out of the way (scaled with the incidence, so that it is the same
// distance from the face's plane), an occupied voxel between blocks it, unknown voxels count
// as told.
#include "sensing/cell_ray.h"

#include <gtest/gtest.h>

#include <limits>

#include "testing/scenes.h"

namespace asip {
namespace {

class CellRay : public ::testing::Test {
 protected:
  CellRay()
      : room_(test::RectRoom(6, 4, 2.0)),
        surface_(BuildTargetSurface(room_, 0.1)),
        map_(Vec3(-0.5, -0.5, -0.2), Vec3(6.5, 4.5, 2.2)) {
    map_.SeedFromScene(room_);
    cell_ = CellNear(Vec3(3.05, 0.0, 1.05));
  }

  // The cell of the south wall (y = 0, facing +y) whose centre is nearest to q.
  uint32_t CellNear(const Vec3& q) const {
    uint32_t best = 0;
    double d = std::numeric_limits<double>::infinity();
    for (uint32_t c = 0; c < surface_.cell_count(); ++c) {
      if (surface_.CellNormal(c).y() < 0.99) continue;
      const double e = (surface_.CellCentre(c) - q).norm();
      if (e < d) {
        d = e;
        best = c;
      }
    }
    return best;
  }

  Scene room_;
  TargetSurface surface_;
  VoxelMap map_;
  uint32_t cell_ = 0;
};

TEST_F(CellRay, TheMarginKeepsTheFacesOwnWallVoxelsOutOfTheWay) {
  const Vec3 q = surface_.CellCentre(cell_);
  ASSERT_NEAR(q.y(), 0.0, 1e-9);
  const Vec3 front(q.x(), 2.0, q.z());
  // Stopped 0.12 m in front of the face: in the voxel row y in [0.1, 0.2), free. Stopped
  // 0.04 m in front: in the row [0, 0.1), which the seeding marks as the wall's edge.
  EXPECT_TRUE(CellRayFree(map_, surface_, front, cell_, 0.12, UnknownAs::kFree));
  EXPECT_FALSE(CellRayFree(map_, surface_, front, cell_, 0.04, UnknownAs::kFree));
  // At 60 degrees of incidence the ray stops 0.12 / cos(60) = 0.24 m short, again 0.12 m in
  // front of the face's plane; without the scaling it would end 0.06 m in front, in the wall.
  const Vec3 oblique = q + Vec3(std::sqrt(3.0), 1.0, 0.0);
  EXPECT_TRUE(CellRayFree(map_, surface_, oblique, cell_, 0.12, UnknownAs::kFree));
  EXPECT_FALSE(CellRayFree(map_, surface_, oblique, cell_, 0.05, UnknownAs::kFree));
  // On the cell's centre: in view.
  EXPECT_TRUE(CellRayFree(map_, surface_, q, cell_, 0.12, UnknownAs::kFree));
}

TEST_F(CellRay, AnOccupiedVoxelBetweenBlocksTheRay) {
  const Vec3 q = surface_.CellCentre(cell_);
  const Vec3 front(q.x(), 2.0, q.z());
  map_.InsertRays(Vec3(5.0, 1.0, q.z()), {Vec3(q.x(), 1.0, q.z())}, {1});
  EXPECT_FALSE(CellRayFree(map_, surface_, front, cell_, 0.12, UnknownAs::kFree));
  // From beside the return, across the room, the ray is clear again.
  EXPECT_TRUE(
      CellRayFree(map_, surface_, Vec3(q.x() - 1.0, 2.0, q.z()), cell_, 0.12, UnknownAs::kFree));
}

TEST_F(CellRay, UnknownVoxelsCountAsTold) {
  const VoxelMap unknown(Vec3(-0.5, -0.5, -0.2), Vec3(6.5, 4.5, 2.2));
  const Vec3 front(surface_.CellCentre(cell_).x(), 2.0, 1.0);
  EXPECT_TRUE(CellRayFree(unknown, surface_, front, cell_, 0.12, UnknownAs::kFree));
  EXPECT_FALSE(CellRayFree(unknown, surface_, front, cell_, 0.12, UnknownAs::kOccupied));
}

}  // namespace
}  // namespace asip
