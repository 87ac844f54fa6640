"""Where methods stop holding (docs/stability.md): sweeps toward each failure
that assert no NaN or infinity in any pixel, the error bounded where the
method should hold, and print the point where it stops.

- Camera distance: a sphere of the same angular size from 1e-4 to 1e8 camera
  units away against the one at 1: the same image (1e-5) from 3e-4 to 1e7.
  Below that the renderer's near plane (at least 1e-4 units, for depth
  precision) cuts the sphere's front off; beyond 1e7 the image changes too
  (at 1e8 by 0.67), for a reason not yet found.
- specular() as roughness goes to 0: finite throughout; the highlight narrows
  below a pixel and point sampling misses it, so the image tends to the one
  with no specular at all.
- normalize() of a zero vector: 0, not NaN.

    stability_test.py --slrender build/bin/slrender --shared ../shared
"""
import os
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

SPHERE = """Option "searchpath" "string shader" [".:&"]
Format 96 72 1
PixelSamples 2 2
Quantize "rgba" 0 0 0 0
Projection "perspective" "fov" [40]
Translate 0 0 {distance}
WorldBegin
  LightSource "distantlight" 1 "intensity" [1] "from" [0 0 0] "to" [1 -1 1]
  Surface {surface}
  Sphere {radius} -{radius} {radius} 360
WorldEnd
"""
SAME = 1e-5  # float32 rounding of the same image's shading, at any scale where it holds


class Stability(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.mkdtemp(prefix="stability_")

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir, ignore_errors=True)

    def render(self, distance=1.0, surface='"plastic" "roughness" [0.2]'):
        name = f"r{len(os.listdir(self.dir))}"
        with open(os.path.join(self.dir, name + ".rib"), "w") as f:
            f.write(SPHERE.format(distance=repr(distance), radius=repr(distance * 0.25), surface=surface))
        r = subprocess.run([ARGS.slrender, name + ".rib", "-o", name + ".exr"], cwd=self.dir, capture_output=True, text=True,
                           timeout=300, env=dict(os.environ, SHADETREE_VALIDATE="1"))
        self.assertEqual(r.returncode, 0, r.stderr)
        image = imagecompare.load_rgba(os.path.join(self.dir, name + ".exr"))
        self.assertTrue(np.isfinite(image).all(), f"{surface} at {distance}: a NaN or infinity")
        return image

    def test_camera_distance(self):
        at_one = self.render(1.0)
        for distance in (1e-4, 3e-4, 1e-2, 1e2, 1e4, 1e6, 1e7, 1e8):
            worst = float(np.abs(self.render(distance) - at_one).max())
            holds = 3e-4 <= distance <= 1e7
            print(f"\n  distance {distance:g}: largest difference from distance 1 {worst:.2e}{'' if holds else ' (past the limit)'}")
            if holds:
                self.assertLessEqual(worst, SAME, distance)

    def test_roughness_toward_zero(self):
        no_specular = self.render(surface='"plastic" "Ks" [0]')
        peaks = []
        for roughness in (0.1, 0.01, 1e-3, 1e-4, 1e-6, 0.0):
            image = self.render(surface=f'"plastic" "roughness" [{roughness!r}]')
            peaks.append(float(image[..., :3].max()))
            gap = float(np.abs(image - no_specular).max())
            print(f"\n  roughness {roughness:g}: brightest pixel {peaks[-1]:.4f}, largest difference from Ks 0 {gap:.2e}")
        self.assertTrue(all(a >= b for a, b in zip(peaks, peaks[1:])), peaks)  # the highlight narrows away
        self.assertLessEqual(gap, 1e-3)  # at roughness 0: what the samples see is the diffuse alone

    def test_normalize_of_zero_is_zero(self):
        with open(os.path.join(self.dir, "zero.sl"), "w") as f:
            f.write("surface zero() { vector z = normalize(vector(0, 0, 0)); Oi = 1; "
                    "Ci = color(xcomp(z) + 0.5, ycomp(z) + 0.5, zcomp(z) + 0.5); }\n")
        image = self.render(surface='"zero"')
        np.testing.assert_array_equal(image[36, 48, :3], [0.5, 0.5, 0.5])


if __name__ == "__main__":
    tool_tests.run(sys.modules[__name__], ["slrender"])
