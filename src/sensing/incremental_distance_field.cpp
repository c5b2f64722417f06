// The incremental signed distance field (see incremental_distance_field.h).
#include "sensing/incremental_distance_field.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace asip {
namespace {

// The search's slack: twice the largest distance from a voxel centre to a segment crossing the
// voxel (sqrt(3)/2), with room for the single-precision rounding of the test [voxels].
constexpr float kSlack = 1.7320508f + 1e-3f;

int Norm2(int dx, int dy, int dz) { return dx * dx + dy * dy + dz * dz; }

}  // namespace

bool IncrementalDistanceField::Occupied(const VoxelMap& map, const Vec3i& index) const {
  const VoxelState s = map.StateAt(index);
  return s == VoxelState::kOccupied ||
         (s == VoxelState::kUnknown && unknown_ == UnknownAs::kOccupied);
}

void IncrementalDistanceField::Update(const VoxelMap& map) {
  flipped_.clear();
  rebuilt_ = false;
  changes_.clear();
  const bool same_grid =
      map_ == &map && lo_ == map.lo() && n_ == map.size() && res_ == map.resolution();
  if (!same_grid || !map.ChangesSince(read_, &changes_)) {
    Rebuild(map);
    return;
  }
  read_ = map.change_count();
  for (const Vec3i& k : changes_) {
    const Vec3i c = k - lo_;
    const Cell v{c.x(), c.y(), c.z()};
    const uint8_t now = Occupied(map, k) ? 1 : 0;
    if (occ_[Linear(v)] == now) continue;  // flipped back, or listed twice
    Flip(v);
    flipped_.push_back(k);
    ++flip_count_;
  }
}

void IncrementalDistanceField::Rebuild(const VoxelMap& map) {
  map_ = &map;
  read_ = map.change_count();
  rebuilt_ = true;
  ++full_updates_;
  res_ = map.resolution();
  lo_ = map.lo();
  n_ = map.size();
  max_distance_ = static_cast<float>(n_.cast<double>().norm() * res_);  // as stored
  const size_t count = static_cast<size_t>(n_.x()) * n_.y() * n_.z();
  occ_.resize(count);
  size_t i = 0;
  for (int z = 0; z < n_.z(); ++z) {
    for (int y = 0; y < n_.y(); ++y) {
      for (int x = 0; x < n_.x(); ++x, ++i) occ_[i] = Occupied(map, lo_ + Vec3i(x, y, z));
    }
  }
  std::vector<float> out, in;
  SquaredEdt(occ_, n_, &out, &scratch_);
  box_site_.resize(count);
  for (size_t j = 0; j < count; ++j) box_site_[j] = !occ_[j];
  SquaredEdt(box_site_, n_, &in, &scratch_);
  sq_.resize(count);
  dist_.resize(count);
  for (size_t j = 0; j < count; ++j) Store(j, occ_[j] ? in[j] : out[j]);
  seen_.assign(count, 0);
  stamp_ = 0;
}

void IncrementalDistanceField::Store(size_t li, float sq) {
  sq_[li] = sq;
  const float cap = static_cast<float>(max_distance_);
  // The expression of DistanceField::Update, so that both give the same floats.
  const float d = occ_[li] ? -std::sqrt(sq) * static_cast<float>(res_)
                           : std::sqrt(sq) * static_cast<float>(res_);
  dist_[li] = std::clamp(d, -cap, cap);
}

template <typename Visit>
void IncrementalDistanceField::Search(const Cell& from, uint8_t site_occ, Visit&& visit) {
  if (++stamp_ == 0) {  // wrapped: clear the stamps
    std::fill(seen_.begin(), seen_.end(), 0);
    stamp_ = 1;
  }
  queue_.clear();
  queue_.push_back(from);
  seen_[Linear(from)] = stamp_;
  static const int kSteps[6][3] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                   {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
  for (size_t head = 0; head < queue_.size(); ++head) {
    const Cell p = queue_[head];
    const size_t li = Linear(p);
    const int r2 = Norm2(p.x - from.x, p.y - from.y, p.z - from.z);
    if (std::sqrt(static_cast<float>(r2)) - std::sqrt(Sq(li, site_occ)) > kSlack) continue;
    visit(p, li, r2);
    for (const auto& s : kSteps) {
      const Cell q{p.x + s[0], p.y + s[1], p.z + s[2]};
      if (q.x < 0 || q.y < 0 || q.z < 0 || q.x >= n_.x() || q.y >= n_.y() || q.z >= n_.z()) {
        continue;
      }
      uint32_t& seen = seen_[Linear(q)];
      if (seen == stamp_) continue;
      seen = stamp_;
      queue_.push_back(q);
    }
  }
}

void IncrementalDistanceField::Flip(const Cell& v) {
  const size_t lv = Linear(v);
  const uint8_t before = occ_[lv], after = !before;
  // v leaves the sites of the EDT of `before`: the voxels it was nearest to need new values.
  std::vector<Cell> region;
  Search(v, before, [&](const Cell& p, size_t li, int r2) {
    if (occ_[li] != before && li != lv && sq_[li] == static_cast<float>(r2)) region.push_back(p);
  });
  // v joins the sites of the EDT of `after`: its cell gets the distance to v.
  Search(v, after, [&](const Cell&, size_t li, int r2) {
    if (li != lv && occ_[li] != after && static_cast<float>(r2) < sq_[li]) {
      Store(li, static_cast<float>(r2));
    }
  });
  // The old distances of the region are lower bounds of its new ones; v's own is 1 at least.
  float old_max = 1.0f;
  for (const Cell& c : region) old_max = std::max(old_max, sq_[Linear(c)]);
  occ_[lv] = after;
  region.push_back(v);
  Recompute(region, before, old_max);
}

void IncrementalDistanceField::Recompute(const std::vector<Cell>& region, uint8_t site_occ,
                                         float old_max) {
  Cell lo = region.front(), hi = region.front();
  for (const Cell& c : region) {
    lo = {std::min(lo.x, c.x), std::min(lo.y, c.y), std::min(lo.z, c.z)};
    hi = {std::max(hi.x, c.x), std::max(hi.y, c.y), std::max(hi.z, c.z)};
  }
  // The region's largest old distance, a lower bound of its new ones, is where M starts.
  int m = static_cast<int>(std::ceil(std::sqrt(old_max)));
  while (true) {
    const Cell b0{std::max(lo.x - m, 0), std::max(lo.y - m, 0), std::max(lo.z - m, 0)};
    const Cell b1{std::min(hi.x + m, n_.x() - 1), std::min(hi.y + m, n_.y() - 1),
                  std::min(hi.z + m, n_.z() - 1)};
    const Vec3i nb(b1.x - b0.x + 1, b1.y - b0.y + 1, b1.z - b0.z + 1);
    box_site_.resize(static_cast<size_t>(nb.x()) * nb.y() * nb.z());
    size_t i = 0;
    for (int z = b0.z; z <= b1.z; ++z) {
      for (int y = b0.y; y <= b1.y; ++y) {
        const size_t row = Linear(Cell{b0.x, y, z});
        for (int x = 0; x < nb.x(); ++x, ++i) box_site_[i] = occ_[row + x] == site_occ;
      }
    }
    SquaredEdt(box_site_, nb, &box_sq_, &scratch_);
    const bool whole = nb == n_;
    const float bound = static_cast<float>(m) * static_cast<float>(m);
    auto local = [&](const Cell& c) {
      return static_cast<size_t>(c.x - b0.x) +
             static_cast<size_t>(nb.x()) *
                 ((c.y - b0.y) + static_cast<size_t>(nb.y()) * (c.z - b0.z));
    };
    bool exact = true;
    for (const Cell& c : region) exact = exact && (whole || box_sq_[local(c)] <= bound);
    if (exact) {
      for (const Cell& c : region) Store(Linear(c), box_sq_[local(c)]);
      return;
    }
    m *= 2;
  }
}

}  // namespace asip
