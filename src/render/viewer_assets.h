// The 3D viewer's page template, its script and the JavaScript modules it imports (three.js),
// compiled into the program: the definitions are generated at build time by viewer/CMakeLists.txt
// from viewer/ and viewer/node_modules, so a page needs no network and no other file.
#pragma once

#include <span>
#include <string_view>

namespace asip::viewer_assets {

/// An ES module the page provides under an import-map name (e.g. "three").
struct Module {
  std::string_view specifier;  ///< the name the viewer's script imports it by
  std::string_view text;       ///< its source, with imports of other modules by name only
};

/// viewer/viewer.html: the page with the placeholders render_html.cpp fills in.
std::string_view PageTemplate();
/// viewer/viewer.js: the viewer (an ES module importing the modules below).
std::string_view ViewerScript();
/// three.js core, renderer and OrbitControls, in an order where each imports only earlier ones.
std::span<const Module> Modules();
/// The version of the three package embedded (from its package.json).
std::string_view ThreeVersion();
/// False in a build configured with -DASIP_BUILD_VIEWER=OFF: then every text above is empty.
bool Embedded();

}  // namespace asip::viewer_assets
