// The inspection report page (see report_html.h).
#include "inspect/report_html.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <opencv2/imgproc.hpp>

#include "common/markup.h"
#include "imaging/frame_io.h"
#include "imaging/pinhole.h"

namespace asip {
namespace {

// The defect's points projected into a frame: pixel (u, v) of those in front and in the image.
std::vector<Vec2> InImage(const Intrinsics& k, const CameraPose& pose, const std::vector<Vec3>& pts,
                          double* mean_depth) {
  std::vector<Vec2> uv;
  double depth = 0.0;
  for (const Vec3& q : pts) {
    const auto p = ProjectPoint(k, pose, q);
    if (!p || p->x() < 0 || p->y() < 0 || p->x() >= k.width || p->y() >= k.height) continue;
    uv.emplace_back(p->x(), p->y());
    depth += p->z();
  }
  if (mean_depth) *mean_depth = uv.empty() ? 0.0 : depth / uv.size();
  return uv;
}

// Per frame, the defects (index, thumbnail slot) it shows: each defect's frames that see most
// of its points, the nearest first among equals, at most ro.thumbnails.
std::map<int, std::vector<std::pair<int, int>>> ChooseThumbnails(const Intrinsics& k,
                                                                 const InspectionResult& r,
                                                                 const ReportOptions& ro) {
  std::map<int, std::vector<std::pair<int, int>>> by_frame;
  for (size_t d = 0; d < r.defects.size(); ++d) {
    struct Seen {
      int frame;
      size_t points;
      double depth;
    };
    std::vector<Seen> seen;
    for (int f : r.defects[d].frames) {
      if (f < 0 || f >= static_cast<int>(r.captures.size())) continue;
      double depth = 0.0;
      const size_t n = InImage(k, r.captures[f].pose, r.defects[d].points, &depth).size();
      if (n > 0) seen.push_back({f, n, depth});
    }
    std::sort(seen.begin(), seen.end(), [](const Seen& a, const Seen& b) {
      return a.points != b.points ? a.points > b.points : a.depth < b.depth;
    });
    for (int s = 0; s < std::min<int>(ro.thumbnails, static_cast<int>(seen.size())); ++s) {
      by_frame[seen[s].frame].push_back({static_cast<int>(d), s});
    }
  }
  return by_frame;
}

// A crop of the frame around the defect's projection, scaled to the thumbnail size, with the
// defect drawn in red; as a data URI.
std::string Thumbnail(const Frame& frame, const std::vector<Vec2>& uv, const ReportOptions& ro) {
  const int w = frame.k.width, h = frame.k.height;
  Vec2 lo = uv.front(), hi = uv.front();
  for (const Vec2& p : uv) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const int cw =
      std::min(w, std::max(ro.min_crop_px, static_cast<int>(hi.x() - lo.x()) + 2 * ro.margin_px));
  const int ch =
      std::min(h, std::max(ro.min_crop_px, static_cast<int>(hi.y() - lo.y()) + 2 * ro.margin_px));
  const int x0 = std::clamp(static_cast<int>(0.5 * (lo.x() + hi.x())) - cw / 2, 0, w - cw);
  const int y0 = std::clamp(static_cast<int>(0.5 * (lo.y() + hi.y())) - ch / 2, 0, h - ch);
  const cv::Mat rgb(h, w, CV_8UC3, const_cast<uint8_t*>(frame.rgb.data()));
  const double s = static_cast<double>(ro.thumbnail_px) / std::max(cw, ch);
  cv::Mat img;
  cv::resize(rgb(cv::Rect(x0, y0, cw, ch)), img, cv::Size(), s, s, cv::INTER_AREA);
  std::vector<cv::Point> line;
  for (const Vec2& p : uv) {
    line.emplace_back(static_cast<int>((p.x() - x0) * s), static_cast<int>((p.y() - y0) * s));
  }
  cv::polylines(img, line, false, cv::Scalar(230, 30, 30), 1, cv::LINE_AA);  // RGB: red
  return "data:image/png;base64," + EncodeBase64(EncodePng(img.data, img.cols, img.rows, 3, 8));
}

// Top view: the target faces in grey, each defect's polyline in red with its id.
std::string TopView(const RenderWorld& world, const InspectionResult& r, const ReportOptions& ro) {
  if (world.faces().empty()) return "";
  Vec2 lo = world.faces()[0].a, hi = lo;
  for (const Face& f : world.faces()) {
    lo = lo.cwiseMin(f.a).cwiseMin(f.b);
    hi = hi.cwiseMax(f.a).cwiseMax(f.b);
  }
  const Vec2 size = (hi - lo).cwiseMax(Vec2::Constant(1e-3));
  const double scale = ro.plan_px_per_m > 0 ? ro.plan_px_per_m : 800.0 / size.maxCoeff();
  const double pad = 20;
  auto X = [&](double x) { return pad + (x - lo.x()) * scale; };
  auto Y = [&](double y) { return pad + (hi.y() - y) * scale; };  // north up
  std::string svg =
      fmt::format("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{:.0f}\" height=\"{:.0f}\">\n",
                  size.x() * scale + 2 * pad, size.y() * scale + 2 * pad);
  for (const Face& f : world.faces()) {
    svg += fmt::format(
        "<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"#888\" "
        "stroke-width=\"2\"/>\n",
        X(f.a.x()), Y(f.a.y()), X(f.b.x()), Y(f.b.y()));
  }
  for (const Defect& d : r.defects) {
    std::string pts;
    for (const Vec3& p : d.points) pts += fmt::format("{:.1f},{:.1f} ", X(p.x()), Y(p.y()));
    svg += fmt::format(
        "<polyline points=\"{}\" fill=\"none\" stroke=\"#d62728\" stroke-width=\"4\"/>\n"
        "<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"12\" fill=\"#d62728\">{}</text>\n",
        pts, X(d.points.front().x()) + 4, Y(d.points.front().y()) - 4, d.id);
  }
  return svg + "</svg>\n";
}

std::string ScoreSection(const InspectionResult& r, const InspectOptions& o) {
  const nlohmann::ordered_json j = ScoreToJson(r.score, o.score);
  std::string h = fmt::format(
      "<h2>Scores against the true cracks</h2>\n<p>{} detections, {} matching a true crack "
      "(within {:.2f} m over at least {:.0f} % of their length): precision {:.3f}; {} true "
      "cracks.</p>\n<table><tr><th>class</th><th>cracks</th><th>found</th><th>recall</th>"
      "<th>localisation median m</th><th>p95 m</th><th>length error median m</th></tr>\n",
      r.score.detections, r.score.matched_detections, o.score.match_distance_m,
      100 * o.score.min_overlap, j["precision"].get<double>(), r.score.truths.size());
  for (const auto& c : j["classes"]) {
    if (c["cracks"].get<int>() == 0) continue;
    h += fmt::format(
        "<tr><td>{}</td><td>{}</td><td>{}</td><td>{:.3f}</td><td>{:.4f}</td><td>{:.4f}</td>"
        "<td>{:.3f}</td></tr>\n",
        EscapeMarkup(c["class"].get<std::string>()), c["cracks"].get<int>(), c["found"].get<int>(),
        c["recall"].get<double>(), c["localisation_median_m"].get<double>(),
        c["localisation_p95_m"].get<double>(), c["length_error_median_m"].get<double>());
  }
  return h + "</table>\n";
}

}  // namespace

std::string InspectionReportHtml(const Scene& scene, const RenderWorld& world, const Intrinsics& k,
                                 const InspectionResult& r, const InspectOptions& o,
                                 const ReportSources& sources, const ReportOptions& ro) {
  // Thumbnails, rendering each frame once for all the defects it shows.
  std::vector<std::vector<std::string>> thumbs(r.defects.size());
  for (const auto& [frame, shown] : ChooseThumbnails(k, r, ro)) {
    const Frame f = RenderFrame(world, k, r.captures[frame].pose, o.render, frame);
    for (const auto& [d, slot] : shown) {
      const auto uv = InImage(k, f.pose, r.defects[d].points, nullptr);
      if (thumbs[d].size() <= static_cast<size_t>(slot)) thumbs[d].resize(slot + 1);
      thumbs[d][slot] = Thumbnail(f, uv, ro);
    }
  }
  std::string h =
      "<!doctype html>\n<html><head><meta charset=\"utf-8\"><title>asip inspection "
      "report</title>\n<style>body{font-family:sans-serif;margin:1.5em}table{border-collapse:"
      "collapse}td,th{border:1px solid #ccc;padding:3px 6px;text-align:right;vertical-align:"
      "top}img{margin:2px}</style></head><body>\n";
  h += fmt::format(
      "<h1>Inspection report</h1>\n<p>Scene <code>{}</code>, run <code>{}</code>: {} frames, "
      "{} defects. Render {:.1f} ms, detection {:.1f} ms per frame (median).</p>\n",
      EscapeMarkup(sources.scene), EscapeMarkup(sources.run), r.captures.size(), r.defects.size(),
      MedianOf(r.render_ms), MedianOf(r.detect_ms));
  h += "<h2>Defects on the walls (top view, north up)</h2>\n" + TopView(world, r, ro);
  h += "<h2>Defects</h2>\n<table><tr><th>id</th><th>centre x, y, z m</th><th>length m</th>"
       "<th>width mm</th><th>confidence</th><th>frames</th>";
  const bool scored = !scene.defects.empty();
  if (scored) h += "<th>true crack</th>";
  h += "<th>seen in</th></tr>\n";
  for (size_t i = 0; i < r.defects.size(); ++i) {
    const Defect& d = r.defects[i];
    Vec3 c = Vec3::Zero();
    for (const Vec3& p : d.points) c += p;
    c /= std::max<size_t>(1, d.points.size());
    std::string frames;
    for (int f : d.frames) frames += fmt::format("{}{}", frames.empty() ? "" : " ", f);
    h += fmt::format(
        "<tr><td>{}</td><td>{:.2f}, {:.2f}, {:.2f}</td><td>{:.3f}</td><td>{:.2f}</td>"
        "<td>{:.2f}</td><td>{}</td>",
        d.id, c.x(), c.y(), c.z(), d.length_m, d.width_mm, d.confidence, frames);
    if (scored) {
      const int t = i < r.score.detection_truth.size() ? r.score.detection_truth[i] : -1;
      h += t >= 0 ? fmt::format("<td>{}</td>", t) : "<td>none</td>";
    }
    h += "<td style=\"text-align:left\">";
    for (const std::string& uri : thumbs[i]) {
      if (!uri.empty()) h += fmt::format("<img alt=\"defect {}\" src=\"{}\">", d.id, uri);
    }
    h += "</td></tr>\n";
  }
  h += "</table>\n";
  if (scored) h += ScoreSection(r, o);
  return h + "</body></html>\n";
}

}  // namespace asip
