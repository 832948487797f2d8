# Wide system, bottom tapping, immersed in a fluid 1000 kg/m^3, 1 Pa s (paper Sec. 7.1, Figs. 7-9).
#   build/bin/coupler run scenarios/paper/wide-bottom-immersed.yaml
time:      {end: 4.0}
box:       {width: 0.06, height: 0.2}
gravity:   [0.0, -9.81]
material:  {density: 6000, young: 1.0e6, damping: 1.5, friction: 0.3, tangential_ratio: 0.285714}
tapping:   {walls: bottom, amplitude: 0.085, duration: 1.0e-3, period: 0.4, shape: half-sine, start: 0.005}
particles: {from: ../prepared/wide.h5}
output:    {file: wide-bottom-immersed.h5, interval: 1.0e-3, window: [0.004, 0.010]}
fluid:     {density: 1000, viscosity: 1.0, core_ratio: 0.72, mesh_size: 1.0e-3, top: open}
coupling:  {every: 1}
