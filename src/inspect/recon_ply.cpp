// The reconstruction's PLY files (see recon_ply.h).
#include "inspect/recon_ply.h"

#include <fmt/format.h>

#include <cstring>
#include <filesystem>
#include <sstream>

#include "common/error.h"
#include "common/files.h"

namespace asip {
namespace {

template <typename T>
void Put(std::string* out, T v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  out->append(b, sizeof(T));
}

// Reads T at *at from bytes, advancing; throws when the file ends first.
template <typename T>
T Take(const std::string& bytes, size_t* at, const std::string& name) {
  if (*at + sizeof(T) > bytes.size()) {
    throw InputError(fmt::format("{}: the data ends at byte {}, before the counts of the header",
                                 name, bytes.size()));
  }
  T v;
  std::memcpy(&v, bytes.data() + *at, sizeof(T));
  *at += sizeof(T);
  return v;
}

// The header lines (up to end_header) and the offset of the data after them.
std::vector<std::string> HeaderLines(const std::string& bytes, const std::string& name,
                                     size_t* data) {
  const size_t end = bytes.find("end_header\n");
  if (bytes.rfind("ply\n", 0) != 0 || end == std::string::npos) {
    throw InputError(fmt::format("{}: not a PLY file (no 'ply' ... 'end_header')", name));
  }
  *data = end + std::strlen("end_header\n");
  std::vector<std::string> lines;
  std::istringstream in(bytes.substr(0, end));
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

}  // namespace

std::string PlyBytes(const ColouredGeometry& g, const std::string& comment) {
  const bool normals = !g.normals.empty(), colours = !g.rgb.empty();
  std::string h = "ply\nformat binary_little_endian 1.0\n";
  if (!comment.empty()) h += "comment " + comment + "\n";
  h += fmt::format("element vertex {}\nproperty float x\nproperty float y\nproperty float z\n",
                   g.points.size());
  if (normals) h += "property float nx\nproperty float ny\nproperty float nz\n";
  if (colours) h += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  if (!g.triangles.empty()) {
    h += fmt::format("element face {}\nproperty list uchar int vertex_indices\n",
                     g.triangles.size());
  }
  h += "end_header\n";
  std::string out = h;
  for (size_t i = 0; i < g.points.size(); ++i) {
    for (int k = 0; k < 3; ++k) Put(&out, static_cast<float>(g.points[i][k]));
    if (normals) {
      for (int k = 0; k < 3; ++k) Put(&out, static_cast<float>(g.normals[i][k]));
    }
    if (colours) out.append(reinterpret_cast<const char*>(g.rgb[i].data()), 3);
  }
  for (const auto& t : g.triangles) {
    Put(&out, static_cast<uint8_t>(3));
    for (int v : t) Put(&out, static_cast<int32_t>(v));
  }
  return out;
}

ColouredGeometry ParsePly(const std::string& bytes, const std::string& name) {
  size_t at = 0;
  const std::vector<std::string> lines = HeaderLines(bytes, name, &at);
  size_t vertices = 0, faces = 0;
  bool normals = false, colours = false;
  for (const std::string& l : lines) {
    if (l.rfind("format ", 0) == 0 && l != "format binary_little_endian 1.0") {
      throw InputError(fmt::format("{}: '{}': only binary_little_endian 1.0 is read", name, l));
    }
    if (std::sscanf(l.c_str(), "element vertex %zu", &vertices) == 1) continue;
    if (std::sscanf(l.c_str(), "element face %zu", &faces) == 1) continue;
    if (l == "property float nx") normals = true;
    if (l == "property uchar red") colours = true;
  }
  ColouredGeometry g;
  for (size_t i = 0; i < vertices; ++i) {
    Vec3 p;
    for (int k = 0; k < 3; ++k) p[k] = Take<float>(bytes, &at, name);
    g.points.push_back(p);
    if (normals) {
      for (int k = 0; k < 3; ++k) p[k] = Take<float>(bytes, &at, name);
      g.normals.push_back(p);
    }
    if (colours) {
      std::array<uint8_t, 3> c;
      for (int k = 0; k < 3; ++k) c[k] = Take<uint8_t>(bytes, &at, name);
      g.rgb.push_back(c);
    }
  }
  for (size_t i = 0; i < faces; ++i) {
    const uint8_t n = Take<uint8_t>(bytes, &at, name);
    if (n != 3) throw InputError(fmt::format("{}: face {}: {} vertices, not 3", name, i, n));
    std::array<int, 3> t;
    for (int k = 0; k < 3; ++k) {
      t[k] = Take<int32_t>(bytes, &at, name);
      if (t[k] < 0 || static_cast<size_t>(t[k]) >= vertices) {
        throw InputError(
            fmt::format("{}: face {}: vertex {} is outside [0, {})", name, i, t[k], vertices));
      }
    }
    g.triangles.push_back(t);
  }
  if (at != bytes.size()) {
    throw InputError(
        fmt::format("{}: {} bytes after the data the header counts", name, bytes.size() - at));
  }
  return g;
}

void WriteReconstructionPly(const Reconstruction& r, const std::string& dir) {
  const std::filesystem::path d(dir);
  WriteFileAtomic((d / "cloud.ply").string(),
                  PlyBytes(r.cloud, "asip reconstruction: LiDAR cloud, red = on a defect"));
  WriteFileAtomic((d / "mesh.ply").string(),
                  PlyBytes(r.mesh, "asip reconstruction: Poisson mesh, red = on a defect"));
}

}  // namespace asip
