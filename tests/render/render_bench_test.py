"""bench/render_bench: its --stats parsing, the RIB variants it gives Aqsis,
and one small run of slrender through it (no timing is checked: only that
the numbers are there and the failures are recorded).

    render_bench_test.py --slrender build/bin/slrender --shared ../shared
"""
import argparse
import csv
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

ARGS = None
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCRIPT = os.path.join(ROOT, "bench", "render_bench")


sys.path.insert(0, os.path.join(ROOT, "bench"))
import bench_common  # noqa: E402

bench = bench_common.load_render_bench()

TWO_FRAMES = """Option "searchpath" "string shader" ["shaders:&"]
FrameBegin 1
  Display "spot.z" "zfile" "z"
  Format 512 512 1
  PixelSamples 1 1
  ShadingRate 2
  WorldBegin
  WorldEnd
FrameEnd
MakeShadow "spot.z" "spot.shad"
FrameBegin 2
  Display "two.exr" "exr" "rgba" "string exrpixeltype" "float"
  Format 320 240 1
  PixelSamples 2 2          # @quality
  ShadingRate 1             # @quality
  WorldBegin
  WorldEnd
FrameEnd
"""


class Parsing(unittest.TestCase):
    def test_stats_sum_passes_by_name_over_frames_and_keep_the_last_frame(self):
        stdout = """device: llvmpipe (LLVM 15.0.6, 256 bits) (Vulkan 1.3.230)
frame 1: 1 materials, 0 lights, 100 triangles, 1x1 samples per pixel
  G-buffer: 8 bytes per sample: material object
  times (ms): compile 1.0, setup 2.0, depth 3.0, G-buffer 4.0, lighting 0.0
frame 2: 3 materials, 2 lights, 5000 triangles, 4x2 samples per pixel
  G-buffer: 60 bytes per sample: material object P Os N
  times (ms): compile 10.0, setup 20.0, depth 30.0, G-buffer 40.0, lighting 50.5, newpass 7.5
  pass times: GPU timestamps; submitting and waiting took 1.5 ms more
"""
        passes, frame, device = bench.parse_stats(stdout)
        self.assertEqual(passes, {"compile": 11.0, "setup": 22.0, "depth": 33.0, "G-buffer": 44.0,
                                  "lighting": 50.5, "newpass": 7.5})
        self.assertEqual(frame, {"triangles": 5000, "samples": "4x2", "gbuffer_bytes": 60, "timer": "GPU timestamps"})
        self.assertEqual(device, "llvmpipe (LLVM 15.0.6, 256 bits) (Vulkan 1.3.230)")

    def test_earlier_aqsis_times_come_from_the_ok_320x240_rows(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "earlier.csv")
            with open(path, "w") as f:
                f.write("# date: x\nscene,quality,width,height,aqsis_status,aqsis_wall_s\n"
                        "quadrics,Q1,320,240,ok,0.125\nquadrics,Q3,320,240,failed,\nquadrics,Q1,1920,1080,ok,2.5\n")
            self.assertEqual(bench.earlier_aqsis_times(path), {("quadrics", "Q1"): 0.125})
            self.assertEqual(bench.earlier_aqsis_times(os.path.join(d, "none.csv")), {})

    def test_the_aqsis_variant_changes_only_the_final_frame(self):
        text = bench.aqsis_variant(TWO_FRAMES, "Q3", 1920, 1080, "/tmp/out.exr", "two")
        depth, final = text.split("MakeShadow")
        self.assertIn("Format 512 512 1", depth)
        self.assertIn("PixelSamples 1 1", depth)
        self.assertIn("ShadingRate 2", depth)
        self.assertIn("Format 1920 1080 1", final)
        self.assertIn("PixelSamples 8 8", final)
        self.assertIn("ShadingRate 0.25", final)
        self.assertIn('Display "/tmp/out.exr" "exr"', final)
        self.assertNotIn("two.exr", text)


class Run(unittest.TestCase):
    def test_one_scene_gives_a_row_and_a_failure_is_recorded(self):
        out = tempfile.mkdtemp(prefix="render_bench_test_")
        try:
            # quadrics at Q1 renders; at 3840x2160 its G-buffer is beyond lavapipe's
            # storage buffers today, but either way the bench must go on and say what happened.
            r = subprocess.run([sys.executable, SCRIPT, "--scenes", "quadrics", "--qualities", "Q1",
                                "--sizes", "320x240,3840x2160", "--runs", "1", "--no-aqsis",
                                "--slrender", ARGS.slrender, "--shared", ARGS.shared,
                                "--out", os.path.join(out, "rb")], capture_output=True, text=True, timeout=600)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("quadrics Q1 320x240 slrender", r.stderr)  # the progress line
            with open(os.path.join(out, "rb.csv")) as f:
                lines = [l for l in f if not l.startswith("#")]
            rows = list(csv.DictReader(lines))
            self.assertEqual([(x["scene"], x["width"]) for x in rows], [("quadrics", "320"), ("quadrics", "3840")])
            small, large = rows
            self.assertEqual(small["slrender_status"], "ok", small)
            self.assertGreater(float(small["slrender_wall_s"]), 0)
            self.assertGreater(float(small["slrender_peak_rss_mb"]), 0)
            self.assertGreater(float(small["ms lighting"]), 0)
            self.assertEqual(small["samples_per_pixel"], "2x2")
            self.assertGreater(int(small["triangles"]), 0)
            if large["slrender_status"] == "failed":
                self.assertTrue(large["slrender_error"].startswith("exit "), large)
            else:
                self.assertEqual(large["slrender_status"], "ok", large)
            with open(os.path.join(out, "rb.md")) as f:
                md = f.read()
            self.assertIn("| quadrics | Q1 | 320x240 |", md)
            self.assertIn("vulkan device: ", md)
        finally:
            shutil.rmtree(out, ignore_errors=True)


if __name__ == "__main__":
    parser = argparse.ArgumentParser()
    parser.add_argument("--slrender", required=True)
    parser.add_argument("--shared", required=True)
    ARGS, rest = parser.parse_known_args()
    ARGS.slrender = os.path.abspath(ARGS.slrender)
    ARGS.shared = os.path.abspath(ARGS.shared)
    unittest.main(argv=[sys.argv[0]] + rest, verbosity=2)
