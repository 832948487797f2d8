# A small packing for the default scenario: 60 polygons (5-9 corners on ellipses of semi-axes 1.2 L and L,
# paper Sec. 5.1) dropped from a grid in a box 0.03 m wide and settled under gravity.
#   build/bin/dem prepare scenarios/prepared/prepare-small.yaml --out scenarios/prepared/small.h5 \
#       --set output.interval=10 --set output.xdmf=false
# (interval 10 s: only the initial grid and the settled frame are stored, which keeps the file small.)
time:      {end: 2.0}
box:       {width: 0.03, height: 0.2}
gravity:   [0.0, -9.81]
material:  {density: 5000, young: 1.0e6, damping: 1.5, friction: 0.3, tangential_ratio: 0.285714}
particles:
  generate:
    count: 60
    length_scale: 2.0e-3
    corners: [5, 9]
    aspect: 1.2
    radius_jitter: 0.1
    seed: 7
    free_stripe: 2.5e-3
    settle: {kinetic_energy: 1.0e-7, max_time: 2.0}
output:    {file: small.h5, interval: 1.0e-2}
