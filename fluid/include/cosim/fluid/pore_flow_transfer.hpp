// Field transfer between two meshes of the same pore space (after re-meshing): each node of the new mesh is
// located in the old one (bucket grid, cosim/fluid/mesh/point_locator.hpp) and the old fields are evaluated
// there — the P2 velocity with the P2 basis, the P1 pressure with the barycentric coordinates.
#pragma once

#include "cosim/fluid/navier_stokes_solver.hpp"
#include "cosim/fluid/taylor_hood_space.hpp"

namespace cosim::fluid {

/// `state` (on `from`, at its current node positions) interpolated onto the nodes of `to`. Both spaces must
/// cover the same domain (to round-off); straight-sided elements. Throws std::runtime_error naming the first
/// node of `to` that lies outside `from` by more than round-off.
FlowState transfer_state(const TaylorHoodSpace& from, const FlowState& state, const TaylorHoodSpace& to);

}  // namespace cosim::fluid
