// OctoMap files of the live map (see octomap_io.h).
#include "sensing/octomap_io.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <octomap/octomap.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace asip {
namespace {

constexpr char kBinaryHeader[] = "# Octomap OcTree binary file";
constexpr char kFullHeader[] = "# Octomap OcTree file";

std::string Extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

[[noreturn]] void Fail(const std::string& path, const std::string& what) {
  throw std::runtime_error(fmt::format("{}: {}", path, what));
}

// OctoMap prints progress ("done.") and parse problems on stdout, stderr, std::cout and
// std::cerr; while it reads or writes, all four are silenced, and a caller gets one error line.
class QuietOctomap {
 public:
  QuietOctomap()
      : old_cout_(std::cout.rdbuf(sink_.rdbuf())), old_cerr_(std::cerr.rdbuf(sink_.rdbuf())) {
    std::fflush(stdout);
    std::fflush(stderr);
    const int null_fd = ::open("/dev/null", O_WRONLY);
    for (int i = 0; i < 2; ++i) {
      saved_[i] = ::dup(kFds[i]);
      if (saved_[i] >= 0 && null_fd >= 0) ::dup2(null_fd, kFds[i]);
    }
    if (null_fd >= 0) ::close(null_fd);
  }
  ~QuietOctomap() {
    std::fflush(stdout);
    std::fflush(stderr);
    for (int i = 0; i < 2; ++i) {
      if (saved_[i] < 0) continue;
      ::dup2(saved_[i], kFds[i]);
      ::close(saved_[i]);
    }
    std::cout.rdbuf(old_cout_);
    std::cerr.rdbuf(old_cerr_);
  }
  QuietOctomap(const QuietOctomap&) = delete;
  QuietOctomap& operator=(const QuietOctomap&) = delete;

 private:
  static constexpr int kFds[2] = {STDOUT_FILENO, STDERR_FILENO};
  std::ostringstream sink_;
  std::streambuf* old_cout_;
  std::streambuf* old_cerr_;
  int saved_[2] = {-1, -1};
};

std::unique_ptr<octomap::OcTree> BuildTree(const VoxelMap& map, bool max_likelihood) {
  const VoxelMapOptions& o = map.options();
  auto tree = std::make_unique<octomap::OcTree>(map.resolution());
  tree->setProbHit(o.prob_hit);
  tree->setProbMiss(o.prob_miss);
  tree->setClampingThresMin(o.clamp_min);
  tree->setClampingThresMax(o.clamp_max);
  tree->setOccupancyThres(o.occupancy_threshold);
  const Vec3i lo = map.lo(), n = map.size();
  for (int z = 0; z < n.z(); ++z) {
    for (int y = 0; y < n.y(); ++y) {
      for (int x = 0; x < n.x(); ++x) {
        const Vec3i k = lo + Vec3i(x, y, z);
        const VoxelState s = map.StateAt(k);
        if (s == VoxelState::kUnknown) continue;
        const Vec3 c = map.CenterOf(k);
        octomap::OcTreeKey key;
        if (!tree->coordToKeyChecked(octomap::point3d(c.x(), c.y(), c.z()), key)) {
          throw std::runtime_error(fmt::format(
              "octomap: voxel at ({:.2f}, {:.2f}, {:.2f}) m is beyond an OcTree's range", c.x(),
              c.y(), c.z()));
        }
        float l = map.LogOddsAt(k);
        if (max_likelihood) {
          l = s == VoxelState::kOccupied ? tree->getClampingThresMaxLog()
                                         : tree->getClampingThresMinLog();
        }
        tree->setNodeValue(key, l, true);
      }
    }
    // A completed pair of layers closes 2 x 2 x 2 blocks: prune to keep memory bounded.
    if (((lo.z() + z) & 1) != 0) tree->prune();
  }
  tree->updateInnerOccupancy();
  tree->prune();
  return tree;
}

std::unique_ptr<octomap::OcTree> ReadTree(const std::string& path) {
  const std::string ext = Extension(path);
  if (ext != ".bt" && ext != ".ot") {
    Fail(path, fmt::format("unknown OctoMap extension '{}' (expected .bt or .ot)", ext));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) Fail(path, "cannot open file");
  std::string first;
  std::getline(in, first);
  if (!first.empty() && first.back() == '\r') first.pop_back();
  in.clear();
  in.seekg(0);
  if (ext == ".bt") {
    if (first.rfind(kBinaryHeader, 0) != 0) {
      Fail(path,
           fmt::format("not an OctoMap binary file (first line should be '{}')", kBinaryHeader));
    }
    auto tree = std::make_unique<octomap::OcTree>(0.1);
    bool ok;
    {
      QuietOctomap quiet;
      ok = tree->readBinary(in);
    }
    if (!ok || in.bad()) Fail(path, "corrupt OctoMap binary file");
    return tree;
  }
  if (first.rfind(kFullHeader, 0) != 0) {
    Fail(path, fmt::format("not an OctoMap file (first line should be '{}')", kFullHeader));
  }
  std::unique_ptr<octomap::AbstractOcTree> abstract;
  {
    QuietOctomap quiet;
    abstract.reset(octomap::AbstractOcTree::read(in));
  }
  if (!abstract) Fail(path, "corrupt OctoMap file");
  auto* tree = dynamic_cast<octomap::OcTree*>(abstract.get());
  if (tree == nullptr) {
    Fail(path, fmt::format("holds a {}, expected an OcTree", abstract->getTreeType()));
  }
  abstract.release();
  return std::unique_ptr<octomap::OcTree>(tree);
}

}  // namespace

std::unique_ptr<octomap::OcTree> ToOcTree(const VoxelMap& map) { return BuildTree(map, false); }

int64_t CopyOcTree(const octomap::OcTree& tree, VoxelMap* map) {
  const double res = map->resolution();
  if (std::abs(tree.getResolution() - res) > 1e-6 * res) {
    throw std::invalid_argument(fmt::format("octomap: resolution {} m differs from the map's {} m",
                                            tree.getResolution(), res));
  }
  const Vec3i map_lo = map->lo(), map_hi = map->lo() + map->size();
  int64_t count = 0;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    const double size = it.getSize();
    const int n = std::max(1, static_cast<int>(std::lround(size / res)));
    const octomap::point3d c = it.getCoordinate();
    const Vec3 first = Vec3(c.x(), c.y(), c.z()) - Vec3::Constant(0.5 * size - 0.5 * res);
    const Vec3i k0 = map->IndexOf(first);
    const Vec3i a = k0.cwiseMax(map_lo), b = (k0 + Vec3i::Constant(n)).cwiseMin(map_hi);
    const float l = it->getLogOdds();
    for (int z = a.z(); z < b.z(); ++z)
      for (int y = a.y(); y < b.y(); ++y)
        for (int x = a.x(); x < b.x(); ++x) {
          map->SetLogOdds(Vec3i(x, y, z), l);
          ++count;
        }
  }
  return count;
}

void SaveOctomap(const VoxelMap& map, const std::string& path) {
  const std::string ext = Extension(path);
  if (ext != ".bt" && ext != ".ot") {
    Fail(path, fmt::format("unknown OctoMap extension '{}' (expected .bt or .ot)", ext));
  }
  const bool binary = ext == ".bt";
  const std::unique_ptr<octomap::OcTree> tree = BuildTree(map, binary);
  std::ostringstream os(std::ios::binary);
  bool ok;
  {
    QuietOctomap quiet;
    ok = binary ? tree->writeBinaryConst(os) : tree->write(os);
  }
  if (!ok) Fail(path, "OctoMap could not serialise the map");
  const std::string tmp = fmt::format("{}.tmp{}", path, static_cast<long>(::getpid()));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) Fail(path, "cannot open for writing");
    const std::string data = os.str();
    out.write(data.data(), static_cast<std::streamsize>(data.size()));
    out.close();
    if (!out) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      Fail(path, "write failed");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    Fail(path, fmt::format("cannot rename the temporary file into place: {}", ec.message()));
  }
}

VoxelMap LoadOctomap(const std::string& path, const VoxelMapOptions& base) {
  std::unique_ptr<octomap::OcTree> tree = ReadTree(path);
  if (tree->size() == 0) Fail(path, "holds an empty OcTree");
  double x0, y0, z0, x1, y1, z1;
  tree->getMetricMin(x0, y0, z0);
  tree->getMetricMax(x1, y1, z1);
  VoxelMapOptions o = base;
  o.resolution_m = tree->getResolution();
  const Vec3 half = Vec3::Constant(0.5 * o.resolution_m);
  try {
    VoxelMap map(Vec3(x0, y0, z0) + half, Vec3(x1, y1, z1) - half, o);
    CopyOcTree(*tree, &map);
    return map;
  } catch (const std::invalid_argument& e) {
    Fail(path, e.what());
  }
}

int64_t LoadOctomapInto(const std::string& path, VoxelMap* map) {
  std::unique_ptr<octomap::OcTree> tree = ReadTree(path);
  try {
    return CopyOcTree(*tree, map);
  } catch (const std::invalid_argument& e) {
    Fail(path, e.what());
  }
}

}  // namespace asip
