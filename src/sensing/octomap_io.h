// The live map where users meet it: saving a VoxelMap as an OctoMap file (.bt binary, .ot
// full log-odds) for octovis or RViz, and loading a prior map from one.
#pragma once

#include <memory>
#include <string>

#include "sensing/voxel_map.h"

namespace octomap {
class OcTree;
}  // namespace octomap

namespace asip {

/// An OcTree of the map's resolution and sensor model holding every observed voxel at its
/// log-odds (unknown voxels stay absent), pruned.
std::unique_ptr<octomap::OcTree> ToOcTree(const VoxelMap& map);

/// Copies the leaves of tree into map (a pruned leaf fills every voxel it covers; voxels
/// outside the map are skipped). Throws std::invalid_argument when the resolutions differ.
/// Returns the number of voxels set.
int64_t CopyOcTree(const octomap::OcTree& tree, VoxelMap* map);

/// Writes the map by extension: .bt (OctoMap binary, maximum-likelihood free/occupied) or
/// .ot (full log-odds). Writes a temporary file and renames it, so a failed save leaves no
/// partial file. Throws std::runtime_error "PATH: what is wrong" (unknown extension, cannot
/// write).
void SaveOctomap(const VoxelMap& map, const std::string& path);

/// Reads a .bt or .ot file into a new map covering the tree's bounds at the file's resolution,
/// with base's sensor model and limits. Throws std::runtime_error "PATH: what is wrong"
/// (missing, not an OctoMap file of that kind, corrupt, not an OcTree, too large).
VoxelMap LoadOctomap(const std::string& path, const VoxelMapOptions& base = {});

/// Reads a .bt or .ot file into an existing map of the same resolution (a prior map over the
/// scene's grid); returns the number of voxels set. Throws as LoadOctomap does.
int64_t LoadOctomapInto(const std::string& path, VoxelMap* map);

}  // namespace asip
