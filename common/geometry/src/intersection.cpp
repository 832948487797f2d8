#include "cosim/geometry/intersection.hpp"

#include <array>
#include <cassert>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace cosim::geometry {
namespace {

// Sutherland–Hodgman clipping of a convex polygon by a sequence of half planes, with provenance: every vertex
// carries whether the edge leaving it lies on the clipping outline ("second") or on the clipped polygon's own
// outline ("first"). A vertex whose incoming and outgoing edges come from different outlines is a point where
// the two outlines cross (paper Fig. 2).
struct TaggedVertex {
  Vec2 point;
  bool edge_on_second;  ///< the edge from this vertex to the next lies on the clipping outline
};

// The allocation-free working polygon of the hot path. Capacity: clipping a convex polygon by one line adds at
// most one vertex, so an n-gon clipped by the m edges of another keeps at most n + m ≤ 2·kMaxVertices vertices.
struct FixedBuffer {
  std::array<TaggedVertex, 2 * kMaxVertices> vertex;
  std::size_t count = 0;
  std::size_t size() const { return count; }
  bool empty() const { return count == 0; }
  void clear() { count = 0; }
  void push_back(const TaggedVertex& v) {
    assert(count < vertex.size());
    vertex[count++] = v;
  }
  const TaggedVertex& operator[](std::size_t i) const { return vertex[i]; }
};

template <class Buffer>
void load(std::span<const Vec2> polygon, Buffer& out) {
  out.clear();
  for (const Vec2& v : polygon) out.push_back({v, false});
}

// The round-off band of side(x) = cross(direction, x − origin): |side| below it counts as on the line (a few ulps
// of the coordinates), so vertices of collinear edges are classified alike on both ends.
double on_line_tolerance(const Vec2& origin, const Vec2& direction) {
  const double direction_size = std::abs(direction.x()) + std::abs(direction.y());
  return 16.0 * std::numeric_limits<double>::epsilon() * direction_size *
         (std::abs(origin.x()) + std::abs(origin.y()) + direction_size);
}

// Keeps the part of `in` where side(x) = cross(direction, x − origin) ≥ 0 (left of the directed line).
// Points on the line (within on_line_tolerance) count as inside, so touching outlines give a zero-area polygon,
// removed later; an edge lying on both outlines keeps the clipped polygon's tag.
template <class Input, class Buffer>
void clip_left_of(const Input& in, const Vec2& origin, const Vec2& direction, Buffer& out) {
  out.clear();
  const std::size_t n = in.size();
  if (n == 0) return;
  const double on_line = on_line_tolerance(origin, direction);
  const auto side = [&](const Vec2& x) {
    const double d = cross(direction, x - origin);
    return std::abs(d) <= on_line ? 0.0 : d;
  };
  double d_cur = side(in[0].point);
  const double d_first = d_cur;
  for (std::size_t i = 0; i < n; ++i) {
    const TaggedVertex& cur = in[i];
    const TaggedVertex& next = in[i + 1 < n ? i + 1 : 0];
    const double d_next = i + 1 < n ? side(next.point) : d_first;
    if (d_cur >= 0.0) {
      if (d_next >= 0.0) {
        out.push_back(cur);
      } else if (d_cur == 0.0) {
        out.push_back({cur.point, true});  // leaving along the clip line from a point on it
      } else {
        out.push_back(cur);
        const double t = d_cur / (d_cur - d_next);
        out.push_back({cur.point + t * (next.point - cur.point), true});
      }
    } else if (d_next > 0.0) {
      const double t = d_cur / (d_cur - d_next);
      out.push_back({cur.point + t * (next.point - cur.point), cur.edge_on_second});
    }
    d_cur = d_next;
  }
}

// True when clip_left_of(in, origin, direction) would return `in` unchanged because every point of the box
// [lo, hi] (the bounding box of `in`) lies strictly left of the line, beyond the round-off band. Only the box
// corner with the smallest side(x) is tested: side is monotone in each coordinate and so is its floating-point
// evaluation (rounding is monotone), so side(vertex) ≥ side(corner) > tolerance for every vertex.
bool box_left_of(const Vec2& lo, const Vec2& hi, const Vec2& origin, const Vec2& direction) {
  const Vec2 corner(direction.y() > 0.0 ? hi.x() : lo.x(), direction.x() > 0.0 ? lo.y() : hi.y());
  return cross(direction, corner - origin) > on_line_tolerance(origin, direction);
}

template <class Buffer>
void bounding_box_of(const Buffer& polygon, Vec2& lo, Vec2& hi) {
  lo = hi = polygon[0].point;
  for (std::size_t i = 1; i < polygon.size(); ++i) {
    lo = lo.cwiseMin(polygon[i].point);
    hi = hi.cwiseMax(polygon[i].point);
  }
}

// Area, centroid and crossings of the tagged result; an empty Overlap when its area is not positive.
template <class Buffer>
Overlap finish(const Buffer& clipped) {
  Overlap result;
  const std::size_t n = clipped.size();
  if (n < 3) return result;
  const Vec2 o = clipped[0].point;
  double twice_area = 0.0;
  Vec2 sum = Vec2::Zero();
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const Vec2 p = clipped[i].point - o, q = clipped[i + 1].point - o;
    const double c = cross(p, q);
    twice_area += c;
    sum += c * (p + q);
  }
  if (!(twice_area > 0.0)) return result;
  result.area = 0.5 * twice_area;
  result.centroid = o + sum / (3.0 * twice_area);
  for (std::size_t i = 0; i < n; ++i) {
    result.polygon.push_back(clipped[i].point);
    result.edge_on_second.push_back(clipped[i].edge_on_second);
    const bool incoming = clipped[i == 0 ? n - 1 : i - 1].edge_on_second;
    if (incoming != clipped[i].edge_on_second) result.crossings.push_back(clipped[i].point);
  }
  return result;
}

// The measures of the tagged result: the fan sums of `finish` (area, centroid), then in one pass over the edges
// the first-outline normal sum, the dA/dt sum of overlap_area_rate and the crossings, each accumulated in the
// order and with the expressions used there (bit-identical results). Empty when the area is not positive.
template <class Buffer>
OverlapMeasures measure(const Buffer& clipped, const RigidMotion& first, const RigidMotion& second) {
  OverlapMeasures result;
  const std::size_t n = clipped.size();
  if (n < 3) return result;
  const Vec2 o = clipped[0].point;
  double twice_area = 0.0;
  Vec2 sum = Vec2::Zero();
  for (std::size_t i = 1; i + 1 < n; ++i) {  // fan of triangles (o, p_i, p_i+1)
    const Vec2 p = clipped[i].point - o, q = clipped[i + 1].point - o;
    const double c = cross(p, q);
    twice_area += c;
    sum += c * (p + q);
  }
  if (!(twice_area > 0.0)) return result;
  Vec2 normal = Vec2::Zero();
  double rate = 0.0;
  bool incoming = clipped[n - 1].edge_on_second;
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2& p = clipped[k].point;
    const Vec2& q = clipped[k + 1 < n ? k + 1 : 0].point;
    const bool on_second = clipped[k].edge_on_second;
    if (incoming != on_second) {
      if (result.crossing_count < 2) result.crossings[result.crossing_count] = p;
      ++result.crossing_count;
    }
    incoming = on_second;
    const Vec2 d = q - p;
    const Vec2 outward(d.y(), -d.x());  // |outward| = edge length; outward for a CCW polygon
    if (!on_second) normal += outward;
    const Vec2 mid = 0.5 * (p + q);
    rate += outward.dot(on_second ? second.at(mid) : first.at(mid));
  }
  result.area = 0.5 * twice_area;
  result.centroid = o + sum / (3.0 * twice_area);
  result.first_outline_normal = normal;
  result.area_rate = rate;
  return result;
}

// Clips `a` by every edge line of `b`, starting with the edge of b that faces a most (the largest outward normal
// component towards a's vertex mean): for the shallow overlaps of a DEM that first cut leaves a few vertices,
// which makes the remaining passes cheap. The two buffers alternate; no copies between passes.
// The input polygon read as tagged vertices (every edge on its own outline), without copying it.
struct UntaggedView {
  std::span<const Vec2> points;
  std::size_t size() const { return points.size(); }
  TaggedVertex operator[](std::size_t i) const { return {points[i], false}; }
};

template <class Buffer>
const Buffer& clip_by_polygon(std::span<const Vec2> a, std::span<const Vec2> b, Buffer& first, Buffer& second) {
  first.clear();
  const std::size_t n = a.size(), m = b.size();
  if (n == 0) return first;
  Vec2 lo = a[0], hi = a[0];
  Vec2 towards_a = Vec2::Zero();
  for (const Vec2& v : a) {
    towards_a += v;
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  towards_a /= static_cast<double>(n);
  Vec2 mean_b = Vec2::Zero();
  for (const Vec2& v : b) mean_b += v;
  towards_a -= mean_b / static_cast<double>(m);
  std::size_t start = 0;
  double best = -std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < m; ++j) {
    const Vec2 d = b[j + 1 < m ? j + 1 : 0] - b[j];
    if (const double facing = d.y() * towards_a.x() - d.x() * towards_a.y(); facing > best) {
      best = facing;
      start = j;
    }
  }
  // `in` is null while no pass has cut a (the first real pass reads a in place); the two buffers then alternate.
  // Passes whose line leaves the working polygon's bounding box [lo, hi] entirely inside are skipped (they would
  // copy it unchanged): for a shallow contact only the one or two edges of b that cut a do any work.
  const Buffer* in = nullptr;
  Buffer* out = &first;
  for (std::size_t k = 0, j = start; k < m; ++k) {
    const Vec2& p = b[j];
    j = j + 1 < m ? j + 1 : 0;
    const Vec2 direction = b[j] - p;
    if (box_left_of(lo, hi, p, direction)) continue;
    if (in) clip_left_of(*in, p, direction, *out);
    else clip_left_of(UntaggedView{a}, p, direction, *out);
    in = out;
    out = out == &first ? &second : &first;
    if (in->empty()) return *in;
    bounding_box_of(*in, lo, hi);
  }
  if (in) return *in;
  load(a, first);  // a lies inside b
  return first;
}

}  // namespace

Overlap overlap_of(std::span<const Vec2> a, std::span<const Vec2> b) {
  if (a.size() > kMaxVertices || b.size() > kMaxVertices)
    throw std::length_error("overlap_of: polygons with more than kMaxVertices vertices");
  FixedBuffer first, second;
  return finish(clip_by_polygon(a, b, first, second));
}

Overlap half_plane_overlap(std::span<const Vec2> polygon, const Vec2& point_on_line, const Vec2& outward_normal) {
  if (polygon.size() > kMaxVertices)
    throw std::length_error("half_plane_overlap: polygon with more than kMaxVertices vertices");
  FixedBuffer clipped;
  // The inner side (x − p)·n ≤ 0 is the left of the direction perp(n): cross(perp(n), x − p) = −n·(x − p).
  clip_left_of(UntaggedView{polygon}, point_on_line, perp(outward_normal), clipped);
  return finish(clipped);
}

OverlapMeasures overlap_measures(std::span<const Vec2> a, std::span<const Vec2> b, const RigidMotion& first,
                                 const RigidMotion& second) {
  if (a.size() > kMaxVertices || b.size() > kMaxVertices)
    throw std::length_error("overlap_measures: polygons with more than kMaxVertices vertices");
  FixedBuffer buffer_1, buffer_2;
  return measure(clip_by_polygon(a, b, buffer_1, buffer_2), first, second);
}

OverlapMeasures half_plane_overlap_measures(std::span<const Vec2> polygon, const Vec2& point_on_line,
                                            const Vec2& outward_normal, const RigidMotion& first,
                                            const RigidMotion& second) {
  if (polygon.size() > kMaxVertices)
    throw std::length_error("half_plane_overlap_measures: polygon with more than kMaxVertices vertices");
  FixedBuffer clipped;
  clip_left_of(UntaggedView{polygon}, point_on_line, perp(outward_normal), clipped);
  return measure(clipped, first, second);
}

double overlap_area_rate(const Overlap& overlap, const RigidMotion& first, const RigidMotion& second) {
  const std::size_t n = overlap.polygon.size();
  double rate = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2& p = overlap.polygon[k];
    const Vec2& q = overlap.polygon[k + 1 < n ? k + 1 : 0];
    const Vec2 d = q - p;
    const Vec2 outward(d.y(), -d.x());  // |outward| = edge length; outward for a CCW polygon
    const Vec2 mid = 0.5 * (p + q);
    rate += outward.dot(overlap.edge_on_second[k] ? second.at(mid) : first.at(mid));
  }
  return rate;
}

Polygon clip_half_plane(std::span<const Vec2> polygon, const Vec2& point_on_line, const Vec2& outward_normal) {
  std::vector<TaggedVertex> work, spare;
  load(polygon, work);
  clip_left_of(work, point_on_line, perp(outward_normal), spare);
  Polygon out;
  if (spare.size() < 3) return out;
  for (const TaggedVertex& v : spare) out.push_back(v.point);
  if (!(signed_area(out) > 0.0)) out.clear();
  return out;
}

Polygon convex_intersection(std::span<const Vec2> a, std::span<const Vec2> b) {
  std::vector<TaggedVertex> first, second;
  first.reserve(a.size() + b.size());
  second.reserve(a.size() + b.size());
  Polygon out;
  for (const TaggedVertex& v : clip_by_polygon(a, b, first, second)) out.push_back(v.point);
  if (out.size() < 3 || !(signed_area(out) > 0.0)) out.clear();
  return out;
}

}  // namespace cosim::geometry
