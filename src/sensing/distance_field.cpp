// Local Euclidean signed distance field (see distance_field.h).
#include "sensing/distance_field.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace asip {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

void DistanceTransform1d(const double* f, int n, double* d, int* v, double* z) {
  // Lower envelope of the parabolas rooted at the finite samples.
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (f[q] == kInf) continue;
    if (k < 0) {
      k = 0;
      v[0] = q;
      z[0] = -kInf;
      z[1] = kInf;
      continue;
    }
    double s;
    while (true) {
      const int p = v[k];
      s = ((f[q] + static_cast<double>(q) * q) - (f[p] + static_cast<double>(p) * p)) /
          (2.0 * (q - p));
      if (s <= z[k]) {
        --k;  // z[0] = -inf ends the loop
        continue;
      }
      break;
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = kInf;
  }
  if (k < 0) {
    std::fill(d, d + n, kInf);
    return;
  }
  int j = 0;
  for (int q = 0; q < n; ++q) {
    while (z[j + 1] < q) ++j;
    const double dq = q - v[j];
    d[q] = dq * dq + f[v[j]];
  }
}

DistanceField::DistanceField(const DistanceFieldOptions& options) : options_(options) {}

void SquaredEdt(const std::vector<uint8_t>& site, const Vec3i& n, std::vector<float>* sq,
                EdtScratch* scratch) {
  const int nx = n.x(), ny = n.y(), nz = n.z();
  const int longest = std::max({nx, ny, nz});
  std::vector<double>& f = scratch->f;
  std::vector<double>& d = scratch->d;
  f.resize(longest);
  d.resize(longest);
  scratch->z.resize(longest + 1);
  scratch->v.resize(longest);
  std::vector<float>& g = *sq;
  g.resize(site.size());
  const float inf = std::numeric_limits<float>::infinity();
  // Along x the input is binary, so the squared distance to the nearest site on the row comes
  // from one sweep each way; the parabola envelopes are needed from the second axis on.
  for (size_t row = 0; row < site.size(); row += nx) {
    const uint8_t* s = site.data() + row;
    float* out = g.data() + row;
    int last = -1;
    for (int q = 0; q < nx; ++q) {
      if (s[q]) last = q;
      out[q] = last < 0 ? inf : static_cast<float>(q - last);
    }
    last = -1;
    for (int q = nx - 1; q >= 0; --q) {
      if (s[q]) last = q;
      if (last >= 0) out[q] = std::min(out[q], static_cast<float>(last - q));
      out[q] *= out[q];
    }
  }
  auto pass = [&](int len, size_t stride, int count_a, size_t stride_a, int count_b,
                  size_t stride_b) {
    for (int b = 0; b < count_b; ++b) {
      for (int a = 0; a < count_a; ++a) {
        const size_t base = a * stride_a + b * stride_b;
        for (int q = 0; q < len; ++q) f[q] = g[base + q * stride];
        DistanceTransform1d(f.data(), len, d.data(), scratch->v.data(), scratch->z.data());
        for (int q = 0; q < len; ++q) g[base + q * stride] = static_cast<float>(d[q]);
      }
    }
  };
  const size_t sx = 1, sy = nx, sz = static_cast<size_t>(nx) * ny;
  pass(ny, sy, nx, sx, nz, sz);
  pass(nz, sz, nx, sx, ny, sy);
}

void DistanceField::Update(const VoxelMap& map, const Vec3& centre) {
  res_ = map.resolution();
  const Vec3i half = (options_.half_extent_m / res_).array().round().cast<int>().max(0);
  lo_ = map.IndexOf(centre) - half;
  n_ = 2 * half + Vec3i::Ones();
  max_distance_ = static_cast<float>(n_.cast<double>().norm() * res_);  // as stored
  const size_t count = static_cast<size_t>(n_.x()) * n_.y() * n_.z();
  std::vector<uint8_t>& occupied = occupied_;
  std::vector<uint8_t>& free = free_;
  occupied.resize(count);
  free.resize(count);
  size_t i = 0;
  const bool unknown_occ = options_.unknown == UnknownAs::kOccupied;
  for (int z = 0; z < n_.z(); ++z) {
    for (int y = 0; y < n_.y(); ++y) {
      for (int x = 0; x < n_.x(); ++x, ++i) {
        const Vec3i k = lo_ + Vec3i(x, y, z);
        bool occ;
        if (!map.Contains(k)) {
          occ = options_.outside_map_occupied;
        } else {
          const VoxelState s = map.StateAt(k);
          occ = s == VoxelState::kOccupied || (s == VoxelState::kUnknown && unknown_occ);
        }
        occupied[i] = occ;
        free[i] = !occ;
      }
    }
  }
  std::vector<float>& out = g_;
  std::vector<float>& in = in_;
  SquaredEdt(occupied, n_, &out, &scratch_);
  SquaredEdt(free, n_, &in, &scratch_);
  dist_.resize(count);
  const float cap = static_cast<float>(max_distance_);
  for (size_t j = 0; j < count; ++j) {
    const float d = occupied[j] ? -std::sqrt(in[j]) * static_cast<float>(res_)
                                : std::sqrt(out[j]) * static_cast<float>(res_);
    dist_[j] = std::clamp(d, -cap, cap);
  }
}

double DistanceField::DistanceAt(const Vec3i& index) const {
  const Vec3i c = index - lo_;
  if ((c.array() < 0).any() || (c.array() >= n_.array()).any()) return max_distance_;
  return At(c.x(), c.y(), c.z());
}

bool DistanceField::InWindow(const Vec3& p) const {
  if (dist_.empty()) return false;
  const Vec3 u = p / res_ - Vec3::Constant(0.5) - lo_.cast<double>();
  return (u.array() >= 0.0).all() &&
         (u.array() <= (n_ - Vec3i::Ones()).cast<double>().array()).all();
}

double DistanceField::Distance(const Vec3& p) const { return Distance(p, nullptr); }

double DistanceField::Distance(const Vec3& p, Vec3* gradient) const {
  if (gradient) gradient->setZero();
  if (!InWindow(p)) return max_distance_;
  const Vec3 u = p / res_ - Vec3::Constant(0.5) - lo_.cast<double>();
  return Trilinear(
      u, n_, res_, [this](int x, int y, int z) { return At(x, y, z); }, gradient);
}

}  // namespace asip
