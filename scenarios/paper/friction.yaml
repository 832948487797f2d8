# Friction reduction from the settled wide packing, no tapping (paper Sec. 6.1, Figs. 5-6). Sweep with
#   for mu in 0.3 0.2 0.1 0.05 0.01 0; do
#     build/bin/dem run scenarios/paper/friction.yaml --set material.friction=$mu --out friction-$mu.h5 --force
#   done
#   tools/analyze friction friction-*.h5 --out friction/
time:      {end: 1.0, dt: 1.0e-5}   # the packing comes to rest at each μ within this (kinetic energy, docs/reproduction.md)
box:       {width: 0.06, height: 0.2}
gravity:   [0.0, -9.81]
material:  {density: 5000, young: 1.0e6, damping: 1.5, friction: 0.3, tangential_ratio: 0.285714}
particles: {from: ../prepared/wide.h5}
output:    {file: friction.h5, interval: 1.0e-3}
