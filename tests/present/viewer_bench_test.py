"""bench/viewer_bench: its relighting run (in slview under Xvfb: frame 3
drawn, frame 4 relit) and its reading of slview's frame lines. Times are not
checked."""
import argparse
import importlib.machinery
import importlib.util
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
loader = importlib.machinery.SourceFileLoader("viewer_bench", os.path.join(ROOT, "bench", "viewer_bench"))
spec = importlib.util.spec_from_loader("viewer_bench", loader)
bench = importlib.util.module_from_spec(spec)
loader.exec_module(bench)


class ViewerBench(unittest.TestCase):
    def test_the_relight_run_relights_its_last_frame(self):
        work = tempfile.mkdtemp(prefix="viewer_bench_test_")
        self.addCleanup(shutil.rmtree, work, True)
        rs = os.path.join(work, "rs")
        shutil.copytree(os.path.join(ARGS.shared, "refscenes"), rs)
        server, env = bench.start_display()
        self.addCleanup(server.terminate)
        args = argparse.Namespace(slview=ARGS.slview, env=env)
        with open(os.path.join(rs, "scenes", "spot_shadow.rib")) as f:
            self.assertEqual(bench.first_light(f.read()), ("2", 75.0))  # the shadowed spot, not the ambient light
        full, relit = bench.relight_run(args, rs, "spot_shadow")  # raises unless frame 3 drawn, frame 4 relit
        self.assertGreater(full, 0)
        self.assertGreater(relit, 0)
        with self.assertRaises(RuntimeError):  # quadrics has no light: said, not timed
            bench.relight_run(args, rs, "quadrics")

    def test_frame_lines(self):
        out = ("slview: frame 1: drawn, 80.5 ms (0.0 ms after the frame before)\n"
               "slview: frame 2: moving: draft at half size, 12.0 ms (15.5 ms after the frame before)\n"
               "slview: frame 3: relit, 9.0 ms (11.0 ms after the frame before), with the shaders reloaded\n")
        self.assertEqual(bench.frame_lines(out), [(1, "drawn", 80.5, 0.0), (2, "moving: draft at half size", 12.0, 15.5),
                                                  (3, "relit", 9.0, 11.0)])


if __name__ == "__main__":
    tool_tests.run(sys.modules[__name__], ['slview'])
