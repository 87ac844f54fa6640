"""The pixel filter as the resolve pass applies it, against a double-precision
evaluation: every filter the RIB reader accepts, each formula written again
here from its source (RISpec 3.2 appendix E; Aqsis 1.8 where the RISpec is
silent; runtime/render/pixel_filter.cpp says which), applied in float64 to the
scene's samples.

The samples come from the same scene rendered at three times the size with
one sample a pixel and a 1-pixel box (each pixel is then one sample, at the
place of the 3x3-sample render's sample), its screen window grown by the
widest filter's reach, since an edge pixel's filter reads the samples beyond
the image too. The scene is flat colours on
polygons (two triangles each, however large the image), shaded once a sample
(ShadingRate 1/9), so both renders see the same samples; its edges do not
pass through sample centres. Threshold: 1e-5 (colours are at most 1): float
accumulation over at most a few hundred weights, the renderer summing in
float32 (the worst measured is 2e-6, bessel's).

    filters_test.py --slrender build/bin/slrender
"""
import argparse
import math
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import imagecompare  # noqa: E402

ARGS = None
TOLERANCE = 1e-5

SCENE = """Format {w} {h} 1
PixelSamples {s} {s}
ShadingRate {rate}
PixelFilter "{filter}" {fw} {fh}
Quantize "rgba" 0 0 0 0
Display "out.exr" "exr" "rgba"
Projection "orthographic"
ScreenWindow {x0} {x1} {y0} {y1}
WorldBegin
  Surface "constant"
  Color [0.1 0.2 0.3]
  Polygon "P" [-2 -2 5  2 -2 5  2 2 5  -2 2 5]
  Color [1 0.5 0]
  Polygon "P" [-0.91 -0.13 4  0.07 -0.77 4  0.43 0.61 4  -0.33 0.83 4]
  Color [0 0.9 0.4]
  Polygon "P" [0.23 -0.93 3  1.21 -0.41 3  0.57 0.37 3]
  Color [0.8 0.1 0.9]
  Polygon "P" [-1.27 0.47 2  -0.61 0.29 2  -0.83 0.97 2]
WorldEnd
"""

W, H, S = 48, 36, 3
SCREEN = (-4 / 3, 4 / 3, -1, 1)
MARGIN = 12  # pixels: the reach of the widest filter below (gaussian 24)


def sinc_pi(t):
    return np.where(t == 0, 1.0, np.sin(math.pi * t) / np.where(t == 0, 1.0, math.pi * t))


def catmull_rom(t):
    t = np.abs(t)
    inner = 3 * t**3 - 5 * t**2 + 2
    outer = -(t**3) + 5 * t**2 - 8 * t + 4
    return np.where(t < 1, inner, np.where(t < 2, outer, 0.0))


def mitchell(t, b=1 / 3, c=1 / 3):
    t = np.abs(t)
    inner = ((12 - 9 * b - 6 * c) * t**3 + (-18 + 12 * b + 6 * c) * t**2 + (6 - 2 * b)) / 6
    outer = ((-b - 6 * c) * t**3 + (6 * b + 30 * c) * t**2 + (-12 * b - 48 * c) * t + (8 * b + 24 * c)) / 6
    return np.where(t < 1, inner, np.where(t < 2, outer, 0.0))


def bessel_j1(x):
    # The power series of J1, exact to double rounding for |x| below about 12.
    total = np.zeros_like(x)
    term = x / 2
    for k in range(40):
        total = total + term
        term = -term * (x / 2) ** 2 / ((k + 1) * (k + 2))
    return total


def blackman_harris(u):
    return 0.35875 + 0.48829 * np.cos(math.pi * u) + 0.14128 * np.cos(2 * math.pi * u) + 0.01168 * np.cos(3 * math.pi * u)


def weight(name, x, y, w, h):
    u, v = 2 * x / w, 2 * y / h
    if name == "box":
        value = np.ones_like(x)
    elif name == "triangle":
        value = (1 - np.abs(u)) * (1 - np.abs(v))
    elif name == "catmull-rom":
        value = catmull_rom(np.hypot(x, y))
    elif name == "gaussian":
        value = np.exp(-2 * (u * u + v * v))
    elif name == "sinc":
        value = np.cos(math.pi / 2 * x / w) * sinc_pi(x) * np.cos(math.pi / 2 * y / h) * sinc_pi(y)
    elif name == "bessel":
        r = np.hypot(x, y)
        e2 = u * u + v * v
        value = np.where(e2 < 1, np.cos(math.pi / 2 * np.sqrt(np.minimum(e2, 1))) *
                         np.where(r == 0, math.pi, 2 * bessel_j1(math.pi * r) / np.where(r == 0, 1, r)), 0.0)
    elif name == "disk":
        value = np.where(u * u + v * v < 1, 1.0, 0.0)
    elif name == "mitchell":
        value = mitchell(2 * u) * mitchell(2 * v)
    elif name == "blackman-harris":
        value = blackman_harris(u) * blackman_harris(v)
    elif name == "lanczos":
        a, b = w / 2, h / 2
        value = (np.where(np.abs(x) < a, sinc_pi(x) * sinc_pi(x / a), 0.0) *
                 np.where(np.abs(y) < b, sinc_pi(y) * sinc_pi(y / b), 0.0))
    elif name == "separable-catmull-rom":
        value = catmull_rom(x) * catmull_rom(y)
    else:
        raise ValueError(name)
    inside = np.logical_and(np.abs(x) <= w / 2, np.abs(y) <= h / 2)
    return np.where(inside, value, 0.0)


def resolve(samples, name, fw, fh):
    """Each pixel: the weighted mean of the samples within the filter's support (MARGIN pixels beyond the image)."""
    out = np.zeros((H, W, samples.shape[2]))
    centres = (np.arange((W + 2 * MARGIN) * S) + 0.5) / S - MARGIN, (np.arange((H + 2 * MARGIN) * S) + 0.5) / S - MARGIN
    reach = (int(math.ceil(fw / 2)) + 1) * S, (int(math.ceil(fh / 2)) + 1) * S  # samples beyond a pixel's own
    for py in range(H):
        ys = slice(max(0, (py + MARGIN) * S - reach[1]), (py + MARGIN + 1) * S + reach[1])
        dy = centres[1][ys] - (py + 0.5)
        for px in range(W):
            xs = slice(max(0, (px + MARGIN) * S - reach[0]), (px + MARGIN + 1) * S + reach[0])
            dx = centres[0][xs] - (px + 0.5)
            wgt = weight(name, dx[None, :], dy[:, None], fw, fh)  # zero beyond the support
            total = wgt.sum()
            out[py, px] = (wgt[:, :, None] * samples[ys, xs]).sum(axis=(0, 1)) / total if total > 0 else 0
    return out


FILTERS = [("box", 1, 1), ("box", 2, 1.5), ("triangle", 2, 2), ("catmull-rom", 4, 4), ("gaussian", 2, 2),
           ("gaussian", 3, 1), ("sinc", 4, 4), ("bessel", 6.49, 6.49), ("disk", 3, 3), ("mitchell", 4, 4),
           ("blackman-harris", 3, 3), ("lanczos", 4, 4), ("separable-catmull-rom", 4, 4),
           # Separable and wide: rows of 96 taps through the rows pass.
           ("gaussian", 24, 2)]


class PixelFilters(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.mkdtemp(prefix="filters_")
        x0, x1, y0, y1 = SCREEN
        grow = MARGIN * (x1 - x0) / W  # the same pixels on every side
        cls.samples = cls.render("samples", (W + 2 * MARGIN) * S, (H + 2 * MARGIN) * S, 1, 1.0, "box", 1, 1,
                                 (x0 - grow, x1 + grow, y0 - grow, y1 + grow))[:, :, :4]

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir, ignore_errors=True)

    @classmethod
    def render(cls, name, w, h, s, rate, filt, fw, fh, screen=SCREEN):
        path = os.path.join(cls.dir, name + ".rib")
        with open(path, "w") as f:
            f.write(SCENE.format(w=w, h=h, s=s, rate=rate, filter=filt, fw=fw, fh=fh, x0=screen[0], x1=screen[1],
                                 y0=screen[2], y1=screen[3]))
        out = os.path.join(cls.dir, name + ".exr")
        env = dict(os.environ, SHADETREE_VALIDATE="1")
        r = subprocess.run([ARGS.slrender, path, "-o", out], cwd=cls.dir, env=env, capture_output=True, text=True,
                           timeout=300)
        if r.returncode != 0:
            raise AssertionError(f"{name}: slrender failed:\n{r.stderr}")
        return imagecompare.load_rgba(out)

    def test_every_filter_matches_its_formula(self):
        self.assertEqual(self.samples.shape, ((H + 2 * MARGIN) * S, (W + 2 * MARGIN) * S, 4))
        self.assertGreater(len(np.unique(self.samples[:, :, 0])), 3)  # the polygons are there
        for name, fw, fh in FILTERS:
            with self.subTest(filter=name, width=fw, height=fh):
                image = self.render(f"{name}_{fw}", W, H, S, 1.0 / (S * S), name, fw, fh)[:, :, :4]
                expected = resolve(self.samples, name, fw, fh)
                worst = float(np.abs(image - expected).max())
                print(f"\n  {name} {fw} {fh}: worst difference {worst:.2e}", end="")
                self.assertLessEqual(worst, TOLERANCE)


def main():
    global ARGS
    parser = argparse.ArgumentParser()
    parser.add_argument("--slrender", required=True)
    parser.add_argument("--shared")
    ARGS, rest = parser.parse_known_args()
    ARGS.slrender = os.path.abspath(ARGS.slrender)
    unittest.main(argv=[sys.argv[0]] + rest, verbosity=2)


if __name__ == "__main__":
    main()
