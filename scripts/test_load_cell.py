#!/usr/bin/python3
"""scripts/load_cell.py on load series known in advance (ctest: LoadCell.*)."""
import json
import os
import subprocess
import sys
import tempfile
import unittest

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import load_cell  # noqa: E402

DT = 1e-4


def series(parts, seconds=4.0, mean=(3.0, -2.0)):
    """Times and [Fx, Fz] loads: Fx = mean + sum of a sin(2 pi f t) over parts [(a, f)], Fz constant."""
    t = np.arange(1, int(round(seconds / DT)) + 1) * DT
    fx = mean[0] + sum(a * np.sin(2 * np.pi * f * t) for a, f in parts)
    return t, np.column_stack([fx, np.full_like(t, mean[1])])


class Statistics(unittest.TestCase):
    def test_each_sine_lands_in_its_band_with_its_rms(self):
        t, f = series([(2.0, 3.0), (5.0, 50.0)])
        s = load_cell.statistics(t, f, 0.0, 4.0, 0.02, 1.0)["Fx"]
        self.assertAlmostEqual(s["mean"], 3.0, places=6)
        self.assertAlmostEqual(s["std"], np.sqrt(2.0 ** 2 / 2 + 5.0 ** 2 / 2), places=3)
        bands = s["bands_raw"]  # < 1, 1-5, 5-20, 20-100, > 100 Hz
        self.assertAlmostEqual(bands[1], 2.0 / np.sqrt(2), delta=0.03)
        self.assertAlmostEqual(bands[3], 5.0 / np.sqrt(2), delta=0.03)
        self.assertLess(bands[0] + bands[2] + bands[4], 0.1)

    def test_the_filter_passes_a_sine_with_a_first_order_gain(self):
        # After the start-up (5 tau), a sine of frequency f comes out with gain 1/sqrt(1 + (2 pi f tau)^2).
        for f, tau in ((50.0, 0.02), (5.0, 0.05)):
            t, x = series([(4.0, f)])
            s = load_cell.statistics(t, x, 1.0, 4.0, tau, 1.0)["Fx"]
            gain = 1.0 / np.sqrt(1.0 + (2 * np.pi * f * tau) ** 2)
            self.assertAlmostEqual(s["filtered_std"], gain * 4.0 / np.sqrt(2), delta=0.02 * gain * 4.0)
            self.assertAlmostEqual(s["filtered_excursion"], gain * 4.0, delta=0.03 * gain * 4.0)

    def test_no_filter_is_the_raw_load(self):
        t, x = series([(1.0, 30.0)])
        s = load_cell.statistics(t, x, 0.0, 4.0, 0.0, 1.0)["Fx"]
        self.assertEqual(s["filtered_std"], s["std"])

    def test_a_series_of_one_sample_is_refused(self):
        with self.assertRaisesRegex(ValueError, "the load cell has 1 sample"):
            load_cell.statistics([0.1], [[1.0, 2.0]], 0.0, 1.0, 0.02, 1.0)

    def test_a_window_without_samples_is_refused(self):
        t, x = series([(1.0, 30.0)])
        with self.assertRaisesRegex(ValueError, "fewer than two samples in \\[5.0, 6.0\\] s"):
            load_cell.statistics(t, x, 5.0, 6.0, 0.02, 1.0)


class Command(unittest.TestCase):
    def run_on(self, probes):
        with tempfile.TemporaryDirectory() as d:
            with open(os.path.join(d, "summary.json"), "w") as f:
                json.dump({"probes": probes}, f)
            return subprocess.run([sys.executable, load_cell.__file__, d, "--from", "1.0"], capture_output=True,
                                  text=True)

    def test_table_of_a_run_with_a_load_cell(self):
        t, x = series([(2.0, 3.0)], seconds=2.0)
        r = self.run_on([{"name": "p", "quantity": "pressure", "series": [[0.0, 1.0], [1.0, 1.0]]},
                         {"name": "cell", "quantity": "block_force", "block": 0,
                          "series": [[float(a), [float(b), float(c)]] for a, (b, c) in zip(t, x)]}])
        self.assertEqual(r.returncode, 0, r.stderr)
        fx = next(line for line in r.stdout.splitlines() if line.startswith("| Fx |"))
        self.assertEqual(fx.split("|")[2].strip(), "3.00")  # the mean over whole periods
        fz = next(line for line in r.stdout.splitlines() if line.startswith("| Fz |"))
        self.assertNotIn("nan", fz)  # a constant load has no band

    def test_a_run_without_a_load_cell_is_named(self):
        r = self.run_on([{"name": "p1", "quantity": "pressure", "series": []}])
        self.assertEqual(r.returncode, 2)
        self.assertIn("no block_force probe (probes: p1 (pressure))", r.stderr)


if __name__ == "__main__":
    unittest.main()
