// ImportScene: the importer is chosen by the file's extension, the shared options reach the
// importer chosen, and any other extension is a one-line error naming the file.
#include "formats/import.h"

#include <gtest/gtest.h>

#include "common/error.h"
#include "formats/scene_json.h"
#include "testing/errors.h"

namespace asip {
namespace {

const std::string kRosRoom = std::string(ASIP_TEST_DATA_DIR) + "/ros_room.yaml";
const std::string kDxfRoom = std::string(ASIP_TEST_DATA_DIR) + "/room_r12.dxf";

std::string ErrorOf(const std::string& path) {
  return test::OneLineErrorText<InputError>([&] { ImportKindOf(path); });
}

TEST(ImportScene, ChoosesTheImporterByExtension) {
  EXPECT_EQ(ImportKindOf("a/map.yaml"), ImportKind::kRosMap);
  EXPECT_EQ(ImportKindOf("map.YML"), ImportKind::kRosMap);
  EXPECT_EQ(ImportKindOf("plan.dxf"), ImportKind::kDxf);
  EXPECT_EQ(ImportKindOf("plan.DXF"), ImportKind::kDxf);
}

TEST(ImportScene, UnknownExtensionIsAOneLineError) {
  EXPECT_EQ(ErrorOf("plan.dwg"),
            "plan.dwg: unknown input type '.dwg' (expected .yaml ROS map or .dxf)");
  EXPECT_EQ(ErrorOf("dir.d/plan"),
            "dir.d/plan: unknown input type '(none)' (expected .yaml ROS map or .dxf)");
  EXPECT_THROW(ImportScene("scene.json"), InputError);
}

TEST(ImportScene, RosMapGetsTheSharedOptions) {
  ImportOptions o;
  o.wall_height = 2.5;
  o.ros_map.min_passage_m = 0.4;
  ImportReport report;
  const Scene scene = ImportScene(kRosRoom, o, &report);
  EXPECT_EQ(report.kind, ImportKind::kRosMap);
  RosMapImportOptions direct;
  direct.wall_height = 2.5;
  direct.min_passage_m = 0.4;
  RosMapImportReport direct_report;
  EXPECT_EQ(SceneToJsonText(scene),
            SceneToJsonText(ImportRosMap(kRosRoom, direct, &direct_report)));
  EXPECT_EQ(report.ros_map.free_pixels, direct_report.free_pixels);
  EXPECT_EQ(report.ros_map.footprints, direct_report.footprints);
  EXPECT_DOUBLE_EQ(scene.wall_height, 2.5);
}

TEST(ImportScene, DxfGetsTheSharedOptions) {
  ImportReport report;
  const Scene plain = ImportScene(kDxfRoom, {}, &report);
  EXPECT_EQ(report.kind, ImportKind::kDxf);
  EXPECT_EQ(SceneToJsonText(plain), SceneToJsonText(ImportDxf(kDxfRoom)));
  EXPECT_EQ(report.dxf.entities, [] {
    DxfImportReport r;
    ImportDxf(kDxfRoom, {}, &r);
    return r.entities;
  }());
  // A start given as X,Y takes off at min(1, wall_height / 2), as on a ROS map.
  ImportOptions o;
  o.wall_height = 1.6;
  o.start_xy = Vec2(DefaultStart(plain).head<2>());
  Scene s = ImportScene(kDxfRoom, o);
  EXPECT_TRUE(s.has_start);
  EXPECT_DOUBLE_EQ(s.wall_height, 1.6);
  EXPECT_DOUBLE_EQ(s.start.z(), 0.8);
  o.start_z = 0.5;
  s = ImportScene(kDxfRoom, o);
  EXPECT_DOUBLE_EQ(s.start.z(), 0.5);
  EXPECT_DOUBLE_EQ(s.start.x(), o.start_xy->x());
}

TEST(ImportScene, DefaultsAreTheImporters) {
  const ImportOptions o;
  EXPECT_EQ(o.wall_height, RosMapImportOptions{}.wall_height);
  EXPECT_EQ(o.wall_height, DxfImportOptions{}.wall_height);
  EXPECT_FALSE(o.start_xy);
  EXPECT_FALSE(o.start_z);
}

}  // namespace
}  // namespace asip
