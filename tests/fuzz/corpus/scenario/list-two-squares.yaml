time:      {end: 0.01, dt: 1.0e-5}
box:       {width: 0.02, height: 0.05, lid: true}
gravity:   [0.0, -9.81]
material:  {density: 2000, young: 1.0e6, damping: 0.5, friction: 0.3, tangential_ratio: 0.285714}
particles:
  list:
    - {vertices: [[0, 0], [0.004, 0], [0.004, 0.004], [0, 0.004]], position: [0.008, 0.002]}
    - {vertices: [[-0.002, -0.002], [0.002, -0.002], [0.002, 0.002], [-0.002, 0.002]], position: [0.01, 0.01], angle: 0.3, velocity: [0, -0.1], angular_velocity: 2}
output:    {file: two.h5, interval: 1.0e-3}
