# The 60-polygon packing of prepare-small.yaml settled as the paper packings are (docs/reproduction.md, Fig. 4):
# dt 1e-5 s, until the kinetic energy is below 1e-10 J/m, with its tangential springs stored (/dem/final_state),
# so a run from it with dt 1e-5 starts at rest. Used by tests/paper/test_immersed_drainage.py.
#   build/bin/dem prepare scenarios/prepared/prepare-small-springs.yaml --out scenarios/prepared/small-springs.h5 \
#       --set output.interval=10 --set output.xdmf=false
time:      {end: 2.0, dt: 1.0e-5}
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
    settle: {kinetic_energy: 1.0e-10, max_time: 2.0}
output:    {file: small-springs.h5, interval: 1.0e-2}
