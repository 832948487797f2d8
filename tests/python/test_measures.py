"""Unit tests of cosim.measures and cosim.runfile on synthetic data whose answers are known in closed form."""
import csv
import json
import unittest
from pathlib import Path

import numpy as np

from cosim import measures
from cosim.runfile import RunFileError, read_fluid_frame, read_run_or_chain


class ShockFront(unittest.TestCase):
    def test_front_moving_at_known_speed(self):
        # A column of 40 particles 1.5 mm apart; particle i starts moving when a front of speed c = 2.5 m/s
        # reaches it, and then moves with a displacement per step that decays behind the front, so in every step
        # the most displaced particle is the one the front has just reached.
        c, dt = 2.5, 1.0e-6
        heights = 0.75e-3 + 1.5e-3 * np.arange(40)
        t = np.arange(0.0, 3.0e-2, dt)
        arrival = heights / c
        elapsed = np.clip(t[:, None] - arrival[None, :], 0.0, None)
        ux = 1e-4 * (1.0 - np.exp(-elapsed / 2e-5))           # saturating displacement after arrival
        pos = np.zeros((len(t), 40, 2))
        pos[:, :, 0] = ux
        pos[:, :, 1] = heights
        front = measures.shock_front(t, pos, 0.0, t[-1])
        # The front is sampled at particle spacing h = 1.5 mm: its staircase slope is exact on average.
        self.assertAlmostEqual(front.speed, c, delta=0.02 * c)


class ArrivalFront(unittest.TestCase):
    def test_front_with_a_rattler(self):
        # The same column as above, plus a rattler at the top that moves from the first step on: the arrival
        # fit keeps the front speed, one outlier among 40 points.
        c, dt = 2.5, 1.0e-6
        heights = 0.75e-3 + 1.5e-3 * np.arange(40)
        t = np.arange(0.0, 3.0e-2, dt)
        elapsed = np.clip(t[:, None] - (heights / c)[None, :], 0.0, None)
        pos = np.zeros((len(t), 40, 2))
        pos[:, :, 0] = 1e-4 * (1.0 - np.exp(-elapsed / 2e-5))
        pos[:, :, 1] = heights
        pos[:, -1, 0] = 1e-5 * np.sin(2e4 * t)             # the rattler
        front = measures.arrival_front(t, pos, 0.0, t[-1], threshold=1e-6)
        self.assertEqual(len(front.heights), 40)
        # The rattler's point is rejected as an outlier: the front is then sampled as cleanly as without it
        # (arrival times quantised by dt and the threshold crossing: well inside 1 %).
        self.assertAlmostEqual(front.speed, c, delta=0.01 * c)

        clean = measures.arrival_front(t, pos[:, :-1], 0.0, t[-1], threshold=1e-6)
        self.assertAlmostEqual(clean.speed, c, delta=0.005 * c)


def column_with_front(t, c, heights):
    """The synthetic column of the tests above: particle i moves in x once a front of speed c reaches it."""
    elapsed = np.clip(t[:, None] - (heights / c)[None, :], 0.0, None)
    pos = np.zeros((len(t), len(heights), 2))
    pos[:, :, 0] = 1e-4 * (1.0 - np.exp(-elapsed / 2e-5))
    pos[:, :, 1] = heights
    return pos


class FrontsWithCreep(unittest.TestCase):
    """A packing that is still creeping when the pulse starts (a reloaded packing re-settles): the pre-pulse motion
    must be taken out, otherwise the creep sets the front. The window starts 1 ms before the pulse at t = 0."""
    c, dt = 2.5, 1.0e-6
    heights = 0.75e-3 + 1.5e-3 * np.arange(40)
    t = np.arange(-1.0e-3, 3.0e-2, dt)

    def test_running_max_front_with_a_creeping_top_particle(self):
        pos = column_with_front(self.t, self.c, self.heights)
        rng = np.random.default_rng(7)
        creep = rng.uniform(0.01, 0.2, size=40)                 # m/s, every particle drifts sideways at its rate
        creep[-1] = 15.0   # the top particle: 3x the largest step displacement of the pulse (1e-4 m / 2e-5 s = 5 m/s)
        pos[:, :, 0] += creep[None, :] * (self.t - self.t[0])[:, None]
        # Literally (every particle competes), the top particle leads every step: the running maximum sits at the
        # top from the first step and nothing below 0.9 of the top advances.
        literal = measures.shock_front(self.t, pos, 0.0, self.t[-1])
        self.assertTrue(np.isnan(literal.speed) or abs(literal.speed - self.c) > 0.5 * self.c)
        # Against each particle's own pre-pulse step displacement (x3), the creepers drop out: the top particle
        # never moves 3x its creep (5 + 15 < 3 x 15), the others only where the front is (the pulse's 5e-6 m per
        # step against at most 2e-7 m of creep). The heights are untouched by a sideways drift, so the front is
        # the clean one of test_front_moving_at_known_speed, within its 2 %.
        robust = measures.shock_front(self.t, pos, 0.0, self.t[-1], pre_window=1.0e-3)
        self.assertAlmostEqual(robust.speed, self.c, delta=0.02 * self.c)

    def test_arrival_front_with_creep_everywhere(self):
        pos = column_with_front(self.t, self.c, self.heights)
        rng = np.random.default_rng(11)
        drift = rng.uniform(-1e-3, 1e-3, size=(40, 2))          # m/s: 30 ms of it moves a particle up to 30 µm
        pos += drift[None, :, :] * (self.t - self.t[0])[:, None, None]
        threshold = 1e-6                                         # m, 1 % of the pulse's displacement
        # Fixed threshold: every particle whose drift covers 1 µm before the front reaches it arrives early
        # (|v| = 1e-3 m/s takes 1 ms) and the slope is wrong by far more than the 1 % of the clean column.
        literal = measures.arrival_front(self.t, pos, 0.0, self.t[-1], threshold)
        self.assertTrue(np.isnan(literal.speed) or abs(literal.speed - self.c) > 0.05 * self.c)
        # Drift from the pre-pulse millisecond taken out (it is exactly linear here, so it cancels exactly): the
        # clean column's answer, within the clean test's 0.5 %.
        robust = measures.arrival_front(self.t, pos, 0.0, self.t[-1], threshold, pre_window=1.0e-3)
        self.assertEqual(len(robust.heights), 40)
        self.assertAlmostEqual(robust.speed, self.c, delta=0.005 * self.c)

    def test_pre_window_must_hold_frames(self):
        pos = column_with_front(self.t, self.c, self.heights)
        with self.assertRaises(ValueError):
            measures.shock_front(self.t[1000:], pos[1000:], 0.0, self.t[-1], pre_window=1.0e-3)


def column_velocity(t, c, heights):
    """The velocity of column_with_front: 5 m/s·exp(-elapsed/2e-5) in x once the front has reached a particle, so each
    particle's peak speed is in the first frame at or after its arrival h/c."""
    elapsed = t[:, None] - (heights / c)[None, :]
    vel = np.zeros((len(t), len(heights), 2))
    vel[:, :, 0] = np.where(elapsed >= 0.0, 5.0 * np.exp(-np.clip(elapsed, 0.0, None) / 2e-5), 0.0)
    return vel


class PeakSpeedFront(unittest.TestCase):
    """The default estimator: each particle's peak-speed time against its height."""
    c, dt = 2.5, 1.0e-6
    heights = 0.75e-3 + 1.5e-3 * np.arange(40)
    t = np.arange(0.0, 3.0e-2, dt)

    def bound(self):
        # Peak times are the first frame at or after the arrival: late by [0, dt). A bias in [0, dt) moves the
        # least-squares slope of time against height by at most 3·dt/range(h), so c by at most 3·dt·c/range(h).
        return 3.0 * self.dt * self.c / np.ptp(self.heights) * self.c

    def test_front_moving_at_known_speed(self):
        pos, vel = column_with_front(self.t, self.c, self.heights), column_velocity(self.t, self.c, self.heights)
        front = measures.peak_speed_front(self.t, pos, vel, 0.0, self.t[-1])
        self.assertEqual(front.fit_points, 40)
        self.assertAlmostEqual(front.speed, self.c, delta=self.bound())

    def test_a_rattler_low_in_the_packing_is_an_outlier(self):
        # The third particle from the floor rattles in its cage, circling at 8 m/s (1 kHz, radius 1.3 mm) for the
        # first 24 ms, faster than the wave moves anyone (5 m/s): it leads every step while the front crosses the
        # whole column (60 mm at 2.5 m/s).
        pos, vel = column_with_front(self.t, self.c, self.heights), column_velocity(self.t, self.c, self.heights)
        omega, rattling = 2 * np.pi * 1e3, self.t < 2.4e-2
        radius = 8.0 / omega
        pos[:, 2, 0] = np.where(rattling, radius * np.cos(omega * self.t), radius)
        pos[:, 2, 1] = self.heights[2] + np.where(rattling, radius * np.sin(omega * self.t), 0.0)
        vel[:, 2, 0] = np.where(rattling, -8.0 * np.sin(omega * self.t), 0.0)
        vel[:, 2, 1] = np.where(rattling, 8.0 * np.cos(omega * self.t), 0.0)
        front = measures.peak_speed_front(self.t, pos, vel, 0.0, self.t[-1])
        self.assertFalse(front.kept[2])           # its peak (t = 0) is rejected: 1.5 ms before the front's
        self.assertEqual(front.fit_points, 39)
        self.assertAlmostEqual(front.speed, self.c, delta=self.bound())
        # The running maximum (the paper's estimator) follows the rattler's circle up to 5 mm, then jumps to the top:
        # nothing advances below 0.9 of the top beyond those 1.3 mm, so there is no front (NaN), the defect this
        # estimator replaces as the default. The arrival times also reject the rattler (it moves at t = 0).
        literal = measures.shock_front(self.t, pos, 0.0, self.t[-1])
        self.assertTrue(np.isnan(literal.speed))
        arrival = measures.arrival_front(self.t, pos, 0.0, self.t[-1], threshold=1e-6)
        self.assertAlmostEqual(arrival.speed, self.c, delta=0.01 * self.c)   # ArrivalFront's own rattler bound

    def test_every_height_driven_at_once_has_no_front(self):
        pos = column_with_front(self.t, self.c, self.heights)
        vel = np.zeros_like(pos)
        vel[:, :, 1] = np.sin(np.pi * np.clip(self.t / 1e-3, 0.0, 1.0))[:, None]   # all ride one half-sine
        front = measures.peak_speed_front(self.t, pos, vel, 0.0, self.t[-1])
        self.assertTrue(np.isnan(front.speed))
        self.assertEqual(front.fit_points, 0)

    def test_a_creeping_particle_is_left_out(self):
        # The window starts 1 ms before the pulse at t = 0; the top particle creeps at 15 m/s throughout, more than
        # a third of its peak (15 + 5 < 3 × 15): against its pre-pulse speed it does not count.
        t = np.arange(-1.0e-3, 3.0e-2, self.dt)
        pos, vel = column_with_front(t, self.c, self.heights), column_velocity(t, self.c, self.heights)
        vel[:, -1, 0] += 15.0
        pos[:, -1, 0] += 15.0 * (t - t[0])
        front = measures.peak_speed_front(t, pos, vel, 0.0, t[-1], pre_window=1.0e-3)
        self.assertEqual(len(front.heights), 39)
        self.assertAlmostEqual(front.speed, self.c, delta=3.0 * self.dt * self.c / np.ptp(self.heights[:-1]) * self.c)
        with self.assertRaises(ValueError):
            measures.peak_speed_front(t[1000:], pos[1000:], vel[1000:], 0.0, t[-1], pre_window=1.0e-3)


class PulseAcceleration(unittest.TestCase):
    def test_half_sine_velocity(self):
        # v(t) = A sin(π (t - t0)/T) over the pulse: a_max = Aπ/T, mean upward acceleration (1/T)∫ a⁺ = A/T.
        amplitude, duration, t0, g = 0.085, 1.0e-3, 0.4, 9.81
        t = np.arange(0.399, 0.402, 1.0e-7)
        v = np.where((t >= t0) & (t <= t0 + duration), amplitude * np.sin(np.pi * (t - t0) / duration), 0.0)
        acc = measures.pulse_acceleration(t, v, measures.Pulse(t0, duration), g)
        self.assertAlmostEqual(acc.gamma_max, amplitude * np.pi / duration / g, delta=1e-3 * acc.gamma_max)
        self.assertAlmostEqual(acc.gamma_mean, amplitude / duration / g, delta=1e-3 * acc.gamma_mean)


class LowestLayer(unittest.TestCase):
    def test_particles_touching_the_floor(self):
        # Three unit-ish squares of side 2 mm: one pressing 1 µm into the floor at x = 10 mm, one resting exactly on
        # it at x = 25 mm rotated by 90° (the same square), one 1 µm above it. The first two are the lowest layer;
        # the one nearest the middle of a 40 mm box (x = 20 mm) is the second.
        square = 1e-3 * np.array([[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]])
        vertices = np.vstack([square] * 3)
        offsets = np.array([0, 4, 8, 12])
        position = np.array([[10e-3, 1e-3 - 1e-6], [25e-3, 1e-3], [18e-3, 1e-3 + 1e-6]])
        angle = np.array([0.0, np.pi / 2, 0.0])
        self.assertEqual(list(measures.floor_particles(position, angle, vertices, offsets)), [0, 1])
        self.assertEqual(measures.lowest_layer_particle(position, angle, vertices, offsets, 40e-3), 1)


class EveryStepSpan(unittest.TestCase):
    def test_window_inside_coarse_frames(self):
        # Frames every 1 ms, and every 10 µs inside [0.198, 0.24] (an output.window).
        coarse = np.arange(0.0, 1.0, 1e-3)
        fine = 0.198 + 1e-5 * np.arange(4201)
        t = np.unique(np.round(np.concatenate([coarse, fine]), 12))
        lo, hi = measures.every_step_span(t, 0.2)
        self.assertAlmostEqual(lo, 0.198, places=9)
        self.assertAlmostEqual(hi, 0.24, places=9)
        self.assertIsNone(measures.every_step_span(t, 0.6))

    def test_scaled_at_the_first_pulse(self):
        t = np.linspace(0.0, 1.0, 11)
        y = 2.0 - t
        scaled = measures.scaled_centre_of_mass(y, t, 0.25)     # the last row not after 0.25 s is t = 0.2
        self.assertAlmostEqual(scaled[2], 1.0, places=14)
        self.assertAlmostEqual(scaled[-1], 1.0 / 1.8, places=14)


    def test_change_against_the_start(self):
        t = np.linspace(0.0, 1.0, 11)
        y = 2.0 - t
        change = measures.relative_change_at(t, y, [0.0, 0.25, 1.0])  # rows t = 0, 0.2, 1.0
        np.testing.assert_allclose(change, [0.0, 1.8 / 2.0 - 1.0, 1.0 / 2.0 - 1.0], rtol=0, atol=1e-15)


class PowerLaw(unittest.TestCase):
    def test_exact_power_law(self):
        mu = np.array([0.0, 0.01, 0.05, 0.1, 0.2, 0.3])
        e = 3.2 * mu ** 0.41
        fit = measures.power_law_fit(mu, e)
        self.assertAlmostEqual(fit.exponent, 0.41, places=12)
        self.assertAlmostEqual(fit.prefactor, 3.2, places=10)


class Pulses(unittest.TestCase):
    def test_pulse_train(self):
        p = measures.pulses({"start": 0.1, "period": 0.4, "duration": 1e-3, "count": 2}, 10.0)
        self.assertEqual([x.start for x in p], [0.1, 0.5])
        p = measures.pulses({"start": 0.0, "period": 0.4}, 1.0)
        self.assertEqual(len(p), 3)

    def test_sound_speed(self):
        self.assertAlmostEqual(measures.continuum_sound_speed(1.0e6, 5000.0), 14.142135623730951, places=12)


class FluidFrame(unittest.TestCase):
    def test_ragged_fields_and_mesh_versions(self):
        # Two frames on two mesh versions (a re-mesh between them): frame 1's fields are the second block of
        # every ragged field, its triangles those of mesh version 1 (docs/output.md, /fluid).
        import tempfile
        import h5py
        with tempfile.TemporaryDirectory() as d:
            path = Path(d) / "run.h5"
            with h5py.File(path, "w") as f:
                f.create_dataset("/frames/time", data=[0.0, 1e-3, 2e-3])
                f["/frames"].attrs["count"] = 2          # a third row not yet committed
                f.create_dataset("/fluid/frame_mesh", data=[0, 1, 1])
                f.create_dataset("/fluid/mesh/triangles", data=[[0, 1, 2, 9, 9, 9], [0, 2, 3, 9, 9, 9],
                                                                [1, 2, 3, 9, 9, 9]])
                f.create_dataset("/fluid/mesh/triangles_offsets", data=[0, 1, 3])
                nodes = np.arange(14.0).reshape(7, 2)     # 3 nodes in frame 0, 4 in frame 1
                for name, data in (("nodes", nodes), ("velocity", -nodes), ("pressure", np.arange(7.0))):
                    f.create_dataset(f"/fluid/{name}", data=data)
                    f.create_dataset(f"/fluid/{name}_offsets", data=[0, 3, 7])
            frame = read_fluid_frame(path, -1)             # the last committed frame is frame 1
            self.assertEqual(frame.nodes.tolist(), nodes[3:].tolist())
            self.assertEqual(frame.velocity.tolist(), (-nodes[3:]).tolist())
            self.assertEqual(frame.pressure.tolist(), [3.0, 4.0, 5.0, 6.0])
            self.assertEqual(frame.triangles.tolist(), [[0, 2, 3], [1, 2, 3]])
            self.assertEqual(read_fluid_frame(path, 0).triangles.tolist(), [[0, 1, 2]])


def write_segment(path, t_series, t_frames, mass=(1.0, 2.0)):
    """A minimal run file (docs/output.md) of two particles whose y is its time: y(t) = t."""
    import h5py
    n, m = len(t_series), len(t_frames)
    with h5py.File(path, "w") as f:
        f.create_dataset("/scenario", data="time: {end: 1.0}\n")
        f.create_dataset("/series/time", data=t_series)
        f.create_dataset("/series/com", data=np.column_stack([np.zeros(n), t_series]))
        for k in ("kinetic_energy", "potential_energy"):
            f.create_dataset(f"/series/{k}", data=np.zeros(n))
        f["/series"].attrs["rows"] = n
        f.create_dataset("/frames/time", data=t_frames)
        pos = np.zeros((m, 2, 2))
        pos[:, :, 1] = np.asarray(t_frames)[:, None]
        f.create_dataset("/frames/position", data=pos)
        f.create_dataset("/frames/velocity", data=np.zeros((m, 2, 2)))
        f.create_dataset("/frames/angle", data=np.zeros((m, 2)))
        f["/frames"].attrs["count"] = m
        f.create_dataset("/particles/vertices", data=np.zeros((6, 2)))
        f.create_dataset("/particles/offsets", data=[0, 3, 6])
        f.create_dataset("/particles/mass", data=list(mass))


class Chain(unittest.TestCase):
    def test_segments_of_one_run(self):
        # A restart's file may repeat the checkpoint's row (t = 0.2 here): it is written once in the chain.
        import tempfile
        with tempfile.TemporaryDirectory() as d:
            a, b = Path(d) / "a.h5", Path(d) / "b.h5"
            write_segment(a, [0.0, 0.1, 0.2], [0.0, 0.2])
            write_segment(b, [0.2, 0.3, 0.4], [0.2, 0.25, 0.4])
            run = read_run_or_chain(f"{a}+{b}")
            self.assertEqual(run.series_time.tolist(), [0.0, 0.1, 0.2, 0.3, 0.4])
            self.assertEqual(run.com[:, 1].tolist(), [0.0, 0.1, 0.2, 0.3, 0.4])
            self.assertEqual(run.frame_time.tolist(), [0.0, 0.2, 0.25, 0.4])
            self.assertEqual(run.position[:, 1, 1].tolist(), [0.0, 0.2, 0.25, 0.4])
            self.assertEqual(read_run_or_chain(str(a)).series_time.tolist(), [0.0, 0.1, 0.2])

    def test_a_segment_killed_after_its_checkpoint_overlaps_its_continuation(self):
        # a was killed at 0.4 after its checkpoint at 0.2; b continues from 0.2 and writes 0.2-0.4 again, the same
        # rows (restarts are bit-exact): each is kept once. A continuation whose rows differ there is refused.
        import tempfile
        with tempfile.TemporaryDirectory() as d:
            a, b, c = Path(d) / "a.h5", Path(d) / "b.h5", Path(d) / "c.h5"
            write_segment(a, [0.0, 0.1, 0.2, 0.3, 0.4], [0.0, 0.2, 0.4])
            write_segment(b, [0.2, 0.3, 0.4, 0.5], [0.2, 0.4, 0.5])
            run = read_run_or_chain(f"{a}+{b}")
            self.assertEqual(run.series_time.tolist(), [0.0, 0.1, 0.2, 0.3, 0.4, 0.5])
            self.assertEqual(run.frame_time.tolist(), [0.0, 0.2, 0.4, 0.5])
            self.assertEqual(run.position[:, 0, 1].tolist(), [0.0, 0.2, 0.4, 0.5])
            write_segment(c, [0.2, 0.3, 0.4, 0.5], [0.2, 0.4, 0.5])
            import h5py
            with h5py.File(c, "r+") as f:
                f["/series/com"][2, 1] = 0.4 + 1e-9  # another trajectory at 0.4
            with self.assertRaisesRegex(RunFileError, "differ where they overlap"):
                read_run_or_chain(f"{a}+{c}")

    def test_overlapping_or_foreign_segments_are_refused(self):
        import tempfile
        with tempfile.TemporaryDirectory() as d:
            a, b, c = Path(d) / "a.h5", Path(d) / "b.h5", Path(d) / "c.h5"
            write_segment(a, [0.0, 0.1, 0.2], [0.0, 0.2])
            write_segment(b, [0.1, 0.3], [0.1, 0.3])
            write_segment(c, [0.2, 0.3], [0.2, 0.3], mass=(1.0, 3.0))
            with self.assertRaisesRegex(RunFileError, "before .* differ where they overlap"):
                read_run_or_chain(f"{a}+{b}")  # b has no row at 0.2, which a has: not a's continuation
            with self.assertRaisesRegex(RunFileError, "other particles"):
                read_run_or_chain(f"{a}+{c}")


def write_tapped_run(path, t_series, t_frames, amplitude, duration, start, period):
    """A run file of two square particles resting on the floor (side 2 mm) that follow the floor's half-sine
    pulse velocity v = A·sin(π·τ/T) exactly in every pulse, and one particle above them that never moves."""
    import h5py
    t_frames = np.asarray(t_frames)
    tau = (t_frames - start) % period
    in_pulse = (t_frames >= start) & (tau <= duration)
    vy = np.where(in_pulse, amplitude * np.sin(np.pi * np.minimum(tau, duration) / duration), 0.0)
    m, n = len(t_frames), len(t_series)
    pos = np.zeros((m, 3, 2))
    pos[:, :, 0] = [0.002, 0.006, 0.004]
    pos[:, :2, 1] = 0.001 - 1e-7   # outline reaches the floor: in the lowest layer
    pos[:, 2, 1] = 0.003
    vel = np.zeros((m, 3, 2))
    vel[:, :2, 1] = vy[:, None]
    square = np.array([[-1e-3, -1e-3], [1e-3, -1e-3], [1e-3, 1e-3], [-1e-3, 1e-3]])
    scenario = (f"box: {{width: 0.008, height: 0.01}}\ngravity: [0.0, -9.81]\n"
                f"tapping: {{walls: bottom, amplitude: {amplitude}, duration: {duration}, period: {period}, "
                f"shape: half-sine, start: {start}}}\nmaterial: {{density: 5000, young: 1.0e6}}\n")
    with h5py.File(path, "w") as f:
        f.create_dataset("/scenario", data=scenario)
        f.create_dataset("/series/time", data=t_series)
        f.create_dataset("/series/com", data=np.column_stack([np.full(n, 0.004), np.full(n, 0.0017)]))
        for k in ("kinetic_energy", "potential_energy"):
            f.create_dataset(f"/series/{k}", data=np.zeros(n))
        f["/series"].attrs["rows"] = n
        f.create_dataset("/frames/time", data=t_frames)
        f.create_dataset("/frames/position", data=pos)
        f.create_dataset("/frames/velocity", data=vel)
        f.create_dataset("/frames/angle", data=np.zeros((m, 3)))
        f["/frames"].attrs["count"] = m
        f.create_dataset("/particles/vertices", data=np.vstack([square] * 3))
        f.create_dataset("/particles/offsets", data=[0, 4, 8, 12])
        f.create_dataset("/particles/mass", data=[0.02, 0.02, 0.02])


class AnalyzeCommand(unittest.TestCase):
    def test_pulses_csv_has_the_closed_form_accelerations_of_every_resolved_pulse(self):
        # Floor particles that follow v = A·sin(π·τ/T): a = A·π/T·cos(π·τ/T), so Γ̄ = (1/T)∫max(a, 0)dτ/g =
        # A/(T·g) and Γ_max = A·π/(T·g). A = g·T gives Γ̄ = 1 and Γ_max = π. Central differences over 100 steps
        # per pulse: the peak is at τ = dt, the difference over [0, 2dt], sin(2x)/(2x) of the true value with
        # x = π·dt/T, i.e. (2π·dt/T)²/6 = 6.6e-4 relative low; Γ̄ is off by the trapezoid over the kink at T/2
        # and the pulse's ends (≤ dt/T = 1e-2 relative; measured 0.992). Written as two segments that overlap by 5 ms (a run killed after its
        # checkpoint and continued from it), every step around pulses 1 and 2 and 1 ms frames otherwise.
        import csv
        import subprocess
        import tempfile
        T, dt, g = 1.0e-3, 1.0e-5, 9.81
        A = g * T
        start, period = 0.01, 0.04
        def frames(t0, t1):
            coarse = np.round(np.arange(t0, t1 + 1e-12, 1e-3), 9)
            fine = [np.round(np.arange(p - 2e-3, p + 5e-3 + 1e-12, dt), 9) for p in (start, start + period)]
            t = np.unique(np.concatenate([coarse] + fine))
            return t[(t >= t0 - 1e-12) & (t <= t1 + 1e-12)]
        with tempfile.TemporaryDirectory() as d:
            a, b, out = Path(d) / "a.h5", Path(d) / "b.h5", Path(d) / "an"
            ta, tb = frames(0.0, 0.035), frames(0.030, 0.08)
            write_tapped_run(a, ta, ta, A, T, start, period)
            write_tapped_run(b, tb, tb, A, T, start, period)
            tool = Path(__file__).resolve().parents[2] / "tools" / "analyze"
            done = subprocess.run(["/usr/bin/python3", str(tool), "compare", f"{a}+{b}", "--label", "tapped",
                                   "--out", str(out)], capture_output=True, text=True, timeout=100)
            self.assertEqual(done.returncode, 0, done.stderr)
            with (out / "pulses.csv").open() as f:
                rows = list(csv.DictReader(f))
            self.assertEqual([(r["label"], r["pulse"]) for r in rows], [("tapped", "1"), ("tapped", "2")])
            for r, t_pulse in zip(rows, (start, start + period)):
                self.assertAlmostEqual(float(r["start_s"]), t_pulse, places=9)
                self.assertEqual(r["layer_particles"], "2")
                self.assertAlmostEqual(float(r["gamma_mean"]), 1.0, delta=1e-2)
                self.assertAlmostEqual(float(r["layer_gamma_mean"]), 1.0, delta=1e-2)
                self.assertAlmostEqual(float(r["gamma_max"]), np.pi, delta=np.pi * 1e-3)
            with (out / "com.csv").open() as f:
                com = list(csv.DictReader(f))
            self.assertEqual(len(com), len(np.unique(np.concatenate([ta, tb]))))  # the overlap once
            self.assertTrue(all(abs(float(c["com_scaled"]) - 1.0) < 1e-12 for c in com))
            # summary.json is strict JSON: the shock speed of particles that all move with the floor (no front, no
            # fit point) is null, not NaN.
            def reject(constant):
                raise ValueError(f"{constant} in summary.json")
            summary = json.loads((out / "summary.json").read_text(), parse_constant=reject)
            self.assertEqual([(p["shock_fit_points"], p["shock_speed"]) for p in summary["tapped"]["pulses"]],
                             [(0, None), (0, None)])
            self.assertEqual(json.loads(done.stdout, parse_constant=reject), summary)



DEM_ENERGY_COLUMNS = ("kinetic_translational", "kinetic_rotational", "elastic", "tangential_spring",
                      "normal_damping", "tangential_damping", "sliding", "wall_work", "contact_model_work", "residual")
FLUID_ENERGY_COLUMNS = ("fluid_load_work", "fluid_kinetic", "viscous_dissipation", "fluid_gravity_work")


def analyze_energy_of_a_tapped_run(d, shares, columns):
    """Pulses at 10 and 30 ms (period 20 ms) in a run to 50 ms: the intervals "before", "tap 1", "tap 2". The walls
    supply 50 J/m per s from the first pulse on; each line of `shares` (column name: fraction of the wall work)
    grows with it, the potential energy by 0.1 of it, every other column stays 0. Runs `tools/analyze energy` on
    the file and returns (the completed process, the output folder)."""
    import subprocess
    import h5py
    t = np.linspace(0.0, 0.05, 501)
    write_tapped_run(d / "run.h5", t, t, 0.1, 1e-3, 0.01, 0.02)
    wall = 50.0 * np.clip(t - 0.01, 0.0, None)
    with h5py.File(d / "run.h5", "a") as f:
        del f["/series/potential_energy"]
        f["/series/potential_energy"] = 0.25 + 0.1 * wall
        lines = {name: share * wall for name, share in shares.items()}
        lines["wall_work"] = wall
        f["/series/energy"] = np.column_stack([lines.get(name, np.zeros_like(t)) for name in columns])
        f["/series"].attrs["energy_columns"] = ",".join(columns)
    tool = Path(__file__).resolve().parents[2] / "tools" / "analyze"
    done = subprocess.run(["/usr/bin/python3", str(tool), "energy", str(d / "run.h5"), "--label", "r",
                           "--out", str(d / "out")], capture_output=True, text=True, timeout=100)
    return done, d / "out"


class EnergyCommand(unittest.TestCase):
    def test_where_each_taps_energy_went_as_fractions_of_the_wall_work(self):
        # Normal damping takes 0.6 of the walls' work, sliding 0.3, the potential energy rises by 0.1 of it, the
        # contact law creates nothing, the residual is 0: so the fractions are exactly 0.6, 0.3, 0.1 in each tap
        # and the lines balance.
        import subprocess
        import tempfile
        with tempfile.TemporaryDirectory() as d:
            d = Path(d)
            done, out = analyze_energy_of_a_tapped_run(d, {"normal_damping": 0.6, "sliding": 0.3},
                                                       DEM_ENERGY_COLUMNS)
            self.assertEqual(done.returncode, 0, done.stderr)
            intervals = json.loads(done.stdout)["r"]["intervals"]
            self.assertEqual([i["interval"] for i in intervals], ["before", "tap 1", "tap 2"])
            self.assertIsNone(intervals[0]["fraction_of_wall_work"]["energy_wall_work"])
            for i in intervals[1:]:
                self.assertAlmostEqual(i["change"]["energy_wall_work"], 1.0, places=12)
                share = i["fraction_of_wall_work"]
                for key, value in (("energy_normal_damping", 0.6), ("energy_sliding", 0.3),
                                   ("potential_energy", 0.1), ("energy_tangential_damping", 0.0),
                                   ("energy_residual", 0.0)):
                    self.assertAlmostEqual(share[key], value, places=12)
            self.assertTrue((out / "energy.png").exists())
            with (out / "energy.csv").open() as f:
                self.assertEqual(len(list(csv.DictReader(f))), 3 * 11)   # intervals × lines
            # A run file without the budget: a clear error naming it, exit 1
            t = np.linspace(0.0, 0.05, 501)
            write_tapped_run(d / "old.h5", t, t, 0.1, 1e-3, 0.01, 0.02)
            tool = Path(__file__).resolve().parents[2] / "tools" / "analyze"
            old = subprocess.run(["/usr/bin/python3", str(tool), "energy", str(d / "old.h5"), "--out", str(d / "o2")],
                                 capture_output=True, text=True, timeout=100)
            self.assertEqual(old.returncode, 1)
            self.assertIn("old.h5: no energy budget", old.stderr)

    def test_a_coupled_runs_fluid_lines(self):
        # With a fluid: of the walls' work the particles hand 0.3 to the fluid (fluid-load work −0.3), damping
        # takes 0.4, sliding 0.2, the potential energy rises by 0.1 (0.4 + 0.2 + 0.1 = 1 − 0.3); the fluid
        # dissipates 0.25 of it and keeps 0.05 as kinetic energy. Those fractions come back exactly in each tap.
        import tempfile
        with tempfile.TemporaryDirectory() as d:
            shares = {"normal_damping": 0.4, "sliding": 0.2, "fluid_load_work": -0.3, "viscous_dissipation": 0.25,
                      "fluid_kinetic": 0.05}
            done, out = analyze_energy_of_a_tapped_run(Path(d), shares, DEM_ENERGY_COLUMNS + FLUID_ENERGY_COLUMNS)
            self.assertEqual(done.returncode, 0, done.stderr)
            intervals = json.loads(done.stdout)["r"]["intervals"]
            for i in intervals[1:]:
                share = i["fraction_of_wall_work"]
                for key, value in (("energy_normal_damping", 0.4), ("energy_sliding", 0.2), ("potential_energy", 0.1),
                                   ("energy_fluid_load_work", -0.3), ("energy_viscous_dissipation", 0.25),
                                   ("energy_fluid_kinetic", 0.05), ("energy_fluid_gravity_work", 0.0),
                                   ("energy_residual", 0.0)):
                    self.assertAlmostEqual(share[key], value, places=12)
            self.assertTrue((out / "energy.png").exists())
            with (out / "energy.csv").open() as f:
                self.assertEqual(len(list(csv.DictReader(f))), 3 * 15)   # intervals × lines

if __name__ == "__main__":
    unittest.main()
