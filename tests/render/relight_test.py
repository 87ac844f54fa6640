"""Relighting over a kept G-buffer (docs/renderer.md, "Relighting"): a frame
whose depth, G-buffer and elect passes would draw what the frame before drew
(only lights, or surface parameters that only the lighting pass reads,
changed) lights the kept G-buffer again. Each such frame must equal, to the
bit, the same frame rendered on its own; a change the G-buffer sees must draw
it again. Frames are those of a RIB with several FrameBegin blocks, rendered
by one slrender process (one Renderer), with the validation layer on."""
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import imagecompare  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
import tool_tests  # noqa: E402

ARGS = None


class Relight(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="relight_")
        self.addCleanup(shutil.rmtree, self.dir, True)
        shutil.copytree(os.path.join(ARGS.shared, "refscenes"), os.path.join(self.dir, "rs"))
        self.work = os.path.join(self.dir, "rs")

    def run_rib(self, name, text=None):
        if text is not None:
            with open(os.path.join(self.work, name), "w") as f:
                f.write(text)
        env = dict(os.environ, SHADETREE_VALIDATE="1")
        r = subprocess.run([ARGS.slrender, name, "--stats"], cwd=self.work, env=env, capture_output=True, text=True,
                           timeout=300)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertNotIn("validation", r.stderr)
        # Which frames were relit, in order. A relit frame made no pipeline (nothing compiled) and
        # drew nothing: its depth and G-buffer passes took no time.
        frames = re.split(r"^frame \d+:", r.stdout, flags=re.M)[1:]
        for f in frames:
            if "relit:" in f:
                self.assertRegex(f, r"pipelines: .*\(0 made")
                self.assertRegex(f, r"depth 0\.0, G-buffer 0\.0,")
        return ["relit:" in f for f in frames]

    def frames(self, scene, edits):
        """The scene as frame 1, then one frame per edit (each applied to the scene as it is),
        and each edited frame alone, for comparison."""
        with open(os.path.join(self.work, "scenes", scene + ".rib")) as f:
            text = f.read()
        at = text.index("Display")
        head, body = text[:at], text[at:]
        display = re.search(r'Display "([^"]+)"', body).group(1)
        bodies = [body.replace(display, "frame0.exr")]
        for k, (old, new) in enumerate(edits, start=1):
            self.assertIn(old, body)
            body = body.replace(old, new)
            bodies.append(body.replace(display, f"frame{k}.exr"))
            with open(os.path.join(self.work, f"alone{k}.rib"), "w") as f:
                f.write(head + body.replace(display, f"alone{k}.exr"))
        frames = "".join(f"FrameBegin {k + 1}\n{b}FrameEnd\n" for k, b in enumerate(bodies))
        return head + frames

    def same_as_alone(self, k):
        self.assertEqual(self.run_rib(f"alone{k}.rib"), [False])
        a = imagecompare.load_rgba(os.path.join(self.work, f"frame{k}.exr"))
        b = imagecompare.load_rgba(os.path.join(self.work, f"alone{k}.exr"))
        return float(np.abs(a - b).max())

    def test_lights_and_lighting_parameters_relight_the_kept_g_buffer(self):
        # displacement: three lights, plastic surfaces, a bump and a true displacement.
        rib = self.frames("displacement", [
            ('"intensity" [0.85]', '"intensity" [0.4]'),  # a light
            ('"Kd" [0.75]', '"Kd" [0.3]'),                # plastic's Kd: only its lighting reads it
            ('"float Km" [0.06]', '"float Km" [0.2]'),    # the ground's bump: its G-buffer stage reads it
            ('Rotate -14 1 0 0', 'Rotate -16 1 0 0'),     # the camera
        ])
        relit = self.run_rib("frames.rib", rib)
        self.assertEqual(relit, [False, True, True, False, False])
        for k in (1, 2, 3, 4):
            self.assertEqual(self.same_as_alone(k), 0.0, f"frame {k}")
        # The light's change shows: the relit frame is not the frame before it.
        a, b = (imagecompare.load_rgba(os.path.join(self.work, f"frame{k}.exr")) for k in (0, 1))
        self.assertGreater(float(np.abs(a - b).max()), 0.1)

    def test_frames_with_transparent_layers_draw_again(self):
        # imager: a half-transparent sphere is peeled in layers; its G-buffer is not kept.
        rib = self.frames("imager", [('"intensity" [1.0]', '"intensity" [0.5]')])
        self.assertEqual(self.run_rib("frames.rib", rib), [False, False])
        self.assertEqual(self.same_as_alone(1), 0.0)


if __name__ == "__main__":
    tool_tests.run(sys.modules[__name__], ['slrender'])
