// View quality of covered cells (what an inspector gets from the images): the ground sampling
// distance (GSD) of the best view of each cell and the incidence of that view.
//
// GSD of a pinhole camera along its image width: one pixel spans 2 d tan(hfov / 2) / width at
// distance d (the length of the ray from the camera to the cell centre), and a face seen at
// incidence theta (the angle between that ray and the face normal) stretches it by
// 1 / cos(theta). The best view of a cell is the one of least GSD among the poses that see it
// (SPEC section 4 "seen").
#pragma once

#include <vector>

#include "sensing/camera.h"
#include "world/target_surface.h"

namespace asip {

/// GSD [mm/px] of the point q on a face of unit horizontal normal n seen from p, and the
/// incidence [deg] of that view in *incidence_deg.
double GroundSamplingMm(const CameraModel& camera, const Vec3& p, const Vec3& q, const Vec2& n,
                        double* incidence_deg);

/// One bin of the GSD histogram: the target cells whose best GSD is in [from_mm, to_mm).
struct GsdBin {
  double from_mm = 0.0;  ///< lower edge, mm/px
  double to_mm = 0.0;    ///< upper edge, mm/px; infinity for the last, open bin
  int cells = 0;         ///< target cells in the bin
  double share = 0.0;    ///< their area / target area
};

/// The histogram of the best GSD of the target cells, in bins of kGsdBinMm from 0; the last
/// bin (from kGsdBinMm * (kGsdMaxBins - 1)) is open above. Bins past the largest seen GSD are
/// left out; the unseen cells are counted apart.
struct GsdHistogram {
  std::vector<GsdBin> bins;
  int unseen_cells = 0;       ///< target cells no pose sees
  double unseen_share = 0.0;  ///< their area / target area
};
inline constexpr double kGsdBinMm = 0.25;  ///< width of a histogram bin, mm/px
inline constexpr int kGsdMaxBins = 40;     ///< bins at most (the last is open above 9.75)

/// The histogram of per-cell best GSDs (`gsd_mm`, infinity where unseen).
GsdHistogram HistogramGsd(const TargetSurface& surface, const std::vector<float>& gsd_mm);

/// The bin-by-bin mean of histograms (shares averaged, cells summed), for a benchmark row.
GsdHistogram MeanGsdHistogram(const std::vector<GsdHistogram>& histograms);

/// The figures of the best views over the seen cells.
struct GsdSummary {
  double limit_mm = 0.0;            ///< the limit counted against; 0: none
  double coverage_at_limit = 0.0;   ///< area seen at GSD <= limit_mm / target area
  double median_mm = 0.0;           ///< median best GSD of the seen cells (by cell count)
  double p95_mm = 0.0;              ///< its 95th percentile
  double mean_incidence_deg = 0.0;  ///< mean incidence of the best views of the covered cells
  GsdHistogram histogram;           ///< best GSD of every target cell
};

/// Summary of per-cell best GSDs (`gsd_mm`, infinity where unseen) and their incidences,
/// counting as covered the cells at GSD <= limit_mm (every seen cell when limit_mm <= 0).
GsdSummary SummariseGsd(const TargetSurface& surface, const std::vector<float>& gsd_mm,
                        const std::vector<float>& incidence_deg, double limit_mm);

/// Colour classes of the figures coloured by GSD, from a reference GSD G [mm/px]: at most
/// G / 2, G, 1.5 G, 2 G, above 2 G, and unseen.
enum class GsdBand : int {
  kFine = 0,       ///< GSD <= G / 2
  kWithin = 1,     ///< G / 2 < GSD <= G
  kNear = 2,       ///< G < GSD <= 1.5 G
  kCoarse = 3,     ///< 1.5 G < GSD <= 2 G
  kTooCoarse = 4,  ///< GSD > 2 G
  kUnseen = 5,     ///< no view
};
inline constexpr int kGsdBandCount = 6;

/// The band of a best GSD (infinity: unseen) against the reference reference_mm > 0.
GsdBand BandOfGsd(double gsd_mm, double reference_mm);

/// Upper edges of the first four bands against reference_mm, mm/px.
std::vector<double> GsdBandEdges(double reference_mm);

}  // namespace asip
