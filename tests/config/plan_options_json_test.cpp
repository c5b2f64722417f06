// Planning options from JSON: a plan's settings load back unchanged, every recorded key is read
// (each leaf changed in turn must come back changed), and unknown keys are refused with the
// file, the path and a suggestion.
#include "config/plan_options_json.h"

#include <gtest/gtest.h>

#include <functional>

#include "formats/json_util.h"
#include "global/planner.h"
#include "testing/errors.h"
#include "testing/scenes.h"

namespace asip {
namespace {

using Json = nlohmann::ordered_json;

std::string ErrorOf(const std::string& text) {
  return test::ErrorText<InputError>([&] { PlanOptionsFromJson(Json::parse(text), "p.json"); });
}

// Calls f with the JSON pointer of every leaf (numbers, bools, arrays) of j.
void ForEachLeaf(const Json& j, const Json::json_pointer& at,
                 const std::function<void(const Json::json_pointer&)>& f) {
  if (j.is_object()) {
    for (const auto& [key, value] : j.items()) ForEachLeaf(value, at / key, f);
  } else {
    f(at);
  }
}

TEST(PlanOptionsJson, DefaultsAndAPlansSettingsLoadBackUnchanged) {
  const GlobalPlanOptions defaults;
  EXPECT_EQ(PlanOptionsToJson(PlanOptionsFromJson(Json::object(), "p.json")),
            PlanOptionsToJson(defaults));
  EXPECT_EQ(PlanOptionsToJson(PlanOptionsFromJson(PlanOptionsToJson(defaults), "p.json")),
            PlanOptionsToJson(defaults));
  // A plan records the common sections and its own method's: they load as they are.
  const Scene room = test::RectRoom(6, 4);
  for (const std::string method : {"asip", "asip-paper", "flat", "fc-style", "hcpp-style"}) {
    const Plan plan = PlanScene(room, method, defaults);
    ASSERT_TRUE(plan.settings.contains(method)) << plan.settings.dump();
    EXPECT_EQ(PlanOptionsToJson(PlanOptionsFromJson(plan.settings, "p.json")),
              PlanOptionsToJson(defaults))
        << method;
  }
}

// A plan written with --no-timing records `timing: "omitted"` in its settings; the settings
// still load back as a config (the key says nothing about planning and is ignored), and any
// other value of it is refused as a misspelt setting would be.
TEST(PlanOptionsJson, SettingsOfAPlanWithoutTimingsLoadBack) {
  const GlobalPlanOptions defaults;
  Plan plan = PlanScene(test::RectRoom(6, 4), "asip", defaults);
  OmitTimings(&plan);
  ASSERT_EQ(plan.settings["timing"], "omitted");
  EXPECT_EQ(PlanOptionsToJson(PlanOptionsFromJson(plan.settings, "p.json")),
            PlanOptionsToJson(defaults));
  EXPECT_EQ(
      test::ErrorText<InputError>(
          [] { PlanOptionsFromJson(Json::parse(R"({"timing": "all"})"), "p.json"); }),
      "p.json: timing: takes only \"omitted\" (the record of a plan written without timings)");
}

// Each recorded leaf, changed within its range, comes back changed: no key is recorded and
// then ignored by the reader (the method's own `clustering` switch excepted).
TEST(PlanOptionsJson, EveryRecordedKeyIsRead) {
  const Json base = PlanOptionsToJson(GlobalPlanOptions{});
  int checked = 0;
  ForEachLeaf(base, Json::json_pointer(), [&](const Json::json_pointer& at) {
    if (at.back() == "clustering") return;  // set by the method name, not by a config
    // asip-paper records the settings it fixes (Algorithm 1 alone); a config cannot set them.
    if (at.to_string().starts_with("/asip-paper/") &&
        (at.back() == "fill_gaps" || at.back() == "prune_redundant" ||
         at.back() == "yaw_weight_m_per_rad")) {
      return;
    }
    const Json& v = base.at(at);
    ASSERT_TRUE(v.is_boolean() || v.is_number() || v.is_array()) << at.to_string();
    // Two changes of a number (the second where the first leaves the key's range).
    for (double scale : {0.8, 1.2}) {
      auto change = [scale](const Json& x) { return Json(x.get<double>() * scale + 0.013); };
      Json changed = v;
      if (v.is_boolean()) {
        changed = !v.get<bool>();
      } else if (v.is_number_integer()) {
        changed = v.get<int64_t>() + (scale < 1 ? 1 : 2);
      } else if (v.is_number()) {
        changed = change(v);
      } else {
        changed[0] = change(v[0]);
      }
      Json config = Json::object();
      config[at] = changed;
      Json back;
      try {
        back = PlanOptionsToJson(PlanOptionsFromJson(config, "p.json"));
      } catch (const InputError& e) {
        if (scale < 1) continue;  // out of range: try the other change
        FAIL() << e.what();
      }
      ASSERT_NE(changed, v);
      EXPECT_EQ(back.at(at), changed) << at.to_string() << " was not read";
      break;
    }
    ++checked;
  });
  EXPECT_GT(checked, 60);
}

TEST(PlanOptionsJson, UnknownKeysAreRefusedWithASuggestion) {
  EXPECT_EQ(ErrorOf(R"({"asip": {"viewpoints": {"standof_m": 2}}})"),
            "p.json: asip.viewpoints.standof_m: unknown key (did you mean 'standoff_m'?)");
  EXPECT_EQ(ErrorOf(R"({"travel": {"exact_extent_m": 50}})"),
            "p.json: travel.exact_extent_m: unknown key (expected one of: grid_m, merge_nodes_m)");
  EXPECT_EQ(ErrorOf(R"({"fc-style": {"tour": {"sed": 3}}})"),
            "p.json: fc-style.tour.sed: unknown key (did you mean 'seed'?)");
  EXPECT_EQ(ErrorOf(R"({"camera": {"hfov": 90}})"),
            "p.json: camera.hfov: unknown key (expected one of: hfov_deg, image_height_px, "
            "image_width_px, max_incidence_deg, "
            "range_max_m, range_min_m, vfov_deg, intrinsics)");
  EXPECT_EQ(ErrorOf(R"({"camera": {"hfov_deg": 87, "intrinsics": {"fx": 640, "fy": 360,
                                                                  "cx": 640, "cy": 360}}})"),
            "p.json: camera: hfov_deg: 87 disagrees with intrinsics.fx = 640 px, which gives "
            "90.000 deg over image_width_px = 1280 px (tolerance 0.1 deg)");
  EXPECT_EQ(ErrorOf(R"({"camera": {"intrinsics": {"fx": 640, "fy": 360, "cx": 640, "c": 1}}})"),
            "p.json: camera.intrinsics.c: unknown key (did you mean 'cx'?)");
  EXPECT_EQ(ErrorOf(R"({"asip": {"segmentation": {"neighbour_factor": 0.5}}})"),
            "p.json: asip.segmentation.neighbour_factor: 0.5 is outside [1, 10]");
}

}  // namespace
}  // namespace asip
