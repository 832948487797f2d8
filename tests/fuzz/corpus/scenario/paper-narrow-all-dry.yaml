# Narrow system, tapping of the whole boundary, dry (paper Sec. 7.3, Fig. 11).
#   build/bin/dem run scenarios/paper/narrow-all-dry.yaml
time:      {end: 4.0}
box:       {width: 0.03, height: 0.3}
gravity:   [0.0, -9.81]
material:  {density: 5000, young: 1.0e6, damping: 1.5, friction: 0.3, tangential_ratio: 0.285714}
tapping:   {walls: all, amplitude: 0.085, duration: 1.0e-3, period: 0.4, shape: half-sine, start: 0.005}
particles: {from: ../prepared/narrow.h5}
output:    {file: narrow-all-dry.h5, interval: 1.0e-3, window: [0.004, 0.010]}
