// Camera model and frustum test (see camera.h).
#include "sensing/camera.h"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace asip {
namespace sensing_internal {

void ReadJsonNumber(const nlohmann::json& j, const char* key, double lo, double hi, double* out) {
  if (!j.contains(key)) return;
  const auto& v = j.at(key);
  if (!v.is_number()) throw std::runtime_error(fmt::format("{}: not a number", key));
  const double x = v.get<double>();
  if (!std::isfinite(x)) throw std::runtime_error(fmt::format("{}: not a finite number", key));
  if (x < lo || x > hi) {
    throw std::runtime_error(fmt::format("{}: {} is outside [{}, {}]", key, x, lo, hi));
  }
  *out = x;
}

void ReadJsonInt(const nlohmann::json& j, const char* key, int lo, int hi, int* out) {
  if (!j.contains(key)) return;
  const auto& v = j.at(key);
  if (!v.is_number_integer()) throw std::runtime_error(fmt::format("{}: not an integer", key));
  const int64_t x = v.get<int64_t>();
  if (x < lo || x > hi) {
    throw std::runtime_error(fmt::format("{}: {} is outside [{}, {}]", key, x, lo, hi));
  }
  *out = static_cast<int>(x);
}

}  // namespace sensing_internal

namespace {

// The full field of view [deg] that `size_px` pixels span at focal length f_px.
double FovOf(double size_px, double f_px) {
  return RadToDeg(2.0 * std::atan(size_px / (2.0 * f_px)));
}

// Reads j["intrinsics"] into c and sets the fields of view from it; `hfov_given` and
// `vfov_given` say whether j sets those too (they must then agree).
void ReadIntrinsics(const nlohmann::json& j, bool hfov_given, bool vfov_given, CameraModel* c) {
  const nlohmann::json& in = j.at("intrinsics");
  if (!in.is_object()) throw std::runtime_error("intrinsics: not an object");
  for (const auto& [key, value] : in.items()) {
    if (key != "fx" && key != "fy" && key != "cx" && key != "cy") {
      throw std::runtime_error(
          fmt::format("intrinsics.{}: unknown key (expected fx, fy, cx, cy)", key));
    }
  }
  CameraIntrinsics k;
  for (const char* key : {"fx", "fy", "cx", "cy"}) {
    if (!in.contains(key)) {
      throw std::runtime_error(fmt::format("intrinsics.{}: missing (give fx, fy, cx, cy)", key));
    }
  }
  try {
    sensing_internal::ReadJsonNumber(in, "fx", 1e-3, 1e7, &k.fx);
    sensing_internal::ReadJsonNumber(in, "fy", 1e-3, 1e7, &k.fy);
    sensing_internal::ReadJsonNumber(in, "cx", 0.0, c->image_width_px, &k.cx);
    sensing_internal::ReadJsonNumber(in, "cy", 0.0, c->image_height_px, &k.cy);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(fmt::format("intrinsics.{}", e.what()));
  }
  const double hfov = FovOf(c->image_width_px, k.fx), vfov = FovOf(c->image_height_px, k.fy);
  const auto agree = [](const char* key, double given, double implied, const char* f, double fv,
                        const char* size, int px) {
    if (std::abs(given - implied) <= kIntrinsicsFovToleranceDeg) return;
    throw std::runtime_error(fmt::format(
        "{}: {:g} disagrees with intrinsics.{} = {:g} px, which gives {:.3f} deg over {} = {} px "
        "(tolerance {:g} deg)",
        key, given, f, fv, implied, size, px, kIntrinsicsFovToleranceDeg));
  };
  if (hfov_given)
    agree("hfov_deg", c->hfov_deg, hfov, "fx", k.fx, "image_width_px", c->image_width_px);
  if (vfov_given)
    agree("vfov_deg", c->vfov_deg, vfov, "fy", k.fy, "image_height_px", c->image_height_px);
  for (const auto& [key, fov] : {std::pair{"hfov_deg", hfov}, std::pair{"vfov_deg", vfov}}) {
    if (fov > 170.0) {
      throw std::runtime_error(
          fmt::format("intrinsics: {} = {:.3f} is outside [0.001, 170]", key, fov));
    }
  }
  c->hfov_deg = hfov;
  c->vfov_deg = vfov;
  c->intrinsics = k;
}

}  // namespace

CameraModel CameraFromJson(const nlohmann::json& j, const CameraModel& base) {
  if (!j.is_object()) throw std::runtime_error("not an object");
  CameraModel c = base;
  // Physically meaningful cameras only: a field of view up to 170 degrees (a pinhole image
  // wider than that is mostly edge), a useful depth up to 50 m (indoor inspection), and an
  // incidence limit below 90 degrees (a ray along the face sees nothing of it).
  sensing_internal::ReadJsonNumber(j, "hfov_deg", 1e-3, 170.0, &c.hfov_deg);
  sensing_internal::ReadJsonNumber(j, "vfov_deg", 1e-3, 170.0, &c.vfov_deg);
  sensing_internal::ReadJsonNumber(j, "range_min_m", 0.0, 50.0, &c.range_min_m);
  sensing_internal::ReadJsonNumber(j, "range_max_m", 1e-3, 50.0, &c.range_max_m);
  sensing_internal::ReadJsonNumber(j, "max_incidence_deg", 0.0, 90.0, &c.max_incidence_deg);
  if (c.max_incidence_deg >= 90.0) {
    throw std::runtime_error(
        fmt::format("max_incidence_deg: {} is not below 90 (a ray along the face sees nothing)",
                    c.max_incidence_deg));
  }
  sensing_internal::ReadJsonInt(j, "image_width_px", 1, 100000, &c.image_width_px);
  sensing_internal::ReadJsonInt(j, "image_height_px", 1, 100000, &c.image_height_px);
  const bool hfov_given = j.contains("hfov_deg"), vfov_given = j.contains("vfov_deg");
  if (j.contains("intrinsics")) {
    ReadIntrinsics(j, hfov_given, vfov_given, &c);
  } else if (hfov_given || vfov_given) {
    c.intrinsics = {};  // a field of view given alone replaces the base's calibration
  } else if (c.intrinsics.given() &&
             (j.contains("image_width_px") || j.contains("image_height_px"))) {
    c.hfov_deg = FovOf(c.image_width_px, c.intrinsics.fx);
    c.vfov_deg = FovOf(c.image_height_px, c.intrinsics.fy);
  }
  if (c.range_min_m >= c.range_max_m) {
    throw std::runtime_error(
        fmt::format("range_min_m: {} is not below range_max_m = {}", c.range_min_m, c.range_max_m));
  }
  return c;
}

nlohmann::json CameraToJson(const CameraModel& c) {
  nlohmann::json j = {{"hfov_deg", c.hfov_deg},
                      {"vfov_deg", c.vfov_deg},
                      {"range_min_m", c.range_min_m},
                      {"range_max_m", c.range_max_m},
                      {"max_incidence_deg", c.max_incidence_deg},
                      {"image_width_px", c.image_width_px},
                      {"image_height_px", c.image_height_px}};
  if (c.intrinsics.given()) {
    j["intrinsics"] = {{"fx", c.intrinsics.fx},
                       {"fy", c.intrinsics.fy},
                       {"cx", c.intrinsics.cx},
                       {"cy", c.intrinsics.cy}};
  }
  return j;
}

CameraFrustum::CameraFrustum(const CameraModel& c)
    : tan_h(std::tan(DegToRad(0.5 * c.hfov_deg))),
      tan_v(std::tan(DegToRad(0.5 * c.vfov_deg))),
      cos_max_incidence(std::cos(DegToRad(c.max_incidence_deg))),
      range_min(c.range_min_m),
      range_max(c.range_max_m) {}

PoseTrig::PoseTrig(const CameraPose& pose)
    : cy(std::cos(pose.yaw)),
      sy(std::sin(pose.yaw)),
      cp(std::cos(pose.pitch)),
      sp(std::sin(pose.pitch)) {}

bool InView(const CameraFrustum& f, const CameraPose& pose, const Vec3& q, const Vec2& n) {
  return InView(f, pose, PoseTrig(pose), q, n);
}

bool InView(const CameraFrustum& f, const CameraPose& pose, const PoseTrig& trig, const Vec3& q,
            const Vec2& n) {
  const Vec3 d = q - pose.p;
  const double dist = d.norm();
  if (dist < f.range_min || dist > f.range_max) return false;
  // Incidence: angle between the ray back to the camera and the face normal.
  const double cos_inc = -(n.x() * d.x() + n.y() * d.y()) / dist;
  if (cos_inc < f.cos_max_incidence) return false;
  const double cy = trig.cy, sy = trig.sy, cp = trig.cp, sp = trig.sp;
  const double fwd_h = cy * d.x() + sy * d.y();  // horizontal forward component
  const double x = cp * fwd_h + sp * d.z();      // along the optical axis
  if (x <= 0) return false;
  const double y = -sy * d.x() + cy * d.y();  // left
  const double z = -sp * fwd_h + cp * d.z();  // up
  return std::abs(y) <= f.tan_h * x && std::abs(z) <= f.tan_v * x;
}

}  // namespace asip
