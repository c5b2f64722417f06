// asip generate: a randomized benchmark scene (SPEC section 5).
#include <iostream>
#include <memory>

#include "commands.h"
#include "flag_checks.h"
#include "formats/scene_json.h"
#include "world/generator.h"

namespace asip::cli {

void AddGenerate(CLI::App& app) {
  auto* cmd = app.add_subcommand("generate", "Write a randomized benchmark scene (SPEC section 5)");
  auto opts = std::make_shared<GeneratorOptions>();
  auto out = std::make_shared<std::string>();
  cmd->add_option("--config", opts->config, "Scene configuration 1-5 (component count and kinds)")
      ->required();
  cmd->add_option("--seed", opts->seed, "Random seed; the same seed gives the same file")
      ->capture_default_str();
  cmd->add_option("--obstacles", opts->obstacles, "Hidden obstacle boxes to add")
      ->capture_default_str();
  cmd->add_option("--defects", opts->defects,
                  "Cracks to place on the target faces (widths 0.3-3 mm, lengths 0.1-1.5 m)")
      ->capture_default_str();
  cmd->add_option("--scale", opts->scale,
                  "Multiply the boundary's area and the component count by K")
      ->capture_default_str();
  cmd->add_option("--out", *out, "Output scene file (asip-scene/1)")->required();
  cmd->callback([opts, out] {
    const Scene scene = NameFlags({"config", "scale", "obstacles", "defects"},
                                  [&] { return GenerateScene(*opts); });
    SaveScene(scene, *out);
    std::cout << "wrote " << *out << ": config " << opts->config << ", seed " << opts->seed << ", "
              << scene.walls.size() << " components, " << scene.obstacles.size() << " obstacles";
    if (!scene.defects.empty()) std::cout << ", " << scene.defects.size() << " cracks";
    std::cout << "\n";
  });
}

}  // namespace asip::cli
