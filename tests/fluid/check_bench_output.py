"""`fluid bench poiseuille --out FILE`: the stored P2 velocity equals the exact parabola u = 4·u_max·y(H − y)/H²,
v = 0 at every node (P2 represents it exactly: < 1e-10), and the P1 pressure falls linearly along the channel
with gradient −8·μ·u_max/H² (channel 2 × 1, u_max = 1, μ = 0.1; fluid/src/benchmarks/channel_benchmarks.cpp)."""
import subprocess
import sys
import tempfile
from pathlib import Path

import h5py
import numpy as np

fluid = sys.argv[1]
with tempfile.TemporaryDirectory() as d:
    out = Path(d) / "poiseuille.h5"
    subprocess.run([fluid, "bench", "poiseuille", "--level", "1", "--out", str(out)], check=True,
                   stdout=subprocess.DEVNULL)
    with h5py.File(out, "r") as f:
        nodes = f["/fluid/nodes"][()]
        velocity = f["/fluid/velocity"][()]
        pressure = f["/fluid/pressure"][()]
    length, height, u_max, mu = 2.0, 1.0, 1.0, 0.1
    y = nodes[:, 1]
    exact_u = 4 * u_max * y * (height - y) / height**2
    error_u = np.max(np.abs(velocity[:, 0] - exact_u))
    error_v = np.max(np.abs(velocity[:, 1]))
    assert len(pressure) < len(nodes), "pressure lives on the P1 vertices, numbered first"
    x_p = nodes[: len(pressure), 0]
    gradient = np.polyfit(x_p, pressure, 1)[0]
    print(f"nodes {len(nodes)}, |u - u_exact| {error_u:.2e}, |v| {error_v:.2e}, dp/dx {gradient:.12f}")
    assert error_u < 1e-10 and error_v < 1e-10, (error_u, error_v)
    assert abs(gradient + 8 * mu * u_max / height**2) < 1e-9, gradient
