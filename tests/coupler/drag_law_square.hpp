#pragma once
// The drag-law test problem shared by the sub-cycling and variable-step tests (docs/coupling.md, "What k costs
// in accuracy"): a square of side 0.01 m and density 2000 kg/m^3 in a drag-law fluid F = -c·v plus the buoyancy of
// its core, released from rest; v(t) = v_inf (1 - exp(-t / tau)), tau = m / c.
namespace cosim::coupler::testing::drag_law_square {

inline constexpr double kSide = 0.01;           // m
inline constexpr double kDensity = 2000.0;      // kg/m^3
inline constexpr double kFluidDensity = 1000.0; // kg/m^3
inline constexpr double kCoreRatio = 0.72;
inline constexpr double kC = 10.0;              // N·s/m per 1 m depth, the drag coefficient
inline constexpr double kG = 9.81;              // m/s^2
inline constexpr double kDt = 1e-4;             // s, the DEM step

inline double mass() { return kDensity * kSide * kSide; }  // kg per 1 m depth
inline double tau() { return mass() / kC; }                 // 0.02 s
/// The terminal velocity, m/s (negative: downwards): weight minus the core's buoyancy over c.
inline double v_inf() { return -(mass() - kFluidDensity * kCoreRatio * kCoreRatio * kSide * kSide) * kG / kC; }

}  // namespace cosim::coupler::testing::drag_law_square
