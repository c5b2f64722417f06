// View quality (see view_quality.h).
#include "eval/view_quality.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace asip {

double GroundSamplingMm(const CameraModel& camera, const Vec3& p, const Vec3& q, const Vec2& n,
                        double* incidence_deg) {
  const Vec3 ray = q - p;
  const double d = ray.norm();
  const double cos_inc =
      d > 0 ? std::clamp(-(ray.x() * n.x() + ray.y() * n.y()) / d, 0.0, 1.0) : 1.0;
  if (incidence_deg) *incidence_deg = RadToDeg(std::acos(cos_inc));
  const double pixel_m =
      2 * d * std::tan(DegToRad(camera.hfov_deg) / 2) / static_cast<double>(camera.image_width_px);
  return cos_inc > 0 ? 1000.0 * pixel_m / cos_inc : std::numeric_limits<double>::infinity();
}

GsdHistogram HistogramGsd(const TargetSurface& surface, const std::vector<float>& gsd_mm) {
  GsdHistogram h;
  const double total = surface.TotalArea();
  std::vector<GsdBin> bins(kGsdMaxBins);
  for (int k = 0; k < kGsdMaxBins; ++k) {
    bins[k].from_mm = kGsdBinMm * k;
    bins[k].to_mm =
        k + 1 < kGsdMaxBins ? kGsdBinMm * (k + 1) : std::numeric_limits<double>::infinity();
  }
  int last = -1;
  double unseen_area = 0.0;
  for (size_t i = 0; i < gsd_mm.size(); ++i) {
    const double area = surface.CellArea(i);
    if (!std::isfinite(gsd_mm[i])) {
      ++h.unseen_cells;
      unseen_area += area;
      continue;
    }
    const int k = std::min(kGsdMaxBins - 1, static_cast<int>(std::floor(gsd_mm[i] / kGsdBinMm)));
    ++bins[k].cells;
    bins[k].share += area;
    last = std::max(last, k);
  }
  bins.resize(last + 1);
  for (GsdBin& b : bins) b.share = total > 0 ? b.share / total : 0.0;
  h.bins = std::move(bins);
  h.unseen_share = total > 0 ? unseen_area / total : 0.0;
  return h;
}

GsdHistogram MeanGsdHistogram(const std::vector<GsdHistogram>& histograms) {
  GsdHistogram mean;
  if (histograms.empty()) return mean;
  const double n = static_cast<double>(histograms.size());
  for (const GsdHistogram& h : histograms) {
    if (h.bins.size() > mean.bins.size()) {
      const size_t from = mean.bins.size();
      mean.bins.resize(h.bins.size());
      for (size_t k = from; k < h.bins.size(); ++k) {
        mean.bins[k].from_mm = h.bins[k].from_mm;
        mean.bins[k].to_mm = h.bins[k].to_mm;
      }
    }
    for (size_t k = 0; k < h.bins.size(); ++k) {
      mean.bins[k].cells += h.bins[k].cells;
      mean.bins[k].share += h.bins[k].share / n;
    }
    mean.unseen_cells += h.unseen_cells;
    mean.unseen_share += h.unseen_share / n;
  }
  return mean;
}

GsdBand BandOfGsd(double gsd_mm, double reference_mm) {
  if (!std::isfinite(gsd_mm)) return GsdBand::kUnseen;
  const std::vector<double> edges = GsdBandEdges(reference_mm);
  for (size_t k = 0; k < edges.size(); ++k) {
    if (gsd_mm <= edges[k]) return static_cast<GsdBand>(k);
  }
  return GsdBand::kTooCoarse;
}

std::vector<double> GsdBandEdges(double reference_mm) {
  return {0.5 * reference_mm, reference_mm, 1.5 * reference_mm, 2.0 * reference_mm};
}

GsdSummary SummariseGsd(const TargetSurface& surface, const std::vector<float>& gsd_mm,
                        const std::vector<float>& incidence_deg, double limit_mm) {
  GsdSummary s;
  s.limit_mm = std::max(0.0, limit_mm);
  std::vector<float> seen;
  double area = 0.0, incidence = 0.0;
  int covered = 0;
  for (size_t i = 0; i < gsd_mm.size(); ++i) {
    if (!std::isfinite(gsd_mm[i])) continue;
    seen.push_back(gsd_mm[i]);
    if (s.limit_mm > 0 && gsd_mm[i] > s.limit_mm) continue;
    area += surface.CellArea(i);
    incidence += incidence_deg[i];
    ++covered;
  }
  const double total = surface.TotalArea();
  s.coverage_at_limit = total > 0 ? area / total : 0.0;
  if (covered > 0) s.mean_incidence_deg = incidence / covered;
  if (!seen.empty()) {
    std::sort(seen.begin(), seen.end());
    // Nearest rank: the smallest value with at least q of the cells at or below it.
    auto rank = [&](double q) {
      const size_t k = static_cast<size_t>(std::ceil(q * static_cast<double>(seen.size())));
      return static_cast<double>(seen[std::clamp<size_t>(k, 1, seen.size()) - 1]);
    };
    s.median_mm = rank(0.5);
    s.p95_mm = rank(0.95);
  }
  s.histogram = HistogramGsd(surface, gsd_mm);
  return s;
}

}  // namespace asip
