// The randomized benchmark scenes of SPEC section 5 (`asip generate`): a square room holding
// 10-15 non-touching structural components with free passages, plus optional hidden boxes.
#pragma once

#include <cstdint>
#include <vector>

#include "world/components.h"
#include "world/scene.h"

namespace asip {

/// Sizes, clearances and placement of the hidden obstacle boxes.
struct ObstacleOptions {
  SizeRange side_m{0.4, 2.0};       ///< each horizontal side of a box, m
  SizeRange height_m{0.5, 3.0};     ///< box height (capped at the wall height), m; z from 0
  double clearance_m = 0.8;         ///< min gap from any wall, the boundary and other boxes, m
  double start_clearance_m = 1.5;   ///< min distance of a box footprint from the start, m
  double near_face_fraction = 0.8;  ///< share of boxes placed in front of a wall face
  SizeRange face_gap_m{0.8, 2.0};   ///< gap between such a box and its face, m
  int max_tries_per_box = 3000;     ///< candidate positions drawn before giving up
};

/// Sizes and shapes of the generated cracks (Scene::defects).
struct DefectOptions {
  SizeRange width_mm{0.3, 3.0};      ///< crack width, mm, drawn uniformly
  SizeRange length_m{0.1, 1.5};      ///< crack length (a branch: see branch_*), m
  double step_m = 0.05;              ///< polyline step, m
  double turn_deg = 20.0;            ///< largest direction change per step, deg
  double margin_m = 0.1;             ///< min distance from a face's edges, floor and ceiling, m
  double branch_probability = 0.25;  ///< chance that a crack branches off the previous one
  int max_tries_per_crack = 200;     ///< candidate starts before giving up
};

/// Everything that determines a generated scene; the same options give the same scene byte
/// for byte on any machine.
struct GeneratorOptions {
  int config = 5;                      ///< benchmark configuration, 1..5 (SPEC section 5)
  uint64_t seed = 1;                   ///< random seed
  int obstacles = 0;                   ///< hidden boxes to add, 0..1000
  double scale = 1.0;                  ///< multiplies boundary area and component count, (0, 64]
  double side_m = 30.0;                ///< side of the square boundary at scale 1, m
  double wall_height_m = 3.0;          ///< height of every wall, m
  double min_passage_m = 1.5;          ///< min gap between components and to the boundary, m
  double thickness_m = 0.2;            ///< wall thickness, also the arm width of T and cross, m
  double start_inset_m = 1.0;          ///< start lies this far from the first corner in x and y, m
  double start_clearance_m = 2.0;      ///< min distance of every component from the start, m
  double rotation_step_deg = 15.0;     ///< component rotations are multiples of this; 0: any, deg
  double max_chord_m = 0.24;           ///< arc / circle chords before 1 mm rounding (SPEC: 0.25), m
  ComponentSizes sizes;                ///< size ranges of the six component kinds
  ObstacleOptions obstacle;            ///< the hidden boxes
  int defects = 0;                     ///< cracks to place on target faces, 0..1000
  DefectOptions defect;                ///< the cracks
  int max_tries_per_component = 3000;  ///< candidate poses of one component before a restart
  int max_restarts = 25;               ///< fresh placements (next sub-seed) before giving up
};

/// The component kinds of a configuration (SPEC section 5): 1 {line, L}, 2 {line, L, T},
/// 3 {line, L, T, cross}, 4 {line, arc, circle}, 5 all six. Throws std::invalid_argument
/// for a config outside 1..5.
std::vector<ComponentKind> ConfigKinds(int config);

/// Number of components of a configuration at a scale: 10/12/15/12/15 times scale, rounded,
/// at least 1.
int ComponentCount(int config, double scale);

/// Throws std::invalid_argument naming the first bad option (e.g. "config: 7 is not one of
/// 1..5").
void CheckGeneratorOptions(const GeneratorOptions& opts);

/// A benchmark scene: boundary (0,0), (s,0), (s,s), (0,s) counter-clockwise with
/// s = side_m * sqrt(scale); one wall per component, labelled with its kind (line and L as
/// open walls of 2 and 3 points, arc as an open polyline, T, cross and circle as closed
/// footprints); components at least min_passage_m from each other and from the boundary;
/// start at (start_inset_m, start_inset_m, min(1, wall_height / 2)); `obstacles` boxes from an
/// independent random stream, so that they never change the walls. Every coordinate is
/// rounded to 1 mm. Component rotations are multiples of rotation_step_deg drawn uniformly.
/// Throws std::invalid_argument for bad options and std::runtime_error when the components or
/// the boxes do not fit after the bounded number of tries.
Scene GenerateScene(const GeneratorOptions& opts = {});

/// Adds `count` hidden boxes to `scene` with the random stream `rng`, following `opts`: most
/// in front of a target face (gap opts.face_gap_m), the rest anywhere, every footprint at
/// least opts.clearance_m from all solids and other boxes. Throws std::runtime_error when a box
/// finds no place after opts.max_tries_per_box candidates.
void PlaceObstacles(Scene& scene, int count, const ObstacleOptions& opts, Rng& rng);

/// Adds `count` cracks to `scene` with the random stream `rng`, following `opts`: each on a
/// target face drawn with probability proportional to its length, a random walk of
/// opts.step_m steps turning at most opts.turn_deg per step, kept opts.margin_m inside the
/// face; with opts.branch_probability a crack starts on the previous one (same face) at
/// 30-70 deg from it, 0.3-0.6 of its length. Points rounded to 1 mm, widths to 0.01 mm.
/// Throws std::runtime_error when a crack finds no place after opts.max_tries_per_crack starts.
void PlaceDefects(Scene& scene, int count, const DefectOptions& opts, Rng& rng);

}  // namespace asip
