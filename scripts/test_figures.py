#!/usr/bin/python3
"""The figure scripts on a real run (ctest: Figures.PlotsAndAnimationOfARun):
a short drop jet with a block held on the bed, then plot_run.py and
animate.py; every figure written, the film one picture a frame."""
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import h5py
from PIL import Image

HERE = os.path.dirname(os.path.abspath(__file__))
CASE = os.path.join(HERE, "..", "cases", "drop_jet_held_block.toml")


class Figures(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.mkdtemp(prefix="emps_figures_")
        subprocess.run([os.environ["EMPS_CLI"], "run", CASE, "--quiet", "--end-time", "0.5", "--set",
                        "diagnostics.average_window=0.3", "--out", cls.dir], check=True, stdout=subprocess.DEVNULL)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir, ignore_errors=True)

    def frames(self):
        with h5py.File(os.path.join(self.dir, "run.h5"), "r") as f:
            return len(f["frames"])

    def test_plot_run_draws_every_figure_of_the_scene(self):
        subprocess.run([sys.executable, os.path.join(HERE, "plot_run.py"), self.dir], check=True, stdout=subprocess.DEVNULL)
        for name in ("snapshot.png", "blocks.png", "blocks_overview.png", "surface_profile.png", "velocity_vectors.png",
                     "discharge.png"):
            self.assertGreater(os.path.getsize(os.path.join(self.dir, name)), 10000, name)

    def test_comparison_of_a_run_with_itself_finds_no_difference(self):
        out = os.path.join(self.dir, "comparison.png")
        done = subprocess.run([sys.executable, os.path.join(HERE, "compare_drop_jet.py"), self.dir, self.dir, "--out", out],
                              check=True, capture_output=True, text=True)
        self.assertGreater(os.path.getsize(out), 10000)
        self.assertIn("u, mean-flow grids: rms difference 0.000 m/s", done.stdout)

    def test_animation_has_a_picture_for_every_frame(self):
        out = os.path.join(self.dir, "film.gif")
        subprocess.run([sys.executable, os.path.join(HERE, "animate.py"), self.dir, "--out", out], check=True,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        with Image.open(out) as film:
            self.assertEqual(film.n_frames, self.frames())

    @unittest.skipUnless(shutil.which("ffmpeg") and shutil.which("ffprobe"), "no ffmpeg: the GIF path only")
    def test_mp4_has_a_picture_for_every_frame(self):
        out = os.path.join(self.dir, "film.mp4")
        subprocess.run([sys.executable, os.path.join(HERE, "animate.py"), self.dir, "--out", out], check=True,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        probe = subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
                                "stream=nb_read_frames,codec_name", "-of", "csv=p=0", out],
                               capture_output=True, text=True, check=True)
        codec, count = probe.stdout.strip().split(",")
        self.assertEqual(int(count), self.frames(), codec)

    def test_animate_refuses_what_it_cannot_do_with_exit_2(self):
        missing = subprocess.run([sys.executable, os.path.join(HERE, "animate.py"), os.path.join(self.dir, "nothing")],
                                 capture_output=True, text=True)
        self.assertEqual(missing.returncode, 2)
        self.assertIn("no run.h5", missing.stderr)
        if not shutil.which("ffmpeg"):
            mp4 = subprocess.run([sys.executable, os.path.join(HERE, "animate.py"), self.dir, "--out",
                                  os.path.join(self.dir, "film.mp4")], capture_output=True, text=True)
            self.assertEqual(mp4.returncode, 2)
            self.assertIn("ffmpeg", mp4.stderr)


if __name__ == "__main__":
    unittest.main()
