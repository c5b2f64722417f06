// Reading and writing scene files (asip-scene/1, SPEC section 3) with errors that name the
// file and the JSON path of the problem.
#pragma once

#include <string>

#include "world/scene.h"

namespace asip {

/// Parses and validates a scene; `file` names the source in error messages. Throws
/// InputError "FILE: PATH: what is wrong".
Scene SceneFromJsonText(const std::string& text, const std::string& file,
                        const SceneLimits& limits = {});
/// Reads, parses and validates a scene file.
Scene LoadScene(const std::string& path, const SceneLimits& limits = {});

/// The scene as JSON text (keys in the SPEC's order, two-space indent, trailing newline).
std::string SceneToJsonText(const Scene& scene);
/// Writes a scene file atomically.
void SaveScene(const Scene& scene, const std::string& path);

}  // namespace asip
