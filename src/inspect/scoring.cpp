// Scoring against the true cracks (see scoring.h).
#include "inspect/scoring.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "geometry/polygon.h"
#include "world/defects.h"

namespace asip {
namespace {

double PointPolylineDistance(const Vec3& p, const std::vector<Vec3>& line) {
  double best = 1e30;
  for (size_t i = 1; i < line.size(); ++i) {
    const Vec3 e = line[i] - line[i - 1];
    const double len2 = e.squaredNorm();
    const double t = len2 > 0 ? std::clamp((p - line[i - 1]).dot(e) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (p - line[i - 1] - t * e).norm());
  }
  if (line.size() == 1) best = (p - line[0]).norm();
  return best;
}

double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double pos = q * (v.size() - 1);
  const size_t i = static_cast<size_t>(std::floor(pos));
  const double f = pos - i;
  return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}

struct Bin {
  std::string label;
  double w_lo, w_hi, g_lo, g_hi;  // width [lo, hi) mm, best GSD (lo, hi] mm
};

nlohmann::ordered_json BinToJson(const InspectionScore& s, const Bin& b) {
  int n = 0, hit = 0;
  std::vector<double> loc, len, wid;
  for (const TruthRecord& t : s.truths) {
    if (t.width_mm < b.w_lo || t.width_mm >= b.w_hi) continue;
    if (!(t.best_gsd_mm > b.g_lo && t.best_gsd_mm <= b.g_hi)) continue;
    ++n;
    if (!t.recalled) continue;
    ++hit;
    loc.push_back(t.localisation_m);
    len.push_back(std::abs(t.length_error_m));
    wid.push_back(std::abs(t.width_error_mm));
  }
  return {{"class", b.label},
          {"cracks", n},
          {"found", hit},
          {"recall", n > 0 ? static_cast<double>(hit) / n : 0.0},
          {"localisation_median_m", Quantile(loc, 0.5)},
          {"localisation_p95_m", Quantile(loc, 0.95)},
          {"length_error_median_m", Quantile(len, 0.5)},
          {"width_error_median_mm", Quantile(wid, 0.5)}};
}

std::vector<Bin> Bins(const ScoreOptions& o) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<Bin> bins{{"all", 0, inf, -1, inf}, {"target", 1.0, inf, -1, o.target_gsd_mm}};
  const double widths[] = {0.0, 0.6, 1.0, 2.0, inf};
  const char* wname[] = {"<0.6mm", "0.6-1mm", "1-2mm", ">=2mm"};
  const double gsd[] = {-1, 1.0, 2.0, 4.0, inf};
  const char* gname[] = {"gsd<=1", "gsd1-2", "gsd2-4", "gsd>4"};
  for (int w = 0; w < 4; ++w) {
    for (int g = 0; g < 4; ++g) {
      bins.push_back(
          {fmt::format("{} {}", wname[w], gname[g]), widths[w], widths[w + 1], gsd[g], gsd[g + 1]});
    }
  }
  return bins;
}

}  // namespace

void AddSightings(const std::vector<std::vector<Vec3>>& truth_samples, const Intrinsics& k,
                  const CameraPose& pose, const std::vector<float>& depth, const ScoreOptions& o,
                  std::vector<CrackSighting>* sightings) {
  sightings->resize(truth_samples.size());
  for (size_t c = 0; c < truth_samples.size(); ++c) {
    std::vector<double> gsd;
    for (const Vec3& q : truth_samples[c]) {
      const auto uvd = ProjectPoint(k, pose, q);
      if (!uvd || uvd->x() < 0 || uvd->y() < 0 || uvd->x() >= k.width || uvd->y() >= k.height) {
        continue;
      }
      const size_t px = static_cast<size_t>(uvd->y()) * k.width + static_cast<size_t>(uvd->x());
      if (std::abs(depth[px] - uvd->z()) > o.visible_depth_m) continue;
      gsd.push_back(1000.0 * GroundSampling(k, uvd->z()));
    }
    if (gsd.empty() || 2 * gsd.size() < truth_samples[c].size()) continue;
    CrackSighting& s = (*sightings)[c];
    ++s.frames;
    s.best_gsd_mm = std::min(s.best_gsd_mm, Quantile(gsd, 0.5));
  }
}

InspectionScore ScoreDefects(const std::vector<Crack>& truth,
                             const std::vector<CrackSighting>& sightings,
                             const std::vector<Defect>& defects, const ScoreOptions& o) {
  InspectionScore s;
  s.detections = static_cast<int>(defects.size());
  s.truths.resize(truth.size());
  // Per true crack: the best match (largest overlap) and the total matched length.
  std::vector<double> best_overlap(truth.size(), -1.0), matched_length(truth.size(), 0.0);
  for (const Defect& d : defects) {
    const std::vector<Vec3> samples = SamplePolyline(d.points, o.sample_m);
    bool matched = false;
    double own_best = -1.0;
    s.detection_truth.push_back(-1);
    for (size_t t = 0; t < truth.size(); ++t) {
      std::vector<double> dist;
      for (const Vec3& p : samples) dist.push_back(PointPolylineDistance(p, truth[t].points));
      const double on = std::count_if(dist.begin(), dist.end(),
                                      [&](double x) { return x <= o.match_distance_m; });
      const double overlap = on / samples.size();
      if (overlap < o.min_overlap) continue;
      matched = true;
      if (overlap > own_best) {
        own_best = overlap;
        s.detection_truth.back() = static_cast<int>(t);
      }
      TruthRecord& r = s.truths[t];
      r.recalled = true;
      matched_length[t] += d.length_m;
      if (overlap > best_overlap[t]) {
        best_overlap[t] = overlap;
        r.localisation_m = Quantile(dist, 0.5);
        r.width_error_mm = d.width_mm - truth[t].width_mm;
      }
    }
    s.matched_detections += matched;
  }
  for (size_t t = 0; t < truth.size(); ++t) {
    TruthRecord& r = s.truths[t];
    r.width_mm = truth[t].width_mm;
    r.length_m = CrackLength(truth[t]);
    if (t < sightings.size()) r.best_gsd_mm = sightings[t].best_gsd_mm;
    if (r.recalled) r.length_error_m = matched_length[t] - r.length_m;
  }
  return s;
}

void MergeScores(InspectionScore* a, const InspectionScore& b) {
  // Truth indices of b's detections move past a's truths.
  const int offset = static_cast<int>(a->truths.size());
  for (int t : b.detection_truth) a->detection_truth.push_back(t < 0 ? t : t + offset);
  a->truths.insert(a->truths.end(), b.truths.begin(), b.truths.end());
  a->detections += b.detections;
  a->matched_detections += b.matched_detections;
}

nlohmann::ordered_json ScoreToJson(const InspectionScore& s, const ScoreOptions& o) {
  nlohmann::ordered_json j;
  j["detections"] = s.detections;
  j["matched_detections"] = s.matched_detections;
  j["precision"] =
      s.detections > 0 ? static_cast<double>(s.matched_detections) / s.detections : 0.0;
  j["true_cracks"] = s.truths.size();
  nlohmann::ordered_json classes = nlohmann::ordered_json::array();
  for (const Bin& b : Bins(o)) classes.push_back(BinToJson(s, b));
  j["classes"] = classes;
  return j;
}

std::string ScoreToText(const InspectionScore& s, const ScoreOptions& o) {
  const nlohmann::ordered_json j = ScoreToJson(s, o);
  std::string out = fmt::format("detections {}, precision {:.3f}, true cracks {}\n", s.detections,
                                j["precision"].get<double>(), s.truths.size());
  out += fmt::format("{:<20} {:>6} {:>6} {:>7} {:>9} {:>9} {:>9}\n", "class", "cracks", "found",
                     "recall", "loc_med_m", "loc_p95_m", "len_err_m");
  for (const auto& c : j["classes"]) {
    if (c["cracks"].get<int>() == 0) continue;
    out += fmt::format("{:<20} {:>6} {:>6} {:>7.3f} {:>9.4f} {:>9.4f} {:>9.3f}\n",
                       c["class"].get<std::string>(), c["cracks"].get<int>(), c["found"].get<int>(),
                       c["recall"].get<double>(), c["localisation_median_m"].get<double>(),
                       c["localisation_p95_m"].get<double>(),
                       c["length_error_median_m"].get<double>());
  }
  return out;
}

}  // namespace asip
