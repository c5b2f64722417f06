// The inspector's report of a flight: one self-contained HTML page (images embedded as base64
// PNG, no script, nothing fetched) with a top view of the defects on the walls, the defect
// table (id, position, length, width, confidence, the frames that saw it, thumbnails of up to
// three of them with the defect drawn in) and, when the scene holds its true cracks, the
// scores against them.
#pragma once

#include <string>

#include "imaging/render_world.h"
#include "inspect/inspection.h"

namespace asip {

struct ReportOptions {
  int thumbnails = 3;        ///< frames shown per defect (those that see most of it, nearest)
  int thumbnail_px = 240;    ///< longest side of a thumbnail, px
  int margin_px = 40;        ///< frame pixels kept around the defect's projection, px
  int min_crop_px = 160;     ///< smallest crop of the frame, px
  double plan_px_per_m = 0;  ///< top view scale, px per m (0: fit 800 px)
};

/// What the report names its inputs by (shown in its heading).
struct ReportSources {
  std::string scene, run;
};

/// The report page. The frames are rendered again from the captures' poses with o.render
/// (the renderer is deterministic, so they are the frames the detector saw); `world` is the
/// scene's render world, `k` the run's camera.
std::string InspectionReportHtml(const Scene& scene, const RenderWorld& world, const Intrinsics& k,
                                 const InspectionResult& r, const InspectOptions& o,
                                 const ReportSources& sources, const ReportOptions& ro = {});

}  // namespace asip
