// The inspection's viewer layers: the mesh's vertices, red flags and triangles with the ceiling
// left out, the defects with their figures, the counts, and the whole page.
#include "render/viewer_inspection.h"

#include <gtest/gtest.h>

#include "render/viewer_assets.h"
#include "testing/scenes.h"

namespace asip {
namespace {

// A floor triangle (one red vertex) and a ceiling triangle at 2.95 m of a 3 m room.
ColouredGeometry FloorAndCeiling() {
  ColouredGeometry g;
  g.points = {Vec3(0, 0, 0),    Vec3(1, 0, 0),    Vec3(0, 1, 0.0004),
              Vec3(0, 0, 2.95), Vec3(1, 0, 2.95), Vec3(0, 1, 2.95)};
  g.rgb = {{180, 180, 180}, {220, 30, 30},   {180, 180, 180},
           {180, 180, 180}, {180, 180, 180}, {180, 180, 180}};
  g.triangles = {{0, 1, 2}, {3, 4, 5}};
  return g;
}

Defect OneDefect() {
  Defect d;
  d.id = 3;
  d.points = {Vec3(1, 0, 1), Vec3(1.2344, 0, 1.1)};
  d.length_m = 0.25448;
  d.width_mm = 1.234;
  d.frames = {4, 7};
  d.confidence = 0.81234;
  return d;
}

TEST(InspectionLayers, MeshWithoutItsCeilingAndTheDefects) {
  nlohmann::ordered_json data;
  AddInspectionLayers(FloorAndCeiling(), {OneDefect()}, 3.0, &data);
  const auto& r = data.at("reconstruction");
  EXPECT_EQ(r.at("positions").size(), 18u);
  EXPECT_EQ(r.at("positions")[8], 0.0);  // 0.4 mm rounds to 0
  EXPECT_EQ(r.at("red"), nlohmann::json::parse("[0, 1, 0, 0, 0, 0]"));
  EXPECT_EQ(r.at("triangles"), nlohmann::json::parse("[0, 1, 2]"));
  const auto& d = data.at("defects").at(0);
  EXPECT_EQ(d.at("id"), 3);
  EXPECT_EQ(d.at("points"), nlohmann::json::parse("[1.0, 0.0, 1.0, 1.234, 0.0, 1.1]"));
  EXPECT_EQ(d.at("length_m"), 0.254);
  EXPECT_EQ(d.at("width_mm"), 1.23);
  EXPECT_EQ(d.at("frames"), nlohmann::json::parse("[4, 7]"));
  EXPECT_EQ(d.at("confidence"), 0.812);
  EXPECT_EQ(data.at("counts").at("reconstruction_triangles"), 1);
  EXPECT_EQ(data.at("counts").at("reconstruction_vertices"), 6);
  EXPECT_EQ(data.at("counts").at("defects"), 1);
}

TEST(InspectionLayers, NoMeshNoReconstructionKey) {
  nlohmann::ordered_json data;
  AddInspectionLayers({}, {}, 3.0, &data);
  EXPECT_FALSE(data.contains("reconstruction"));
  EXPECT_EQ(data.at("defects").size(), 0u);
  EXPECT_EQ(data.at("counts").at("reconstruction_triangles"), 0);
}

TEST(InspectionViewer, PageHoldsTheLayers) {
  if (!viewer_assets::Embedded()) GTEST_SKIP() << "built without the viewer";
  const Scene scene = test::RectRoom(3, 3);
  asip::Run run;
  run.trajectory = {{0.0, Vec3(1, 1, 1), Vec3::Zero(), 0.0},
                    {1.0, Vec3(2, 2, 1), Vec3::Zero(), 0.5}};
  InspectionResult r;
  r.reconstruction.viewer_mesh = FloorAndCeiling();
  r.defects = {OneDefect()};
  const std::string page = RenderInspectionViewer(scene, run, r);
  EXPECT_NE(page.find("\"reconstruction\":{\"positions\""), std::string::npos);
  EXPECT_NE(page.find("\"defects\":[{\"id\":3"), std::string::npos);
  EXPECT_NE(page.find("<title>asip: inspection</title>"), std::string::npos);
}

}  // namespace
}  // namespace asip
