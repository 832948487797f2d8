"""Unit tests of tools/cosim_analysis/measures.py on synthetic data whose answers are known in closed form."""
import sys
import unittest
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "tools"))
from cosim_analysis import measures  # noqa: E402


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


class PulseAcceleration(unittest.TestCase):
    def test_half_sine_velocity(self):
        # v(t) = A sin(π (t - t0)/T) over the pulse: a_max = Aπ/T, mean upward acceleration (1/T)∫ a⁺ = A/T.
        amplitude, duration, t0, g = 0.085, 1.0e-3, 0.4, 9.81
        t = np.arange(0.399, 0.402, 1.0e-7)
        v = np.where((t >= t0) & (t <= t0 + duration), amplitude * np.sin(np.pi * (t - t0) / duration), 0.0)
        acc = measures.pulse_acceleration(t, v, measures.Pulse(t0, duration), g)
        self.assertAlmostEqual(acc.gamma_max, amplitude * np.pi / duration / g, delta=1e-3 * acc.gamma_max)
        self.assertAlmostEqual(acc.gamma_mean, amplitude / duration / g, delta=1e-3 * acc.gamma_mean)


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


if __name__ == "__main__":
    unittest.main()
