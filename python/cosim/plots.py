"""PNG plots of the measurements (matplotlib, no display needed)."""
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import PolyCollection  # noqa: E402


def centre_of_mass(curves: dict, path, zoom_after: float | None = None):
    """Figs. 5, 9-11: scaled centre of mass against time, one curve per run, and a zoomed lower panel."""
    fig, axes = plt.subplots(2 if zoom_after is not None else 1, 1, figsize=(7, 6 if zoom_after else 3.5),
                             squeeze=False)
    for label, (t, y) in curves.items():
        axes[0, 0].plot(t, y, label=label, lw=1)
    axes[0, 0].set_xlabel("t [s]")
    axes[0, 0].set_ylabel("centre of mass (scaled)")
    axes[0, 0].legend()
    if zoom_after is not None:
        for label, (t, y) in curves.items():
            keep = t >= zoom_after
            axes[1, 0].plot(t[keep], y[keep], label=label, lw=1)
        axes[1, 0].set_xlabel("t [s]")
        axes[1, 0].set_ylabel("zoom")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def centre_of_mass_change(curves: dict, path):
    """Centre of mass against the start of each run, y(t)/y(0) − 1, one curve per run."""
    fig, ax = plt.subplots(figsize=(7, 4))
    for label, (t, dy) in curves.items():
        ax.plot(t, dy, label=label, lw=1)
    ax.axhline(0.0, color="0.6", lw=0.5)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("centre of mass y(t)/y(0) − 1")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def shock_front(fronts: dict, path, arrivals: dict | None = None, peaks: dict | None = None):
    """Fig. 8: height of the most displaced particle per step, with the fitted front over the heights it was fitted
    to; beside it (when given) the arrival time of the disturbance at each particle's height, and each particle's
    peak-speed time against its height with the fitted front (outliers hollow)."""
    panels = 1 + bool(arrivals) + bool(peaks)
    fig, axes = plt.subplots(1, panels, figsize=(6 * panels, 4), squeeze=False)
    ax = axes[0, 0]
    for (label, front), marker in zip(fronts.items(), ["*", "o", "s", "^"]):
        ax.plot(front.times * 1e3, front.heights * 1e3, marker, ms=3, ls="none", label=label)
        if np.isfinite(front.speed):
            top = front.heights.max()
            t_line = front.times[(front.fit_intercept + front.speed * front.times) <= top]
            ax.plot(t_line * 1e3, (front.fit_intercept + front.speed * t_line) * 1e3, "--", lw=1,
                    label=f"{label}: {front.speed:.2f} m/s")
    ax.set_xlabel("t [ms]")
    ax.set_ylabel("height of the most displaced particle [mm]")
    ax.legend(fontsize=8)
    if arrivals:
        ax = axes[0, 1]
        for (label, arr), marker in zip(arrivals.items(), ["*", "o", "s", "^"]):
            ax.plot(arr.arrival * 1e3, arr.heights * 1e3, marker, ms=3, ls="none",
                    label=f"{label}: {arr.speed:.2f} m/s")
        ax.set_xlabel("arrival time [ms]")
        ax.set_ylabel("particle height [mm]")
        ax.legend(fontsize=8)
    if peaks:
        ax = axes[0, panels - 1]
        for (label, pk), marker in zip(peaks.items(), ["*", "o", "s", "^"]):
            line, = ax.plot(pk.peak_time[pk.kept] * 1e3, pk.heights[pk.kept] * 1e3, marker, ms=3, ls="none",
                            label=f"{label}: {pk.speed:.2f} m/s")
            ax.plot(pk.peak_time[~pk.kept] * 1e3, pk.heights[~pk.kept] * 1e3, marker, ms=4, ls="none", mfc="none",
                    color=line.get_color())
            if np.isfinite(pk.speed) and len(pk.heights):
                h = np.array([0.0, pk.heights.max()])
                ax.plot((pk.fit_intercept + h / pk.speed) * 1e3, h * 1e3, "--", lw=1, color=line.get_color())
        ax.set_xlabel("time of the peak speed [ms]")
        ax.set_ylabel("particle height [mm]")
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def pulse_acceleration(accels: dict, g: float, path, wall=None):
    """Fig. 7: acceleration of a lowest-layer particle during a pulse, in units of g; `wall` = (t, a) of the
    wall's (dummy) surface velocity's derivative, the "intensity of the original pulse", dashed."""
    fig, ax = plt.subplots(figsize=(6, 4))
    if wall is not None:
        ax.plot(wall[0] * 1e3, wall[1] / g, "k--", lw=1, label="wall (dummy) velocity, d/dt")
    for label, acc in accels.items():
        ax.plot(acc.times * 1e3, acc.accel_y / g, lw=1,
                label=f"{label}: Γ̄={acc.gamma_mean:.1f}, Γmax={acc.gamma_max:.1f}")
    ax.set_xlabel("t [ms]")
    ax.set_ylabel("a / g")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def friction_energy(mu, energy, fit, path):
    """Fig. 6: final potential energy against μ, double logarithmic, with the power-law fit."""
    fig, ax = plt.subplots(figsize=(5, 4))
    ax.loglog(mu, energy, "o", mfc="none")
    m = np.geomspace(min(x for x in mu if x > 0), max(mu), 50)
    ax.loglog(m, fit.prefactor * m ** fit.exponent, "-", label=f"{fit.prefactor:.4g}·μ^{fit.exponent:.3f}")
    ax.set_xlabel("μ")
    ax.set_ylabel("final potential energy [J/m]")
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def snapshot(run, frame: int, path, box=None, fluid=None):
    """The packing at one frame, particles coloured by speed; underneath, when given (runfile.FluidFrame), the
    pore mesh of that frame coloured by the fluid speed, else the first stored pore mesh when there is one."""
    fig, ax = plt.subplots(figsize=(6.5 if fluid is not None else 5, 6))
    nodes = run.extra.get("/fluid/mesh/nodes")
    tris = run.extra.get("/fluid/mesh/triangles")
    if fluid is not None and len(fluid.triangles):
        speed_f = np.linalg.norm(fluid.velocity, axis=1)
        tc = ax.tripcolor(fluid.nodes[:, 0], fluid.nodes[:, 1], fluid.triangles, speed_f, shading="gouraud",
                          cmap="Blues")
        fig.colorbar(tc, ax=ax, label="fluid |u| [m/s]")
    elif nodes is not None and tris is not None and nodes.ndim == 2:
        ax.triplot(nodes[:, 0], nodes[:, 1], tris[:, :3], lw=0.2, color="0.6")
    polys = [run.world_polygon(frame, i) for i in range(run.particle_count)]
    speed = np.linalg.norm(run.velocity[frame], axis=1)
    pc = PolyCollection(polys, array=speed, cmap="viridis", edgecolor="k", linewidth=0.3)
    ax.add_collection(pc)
    fig.colorbar(pc, ax=ax, label="|v| [m/s]")
    if box:
        ax.plot([0, 0, box[0], box[0]], [box[1], 0, 0, box[1]], "k-", lw=1)
    ax.autoscale()
    ax.set_aspect("equal")
    ax.set_title(f"t = {run.frame_time[frame]:.4f} s")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def energy_split(intervals: dict, path):
    """`tools/analyze energy`: per run and tap, a bar of where the walls' work went (fractions of it): the
    dissipations and the changes of the stored energies, stacked (negative changes below zero)."""
    lines = [("energy_normal_damping", "normal damping"), ("energy_tangential_damping", "tangential damping"),
             ("energy_sliding", "Coulomb sliding"), ("potential_energy", "Δ potential"),
             ("energy_elastic", "Δ elastic (contacts)"), ("energy_tangential_spring", "Δ tangential springs"),
             ("energy_kinetic_translational", "Δ kinetic"), ("energy_kinetic_rotational", "Δ kinetic, rotation"),
             ("to_fluid", "to the fluid (−fluid-load work)")]
    # A dry run has no fluid line: its share is 0. A coupled run's −fluid-load work is what the fluid took.
    bars = [(f"{lab}\n{row['interval']}",
             {**row["fraction_of_wall_work"], "to_fluid": -row["fraction_of_wall_work"].get("energy_fluid_load_work", 0.0)})
            for lab, rows in intervals.items()
            for row in rows if row["fraction_of_wall_work"]["energy_wall_work"] is not None]
    fig, ax = plt.subplots(figsize=(max(6, 0.9 * len(bars) + 3), 4))
    x = np.arange(len(bars))
    up, down = np.zeros(len(bars)), np.zeros(len(bars))
    for key, name in lines:
        v = np.array([f[key] for _, f in bars]) if bars else np.zeros(0)
        base = np.where(v >= 0, up, down)
        ax.bar(x, v, bottom=base, label=name)
        up, down = up + np.where(v >= 0, v, 0), down + np.where(v < 0, v, 0)
    ax.axhline(1.0, color="k", lw=0.8, ls="--")
    ax.set_xticks(x, [b for b, _ in bars], fontsize=7)
    ax.set_ylabel("fraction of the walls' work")
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.0, 1.0))
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)

