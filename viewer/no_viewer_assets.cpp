// The viewer's assets in a build without the viewer (-DASIP_BUILD_VIEWER=OFF): no page, no
// script, no modules, and Embedded() false, which RenderHtmlViewer reports as an error.
#include "render/viewer_assets.h"

namespace asip::viewer_assets {

std::string_view PageTemplate() { return {}; }
std::string_view ViewerScript() { return {}; }
std::span<const Module> Modules() { return {}; }
std::string_view ThreeVersion() { return {}; }
bool Embedded() { return false; }

}  // namespace asip::viewer_assets
