# The "wide" packing of the paper (Sec. 5.1, Fig. 4): 195 polygons with 5-9 corners inscribed in ellipses of
# semi-axes 1.2 L and L, dropped from a grid with free stripes along the side walls and settled under gravity.
#   build/bin/dem prepare scenarios/paper/prepare-wide.yaml --out scenarios/prepared/wide.h5 \
#       --set output.interval=10 --set output.xdmf=false
# The settled packing is the initial state of every wide-* scenario (dry and immersed alike, as in the paper).
time:      {end: 3.0, dt: 1.0e-5}   # the paper runs' dt: they continue this settling run bit for bit
box:       {width: 0.06, height: 0.25}
gravity:   [0.0, -9.81]
material:  {density: 5000, young: 1.0e6, damping: 1.5, friction: 0.3, tangential_ratio: 0.285714}
particles:
  generate:
    count: 195
    length_scale: 2.4e-3      # chosen so that the settled height is about 0.07 m (see docs/reproduction.md)
    corners: [5, 9]
    aspect: 1.2
    radius_jitter: 0.1
    seed: 1
    free_stripe: 4.0e-3
    settle: {kinetic_energy: 1.0e-10, max_time: 2.0}   # see docs/reproduction.md (Fig. 4)
output:    {file: wide-packing.h5, interval: 1.0e-2}
