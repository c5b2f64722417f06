// Skeletons of binary masks and their polylines (see crack_detector.h).
#include <algorithm>
#include <cmath>
#include <deque>
#include <opencv2/imgproc.hpp>

#include "inspect/crack_detector.h"

namespace asip {
namespace {

// One Zhang-Suen sub-iteration; returns whether a pixel was removed.
bool ThinPass(std::vector<uint8_t>& im, int w, int h, int pass) {
  std::vector<size_t> remove;
  for (int y = 1; y + 1 < h; ++y) {
    for (int x = 1; x + 1 < w; ++x) {
      const size_t i = static_cast<size_t>(y) * w + x;
      if (!im[i]) continue;
      // Neighbours p2..p9 clockwise from north.
      const uint8_t p[8] = {im[i - w] != 0, im[i - w + 1] != 0, im[i + 1] != 0, im[i + w + 1] != 0,
                            im[i + w] != 0, im[i + w - 1] != 0, im[i - 1] != 0, im[i - w - 1] != 0};
      int b = 0, a = 0;
      for (int k = 0; k < 8; ++k) {
        b += p[k];
        a += (!p[k] && p[(k + 1) % 8]);
      }
      if (b < 2 || b > 6 || a != 1) continue;
      const bool c1 = pass == 0 ? !(p[0] && p[2] && p[4]) : !(p[0] && p[2] && p[6]);
      const bool c2 = pass == 0 ? !(p[2] && p[4] && p[6]) : !(p[0] && p[4] && p[6]);
      if (c1 && c2) remove.push_back(i);
    }
  }
  for (size_t i : remove) im[i] = 0;
  return !remove.empty();
}

// Breadth-first distances (8-neighbour steps) over set pixels from `start`; returns the
// farthest pixel and fills parent (for the path back) and the visited list.
size_t FarthestFrom(const std::vector<uint8_t>& im, int w, int h, size_t start,
                    std::vector<int64_t>& parent, std::vector<size_t>& visited) {
  for (size_t v : visited) parent[v] = -2;
  visited.clear();
  std::deque<size_t> queue{start};
  parent[start] = -1;
  visited.push_back(start);
  size_t last = start;
  while (!queue.empty()) {
    const size_t i = queue.front();
    queue.pop_front();
    last = i;
    const int x = static_cast<int>(i % w), y = static_cast<int>(i / w);
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const int nx = x + dx, ny = y + dy;
        if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
        const size_t j = static_cast<size_t>(ny) * w + nx;
        if (!im[j] || parent[j] != -2) continue;
        parent[j] = static_cast<int64_t>(i);
        visited.push_back(j);
        queue.push_back(j);
      }
    }
  }
  return last;
}

double PathLength(const std::vector<Vec2>& p) {
  double len = 0.0;
  for (size_t i = 1; i < p.size(); ++i) len += (p[i] - p[i - 1]).norm();
  return len;
}

std::vector<Vec2> Simplify(const std::vector<Vec2>& path, double tol) {
  if (tol <= 0 || path.size() < 3) return path;
  std::vector<cv::Point2f> in, out;
  for (const Vec2& p : path) in.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()));
  cv::approxPolyDP(in, out, tol, false);
  std::vector<Vec2> res;
  for (const cv::Point2f& p : out) res.emplace_back(p.x, p.y);
  return res;
}

}  // namespace

void ThinBinary(std::vector<uint8_t>* image, int width, int height) {
  while (ThinPass(*image, width, height, 0) | ThinPass(*image, width, height, 1)) {
  }
}

std::vector<std::vector<Vec2>> SkeletonPolylines(std::vector<uint8_t> im, int w, int h,
                                                 double min_length_px, double simplify_px) {
  std::vector<std::vector<Vec2>> out;
  std::vector<int64_t> parent(im.size(), -2);
  std::vector<size_t> visited;
  for (size_t s = 0; s < im.size(); ++s) {
    // Each piece: its longest path while long enough, then the longest of what remains.
    while (im[s]) {
      const size_t a = FarthestFrom(im, w, h, s, parent, visited);
      const size_t b = FarthestFrom(im, w, h, a, parent, visited);
      std::vector<Vec2> path;
      for (int64_t i = static_cast<int64_t>(b); i >= 0; i = parent[i]) {
        path.emplace_back(i % w + 0.5, i / w + 0.5);
      }
      const std::vector<size_t> piece = visited;
      if (PathLength(path) < min_length_px) {
        for (size_t i : piece) im[i] = 0;  // nothing left in this piece is long enough
        continue;
      }
      for (const Vec2& p : path) {
        im[static_cast<size_t>(p.y()) * w + static_cast<size_t>(p.x())] = 0;
      }
      out.push_back(Simplify(path, simplify_px));
    }
  }
  return out;
}

}  // namespace asip
