# Wide system, tapping of the whole boundary, dry (paper Sec. 7.2, Fig. 10).
#   build/bin/dem run scenarios/paper/wide-all-dry.yaml
# Amplitude 0.78 m/s: the dry wide bottom-tapped run then gives the paper's mean acceleration ratio (Sec. 6)
# Γ̄ ≈ 17.3 in the lowest layer (calibration in docs/reproduction.md).
# dt 1e-5 s (100 steps per pulse), the dt the packing was settled with: the run continues the settling run with its
# tangential springs and history (kinetic energy <= 1.2e-8 J/m before the pulse). The first pulse at 0.01 s: the
# shock-front estimators take the pre-pulse motion from the frames before it (docs/reproduction.md).
time:      {end: 2.41, dt: 1.0e-5}     # 6 taps
box:       {width: 0.06, height: 0.2}
gravity:   [0.0, -9.81]
material:  {density: 5000, young: 1.0e6, damping: 1.5, friction: 0.3, tangential_ratio: 0.285714}
tapping:   {walls: all, amplitude: 0.78, duration: 1.0e-3, period: 0.4, shape: half-sine, start: 0.01}
particles: {from: ../prepared/wide.h5}
# Every step of the first pulse's 42 ms is written (output.window); to resolve every pulse add
#   --set output.window_period=0.4   (≈ 40 MB per repeat)
output:    {file: wide-all-dry.h5, interval: 1.0e-3, window: [0.008, 0.05], xdmf: false}
