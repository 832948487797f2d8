#include "core_placement.hpp"

#include "cosim/fluid/mesh/boundary_distance.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <vector>

namespace cosim::fluid {
namespace {

using geometry::Vec2;

std::string point(const Vec2& p) {
  char text[64];
  std::snprintf(text, sizeof text, "(%.6g, %.6g) m", p.x(), p.y());
  return text;
}

std::string length(double metres) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g m", metres);
  return text;
}

/// The closest approach the fluid meshes, said in a message.
std::string resolved(double min_gap) {
  char text[160];
  std::snprintf(text, sizeof text, "a gap under %.3g m, %.3g of the box's larger side, is not meshed", min_gap,
                kMinCoreGapFraction);
  return text;
}

/// Where segments a0–a1 and b0–b1 cross (their interiors or ends), if they do.
std::optional<Vec2> crossing(const Vec2& a0, const Vec2& a1, const Vec2& b0, const Vec2& b1) {
  const Vec2 r = a1 - a0, s = b1 - b0;
  const double denominator = geometry::cross(r, s);
  if (denominator == 0.0) return std::nullopt;  // parallel: a shared stretch also shows as a zero gap
  const double t = geometry::cross(b0 - a0, s) / denominator, u = geometry::cross(b0 - a0, r) / denominator;
  if (t < 0.0 || t > 1.0 || u < 0.0 || u > 1.0) return std::nullopt;
  return a0 + t * r;
}

/// The closest pair of points of two disjoint polygons: a vertex of one and a point on an edge of the other.
struct Closest {
  double gap;
  Vec2 where;  ///< the vertex
};
Closest closest_vertex_to_edges(const geometry::Polygon& vertices, const geometry::Polygon& edges, Closest best) {
  for (const Vec2& v : vertices)
    for (std::size_t e = 0; e < edges.size(); ++e) {
      const double d = distance_to_segment(v, edges[e], edges[(e + 1) % edges.size()]);
      if (d < best.gap) best = {d, v};
    }
  return best;
}

bool boxes_within(const geometry::Box& a, const geometry::Box& b, double margin) {
  return a.lo.x() <= b.hi.x() + margin && b.lo.x() <= a.hi.x() + margin && a.lo.y() <= b.hi.y() + margin &&
         b.lo.y() <= a.hi.y() + margin;
}

std::optional<std::string> pair_problem(const std::string& noun, std::size_t i, const geometry::Polygon& a,
                                        std::size_t j, const geometry::Polygon& b, double min_gap) {
  const auto name = [&](std::size_t k) { return noun + " " + std::to_string(k); };
  const std::string cores = noun + "s " + std::to_string(j) + " and " + std::to_string(i);
  for (std::size_t e = 0; e < a.size(); ++e)
    for (std::size_t f = 0; f < b.size(); ++f)
      if (const auto x = crossing(a[e], a[(e + 1) % a.size()], b[f], b[(f + 1) % b.size()]))
        return cores + " overlap: edge " + std::to_string(f) + " of " + name(j) + " crosses edge " +
               std::to_string(e) + " of " + name(i) + " at " + point(*x);
  if (geometry::contains(b, a.front())) return name(i) + " lies inside " + name(j);
  if (geometry::contains(a, b.front())) return name(j) + " lies inside " + name(i);
  const Closest c = closest_vertex_to_edges(b, a, closest_vertex_to_edges(a, b, {min_gap, Vec2::Zero()}));
  if (c.gap < min_gap)
    return cores + " are " + length(c.gap) + " apart at " + point(c.where) + ": they touch (" + resolved(min_gap) + ")";
  return std::nullopt;
}

std::optional<std::string> wall_problem(const std::string& noun, std::size_t i, const geometry::Polygon& core,
                                        double width, double height, double min_gap) {
  struct Wall {
    const char* name;
    Vec2 normal;    ///< into the box
    double offset;  ///< normal · x = offset on the wall
  };
  char right[64], top[64];
  std::snprintf(right, sizeof right, "right wall (x = %.6g m)", width);
  std::snprintf(top, sizeof top, "top (y = %.6g m)", height);
  const std::array<Wall, 4> walls = {Wall{"floor (y = 0)", {0.0, 1.0}, 0.0}, Wall{"left wall (x = 0)", {1.0, 0.0}, 0.0},
                                     Wall{right, {-1.0, 0.0}, -width}, Wall{top, {0.0, -1.0}, -height}};
  for (const Wall& wall : walls) {
    std::size_t nearest = 0;
    for (std::size_t k = 1; k < core.size(); ++k)
      if (wall.normal.dot(core[k]) < wall.normal.dot(core[nearest])) nearest = k;
    const double gap = wall.normal.dot(core[nearest]) - wall.offset;
    const std::string vertex = "its vertex " + std::to_string(nearest) + " is at " + point(core[nearest]);
    const std::string name = noun + " " + std::to_string(i);
    if (gap <= 0.0) return name + " reaches past the " + wall.name + ": " + vertex;
    if (gap < min_gap)
      return name + " touches the " + wall.name + ": " + vertex + ", " + length(gap) +
             " from it (" + resolved(min_gap) + ")";
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> core_placement_problem(std::span<const geometry::Polygon> cores,
                                                  std::span<const RigidPose> poses, double width, double height,
                                                  const std::string& noun) {
  const double min_gap = kMinCoreGapFraction * std::max(width, height);
  std::vector<geometry::Polygon> world;
  std::vector<geometry::Box> extents;
  for (std::size_t i = 0; i < cores.size(); ++i) {
    world.push_back(geometry::to_world(cores[i], poses[i].position, poses[i].angle));
    extents.push_back(geometry::bounding_box(world.back()));
    if (auto problem = wall_problem(noun, i, world[i], width, height, min_gap)) return problem;
  }
  // Pairs whose bounding boxes come within the gap; a sweep along x keeps it near-linear for a packing.
  std::vector<std::size_t> order(cores.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return extents[a].lo.x() < extents[b].lo.x(); });
  for (std::size_t m = 0; m < order.size(); ++m)
    for (std::size_t n = m + 1; n < order.size() && extents[order[n]].lo.x() <= extents[order[m]].hi.x() + min_gap; ++n) {
      const std::size_t i = std::max(order[m], order[n]), j = std::min(order[m], order[n]);
      if (!boxes_within(extents[i], extents[j], min_gap)) continue;
      if (auto problem = pair_problem(noun, i, world[i], j, world[j], min_gap)) return problem;
    }
  return std::nullopt;
}

}  // namespace cosim::fluid
