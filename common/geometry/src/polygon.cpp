#include "cosim/geometry/polygon.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

namespace cosim::geometry {

// All sums are taken with coordinates relative to the first vertex: this keeps the round-off of the shoelace
// formula proportional to the polygon's size rather than to its distance from the origin.

double signed_area(std::span<const Vec2> polygon) {
  const std::size_t n = polygon.size();
  if (n < 3) return 0.0;
  const Vec2 o = polygon[0];
  double twice = 0.0;
  for (std::size_t i = 1; i + 1 < n; ++i) twice += cross(polygon[i] - o, polygon[i + 1] - o);
  return 0.5 * twice;
}

double area(std::span<const Vec2> polygon) { return std::abs(signed_area(polygon)); }

Vec2 centroid(std::span<const Vec2> polygon) {
  const std::size_t n = polygon.size();
  assert(n >= 3);
  const Vec2 o = polygon[0];
  double twice_area = 0.0;
  Vec2 sum = Vec2::Zero();
  // Fan of triangles (o, p_i, p_{i+1}); each contributes its centroid weighted by its signed area.
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const Vec2 p = polygon[i] - o, q = polygon[i + 1] - o;
    const double c = cross(p, q);
    twice_area += c;
    sum += c * (p + q);
  }
  return o + sum / (3.0 * twice_area);
}

double second_moment_about(std::span<const Vec2> polygon, const Vec2& point) {
  // Polar moment of a triangle (point, p, q): cross(p,q)/12 · (|p|² + p·q + |q|²), summed over the fan.
  const std::size_t n = polygon.size();
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 p = polygon[i] - point, q = polygon[(i + 1) % n] - point;
    sum += cross(p, q) * (p.squaredNorm() + p.dot(q) + q.squaredNorm());
  }
  return std::abs(sum) / 12.0;
}

bool is_convex(std::span<const Vec2> polygon) {
  const std::size_t n = polygon.size();
  if (n < 3) return false;
  int sign = 0;
  double turning = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e0 = polygon[(i + 1) % n] - polygon[i];
    const Vec2 e1 = polygon[(i + 2) % n] - polygon[(i + 1) % n];
    const double l0 = e0.norm(), l1 = e1.norm();
    if (l0 == 0.0 || l1 == 0.0 || !std::isfinite(l0) || !std::isfinite(l1)) return false;  // repeated vertex
    const double c = cross(e0, e1);
    const double d = e0.dot(e1);
    if (std::abs(c) <= 1e-12 * l0 * l1) {
      if (d < 0.0) return false;  // the outline doubles back on itself
      continue;                   // a straight angle: collinear vertices are accepted
    }
    const int s = c > 0.0 ? 1 : -1;
    if (sign == 0) sign = s;
    if (s != sign) return false;
    turning += std::atan2(c, d);
  }
  // A simple convex outline turns exactly once (±2π); a star polygon with uniform turns winds more often.
  return sign != 0 && std::abs(std::abs(turning) - 2.0 * std::numbers::pi) < 1e-6;
}

Polygon make_ccw(Polygon polygon) {
  if (signed_area(polygon) < 0.0) std::reverse(polygon.begin(), polygon.end());
  return polygon;
}

Polygon scaled_about_centroid(std::span<const Vec2> polygon, double ratio) {
  const Vec2 c = centroid(polygon);
  Polygon out;
  out.reserve(polygon.size());
  for (const Vec2& v : polygon) out.push_back(c + ratio * (v - c));
  return out;
}

Polygon to_world(std::span<const Vec2> body, const Vec2& position, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  Polygon out;
  out.reserve(body.size());
  for (const Vec2& v : body) out.emplace_back(position.x() + c * v.x() - s * v.y(), position.y() + s * v.x() + c * v.y());
  return out;
}

bool contains(std::span<const Vec2> polygon, const Vec2& point) {
  const std::size_t n = polygon.size();
  if (n == 0) return false;
  const Box box = bounding_box(polygon);
  const double tolerance = 1e-12 * (box.hi - box.lo).norm();
  bool inside = false;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2& a = polygon[j];
    const Vec2& b = polygon[i];
    // On the boundary: distance from the point to the segment ab within the tolerance.
    const Vec2 ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((point - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    if ((a + t * ab - point).norm() <= tolerance) return true;
    // Crossing-number test with a ray towards +x.
    if ((a.y() > point.y()) != (b.y() > point.y())) {
      const double x_cross = a.x() + (point.y() - a.y()) / (b.y() - a.y()) * (b.x() - a.x());
      if (point.x() < x_cross) inside = !inside;
    }
  }
  return inside;
}

Circle bounding_circle(std::span<const Vec2> polygon) {
  const Vec2 c = centroid(polygon);
  double r2 = 0.0;
  for (const Vec2& v : polygon) r2 = std::max(r2, (v - c).squaredNorm());
  return {c, std::sqrt(r2)};
}

Box bounding_box(std::span<const Vec2> polygon) {
  assert(!polygon.empty());
  Box box{polygon[0], polygon[0]};
  for (const Vec2& v : polygon) {
    box.lo = box.lo.cwiseMin(v);
    box.hi = box.hi.cwiseMax(v);
  }
  return box;
}

}  // namespace cosim::geometry
