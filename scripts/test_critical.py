#!/usr/bin/python3
"""The critical finder's search on outcomes known in advance (ctest: Critical.*)."""
import os
import sys
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import critical  # noqa: E402


def batch(rule, calls=None):
    def outcomes(values):
        if calls is not None:
            calls.append(len(values))
        return [rule(v) for v in values]
    return outcomes


class Search(unittest.TestCase):
    def test_brackets_a_monotone_threshold_within_the_tolerance(self):
        for threshold in (0.73, 1.05, 1.9):
            calls = []
            points, bracket, monotone = critical.search(batch(lambda v: v >= threshold, calls), 0.5, 2.0, 0.05)
            self.assertTrue(bracket[0] < threshold <= bracket[1])
            self.assertLessEqual(bracket[1] - bracket[0], 0.05 * 0.5 * (bracket[0] + bracket[1]))
            self.assertTrue(monotone)
            self.assertTrue(all(n <= 2 for n in calls))  # two runs at a time
            self.assertFalse(points[bracket[0]])
            self.assertTrue(points[bracket[1]])

    def test_a_decreasing_outcome_is_bracketed_too(self):
        # Heavier blocks stay: moved below the threshold, not above.
        _, bracket, monotone = critical.search(batch(lambda v: v < 1800.0), 1000.0, 3000.0, 0.02)
        self.assertTrue(bracket[0] < 1800.0 <= bracket[1])
        self.assertTrue(monotone)

    def test_no_bracket_when_both_ends_agree(self):
        points, bracket, _ = critical.search(batch(lambda v: True), 0.5, 2.0, 0.05)
        self.assertIsNone(bracket)
        self.assertEqual(sorted(points), [0.5, 2.0])

    def test_a_non_monotone_outcome_is_reported(self):
        # Moves in a window 0.9-1.2 and again from 1.6 on: the first round's
        # runs at 1.0 and 1.5 see it. (A window between two runs is not seen:
        # the search reports what its runs show.)
        _, bracket, monotone = critical.search(batch(lambda v: 0.9 <= v < 1.2 or v >= 1.6), 0.5, 2.0, 0.05)
        self.assertFalse(monotone)
        self.assertIsNotNone(bracket)



class Study(unittest.TestCase):
    """scripts/critical_study.py on a search written by hand: Isbash's C and
    the Shields band worked out here from their definitions."""

    def test_isbash_and_shields_coefficients_of_a_search(self):
        import json
        import math
        import tempfile
        import critical_study
        with tempfile.TemporaryDirectory() as top:
            search = os.path.join(top, "s")
            os.makedirs(os.path.join(search, "below"))
            ends = {"value": 0.3, "dir": "below", "approach_velocity": 0.32, "top_velocity": 0.1, "mobility": 0.02,
                    "mean_drag": 7.0, "mean_lift": 1.0}
            json.dump({"key": "inflow.velocity", "block": 0, "bracket": [0.3, 0.31], "critical_value": 0.305,
                       "monotone": True, "runs": [{}, {}, {}], "last_without_motion": ends,
                       "first_with_motion": dict(ends, value=0.31)}, open(os.path.join(search, "critical.json"), "w"))
            json.dump({"target_depth": 0.15, "blocks": [{"size": [0.04, 0.04], "density": 2300.0, "relative_density": 1.3}]},
                      open(os.path.join(search, "below", "summary.json"), "w"))
            out = os.path.join(top, "study")
            self.assertEqual(critical_study.main([search, "--out", out]), 0)
            row = json.load(open(out + ".json"))[0]
            scale = math.sqrt(2 * 9.81 * 1.3 * 0.04)
            self.assertAlmostEqual(row["c_mean"], 0.305 / scale)
            self.assertAlmostEqual(row["c_approach"], 0.32 / scale)
            # theta = u*^2 / (g Delta D) at the depth-mean velocity C sqrt(2 g Delta D), u* by the rough log law
            for theta, c in zip((0.03, 0.06), row["c_shields"]):
                ustar = c * scale / (5.75 * math.log10(12 * 0.15 / 0.04))
                self.assertAlmostEqual(ustar ** 2 / (9.81 * 1.3 * 0.04), theta)
            self.assertTrue(os.path.exists(out + ".png") and os.path.exists(out + ".md"))
            other = json.load(open(os.path.join(search, "critical.json")))
            json.dump(dict(other, key="blocks.0.density"), open(os.path.join(search, "critical.json"), "w"))
            with self.assertRaises(SystemExit):
                critical_study.main([search, "--out", out])


class ArmourStudy(unittest.TestCase):
    """scripts/armour_study.py on a sweep written by hand: the blocks that
    moved, the first of them, and the discharge, per run."""

    def test_the_first_block_to_move_per_discharge(self):
        import json
        import tempfile
        import armour_study

        def block(i, x, moved_at=None, dislodged=False):
            moved = 0.05 if dislodged else (0.002 if moved_at else 1e-5)
            return {"id": i, "initial": [x, 0.01, 0.0], "size": [0.02, 0.02], "max_displacement": moved,
                    "max_rotation": 0.0, "first_motion_time": moved_at, "dislodged": dislodged}
        with tempfile.TemporaryDirectory() as top:
            runs = {"0.03": (0.024, [block(0, 0.1), block(1, 0.2), block(2, 0.3)]),
                    "0.05": (0.040, [block(0, 0.1, 6.0), block(1, 0.2, 5.0, True), block(2, 0.3)])}
            for v, (q, blocks) in runs.items():
                os.makedirs(os.path.join(top, f"inflow.depth={v}"))
                json.dump({"status": "ok", "discharge_in": q, "blocks": blocks},
                          open(os.path.join(top, f"inflow.depth={v}", "summary.json"), "w"))
            out = os.path.join(top, "study")
            self.assertEqual(armour_study.main([top, "inflow.depth", "--out", out]), 0)
            low, high = json.load(open(out + ".json"))
            self.assertEqual((low["value"], low["moved"], low["first"]), (0.03, [], None))
            self.assertEqual((high["discharge"], high["moved"], high["dislodged"]), (0.040, [1, 0], [1]))
            self.assertEqual(high["first"]["x"], 0.2)
            text = open(out + ".md").read()
            self.assertIn("2 of 3", text)
            self.assertIn("10.0-20.0", text)
            self.assertTrue(os.path.exists(out + ".png"))


@unittest.skipUnless(os.environ.get("EMPS_CLI"), "needs EMPS_CLI, the solver's command line (ctest sets it)")
class CoarseStudy(unittest.TestCase):
    """The finder on real runs: block_dislodgement at d = 10 mm, the edge
    block's density (all blocks alike) between 1100 and 3000 kg/m^3, 10 s
    each (about 2 minutes on 2 cores)."""

    def test_brackets_the_edge_blocks_critical_density(self):
        import json
        import shutil
        import tempfile
        root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
        top = tempfile.mkdtemp(prefix="emps_critical_")
        try:
            rc = critical.main([os.environ["EMPS_CLI"], os.path.join(root, "cases", "block_dislodgement.toml"),
                                "--vary", "blocks.*.density", "--from", "1100", "--to", "3000", "--block", "4",
                                "--out", top, "--", "--set", "particles.spacing=0.01", "--set", "time.dt=2e-4"])
            self.assertEqual(rc, 0)
            with open(os.path.join(top, "critical.json")) as f:
                r = json.load(f)
            lo, hi = r["bracket"]
            self.assertLessEqual(hi - lo, 0.05 * r["critical_value"])
            self.assertTrue(r["monotone"])
            self.assertFalse(r["last_without_motion"] is None or r["first_with_motion"] is None)
            # Light blocks go, heavy ones stay: the threshold's sense.
            self.assertGreater(r["last_without_motion"]["value"], r["first_with_motion"]["value"])
        finally:
            shutil.rmtree(top, ignore_errors=True)


@unittest.skipUnless(os.environ.get("EMPS_CLI"), "needs EMPS_CLI, the solver's command line (ctest sets it)")
class KnownThreshold(unittest.TestCase):
    """The finder on a scene whose threshold follows from friction:
    cases/block_gate.toml, a block holding back still water of depth H,
    its friction coefficient varied from 0.2 to 0.4 (about a minute on 2
    cores). The block must start to slide where mu m g falls below the
    water's push; the push itself is checked against rho g H^2 / 2."""

    def test_finds_the_friction_coefficient_at_which_the_gate_slides(self):
        import json
        import shutil
        import tempfile
        import tomllib
        root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
        case = os.path.join(root, "cases", "block_gate.toml")
        with open(case, "rb") as f:
            c = tomllib.load(f)
        rho, g, H, d = c["fluid"]["density"], 9.81, c["column"]["height"], c["particles"]["spacing"]
        block = c["blocks"][0]
        weight = block["density"] * block["size"][0] * block["size"][1] * g
        tolerance = 0.02
        top = tempfile.mkdtemp(prefix="emps_gate_")
        try:
            rc = critical.main([os.environ["EMPS_CLI"], case, "--vary", "blocks.0.friction", "--from", "0.2", "--to", "0.4",
                                "--tolerance", str(tolerance), "--out", top])
            self.assertEqual(rc, 0)
            with open(os.path.join(top, "critical.json")) as f:
                r = json.load(f)
            self.assertTrue(r["monotone"])
            lo, hi = r["bracket"]
            self.assertLessEqual(hi - lo, tolerance * r["critical_value"])
            # Slippery gates go, rough ones stay.
            self.assertGreater(r["last_without_motion"]["value"], r["first_with_motion"]["value"])
            # The push on the gate where friction holds it (mu = 0.4, its
            # mean over the last half of the run), against hydrostatics. The
            # water's pressure vanishes at its top layer of particles, whose
            # centres lie d/2 below the surface: the push lies between
            # rho g (H - d/2)^2 / 2 (zero at the top layer) and rho g H^2 / 2
            # (zero at the surface), 5% apart at d = H/20.
            with open(os.path.join(top, "blocks.0.friction=0.4", "summary.json")) as f:
                push = json.load(f)["blocks"][0]["mean_drag"]
            self.assertGreaterEqual(push, 0.5 * rho * g * (H - 0.5 * d) ** 2)
            self.assertLessEqual(push, 0.5 * rho * g * H ** 2)
            # Coulomb: the threshold is the push over the weight, found within the tolerance.
            expected = push / weight
            self.assertLessEqual(abs(r["critical_value"] - expected), tolerance * expected,
                                 f"critical {r['critical_value']:.4f}, bracket {r['bracket']}, push / weight {expected:.4f} "
                                 f"(rho g H^2 / 2 / weight: {0.5 * rho * g * H * H / weight:.4f})")
        finally:
            shutil.rmtree(top, ignore_errors=True)


if __name__ == "__main__":
    unittest.main()
