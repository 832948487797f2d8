# The "narrow" packing of the paper (Sec. 5, 7.3): 190 polygons in a box 0.03 m wide, settled to about 0.135 m.
#   build/bin/dem prepare scenarios/paper/prepare-narrow.yaml --out scenarios/prepared/narrow.h5 \
#       --set output.interval=10 --set output.xdmf=false
time:      {end: 3.0, dt: 1.0e-5}   # the paper runs' dt: they continue this settling run bit for bit
box:       {width: 0.03, height: 0.45}
gravity:   [0.0, -9.81]
material:  {density: 5000, young: 1.0e6, damping: 1.5, friction: 0.3, tangential_ratio: 0.285714}
particles:
  generate:
    count: 190
    length_scale: 2.4e-3
    corners: [5, 9]
    aspect: 1.2
    radius_jitter: 0.1
    seed: 2
    free_stripe: 3.0e-3
    settle: {kinetic_energy: 1.0e-10, max_time: 2.0}   # see docs/reproduction.md (Fig. 4)
output:    {file: narrow-packing.h5, interval: 1.0e-2}
