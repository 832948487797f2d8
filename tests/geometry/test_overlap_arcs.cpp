// The overlap from remembered arcs (caps) against the full clip: the same polygon up to round-off when the caps
// are accepted, the full clip's very bits when they are not, and never a wrong overlap from wrong caps.
#include "cosim/geometry/intersection.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

namespace cosim::geometry {
namespace {

Polygon rectangle(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

struct Random {
  std::uint64_t seed;
  double operator()() {  // 64-bit LCG (Knuth's MMIX constants), value in [0, 1)
    seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(seed >> 11) * 0x1.0p-53;
  }
};

// A Sec. 5.1-like particle (5–9 corners on an ellipse 1.2 × 1 mm) about `centre`, turned by `turn`.
Polygon shape(Random& uniform, const Vec2& centre, double turn) {
  const int corners = 5 + static_cast<int>(uniform() * 5);
  const double phase = 2 * std::numbers::pi * uniform(), c = std::cos(turn), s = std::sin(turn);
  Polygon p;
  for (int k = 0; k < corners; ++k) {
    const double phi = phase + 2 * std::numbers::pi * k / corners;
    const Vec2 e(1.2e-3 * std::cos(phi), 1e-3 * std::sin(phi));
    p.push_back(centre + Vec2(c * e.x() - s * e.y(), s * e.x() + c * e.y()));
  }
  return p;
}

// b moved rigidly about `centre` by a DEM step's worth (≤ 2 µm, ≤ 2 mrad).
Polygon moved(const Polygon& b, const Vec2& centre, Random& uniform) {
  const double turn = 4e-3 * uniform() - 2e-3, c = std::cos(turn), s = std::sin(turn);
  const Vec2 shift(4e-6 * uniform() - 2e-6, 4e-6 * uniform() - 2e-6);
  Polygon out;
  for (const Vec2& v : b) {
    const Vec2 r = v - centre;
    out.push_back(centre + shift + Vec2(c * r.x() - s * r.y(), s * r.x() + c * r.y()));
  }
  return out;
}

void expect_same_bits(const OverlapMeasures& u, const OverlapMeasures& v, int trial) {
  EXPECT_EQ(u.area, v.area) << "trial " << trial;
  EXPECT_EQ(u.centroid, v.centroid) << "trial " << trial;
  EXPECT_EQ(u.first_outline_normal, v.first_outline_normal) << "trial " << trial;
  EXPECT_EQ(u.area_rate, v.area_rate) << "trial " << trial;
  EXPECT_EQ(u.crossing_count, v.crossing_count) << "trial " << trial;
}

// Round-off bound (docs/dem.md, "Overlap from the remembered arcs"): both forms compute each overlap vertex by the
// same Sutherland–Hodgman arithmetic, a crossing to within ≈ 4 ulps of the coordinates divided by the sine of the
// crossing angle; with coordinates ≤ X = 0.13 m and crossing angles sin θ ≥ 1e-3 a vertex differs by at most
// δ = 2·4·ε·X/1e-3 between the two forms. The area then differs by ≤ δ·perimeter, the normal sum (a sum of
// edge perps, telescoping to perp(q − p) between the crossings) by ≤ 4δ, the centroid by ≤ δ·(1 + perimeter·L/A)
// (L the polygon size) and dA/dt by ≤ 4δ·(|v| + |ω|·L) per edge.
TEST(OverlapArcs, AgreeWithTheFullClipOverDemSteps) {
  Random uniform{20261214};
  constexpr double kEps = std::numeric_limits<double>::epsilon();
  const double delta = 2 * 4 * kEps * 0.13 / 1e-3;
  const double size = 2.4e-3, perimeter = 2 * std::numbers::pi * 1.2e-3;
  int overlapping = 0, from_arcs = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    const Vec2 ca(0.03 + 0.06 * uniform(), 0.1 * uniform());
    const double direction = 2 * std::numbers::pi * uniform(), distance = 1.7e-3 + 0.6e-3 * uniform();
    const Vec2 cb = ca + distance * Vec2(std::cos(direction), std::sin(direction));
    const Polygon a = shape(uniform, ca, 2 * std::numbers::pi * uniform());
    Polygon b = shape(uniform, cb, 2 * std::numbers::pi * uniform());
    const RigidMotion first{ca, {0.2 * uniform() - 0.1, 0.2 * uniform() - 0.1}, 30 * uniform() - 15};
    const RigidMotion second{cb, {0.2 * uniform() - 0.1, 0.2 * uniform() - 0.1}, 30 * uniform() - 15};
    // The first evaluation of a contact has no arcs: it is the full clip, bit for bit.
    OverlapArcs arcs;
    const OverlapMeasures start = overlap_measures(a, b, first, second, arcs);
    expect_same_bits(start, overlap_measures(a, b, first, second), trial);
    EXPECT_FALSE(start.from_arcs);
    if (start.empty()) {
      EXPECT_EQ(arcs, OverlapArcs{}) << "trial " << trial;
      continue;
    }
    ++overlapping;
    // Ten steps of a persisting contact.
    for (int step = 0; step < 10; ++step) {
      b = moved(b, cb, uniform);
      const OverlapMeasures full = overlap_measures(a, b, first, second);
      const OverlapMeasures m = overlap_measures(a, b, first, second, arcs);
      if (!m.from_arcs) {
        expect_same_bits(m, full, trial);
        continue;
      }
      ++from_arcs;
      ASSERT_FALSE(full.empty()) << "trial " << trial;
      EXPECT_NEAR(m.area, full.area, delta * perimeter) << "trial " << trial;
      EXPECT_NEAR((m.centroid - full.centroid).norm(), 0.0, delta * (1 + perimeter * size / full.area))
          << "trial " << trial;
      EXPECT_NEAR((m.first_outline_normal - full.first_outline_normal).norm(), 0.0, 4 * delta) << "trial " << trial;
      const double speed = 0.15 + 15 * size;
      EXPECT_NEAR(m.area_rate, full.area_rate, 4 * delta * speed * 2 * static_cast<double>(a.size() + b.size()))
          << "trial " << trial;
      EXPECT_EQ(m.crossing_count, full.crossing_count) << "trial " << trial;
    }
  }
  EXPECT_GT(overlapping, 300);
  // Coverage, not speed: these contacts are deeper than a packing's (up to 4 crossings, runs of several edges), so
  // the arcs are rejected more often; the packing's rate is in docs/performance.md.
  EXPECT_GT(from_arcs, 5 * overlapping);
}

// Arcs of another pair, or of nothing: either rejected (then the full clip's bits) or provably right.
TEST(OverlapArcs, WrongArcsNeverGiveAWrongOverlap) {
  Random uniform{4242};
  int accepted = 0, rejected = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Vec2 ca(0.05, 0.05);
    const double direction = 2 * std::numbers::pi * uniform(), distance = 1.2e-3 + 1.2e-3 * uniform();
    const Vec2 cb = ca + distance * Vec2(std::cos(direction), std::sin(direction));
    const Polygon a = shape(uniform, ca, uniform()), b = shape(uniform, cb, uniform());
    OverlapArcs arcs{static_cast<std::uint8_t>(uniform() * 10), static_cast<std::uint8_t>(uniform() * 11),
                     static_cast<std::uint8_t>(uniform() * 10), static_cast<std::uint8_t>(uniform() * 11)};
    const RigidMotion still{};
    const OverlapMeasures full = overlap_measures(a, b, still, still);
    const OverlapMeasures m = overlap_measures(a, b, still, still, arcs);
    if (!m.from_arcs) {
      ++rejected;
      expect_same_bits(m, full, trial);
      continue;
    }
    ++accepted;
    EXPECT_NEAR(m.area, full.area, 1e-12 * full.area) << "trial " << trial;
    EXPECT_EQ(m.crossing_count, full.crossing_count) << "trial " << trial;
  }
  EXPECT_GT(rejected, 100);
  EXPECT_GT(accepted, 10);
}

// A cap that misses part of the overlap is rejected: a square a and a square b overlapping over a's whole top
// edge; the remembered cap of a is its bottom-left corner (vertices 3, 0, 1), so KA ∩ b touches KA's chord.
TEST(OverlapArcs, CapMissingPartOfTheOverlapIsRejected) {
  const Polygon a = rectangle(0, 0, 1, 1), b = rectangle(-0.5, 0.8, 1.5, 2);
  OverlapArcs arcs{3, 3, 0, 4};
  const OverlapMeasures m = overlap_measures(a, b, {}, {}, arcs);
  EXPECT_FALSE(m.from_arcs);
  EXPECT_NEAR(m.area, 0.2, 1e-15);
  // The arcs are now those of this overlap: a's run is its top edge (widened to 4 vertices = all of a), b's its
  // bottom edge (widened to all of b); the next evaluation takes them and gives the same square strip.
  EXPECT_EQ(arcs, (OverlapArcs{0, 4, 0, 4}));
  const OverlapMeasures again = overlap_measures(a, b, {}, {}, arcs);
  EXPECT_TRUE(again.from_arcs);
  EXPECT_NEAR(again.area, 0.2, 1e-15);
}

// A vertex of a triangle b poking 0.1 into the face of a big heptagon-like polygon a: the caps are a's face
// widened by one vertex on each side (4 of 8) and b's two edges at the vertex (3 of 3 = all of b).
TEST(OverlapArcs, VertexIntoFaceCaps) {
  Polygon a;
  for (int k = 0; k < 8; ++k) {
    const double phi = 2 * std::numbers::pi * (k + 0.5) / 8;
    a.push_back(Vec2(std::cos(phi), std::sin(phi)) / std::cos(std::numbers::pi / 8));  // face k at distance 1
  }
  const Polygon b = {{0.9, 0.0}, {1.9, -0.5}, {1.9, 0.5}};  // its vertex (0.9, 0) is 0.1 inside face 7 (x = 1)
  OverlapArcs arcs;
  const OverlapMeasures first = overlap_measures(a, b, {}, {}, arcs);
  EXPECT_NEAR(first.area, 0.1 * 0.1 / 2, 1e-15);  // a triangle of height 0.1 and base 0.1 (slopes ±1/2)
  EXPECT_EQ(arcs, (OverlapArcs{6, 4, 0, 3}));
  const OverlapMeasures next = overlap_measures(a, b, {}, {}, arcs);
  EXPECT_TRUE(next.from_arcs);
  EXPECT_NEAR(next.area, 0.005, 1e-15);
  EXPECT_NEAR((next.centroid - Vec2(1.0 - 0.1 / 3, 0.0)).norm(), 0.0, 1e-15);
}

// A separating edge proves an empty overlap: two squares 0.1 apart are separated by a's right edge (index 1 of a,
// i.e. 4 + 1) and b's left edge (index 3 of b); overlapping or exactly touching squares have none (the margin).
TEST(SeparatingEdge, ProvesAnEmptyOverlapAndNeverAClosedGap) {
  const Polygon a = rectangle(0, 0, 1, 1), apart = rectangle(1.1, 0, 2, 1), touching = rectangle(1, 0, 2, 1);
  EXPECT_EQ(separating_edge(a, apart), 3u);  // b's edges first: b's left edge x = 1.1, all of a outside it
  EXPECT_TRUE(separated_by_edge(a, apart, 4 + 1));
  EXPECT_FALSE(separated_by_edge(a, apart, 0));
  EXPECT_FALSE(separated_by_edge(a, apart, 8));  // out of range
  EXPECT_EQ(separating_edge(a, touching), 8u);
  EXPECT_EQ(separating_edge(a, rectangle(0.5, 0.5, 2, 2)), 8u);
  // Random near pairs: whenever an edge separates, the full clip's overlap is empty.
  Random uniform{777};
  int separated = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Vec2 ca(0.05, 0.05);
    const double direction = 2 * std::numbers::pi * uniform(), distance = 1.8e-3 + 0.8e-3 * uniform();
    const Polygon p = shape(uniform, ca, uniform());
    const Polygon q = shape(uniform, ca + distance * Vec2(std::cos(direction), std::sin(direction)), uniform());
    const std::size_t e = separating_edge(p, q);
    if (e == p.size() + q.size()) continue;
    ++separated;
    EXPECT_TRUE(overlap_measures(p, q, {}, {}).empty()) << "trial " << trial;
  }
  EXPECT_GT(separated, 200);
}

}  // namespace
}  // namespace cosim::geometry
