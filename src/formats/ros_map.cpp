// ROS map_server map import (see ros_map.h).
#include "formats/ros_map.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <opencv2/imgproc.hpp>

#include "common/error.h"
#include "common/files.h"
#include "formats/map_image.h"
#include "formats/raster_outline.h"
#include "world/solids.h"

namespace asip {
namespace {

namespace fs = std::filesystem;

std::string LineOf(const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  return m.is_null() ? std::string("(top level)") : fmt::format("line {}", m.line + 1);
}

[[noreturn]] void Fail(const std::string& file, const YAML::Node& n, const char* key,
                       const std::string& what) {
  throw InputError(fmt::format("{}: {}: {}: {}", file, LineOf(n), key, what));
}

double ReadDouble(const YAML::Node& n, const std::string& file, const char* key) {
  double v = 0.0;
  try {
    if (!n.IsScalar()) Fail(file, n, key, "expected a number");
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    Fail(file, n, key, fmt::format("expected a number, got '{}'", Printable(n.Scalar())));
  }
  if (!std::isfinite(v)) {
    Fail(file, n, key, fmt::format("not a finite number: {}", Printable(n.Scalar())));
  }
  return v;
}

double Round1mm(double v) { return std::round(v * 1000.0) / 1000.0 + 0.0; }

Vec2 Round1mm(const Vec2& p) { return {Round1mm(p.x()), Round1mm(p.y())}; }

// Largest raw-mode pixel value that is an occupancy (raw pixels are occupancy in percent;
// larger values are unknown, hence solid).
constexpr int kRawMaxOccupancy = 100;
// Longest image name quoted in a message, characters.
constexpr size_t kMaxQuotedName = 4096;

// The map image read as 8-bit pixels (`name`: the image as the YAML names it, escaped).
// Existence and size checks come first so that OpenCV never sees a huge file.
cv::Mat ReadImage8(const std::string& path, const std::string& name, const std::string& yaml_path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    if (fs::is_directory(path, ec)) {
      throw InputError(fmt::format("{}: image: {} is a directory, not a file", yaml_path, name));
    }
    throw InputError(fmt::format("{}: image: no such file {}", yaml_path, name));
  }
  if (fs::file_size(path, ec) > kMaxInputBytes) {
    throw InputError(
        fmt::format("{}: image file is larger than the {} MB limit", name, kMaxInputBytes >> 20));
  }
  cv::Mat img = ReadMapImage(path, name);
  if (img.depth() == CV_16U) img.convertTo(img, CV_8U, 1.0 / 257.0);
  if (img.depth() != CV_8U) {
    throw InputError(fmt::format("{}: unsupported pixel type (8 or 16 bit expected)", name));
  }
  return img;
}

// Free cells (255) of the image: occupancy below free_thresh, as map_server classifies them;
// a pixel not fully opaque is unknown, hence solid.
cv::Mat FreeMask(const cv::Mat& img, const RosMapInfo& info) {
  const int ch = img.channels();
  const bool alpha = ch == 2 || ch == 4;
  const int colours = alpha ? ch - 1 : ch;
  cv::Mat free(img.rows, img.cols, CV_8U, cv::Scalar(0));
  for (int r = 0; r < img.rows; ++r) {
    const uint8_t* row = img.ptr<uint8_t>(r);
    for (int c = 0; c < img.cols; ++c) {
      const uint8_t* px = row + static_cast<size_t>(c) * ch;
      bool is_free = false;
      if (info.mode == "raw") {
        is_free = px[0] <= kRawMaxOccupancy && px[0] / 100.0 < info.free_thresh;
      } else if (!alpha || px[ch - 1] == 255) {
        double shade = 0;
        for (int k = 0; k < colours; ++k) shade += px[k];
        shade /= 255.0 * colours;
        const double occ = info.negate ? shade : 1.0 - shade;
        is_free = occ < info.free_thresh;
      }
      free.at<uint8_t>(r, c) = is_free ? 255 : 0;
    }
  }
  return free;
}

// Pixel centres (column, row) <-> map frame.
class MapFrame {
 public:
  MapFrame(const RosMapInfo& info, int rows)
      : res_(info.resolution),
        cy_(std::cos(info.origin.z())),
        sy_(std::sin(info.origin.z())),
        o_(info.origin.x(), info.origin.y()),
        H_(rows) {}

  // Map-frame position (m) of a pixel position.
  Vec2 ToWorld(const Vec2& px) const {
    const Vec2 l((px.x() + 0.5) * res_, (H_ - px.y() - 0.5) * res_);
    return Vec2(o_.x() + cy_ * l.x() - sy_ * l.y(), o_.y() + sy_ * l.x() + cy_ * l.y());
  }
  // The pixel holding a map-frame position (m).
  cv::Point PixelOf(const Vec2& xy) const {
    const Vec2 d = xy - o_;
    const Vec2 l(cy_ * d.x() + sy_ * d.y(), -sy_ * d.x() + cy_ * d.y());
    return cv::Point(static_cast<int>(std::floor(l.x() / res_)),
                     H_ - 1 - static_cast<int>(std::floor(l.y() / res_)));
  }

 private:
  double res_, cy_, sy_;
  Vec2 o_;
  int H_;
};

// The free region holding the start (or the largest), traced with the import's metric
// cleaning options turned into pixels; its errors become InputErrors naming the start.
RasterRegion TraceRegion(const cv::Mat& free, const MapFrame& frame, double res,
                         const RosMapImportOptions& options, const std::string& yaml_path) {
  std::optional<cv::Point> seed;
  if (options.start_xy) seed = frame.PixelOf(*options.start_xy);
  RasterOutlineOptions ro;
  ro.simplify_tolerance_px = options.simplify_tolerance_m / res;
  ro.min_blob_area_px = static_cast<int>(std::ceil(options.min_blob_area_m2 / (res * res)));
  ro.min_passage_px = static_cast<int>(std::lround(options.min_passage_m / res));
  try {
    return TraceFreeRegion(free, seed, ro);
  } catch (const std::runtime_error& e) {
    const std::string where =
        options.start_xy
            ? fmt::format("start ({:g}, {:g})", options.start_xy->x(), options.start_xy->y())
            : std::string("image");
    throw InputError(fmt::format("{}: {}: {}", yaml_path, where, e.what()));
  }
}

// The scene of a traced region: its outline the boundary, its holes closed footprint walls,
// the start given or at the region's deepest pixel; coordinates rounded to 1 mm.
Scene SceneOf(const RasterRegion& region, const MapFrame& frame,
              const RosMapImportOptions& options) {
  const auto to_scene = [&](const Polyline2& px) {
    Polyline2 out;
    for (const Vec2& p : px) out.push_back(Round1mm(frame.ToWorld(p)));
    return DedupPoints(out, true);
  };
  Scene scene;
  scene.wall_height = options.wall_height;
  scene.boundary = to_scene(region.outer);
  for (const Polyline2& h : region.holes) {
    Wall w;
    w.points = to_scene(h);
    w.closed = true;
    w.kind = "footprint";
    scene.walls.push_back(std::move(w));
  }
  const double z = options.start_z.value_or(std::min(1.0, 0.5 * options.wall_height));
  const Vec2 s = options.start_xy ? *options.start_xy
                                  : frame.ToWorld(Vec2(region.deepest.x, region.deepest.y));
  scene.start = Vec3(Round1mm(s.x()), Round1mm(s.y()), Round1mm(z));
  scene.has_start = true;
  return scene;
}

}  // namespace

RosMapInfo ParseRosMapYaml(const std::string& text, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(fmt::format("{}: line {}, column {}: not valid YAML ({})", file,
                                 e.mark.line + 1, e.mark.column + 1, e.msg));
  }
  if (!root.IsMap()) {
    throw InputError(
        fmt::format("{}: {}: expected a map_server mapping (image, resolution, "
                    "origin, ...)",
                    file, LineOf(root)));
  }
  const auto require = [&](const char* key) {
    const YAML::Node n = root[key];
    if (!n) throw InputError(fmt::format("{}: {}: missing required key", file, key));
    return n;
  };
  RosMapInfo info;
  const YAML::Node image = require("image");
  if (!image.IsScalar() || image.Scalar().empty())
    Fail(file, image, "image", "expected a file name");
  info.image = image.Scalar();
  const fs::path img(info.image);
  if (img.is_relative()) info.image = (fs::path(file).parent_path() / img).string();

  const YAML::Node res = require("resolution");
  info.resolution = ReadDouble(res, file, "resolution");
  if (!(info.resolution > 0)) {
    Fail(file, res, "resolution", fmt::format("must be positive, got {}", info.resolution));
  }
  const YAML::Node origin = require("origin");
  if (!origin.IsSequence() || origin.size() < 2 || origin.size() > 3) {
    Fail(file, origin, "origin", "expected [x, y, yaw]");
  }
  for (size_t i = 0; i < origin.size(); ++i) {
    info.origin[i] = ReadDouble(origin[i], file, "origin");
    const double limit = SceneLimits{}.max_abs_coord_m;
    if (i < 2 && std::abs(info.origin[i]) > limit) {  // x, y in metres (not the yaw)
      Fail(file, origin, "origin",
           fmt::format("{:g} m is beyond the limit of {:g} m from the origin", info.origin[i],
                       limit));
    }
  }
  if (const YAML::Node n = root["negate"]) {
    if (n.IsScalar() && (n.Scalar() == "0" || n.Scalar() == "1")) {
      info.negate = n.Scalar() == "1";
    } else {
      try {
        info.negate = n.as<bool>();
      } catch (const YAML::Exception&) {
        Fail(file, n, "negate", fmt::format("expected 0 or 1, got '{}'", Printable(n.Scalar())));
      }
    }
  }
  for (auto [key, dst] : {std::pair{"occupied_thresh", &info.occupied_thresh},
                          std::pair{"free_thresh", &info.free_thresh}}) {
    if (const YAML::Node n = root[key]) {
      *dst = ReadDouble(n, file, key);
      if (*dst < 0 || *dst > 1) Fail(file, n, key, fmt::format("{} is outside [0, 1]", *dst));
    }
  }
  if (info.free_thresh > info.occupied_thresh) {
    Fail(file, root["free_thresh"], "free_thresh",
         fmt::format("{} exceeds occupied_thresh {}", info.free_thresh, info.occupied_thresh));
  }
  if (const YAML::Node n = root["mode"]) {
    info.mode = n.IsScalar() ? n.Scalar() : "";
    if (info.mode != "trinary" && info.mode != "scale" && info.mode != "raw") {
      Fail(file, n, "mode",
           fmt::format("'{}' is not one of trinary, scale, raw", Printable(info.mode)));
    }
  }
  return info;
}

Scene ImportRosMap(const std::string& yaml_path, const RosMapImportOptions& options,
                   RosMapImportReport* report) {
  const RosMapInfo info = ParseRosMapYaml(ReadFileText(yaml_path), yaml_path);
  // The image named as the YAML names it, escaped for a one-line message.
  const std::string image = Printable(info.image, kMaxQuotedName);
  const cv::Mat img = ReadImage8(info.image, image, yaml_path);
  const cv::Mat free = FreeMask(img, info);
  const MapFrame frame(info, img.rows);
  const RasterRegion region = TraceRegion(free, frame, info.resolution, options, yaml_path);
  Scene scene = SceneOf(region, frame, options);
  try {
    ValidateScene(scene);
  } catch (const SceneError& e) {
    throw InputError(fmt::format("{}: imported scene: {}: {}", yaml_path, e.path(), e.what()));
  }
  if (report) {
    report->width_px = img.cols;
    report->height_px = img.rows;
    report->free_pixels = region.free_pixels;
    report->footprints = static_cast<int>(scene.walls.size());
    report->dropped_specks = region.dropped_specks;
    report->dropped_holes = region.dropped_holes;
  }
  return scene;
}

}  // namespace asip
