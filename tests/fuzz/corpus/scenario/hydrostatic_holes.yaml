# `fluid run` system test: fluid at rest under gravity in a 2 cm box with three polygonal holes (a triangle, a
# square, a pentagon; body frames not centred). Expected: the force on each hole is its buoyancy ρ·g·area upward
# and the torque about its centroid vanishes (P1 pressure is exact for the linear hydrostatic field).
time:    {end: 3.0e-3, dt: 1.0e-3}
box:     {width: 0.02, height: 0.02}
gravity: [0.0, -9.81]
material: {density: 2000, young: 1.0e6}
# The scenario shape requires particles; `fluid run` ignores them (the holes are its boundaries).
particles: {list: [{vertices: [[0, 0], [0.001, 0], [0, 0.001]], position: [0.01, 0.01]}]}
output:  {interval: 1.0e-3, xdmf: false}
fluid:
  density: 1000
  viscosity: 1.0
  mesh_size: 1.0e-3
  top: open
holes:
  - {vertices: [[0.0, 0.0], [0.004, 0.0], [0.002, 0.003]], position: [0.004, 0.004], angle: 0.3}
  - {vertices: [[-0.0015, -0.0015], [0.0015, -0.0015], [0.0015, 0.0015], [-0.0015, 0.0015]], position: [0.014, 0.007], angle: -0.4}
  - {vertices: [[0.002, 0.0], [0.00062, 0.0019], [-0.00162, 0.00118], [-0.00162, -0.00118], [0.00062, -0.0019]], position: [0.010, 0.014], angle: 1.0}
