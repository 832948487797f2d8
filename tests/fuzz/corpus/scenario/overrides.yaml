time:      {end: 0.8}
box:       {width: 0.03, height: 0.2}
material:  {density: 5000, young: 1.0e6, damping: 1.5, friction: 0.3, tangential_ratio: 0.285714}
tapping:   {walls: bottom, amplitude: 0.1, duration: 1.0e-3, period: 0.4, shape: half-sine, start: 0.005, count: 2}
particles: {generate: {count: 20, length_scale: 1.0e-3, corners: [3, 7], seed: 4}}
#set material.friction=0.5
#set tapping.walls=all
#set gravity=[0,-1]
#set output.window=[0.004,0.012]
