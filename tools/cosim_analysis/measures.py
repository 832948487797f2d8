"""The paper's measurements as pure functions on arrays (no I/O), each with the definition it implements.

Conventions: times in s, lengths in m, accelerations in m/s^2; g = |gravity| of the scenario (9.81 by default).
"""
from dataclasses import dataclass

import numpy as np


def scaled_centre_of_mass(com_y: np.ndarray) -> np.ndarray:
    """Sec. 6.1: the height of the centre of mass scaled to 1 at the start."""
    return com_y / com_y[0]


@dataclass
class Pulse:
    start: float      # s, beginning of the pulse
    duration: float   # s


def pulses(tapping: dict, t_end: float) -> list[Pulse]:
    """The tapping pulses of a scenario's `tapping` section that begin before t_end."""
    if not tapping:
        return []
    start = float(tapping.get("start", 0.0))
    period = float(tapping.get("period", 0.4))
    duration = float(tapping.get("duration", 1.0e-3))
    count = tapping.get("count")
    out = []
    k = 0
    while start + k * period < t_end and (count is None or k < int(count)):
        out.append(Pulse(start + k * period, duration))
        k += 1
    return out


@dataclass
class ShockFront:
    times: np.ndarray        # s, the output steps inside the pulse window
    heights: np.ndarray      # m, height of the particle with the largest displacement in that step (Fig. 8)
    speed: float             # m/s, least-squares slope of the front (see shock_front)
    fit_intercept: float     # m
    fit_points: int


def shock_front(frame_time, position, t0: float, t1: float, floor_y: float = 0.0) -> ShockFront:
    """Fig. 8: in every step of [t0, t1] the particle with the largest displacement since the previous step, and
    its height. The front is the running maximum of that height (the furthest the disturbance has reached); its
    speed is the least-squares slope of the front over the points where it advances, up to the top of the
    packing. Needs every step written in [t0, t1] (the output window)."""
    sel = np.nonzero((frame_time >= t0) & (frame_time <= t1))[0]
    if len(sel) < 3:
        raise ValueError(f"shock front: only {len(sel)} frames in [{t0}, {t1}]; write every step there "
                         "(output.window)")
    disp = np.linalg.norm(position[sel[1:]] - position[sel[:-1]], axis=2)   # (steps, N)
    leader = np.argmax(disp, axis=1)
    times = frame_time[sel[1:]]
    heights = position[sel[1:], :, 1][np.arange(len(leader)), leader] - floor_y
    front = np.maximum.accumulate(heights)
    advancing = np.concatenate([[True], np.diff(front) > 0])
    top = position[sel[0], :, 1].max() - floor_y
    mask = advancing & (front < 0.9 * top)
    if mask.sum() < 2:
        mask = advancing
    if mask.sum() < 2:
        return ShockFront(times, heights, float("nan"), float("nan"), int(mask.sum()))
    slope, intercept = np.polyfit(times[mask], front[mask], 1)
    return ShockFront(times, heights, float(slope), float(intercept), int(mask.sum()))


@dataclass
class ArrivalFront:
    heights: np.ndarray      # m, heights of the particles the disturbance reached inside the window
    arrival: np.ndarray      # s, the time each of them first moved by more than the threshold
    speed: float             # m/s, least-squares slope of height against arrival time


def arrival_front(frame_time, position, t0: float, t1: float, threshold: float,
                  floor_y: float = 0.0) -> ArrivalFront:
    """The shock front from arrival times, robust to rattlers: a particle's arrival is the first frame in
    [t0, t1] where its displacement from its position at t0 exceeds `threshold` (m); the front speed is the
    inverse slope of arrival time against height, fitted by least squares, then refitted once without the
    outliers (residual above 3 robust standard deviations, 1.4826·MAD): a rattler that moves early is one such
    outlier, where it would set the running maximum of `shock_front` at once."""
    sel = np.nonzero((frame_time >= t0) & (frame_time <= t1))[0]
    if len(sel) < 3:
        raise ValueError(f"arrival front: only {len(sel)} frames in [{t0}, {t1}]")
    disp = np.linalg.norm(position[sel] - position[sel[0]][None, :, :], axis=2)   # (frames, N)
    moved = disp > threshold
    reached = moved.any(axis=0)
    first = np.argmax(moved, axis=0)
    heights = position[sel[0], reached, 1] - floor_y
    arrival = frame_time[sel][first[reached]]
    if reached.sum() < 3 or np.ptp(heights) == 0.0:
        return ArrivalFront(heights, arrival, float("nan"))
    slowness, offset = np.polyfit(heights, arrival, 1)
    residual = arrival - (offset + slowness * heights)
    spread = 1.4826 * np.median(np.abs(residual - np.median(residual)))
    keep = np.abs(residual) <= 3.0 * spread if spread > 0 else np.ones_like(residual, dtype=bool)
    if keep.sum() >= 3:
        slowness, _ = np.polyfit(heights[keep], arrival[keep], 1)
    return ArrivalFront(heights, arrival, float(1.0 / slowness) if slowness > 0 else float("nan"))


@dataclass
class PulseAcceleration:
    times: np.ndarray         # s
    accel_y: np.ndarray       # m/s^2, vertical acceleration of the particle
    gamma_mean: float         # mean over the pulse of the upward acceleration, over g (the paper's Γ̄)
    gamma_max: float          # maximum upward acceleration over the pulse, over g (Γ_max)


def pulse_acceleration(frame_time, velocity_y, pulse: Pulse, g: float) -> PulseAcceleration:
    """Fig. 7: acceleration of one particle during a pulse, by central differences of its velocity over the
    frames of the pulse window. Γ̄ = (1/T) ∫_pulse max(a_y, 0) dt / g and Γ_max = max a_y / g over the pulse of
    duration T: the mean and peak upward acceleration the pulse imparts, in units of gravity."""
    t = frame_time
    a = np.gradient(velocity_y, t)
    inside = (t >= pulse.start) & (t <= pulse.start + pulse.duration)
    if inside.sum() < 3:
        raise ValueError("pulse acceleration: fewer than 3 frames inside the pulse; write every step there")
    ti, ai = t[inside], a[inside]
    up = np.maximum(ai, 0.0)
    mean = np.trapz(up, ti) / pulse.duration
    return PulseAcceleration(ti, ai, float(mean / g), float(ai.max() / g))


def lowest_layer_particle(position0: np.ndarray, box_width: float) -> int:
    """A particle of the lowest layer: among the particles whose centre is within the lowest tenth of the
    packing's height range, the one nearest the middle of the box (away from the side walls)."""
    y = position0[:, 1]
    low = np.nonzero(y <= y.min() + 0.1 * (y.max() - y.min()))[0]
    return int(low[np.argmin(np.abs(position0[low, 0] - 0.5 * box_width))])


@dataclass
class PowerLaw:
    prefactor: float
    exponent: float


def power_law_fit(x: np.ndarray, y: np.ndarray) -> PowerLaw:
    """Fig. 6: y = a·x^b fitted by least squares in log-log (points with x > 0 and y > 0 only)."""
    keep = (x > 0) & (y > 0)
    if keep.sum() < 2:
        raise ValueError("power-law fit needs at least two points with x > 0 and y > 0")
    b, log_a = np.polyfit(np.log(x[keep]), np.log(y[keep]), 1)
    return PowerLaw(float(np.exp(log_a)), float(b))


def continuum_sound_speed(young: float, density: float) -> float:
    """c = sqrt(Y/ρ), the sound speed of the continuum material (Sec. 1, 7.1), per 1 m depth units."""
    return float(np.sqrt(young / density))
