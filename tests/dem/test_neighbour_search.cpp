// The Verlet neighbour list: its candidates always include every pair whose bounding circles overlap (the
// invariant the contact search relies on), in increasing j, and it rebuilds exactly when a centre has moved by
// half the skin.
#include "cosim/dem/neighbour_search.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <set>
#include <utility>
#include <vector>

namespace cosim::dem {
namespace {

using Vec2 = Eigen::Vector2d;

struct Lcg {  // 64-bit LCG (Knuth's MMIX constants), value in [0, 1)
  std::uint64_t state;
  double operator()() {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) * 0x1.0p-53;
  }
};

std::set<std::pair<int, int>> listed(const NeighbourList& list, std::size_t n) {
  std::set<std::pair<int, int>> pairs;
  for (std::size_t i = 0; i < n; ++i) {
    int last = static_cast<int>(i);
    list.for_each_candidate_above(static_cast<std::int32_t>(i), [&](std::int32_t j) {
      EXPECT_GT(j, last) << "candidates of " << i << " not increasing";
      last = j;
      pairs.insert({static_cast<int>(i), j});
    });
  }
  return pairs;
}

TEST(NeighbourList, CoversEveryOverlappingPairWhileCentresMoveLessThanHalfTheSkin) {
  Lcg uniform{7};
  const std::size_t n = 400;
  std::vector<Vec2> centres(n), heading(n);
  std::vector<double> radii(n);
  for (std::size_t i = 0; i < n; ++i) {
    centres[i] = Vec2(uniform(), uniform());
    heading[i] = Vec2(2 * uniform() - 1, 2 * uniform() - 1).normalized();
    radii[i] = 0.02 + 0.01 * uniform();
  }
  const double skin = 0.006;
  NeighbourList list;
  std::int64_t builds = 0;
  for (int step = 0; step < 60; ++step) {
    list.update(centres, radii, skin);
    builds = list.build_count();
    const auto pairs = listed(list, n);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j) {
        const double reach = radii[i] + radii[j];
        if ((centres[i] - centres[j]).squaredNorm() < reach * reach) {
          EXPECT_TRUE(pairs.count({static_cast<int>(i), static_cast<int>(j)})) << "step " << step << ": " << i << ", " << j;
        }
      }
    // The slots passed with the notes number the listed pairs 0, 1, …, pair_count() − 1 in visiting order (the DEM
    // indexes its per-pair damping scales by them).
    std::size_t next_slot = 0;
    for (std::size_t i = 0; i < n; ++i)
      list.for_each_candidate_above_with_note(static_cast<std::int32_t>(i), [&](std::int32_t, std::uint8_t&, std::size_t slot) {
        EXPECT_EQ(slot, next_slot++);
      });
    EXPECT_EQ(next_slot, list.pair_count());
    // Straight lines at 0.1·skin per step (crossing paths): skin/2 is reached after 5 steps (6 with round-off).
    for (std::size_t i = 0; i < n; ++i) centres[i] += 0.1 * skin * heading[i];
  }
  EXPECT_GE(builds, 1 + 59 / 6);
  EXPECT_LE(builds, 1 + 59 / 5);
}

TEST(NeighbourList, RebuildsExactlyWhenACentreHasMovedHalfTheSkin) {
  std::vector<Vec2> centres{{0, 0}, {1, 0}, {0, 1}};  // binary-exact values: the comparisons below are exact
  const std::vector<double> radii{0.375, 0.375, 0.375};
  const double skin = 0.25;
  NeighbourList list;
  list.update(centres, radii, skin);
  EXPECT_EQ(list.build_count(), 1);
  EXPECT_EQ(list.pair_count(), 0u);  // 1 apart, reach 0.75 + skin 0.25 = 1: not listed (strict)
  centres[1].x() = 1.0 - 0.124;      // moved less than skin/2
  list.update(centres, radii, skin);
  EXPECT_EQ(list.build_count(), 1);
  centres[1].x() = 1.0 - 0.125;      // moved exactly skin/2
  list.update(centres, radii, skin);
  EXPECT_EQ(list.build_count(), 2);
  EXPECT_EQ(list.pair_count(), 1u);  // now 0.875 apart
  list.update(centres, radii, 0.3);  // a new skin always rebuilds
  EXPECT_EQ(list.build_count(), 3);
}

}  // namespace
}  // namespace cosim::dem
