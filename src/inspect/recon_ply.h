// The reconstruction's PLY files: binary little-endian, vertices as float x y z (and nx ny nz
// when the geometry has normals, red green blue as uchar when it has colours), faces as a
// uchar count and int vertex indices; and a reader of exactly that layout (for checks).
#pragma once

#include <string>

#include "inspect/reconstruction.h"

namespace asip {

/// The whole PLY file of g (a comment line records `comment`).
std::string PlyBytes(const ColouredGeometry& g, const std::string& comment = "");

/// Reads a file PlyBytes writes; throws InputError "NAME: what is wrong" for another layout,
/// a wrong count or a short file.
ColouredGeometry ParsePly(const std::string& bytes, const std::string& name);

/// Writes DIR/cloud.ply (points, normals, colours) and DIR/mesh.ply (vertices, colours,
/// triangles), each atomically.
void WriteReconstructionPly(const Reconstruction& r, const std::string& dir);

}  // namespace asip
