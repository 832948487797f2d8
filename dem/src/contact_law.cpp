#include "cosim/dem/contact_law.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace cosim::dem {

ContactGeometry particle_contact_geometry(const geometry::Overlap& overlap, const Vec2& first_to_second) {
  assert(!overlap.empty());
  // Σ of the outward edge normals (scaled by edge length) of the overlap along the first outline. The part of
  // the first outline inside the second runs from one crossing to the other, so with two crossings p, q this
  // sum is exactly perp(q − p) oriented away from the first body: the chord normal times the chord length.
  // It is also the gradient of A with respect to a translation of the first body, hence continuous where the
  // crossing points are not (nearly collinear faces, deep contacts with more than two crossings).
  const std::size_t n = overlap.polygon.size();
  Vec2 sum = Vec2::Zero();
  for (std::size_t k = 0; k < n; ++k) {
    if (overlap.edge_on_second[k]) continue;
    const Vec2 d = overlap.polygon[k + 1 < n ? k + 1 : 0] - overlap.polygon[k];
    sum += Vec2(d.y(), -d.x());
  }
  return contact_geometry_from_normal_sum(overlap.area, overlap.centroid, sum, first_to_second);
}

double wall_characteristic_length(double l1, CharacteristicLength kind) {
  return 0.5 * characteristic_length(l1, l1, kind);
}

ContactLawResult contact_law(const ContactLawInput& in, const Material& material) {
  return contact_law(in, material, std::sqrt(material.young * in.reduced_mass));
}

}  // namespace cosim::dem
