# The default scenario (README): a dry tapping run of a small settled packing, about ten seconds on one core.
#   build/bin/dem run scenarios/default.yaml
# 60 polygons (scenarios/prepared/small.h5, made by prepared/prepare-small.yaml) in a box 0.03 m wide with the
# paper's material (Sec. 2: Y = 1e6 N/m, gamma = 1.5, mu = 0.3, density 5000 kg/m^3), tapped twice through
# the floor with 1 ms half-sine velocity pulses 0.4 s apart (Sec. 6). Every step of the first pulse is written
# (output.window) so the shock through the packing is resolved; elsewhere one frame per millisecond.
time:      {end: 0.8}
box:       {width: 0.03, height: 0.2}
gravity:   [0.0, -9.81]
material:  {density: 5000, young: 1.0e6, damping: 1.5, friction: 0.3, tangential_ratio: 0.285714}
tapping:   {walls: bottom, amplitude: 0.1, duration: 1.0e-3, period: 0.4, shape: half-sine, start: 0.005, count: 2}
particles: {from: prepared/small.h5}
output:    {file: default.h5, interval: 1.0e-3, window: [0.004, 0.012]}
