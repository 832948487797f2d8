// The cores a peer sends `fluid serve` (and the holes of `fluid run`) leave a pore space that can be meshed: checked before meshing (Setup) and
// before every step (the cores at the step's poses), so a geometry problem is reported as one, naming the cores,
// the overlap or wall and where, instead of as the mesher's or the solver's symptom ("a fresh mesh inverts;
// reduce dt", a singular matrix, minutes of refinement into a gap of 1e-9 m).
#pragma once

#include "cosim/fluid/mesh/mesh_motion.hpp"
#include "cosim/geometry/polygon.hpp"

#include <optional>
#include <span>
#include <string>

namespace cosim::fluid {

/// Cores closer than this fraction of the box's larger side (to each other or to a wall) count as touching: the
/// mesher would refine into the gap for minutes (a 1e-9 m gap in a 2 cm box), and the flow through it is not
/// resolved anyway.
inline constexpr double kMinCoreGapFraction = 1e-6;

/// What is wrong with the cores `cores` (body frames) at `poses` in the box [0, width] × [0, height]: two cores
/// that overlap (an edge of one crosses an edge of the other, or one lies inside the other) or are closer than
/// kMinCoreGapFraction · max(width, height); a core that crosses or touches the floor, a side wall or the top.
/// The message names the cores (`noun` and index: "core 3", or "hole 3" for `fluid run`), the wall, the gap or
/// crossing point in m. nullopt: every core is apart from the others and inside the box.
/// @pre cores.size() == poses.size(), every core has >= 3 vertices
std::optional<std::string> core_placement_problem(std::span<const geometry::Polygon> cores,
                                                  std::span<const RigidPose> poses, double width, double height,
                                                  const std::string& noun = "core");

}  // namespace cosim::fluid
