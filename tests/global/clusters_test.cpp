// Remap, MergeOutlier and LocalReorder on hand-made tours whose clusters and merges are known.
#include "global/clusters.h"

#include <gtest/gtest.h>

#include <cmath>

namespace asip {
namespace {

// Viewpoints 0..9: segment A = {0..4} at columns 0..4 along x; segment B = {5..9}.
const std::vector<int> kSegment = {0, 0, 0, 0, 0, 1, 1, 1, 1, 1};
const std::vector<int> kColumn = {0, 1, 2, 3, 4, 0, 1, 2, 3, 4};
double Dist(int a, int b) {
  // Segment A along y = 0, segment B along y = 5, one metre per column.
  return std::hypot(kColumn[a] - kColumn[b], 5.0 * (kSegment[a] - kSegment[b]));
}

std::vector<std::vector<int>> Members(const std::vector<Cluster>& cs) {
  std::vector<std::vector<int>> out;
  for (const auto& c : cs) out.push_back(c.members);
  return out;
}

TEST(Remap, ConsecutiveSameSegmentViewpointsFormClusters) {
  const auto cs = Remap({0, 1, 5, 6, 2, 3, 4, 7, 8, 9}, kSegment);
  ASSERT_EQ(cs.size(), 4u);
  EXPECT_EQ(Members(cs), (std::vector<std::vector<int>>{{0, 1}, {5, 6}, {2, 3, 4}, {7, 8, 9}}));
  EXPECT_EQ(cs[1].segment, 1);
}

TEST(MergeOutlier, SmallClusterJoinsTheContiguousNeighbourOfItsSegment) {
  // Tour: A{0,1,2} B{5,6,7,8} A{3} B{9} A{4}. With tau = 2, {3} (column 3) joins {0,1,2}
  // (contiguous; it ties with {4} and the earlier cluster wins), after which B{5..8} and B{9}
  // become neighbours and join; then {4} joins A.
  const auto cs = Remap({0, 1, 2, 5, 6, 7, 8, 3, 9, 4}, kSegment);
  ASSERT_EQ(cs.size(), 5u);
  const auto merged = MergeOutlier(cs, 2, kColumn, Dist);
  EXPECT_EQ(Members(merged), (std::vector<std::vector<int>>{{0, 1, 2, 3, 4}, {5, 6, 7, 8, 9}}));
}

TEST(MergeOutlier, NonContiguousMergeIsRefused) {
  // A{0} then B{5..9} then A{2,3,4}: {0} and {2,3,4} leave column 1 out, so no merge.
  const auto cs = Remap({0, 5, 6, 7, 8, 9, 2, 3, 4}, kSegment);
  const auto merged = MergeOutlier(cs, 2, kColumn, Dist);
  EXPECT_EQ(Members(merged), Members(cs));
  // With column 1 present the run becomes contiguous and the outlier merges.
  const auto cs2 = Remap({0, 5, 6, 7, 8, 9, 1, 2, 3, 4}, kSegment);
  EXPECT_EQ(MergeOutlier(cs2, 2, kColumn, Dist).size(), 2u);
}

TEST(MergeOutlier, TauLoopMergesGrowingClusters) {
  // A{0,1} B{5,6,7,8,9} A{2,3,4}: tau 2 leaves {0,1}; tau 3 merges it.
  const auto cs = Remap({0, 1, 5, 6, 7, 8, 9, 2, 3, 4}, kSegment);
  EXPECT_EQ(MergeOutlier(cs, 2, kColumn, Dist).size(), 3u);
  const auto merged = MergeOutliers(cs, ClusterOptions{2, 3}, kColumn, Dist);
  EXPECT_EQ(merged.size(), 2u);
  EXPECT_EQ(merged[0].segment, 1);
}

TEST(LocalReorder, KeepsClusterOrderAndPassesTheEntry) {
  const auto cs = Remap({2, 0, 1, 7, 5, 6}, kSegment);
  std::vector<int> entries;
  std::vector<size_t> next_sizes;
  const auto out =
      LocalReorder(cs, [&](int entry, const std::vector<int>& m, const std::vector<int>& next) {
        entries.push_back(entry);
        next_sizes.push_back(next.size());
        std::vector<int> sorted = m;
        std::sort(sorted.begin(), sorted.end());
        return sorted;
      });
  EXPECT_EQ(Flatten(out), (std::vector<int>{0, 1, 2, 5, 6, 7}));
  EXPECT_EQ(entries, (std::vector<int>{-1, 2}));
  EXPECT_EQ(next_sizes, (std::vector<size_t>{3, 0}));  // the next cluster, none after the last
}

}  // namespace
}  // namespace asip
