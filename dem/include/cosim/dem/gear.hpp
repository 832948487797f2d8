#pragma once
// The Gear predictor–corrector of 2nd order (BDF2) for second-order equations of motion, in Nordsieck form
// (Gear 1971; Allen & Tildesley, "Computer Simulation of Liquids", Sec. 3.2 and App. E; benchmarks.md).
//
// Per coordinate q (x, y and the angle) the state is the scaled derivatives r_k = dt^k/k!·q^(k), k = 0, 1, 2.
// Predictor (Pascal matrix):  r0 ← r0 + r1 + r2,   r1 ← r1 + 2·r2,   r2 ← r2.
// Corrector with the acceleration a evaluated at the predicted state: Δ = dt²/2·a − r2,  r_k ← r_k + c_k·Δ,
// with the 3-value coefficients c = (0, 1, 1).
// Algebraically this is x_{n+1} = x_n + dt·v_n + dt²/2·a_n and v_{n+1} = v_n + dt/2·(a_n + a_{n+1}) (velocity
// Verlet with the velocity-dependent forces evaluated at the predicted velocity): second order, and for
// position-only forces symplectic and exactly momentum-conserving.

#include <Eigen/Core>

namespace cosim::dem {

/// The Nordsieck vectors of one rigid body: components (x, y, angle).
struct Nordsieck {
  Eigen::Vector3d r0 = Eigen::Vector3d::Zero();  ///< (x, y, θ): m, m, rad
  Eigen::Vector3d r1 = Eigen::Vector3d::Zero();  ///< dt·(vx, vy, ω)
  Eigen::Vector3d r2 = Eigen::Vector3d::Zero();  ///< dt²/2·(ax, ay, α)
};

inline constexpr double kGearC0 = 0.0;
inline constexpr double kGearC1 = 1.0;
inline constexpr double kGearC2 = 1.0;

inline void gear_predict(Nordsieck& s) {
  s.r0 += s.r1 + s.r2;
  s.r1 += 2.0 * s.r2;
}

/// `acceleration` = (ax, ay, α) at the predicted state.
inline void gear_correct(Nordsieck& s, const Eigen::Vector3d& acceleration, double dt) {
  const Eigen::Vector3d delta = 0.5 * dt * dt * acceleration - s.r2;
  s.r0 += kGearC0 * delta;
  s.r1 += kGearC1 * delta;
  s.r2 += kGearC2 * delta;
}

}  // namespace cosim::dem
