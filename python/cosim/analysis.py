"""The measurements of tools/analyze as functions: each takes run files (or `+`-joined restart segments), writes
summary.json, CSV tables and PNG plots into a folder, and returns the summary as a dict."""
import csv
import json
import math
from pathlib import Path

import numpy as np

from . import measures, plots
from .runfile import read_fluid_frame, read_run_or_chain

FRONT_METHODS = measures.FRONT_METHODS  # the shock-front estimators, the default first (tools/analyze --front)


def finite_or_none(value):
    """The value with every non-finite float (NaN, ±inf: a measure a run does not support) replaced by None, so that
    it serialises as JSON null (RFC 8259 has no NaN)."""
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, dict):
        return {k: finite_or_none(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [finite_or_none(v) for v in value]
    return value


def to_json(summary, indent=None) -> str:
    """Strict JSON (no NaN): see finite_or_none."""
    return json.dumps(finite_or_none(summary), indent=indent, allow_nan=False)


def write_summary(path: Path, summary: dict) -> None:
    path.write_text(to_json(summary, indent=2))


def open_runs(files, out, labels=None):
    """(the output folder, created; the runs of `files`, each a file or '+'-joined segments; a label per run,
    default the file's stem)."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    runs = [read_run_or_chain(p) for p in files]
    labels = labels or [r.path.stem for r in runs]
    if len(labels) != len(runs):
        raise ValueError(f"{len(labels)} labels for {len(runs)} files")
    return out, runs, labels


def gravity_magnitude(run) -> float:
    g = run.scenario.get("gravity", [0.0, -9.81])
    return float(np.hypot(g[0], g[1]))


def measure_run(run, front: str = measures.FRONT_METHODS[0]) -> dict:
    """Every measurement one run supports; pulse measurements only where the output window covers a pulse.
    `shock_speed` is the front speed of the estimator `front` (measures.FRONT_METHODS: "peak", each particle's
    peak-speed time against its height, the default; "running-max", the paper's most-displaced particle;
    "arrival", arrival times); every pulse also carries each estimator's own speed."""
    if front not in measures.FRONT_METHODS:
        raise ValueError(f"shock front: unknown estimator {front!r}; one of {', '.join(measures.FRONT_METHODS)}")
    tapping = run.scenario.get("tapping")
    pulse_list = measures.pulses(tapping, float(run.frame_time[-1]))
    # Sec. 6.1: the centre of mass scaled to 1 at the start of the tapping (the packing relaxes before it).
    t_ref = pulse_list[0].start if pulse_list else None
    com_scaled = measures.scaled_centre_of_mass(run.com[:, 1], run.series_time, t_ref)
    young = float(run.material("young", float("nan")))
    density = float(run.material("density", float("nan")))
    out = {
        "file": str(run.path),
        "particles": run.particle_count,
        "simulated_time": float(run.series_time[-1]) if len(run.series_time) else 0.0,
        "com_reference_time": t_ref if t_ref is not None else float(run.series_time[0]),
        "com_scaled_final": float(com_scaled[-1]),
        "com_scaled_min": float(com_scaled[run.series_time >= (t_ref or 0.0)].min()),
        "final_potential_energy": float(run.potential_energy[-1]),
        "continuum_sound_speed": measures.continuum_sound_speed(young, density),
        "pulses": [],
        "_tapping": tapping,
    }
    g = gravity_magnitude(run)
    box = run.scenario.get("box", {})
    for pulse in pulse_list:
        span = measures.every_step_span(run.frame_time, pulse.start)
        if span is None or span[1] < pulse.start + pulse.duration:
            continue
        entry = {"start": pulse.start, "duration": pulse.duration}
        i0 = int(np.nonzero(run.frame_time >= pulse.start)[0][0])
        low = measures.lowest_layer_particle(run.position[i0], run.angle[i0], run.vertices, run.offsets,
                                             float(box.get("width", 1.0)))
        acc = measures.pulse_acceleration(run.frame_time, run.velocity[:, low, 1], pulse, g)
        entry.update(lowest_particle=low, gamma_mean=acc.gamma_mean, gamma_mean_abs=acc.gamma_mean_abs,
                     gamma_max=acc.gamma_max)
        # The same over every particle on the floor: how much the choice of "a particle" matters.
        layer = measures.floor_particles(run.position[i0], run.angle[i0], run.vertices, run.offsets)
        each = [measures.pulse_acceleration(run.frame_time, run.velocity[:, i, 1], pulse, g) for i in layer]
        if each:
            means = np.array([e.gamma_mean for e in each])
            peaks = np.array([e.gamma_max for e in each])
            entry["lowest_layer"] = {"particles": int(len(layer)), "gamma_mean_avg": float(means.mean()),
                                     "gamma_mean_range": [float(means.min()), float(means.max())],
                                     "gamma_max_avg": float(peaks.mean()),
                                     "gamma_max_range": [float(peaks.min()), float(peaks.max())]}
        # The fronts: every step from the pulse start to the end of the every-step window (at most 50 ms),
        # the particles' motion in the written steps before the pulse (at most 2 ms) taken out as creep.
        t_end = min(span[1], pulse.start + 0.05)
        pre_window = min(pulse.start - span[0], 2.0e-3)
        pre_window = pre_window if pre_window > 0 else None
        running = measures.shock_front(run.frame_time, run.position, pulse.start, t_end, pre_window=pre_window)
        peak = measures.peak_speed_front(run.frame_time, run.position, run.velocity, pulse.start, t_end,
                                         pre_window=pre_window)
        # Arrival-time front: threshold at least 0.1 % of the distance the floor would move in one pulse.
        amplitude = float((tapping or {}).get("amplitude", 0.0))
        threshold = max(1e-3 * amplitude * pulse.duration, 1e-12)
        arrival = measures.arrival_front(run.frame_time, run.position, pulse.start, t_end, threshold,
                                         pre_window=pre_window)
        chosen = {"peak": (peak.speed, peak.fit_points), "running-max": (running.speed, running.fit_points),
                  "arrival": (arrival.speed, int(np.isfinite(arrival.speed)) * int(len(arrival.heights)))}[front]
        entry.update(front_window=[pulse.start, t_end], pre_window=pre_window, shock_front_method=front,
                     shock_speed=chosen[0], shock_fit_points=chosen[1],
                     peak_front_speed=peak.speed, peak_front_points=peak.fit_points,
                     running_max_speed=running.speed, running_max_fit_points=running.fit_points,
                     arrival_front_speed=arrival.speed, arrival_front_particles=int(len(arrival.heights)))
        entry["_acc"], entry["_front"], entry["_arrival"], entry["_peak"] = acc, running, arrival, peak
        out["pulses"].append(entry)
    return out


def wall_pulse_acceleration(run):
    """(t, a) of the first pulse's wall velocity derivative for the half-sine law (scenario::pulse_velocity:
    v = A·sin(π·τ/T), so a = A·π/T·cos(π·τ/T)); None for other shapes or without tapping."""
    tapping = run.scenario.get("tapping")
    if not tapping or tapping.get("shape", "half-sine") != "half-sine":
        return None
    t0, T, A = float(tapping.get("start", 0.0)), float(tapping.get("duration", 1e-3)), float(tapping["amplitude"])
    t = np.linspace(t0, t0 + T, 200)
    return t, A * np.pi / T * np.cos(np.pi * (t - t0) / T)


def pulse_peak_frame(run):
    """The frame at the middle of the first pulse (the wall's peak velocity), when the frames resolve it."""
    pulse_list = measures.pulses(run.scenario.get("tapping"), float(run.frame_time[-1]))
    if not pulse_list:
        return None
    mid = pulse_list[0].start + 0.5 * pulse_list[0].duration
    k = int(np.argmin(np.abs(run.frame_time - mid)))
    return k if abs(run.frame_time[k] - mid) <= 0.25 * pulse_list[0].duration else None


def write_csv(path: Path, header: list[str], rows) -> None:
    with path.open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)


PULSE_COLUMNS = ["label", "pulse", "start_s", "lowest_particle", "gamma_mean", "gamma_max", "layer_particles",
                 "layer_gamma_mean", "layer_gamma_max", "shock_speed_m_per_s", "arrival_front_speed_m_per_s",
                 "shock_front_method", "peak_front_speed_m_per_s", "running_max_speed_m_per_s"]


def pulse_rows(label: str, result: dict):
    """pulses.csv: one row per pulse the run resolves (every step written), numbered from 1 in the run's tapping."""
    starts = [p.start for p in measures.pulses(result.get("_tapping"), result["simulated_time"] + 1.0)]
    for e in result["pulses"]:
        layer = e.get("lowest_layer", {})
        number = 1 + int(np.argmin(np.abs(np.array(starts) - e["start"]))) if starts else ""
        yield [label, number, f"{e['start']:.9g}", e["lowest_particle"], f"{e['gamma_mean']:.6g}",
               f"{e['gamma_max']:.6g}", layer.get("particles", 0), f"{layer.get('gamma_mean_avg', float('nan')):.6g}",
               f"{layer.get('gamma_max_avg', float('nan')):.6g}", f"{e['shock_speed']:.6g}",
               f"{e['arrival_front_speed']:.6g}", e["shock_front_method"], f"{e['peak_front_speed']:.6g}",
               f"{e['running_max_speed']:.6g}"]


def public(d: dict) -> dict:
    return {k: ([public(p) for p in v] if k == "pulses" else v) for k, v in d.items() if not k.startswith("_")}


def runs(files, out, labels=None, compare: bool = False, front: str = measures.FRONT_METHODS[0]) -> dict:
    """`tools/analyze run|compare`: every measurement of each run (see measure_run), keyed by label (default: the
    file's stem); writes summary.json, com.csv, pulses.csv and the plots (centre of mass, shock front, pulse
    acceleration; without `compare`, snapshots of each run) into the folder `out`. Returns the summary."""
    out, runs, labels = open_runs(files, out, labels)
    results = {lab: measure_run(r, front) for lab, r in zip(labels, runs)}
    curves = {lab: (r.series_time, measures.scaled_centre_of_mass(r.com[:, 1], r.series_time,
                                                                  res["com_reference_time"]))
              for (lab, res), r in zip(results.items(), runs)}
    t_end = max(float(r.series_time[-1]) for r in runs)
    t_first = min(res["com_reference_time"] for res in results.values())
    plots.centre_of_mass(curves, out / "com.png", zoom_after=t_first + 0.1 * (t_end - t_first))
    fronts = {lab: res["pulses"][0]["_front"] for lab, res in results.items() if res["pulses"]}
    accels = {lab: res["pulses"][0]["_acc"] for lab, res in results.items() if res["pulses"]}
    if fronts:
        arrivals = {lab: res["pulses"][0]["_arrival"] for lab, res in results.items() if res["pulses"]}
        peaks = {lab: res["pulses"][0]["_peak"] for lab, res in results.items() if res["pulses"]}
        plots.shock_front(fronts, out / "shock_front.png", arrivals, peaks)
        plots.pulse_acceleration(accels, gravity_magnitude(runs[0]), out / "pulse_acceleration.png",
                                 wall_pulse_acceleration(runs[0]))
    if not compare:
        for r, lab in zip(runs, labels):
            box = r.scenario.get("box", {})
            wh = (box.get("width"), box.get("height")) if box else None
            last = len(r.frame_time) - 1
            plots.snapshot(r, 0, out / f"{lab}_first.png", wh, read_fluid_frame(r.path, 0))
            plots.snapshot(r, last, out / f"{lab}_last.png", wh, read_fluid_frame(r.path, last))
            peak = pulse_peak_frame(r)
            if peak is not None:
                plots.snapshot(r, peak, out / f"{lab}_pulse.png", wh, read_fluid_frame(r.path, peak))
    write_csv(out / "com.csv", ["label", "t_s", "com_scaled"],
              ([lab, f"{t:.9g}", f"{c:.12g}"] for lab, (ts, cs) in curves.items() for t, c in zip(ts, cs)))
    write_csv(out / "pulses.csv", PULSE_COLUMNS, (row for lab, res in results.items() for row in pulse_rows(lab, res)))
    summary = {lab: public(res) for lab, res in results.items()}
    write_summary(out / "summary.json", summary)
    return summary


def friction(files, out) -> dict:
    """`tools/analyze friction`: the final potential energy against the friction coefficient μ of each run and its
    power-law fit (Fig. 6); writes summary.json, friction.csv and the plots into `out`. Returns the summary."""
    out, runs, _ = open_runs(files, out)
    mu = np.array([float(r.material("friction", 0.0)) for r in runs])
    energy = np.array([float(r.potential_energy[-1]) for r in runs])
    order = np.argsort(mu)
    mu, energy = mu[order], energy[order]
    fit = measures.power_law_fit(mu, energy)
    plots.friction_energy(mu, energy, fit, out / "friction_energy.png")
    curves = {f"μ={runs[i].material('friction', 0.0)}": (runs[i].series_time,
              measures.scaled_centre_of_mass(runs[i].com[:, 1])) for i in order}
    plots.centre_of_mass(curves, out / "com.png")
    monotone = bool(np.all(np.diff(energy) >= 0))
    summary = {"friction": mu.tolist(), "final_potential_energy": energy.tolist(),
               "power_law": {"prefactor": fit.prefactor, "exponent": fit.exponent},
               "energy_increases_with_friction": monotone}
    if mu[0] == 0.0 and len(mu) >= 3:
        # The excess over the frictionless limit, E(μ) − E(0) = a·μ^b: the power law of a quantity that vanishes
        # with μ (E itself tends to E(0) > 0, so its log-log slope flattens towards μ → 0).
        excess = measures.power_law_fit(mu, energy - energy[0])
        summary["excess_power_law"] = {"prefactor": excess.prefactor, "exponent": excess.exponent,
                                       "frictionless_energy": float(energy[0])}
    write_csv(out / "friction.csv", ["friction", "final_potential_energy_J_per_m"],
              ([f"{m:.6g}", f"{e:.12g}"] for m, e in zip(mu, energy)))
    write_summary(out / "summary.json", summary)
    return summary


# Where a tap's energy went (docs/output.md "The energy budget"): the budget's lines, each the change over the tap.
ENERGY_SUPPLIED = ("energy_wall_work", "energy_contact_model_work")
ENERGY_DISSIPATED = ("energy_normal_damping", "energy_tangential_damping", "energy_sliding")
ENERGY_STORED = ("potential_energy", "energy_kinetic_translational", "energy_kinetic_rotational", "energy_elastic",
                 "energy_tangential_spring")
# A coupled run with a fluid: the work of the fluid's loads on the particles (negative: energy handed to the fluid),
# then the fluid's own lines (its kinetic energy, its viscous dissipation, gravity's work on it).
ENERGY_FLUID = ("energy_fluid_load_work", "energy_fluid_kinetic", "energy_viscous_dissipation",
                "energy_fluid_gravity_work")


def energy_intervals(run):
    """The intervals of `tools/analyze energy`: before the first pulse (when the run starts before it), then each tap
    from its pulse's start to the next one's (the last to the run's end). (label, start, end) in s."""
    t0, t_end = float(run.series_time[0]), float(run.series_time[-1])
    starts = [p.start for p in measures.pulses(run.scenario.get("tapping"), t_end) if p.start < t_end - 1e-12]
    edges = [t0] + [t for t in starts if t > t0 + 1e-12] + [t_end]
    labels = (["before"] if not starts or starts[0] > t0 + 1e-12 else []) + [f"tap {k + 1}" for k in range(len(starts))]
    return [(lab, a, b) for lab, a, b in zip(labels, edges[:-1], edges[1:])]


def energy_split(run) -> list[dict]:
    """Per interval of energy_intervals: the change of every line of the budget (J/m), and each as a fraction of
    what the walls supplied in it. The particles' lines balance: Σ dissipated + Σ Δstored = wall work + contact-model
    work (+ fluid-load work in a coupled run) + Δresidual (the integrator's error). A coupled run adds the fluid's
    lines (ENERGY_FLUID): what the fluid took from the particles (−fluid-load work) went into its kinetic energy
    and its viscous dissipation, less gravity's work on it and the walls' power on it (not booked)."""
    if "energy_residual" not in run.energy:
        raise ValueError(f"{run.path}: no energy budget (/series/energy; written by dem run, dem prepare and "
                         "coupler run)")
    columns = {**run.energy, "potential_energy": run.potential_energy}
    fluid = ENERGY_FLUID if all(k in run.energy for k in ENERGY_FLUID) else ()
    lines = ENERGY_SUPPLIED + ENERGY_DISSIPATED + ENERGY_STORED + ("energy_residual",) + fluid
    rows = []
    for label, a, b in energy_intervals(run):
        change = {k: float(np.interp(b, run.series_time, columns[k]) - np.interp(a, run.series_time, columns[k]))
                  for k in lines}
        # Before the first pulse the walls are at rest: no work to take fractions of (only round-off)
        wall = change["energy_wall_work"] if label != "before" else 0.0
        rows.append({"interval": label, "start": a, "end": b, "change": change,
                     "fraction_of_wall_work": {k: (v / wall if wall > 0.0 else None) for k, v in change.items()}})
    return rows


def energy(files, out, labels=None) -> dict:
    """`tools/analyze energy`: where the energy of each run went, per tap (energy_split): summary.json, energy.csv
    (a row per run, interval and line) and energy.png (per tap, the fractions of the wall work)."""
    out, runs, labels = open_runs(files, out, labels)
    summary = {lab: {"file": str(r.path), "intervals": energy_split(r)} for lab, r in zip(labels, runs)}
    write_csv(out / "energy.csv", ["label", "interval", "start_s", "end_s", "line", "change_J_per_m",
                                   "fraction_of_wall_work"],
              ([lab, row["interval"], f"{row['start']:.9g}", f"{row['end']:.9g}", k, f"{v:.9g}",
                "" if row["fraction_of_wall_work"][k] is None else f"{row['fraction_of_wall_work'][k]:.6g}"]
               for lab, res in summary.items() for row in res["intervals"] for k, v in row["change"].items()))
    plots.energy_split({lab: res["intervals"] for lab, res in summary.items()}, out / "energy.png")
    write_summary(out / "summary.json", summary)
    return summary


def taps(files, out, labels=None, at=None) -> dict:
    """The centre of mass of each run relative to its own start, y(t)/y(0) − 1, at fixed times: for runs that
    do not resolve every pulse step (one tap period, immersed), and for comparing consolidation with tapping."""
    out, runs, labels = open_runs(files, out, labels)
    summary, curves = {}, {}
    for lab, r in zip(labels, runs):
        t_end = float(r.series_time[-1])
        pulse_list = [p for p in measures.pulses(r.scenario.get("tapping"), t_end) if p.start < t_end - 1e-9]
        at = sorted(set(at or [p.start for p in pulse_list] + [t_end]))
        change = measures.relative_change_at(r.series_time, r.com[:, 1], at)
        summary[lab] = {"file": str(r.path), "density": float(r.material("density", 0.0)),
                        "simulated_time": t_end, "com_start": float(r.com[0, 1]),
                        "pulse_starts": [p.start for p in pulse_list],
                        # null past the run's end (+1 µs, a tenth of a DEM step), e.g. of a run stopped early:
                        # relative_change_at would repeat its last row
                        "com_change": {f"{t:.6g}": (float(c) if t <= t_end + 1e-6 else None)
                                       for t, c in zip(at, change)},
                        "com_change_min": float(r.com[:, 1].min() / r.com[0, 1] - 1.0),
                        "kinetic_energy_final": float(r.kinetic_energy[-1])}
        curves[lab] = (r.series_time, r.com[:, 1] / r.com[0, 1] - 1.0)
    plots.centre_of_mass_change(curves, out / "com_change.png")
    write_csv(out / "taps.csv", ["label", "t_s", "com_change"],
              ([lab, t, "" if c is None else f"{c:.9g}"] for lab, res in summary.items()
               for t, c in res["com_change"].items()))
    write_summary(out / "summary.json", summary)
    return summary
