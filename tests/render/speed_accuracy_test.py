"""bench/speed_accuracy on one scene (--quick, one run, Aqsis from the table):
every setting of the ladder is rendered and measured, the chart, CSV and
summary are written, and Aqsis's points are marked as from another machine.
No time is checked, only that the numbers are there and make sense (errors
finite and positive, the finest setting no worse than the coarsest).

    speed_accuracy_test.py --slrender build/bin/slrender --shared ../shared
"""
import csv
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
import tool_tests  # noqa: E402

ARGS = None
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


class SpeedAccuracy(unittest.TestCase):
    def test_one_scene_quick(self):
        out = tempfile.mkdtemp(prefix="speed_accuracy_test_")
        self.addCleanup(shutil.rmtree, out, True)
        r = subprocess.run([sys.executable, os.path.join(ROOT, "bench", "speed_accuracy"), "--quick", "--runs", "1", "--no-aqsis",
                            "--scenes", "quadrics", "--slrender", ARGS.slrender, "--shared", ARGS.shared, "--out", out],
                           capture_output=True, text=True, timeout=600)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("4/4", r.stderr)  # the progress bar reached the end
        for name in ("quadrics.png", "quadrics.svg", "speed_accuracy.csv", "speed_accuracy.md"):
            self.assertGreater(os.path.getsize(os.path.join(out, name)), 500, name)
        with open(os.path.join(out, "speed_accuracy.csv")) as f:
            rows = list(csv.DictReader(f))
        self.assertEqual(list(rows[0].keys())[0], "scene")
        ours = [r for r in rows if r["renderer"] == "slrender"]
        aqsis = [r for r in rows if r["renderer"] == "aqsis"]
        self.assertEqual([r["setting"] for r in ours], ["1x1 sr4", "2x2 sr1", "4x4 sr0.5", "8x8 sr0.25"])
        self.assertEqual(len(aqsis), 4)
        self.assertTrue(all("another machine" in r["measured"] for r in aqsis))
        for r in ours:
            self.assertEqual(r["status"], "ok")
            self.assertGreater(float(r["wall_s"]), 0)
            self.assertTrue(0 < float(r["mean_flip"]) < 0.2, r)
            self.assertTrue(20 < float(r["psnr_db"]) < 80, r)
        self.assertLess(float(ours[-1]["mean_flip"]), float(ours[0]["mean_flip"]))
        with open(os.path.join(out, "speed_accuracy.md")) as f:
            text = f.read()
        self.assertIn("## The fastest setting at each accuracy level", text)
        self.assertRegex(text, r"\| quadrics \| \S+ \S+ [0-9.]+ s")


if __name__ == "__main__":
    tool_tests.run(sys.modules[__name__], ["slrender"])
