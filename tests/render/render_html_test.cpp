// The 3D viewer page: self-contained (three.js inlined, no external src / href, no http
// outside the embedded modules), the ready flag, the data blob as ViewerData with the counts
// of a small hand-made scene, escaping, trajectory thinning, and WriteFigure's .html output.
#include "render/render_html.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

#include "formats/json_util.h"
#include "render/figure.h"
#include "render/viewer_assets.h"
#include "testing/errors.h"
#include "testing/files.h"
#include "testing/scenes.h"

namespace asip {
namespace {

namespace fs = std::filesystem;

// 6 m x 4 m, 2 m high, a 1 m block, one hidden obstacle.
Scene Room() {
  Scene s = test::BlockRoom();
  s.obstacles.push_back({{1, 2.5, 0}, {1.5, 3, 1}});
  return test::WithStart(s, {0.5, 0.5, 1.0});
}

Plan TwoViewpoints() {
  Plan p;
  p.method = "test";
  p.viewpoints = {{0, -1, -1, {1.5, 1.0, 1.0}, 0.3, 0.0}, {1, -1, -1, {5.0, 3.0, 1.0}, 2.5, 0.0}};
  p.path = {{0.5, 0.5, 1.0}, {1.5, 1.0, 1.0}, {5.0, 3.0, 1.0}};
  return p;
}

EvalOptions Coarse() {
  EvalOptions e;
  e.cell_size_m = 0.5;  // 4 rows; boundary 12 + 8 + 12 + 8 columns, block 4 x 2
  return e;
}

// The text of the <script id="..."> element.
std::string ScriptText(const std::string& page, const std::string& id) {
  const std::string open = "<script id=\"" + id + "\" type=\"application/json\">";
  const size_t a = page.find(open);
  if (a == std::string::npos) return "";
  const size_t b = page.find("</script>", a);
  return page.substr(a + open.size(), b - a - open.size());
}

TEST(RenderHtml, DataOfASmallSceneHasItsCounts) {
  const Scene s = Room();
  const PlanOrRun input = TwoViewpoints();
  const auto d = ViewerData(s, &input, Coarse());
  EXPECT_EQ(d["input"], "plan");
  EXPECT_EQ(d["wall_height"], 2.0);
  EXPECT_EQ(d["counts"]["target_faces"], 8);
  EXPECT_EQ(d["counts"]["target_cells"], (40 + 8) * 4);
  EXPECT_EQ(d["counts"]["solids"], 1);
  EXPECT_EQ(d["counts"]["obstacles"], 1);
  EXPECT_EQ(d["counts"]["viewpoints"], 2);
  EXPECT_EQ(d["counts"]["path_points"], 3);
  EXPECT_EQ(d["viewpoints"].size(), 2u * 5);
  EXPECT_EQ(d["path"].size(), 3u * 3);
  EXPECT_EQ(d["obstacles"][0], nlohmann::ordered_json({1, 2.5, 0, 1.5, 3, 1}));
  EXPECT_EQ(d["boundary"].size(), 4u);
  EXPECT_EQ(d["solids"][0].size(), 4u);
  // 7 numbers per rectangle, at least one per face, never more than cells.
  const size_t quads = d["counts"]["cell_quads"];
  EXPECT_EQ(d["cell_quads"].size(), 7 * quads);
  EXPECT_GE(quads, 8u);
  EXPECT_LE(quads, 48u * 4);
  EXPECT_EQ(d["column_quads"].size(), 7 * d["counts"]["column_quads"].get<size_t>());
  // Metrics as the figures caption them; colours as the figures use them.
  EXPECT_EQ(d["metrics"][0].get<std::string>().rfind("coverage ", 0), 0u);
  EXPECT_EQ(d["colours"]["seen"], "#1a9850");
  EXPECT_EQ(d["colours"]["unseen"], "#d73027");
  EXPECT_EQ(d["camera"]["hfov_deg"], 87.0);
}

TEST(RenderHtml, GsdLayerIsHiddenUnlessTheEvaluationSetsALimit) {
  const Scene s = Room();
  const PlanOrRun input = TwoViewpoints();
  const auto d = ViewerData(s, &input, Coarse());
  ASSERT_TRUE(d.contains("gsd"));
  EXPECT_EQ(d["gsd"]["shown"], false);
  EXPECT_EQ(d["gsd"]["reference_mm"], 2.0);
  EXPECT_EQ(d["gsd"]["colours"].size(), 6u);
  EXPECT_EQ(d["gsd"]["labels"][1], "1 to 2 mm/px");
  EXPECT_EQ(d["gsd_quads"].size(), 7 * d["counts"]["gsd_quads"].get<size_t>());
  EvalOptions at = Coarse();
  at.gsd_max_mm = 3.0;
  const auto shown = ViewerData(s, &input, at);
  EXPECT_EQ(shown["gsd"]["shown"], true);
  EXPECT_EQ(shown["gsd"]["reference_mm"], 3.0);
  EXPECT_EQ(shown["metrics"][0].get<std::string>().find("<= 3 mm/px") == std::string::npos, false);
  // The top view colours by band and lists the bands in its legend.
  const std::string svg = RenderFigureSvg(s, &input, at, "t");
  EXPECT_NE(svg.find("GSD &lt;= 1.5 mm/px"), std::string::npos);
  EXPECT_NE(svg.find(figure_colours::kGsdBands[5]), std::string::npos);
  EXPECT_EQ(RenderFigureSvg(s, &input, Coarse(), "t").find("mm/px"), std::string::npos);
  EXPECT_FALSE(ViewerData(s, nullptr, Coarse()).contains("gsd"));
}

TEST(RenderHtml, SceneAloneDrawsTargetsAndNoPath) {
  const auto d = ViewerData(Room(), nullptr, Coarse());
  EXPECT_EQ(d["input"], "scene");
  EXPECT_TRUE(d["path"].empty());
  EXPECT_TRUE(d["viewpoints"].empty());
  // No coverage: one rectangle per target face, all of state kTarget (4).
  EXPECT_EQ(d["counts"]["cell_quads"], 8);
  for (size_t i = 6; i < d["cell_quads"].size(); i += 7) EXPECT_EQ(d["cell_quads"][i], 4);
}

TEST(RenderHtml, LongTrajectoryIsThinnedKeepingItsEnds) {
  asip::Run run;
  for (int i = 0; i < 100; ++i) {
    run.trajectory.push_back({0.1 * i, {0.5 + 0.05 * i, 1.0, 1.0}, Vec3::Zero(), 0.0});
  }
  const PlanOrRun input = run;
  HtmlViewerOptions o;
  o.max_trajectory_points = 10;
  const auto d = ViewerData(Room(), &input, Coarse(), o);
  EXPECT_EQ(d["input"], "run");
  EXPECT_EQ(d["counts"]["trajectory_points"], 10);
  ASSERT_EQ(d["trajectory"].size(), 30u);
  EXPECT_DOUBLE_EQ(d["trajectory"][0].get<double>(), 0.5);
  EXPECT_NEAR(d["trajectory"][27].get<double>(), 0.5 + 0.05 * 99, 1e-9);
}

TEST(RenderHtml, PageIsSelfContainedWithTheDataAndTheReadyFlag) {
  if (!viewer_assets::Embedded()) GTEST_SKIP() << "built without the 3D viewer";
  const Scene s = Room();
  const PlanOrRun input = TwoViewpoints();
  HtmlViewerOptions o;
  o.title = "room <b> & plan";
  const std::string page = RenderHtmlViewer(s, &input, Coarse(), o);
  EXPECT_EQ(page.rfind("<!doctype html>", 0), 0u);
  EXPECT_NE(page.find("window.ASIP_READY = true"), std::string::npos);
  EXPECT_NE(page.find("<title>room &lt;b&gt; &amp; plan</title>"), std::string::npos);
  EXPECT_EQ(page.find("@ASIP_"), std::string::npos);
  // No element loads anything: no src= or href= attribute, no <link>, no <iframe>.
  EXPECT_FALSE(std::regex_search(page, std::regex("<[a-zA-Z]+[^>]*\\s(src|href)\\s*=")));
  EXPECT_EQ(page.find("<link"), std::string::npos);
  EXPECT_EQ(page.find("<iframe"), std::string::npos);
  // The data blob is ViewerData itself.
  const std::string blob = ScriptText(page, "asip-data");
  ASSERT_FALSE(blob.empty());
  EXPECT_EQ(blob.find('<'), std::string::npos);
  const auto data = nlohmann::ordered_json::parse(blob);
  EXPECT_EQ(data, ViewerData(s, &input, Coarse(), o));
  EXPECT_EQ(data["title"], "room <b> & plan");
  // Every module is embedded whole, by name; no address outside them.
  const std::string modules_text = ScriptText(page, "asip-modules");
  const auto modules = nlohmann::ordered_json::parse(modules_text);
  size_t module_bytes = 0;
  for (const viewer_assets::Module& m : viewer_assets::Modules()) {
    ASSERT_TRUE(modules.contains(std::string(m.specifier))) << m.specifier;
    EXPECT_EQ(modules[std::string(m.specifier)].get<std::string>(), m.text);
    module_bytes += m.text.size();
  }
  EXPECT_TRUE(modules.contains("three"));
  EXPECT_TRUE(modules.contains("three/addons/controls/OrbitControls.js"));
  std::string outside = page;
  outside.erase(outside.find(modules_text), modules_text.size());
  EXPECT_EQ(outside.find("http:"), std::string::npos);
  EXPECT_EQ(outside.find("https:"), std::string::npos);
  // Size: the modules (a little more for JSON escapes) and a small rest for a small scene.
  EXPECT_GT(module_bytes, 500000u);
  EXPECT_LT(page.size(), module_bytes * 12 / 10 + 60000);
  EXPECT_LT(blob.size(), 20000u);
}

TEST(RenderHtml, ABuildWithoutTheViewerSaysSo) {
  if (viewer_assets::Embedded()) GTEST_SKIP() << "this build embeds the 3D viewer";
  const Scene s = Room();
  EXPECT_EQ(test::ErrorText<InputError>([&] { RenderHtmlViewer(s, nullptr, Coarse(), {}); }),
            "this asip is built without the 3D viewer (ASIP_BUILD_VIEWER=OFF): render .svg "
            "or .png");
}

TEST(RenderHtml, JsonForScriptEscapesEveryOpeningBracket) {
  const nlohmann::ordered_json j = {{"t", "</script><!--"}};
  const std::string s = JsonForScript(j);
  EXPECT_EQ(s.find('<'), std::string::npos);
  EXPECT_EQ(nlohmann::ordered_json::parse(s), j);
}

TEST(RenderHtml, WriteFigureWritesTheViewerForHtml) {
  if (!viewer_assets::Embedded()) GTEST_SKIP() << "built without the 3D viewer";
  const test::TempDir dir("asip_render_html_test");
  const Scene s = Room();
  const PlanOrRun input = TwoViewpoints();
  WriteFigure(dir.File("view.HTML"), s, &input, Coarse(), "t");
  const std::string page = ReadFileText(dir.File("view.HTML"));
  EXPECT_NE(page.find("window.ASIP_READY"), std::string::npos);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 1);
  const std::string htm = test::ErrorText<InputError>(
      [&] { WriteFigure(dir.File("view.htm"), s, &input, Coarse(), "t"); });
  EXPECT_NE(htm.find("supported: .svg, .png, .html"), std::string::npos);
}

}  // namespace
}  // namespace asip
