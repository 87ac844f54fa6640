"""Buckets and shading sharing (docs/renderer.md, "Buckets" and "Shading
sharing"): an image rendered in many small buckets equals the one-bucket
render, the pixel filter reaching across bucket borders; shading points
follow the ShadingRate, not PixelSamples; edge pixels shade every surface
in them; ShadingInterpolation "constant" and "smooth" differ as they say.

    buckets_sharing_test.py --slrender build/bin/slrender --shared ../shared
"""
import argparse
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

ARGS = None
DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "data")

# Buckets against one bucket. Each bucket's clip space is the frame's moved
# and scaled, so rasterisation sees coordinates rounded differently: a sample
# exactly on a triangle edge may fall to the other side. Such a sample
# changes its pixel by at most its weight in the filter, so all but a few
# pixels in ten thousand agree to float rounding (1e-4), and none by more
# than a quarter (one sample of four, at most).
ROUNDING = 1e-4
MOST_PIXELS = 0.999
WORST = 0.25
BORDER_PIXELS = 0.98


def render(rib_text, name, cwd, *extra):
    path = os.path.join(cwd, name + ".rib")
    with open(path, "w") as f:
        f.write(rib_text)
    out = os.path.join(cwd, name + ".exr")
    env = dict(os.environ, SHADETREE_VALIDATE="1")
    r = subprocess.run([ARGS.slrender, path, "-o", out, "--stats", *extra], cwd=cwd, env=env, capture_output=True,
                       text=True, timeout=600)
    if r.returncode != 0:
        raise AssertionError(f"{name}: slrender failed:\n{r.stderr}")
    return imagecompare.load_rgba(out), r.stdout


def stat(stdout, pattern):
    m = re.search(pattern, stdout)
    if not m:
        raise AssertionError(f"no '{pattern}' in --stats:\n{stdout}")
    return int(m.group(1))


class Buckets(unittest.TestCase):
    def compare(self, scene, extra_options="", edits=()):
        refscenes = os.path.join(ARGS.shared, "refscenes")
        with open(os.path.join(refscenes, "scenes", scene + ".rib")) as f:
            text = f.read()
        for old, new in edits:
            self.assertIn(old, text)
            text = text.replace(old, new)
        work = tempfile.mkdtemp(prefix="buckets_")
        try:
            # Rendered from the refscenes folder, as their README says (its shaders and textures).
            cwd = os.path.join(work, "refscenes")
            shutil.copytree(refscenes, cwd, ignore=shutil.ignore_patterns("ref"))
            whole, s1 = render(extra_options + text, "whole", cwd)
            tiled, s2 = render('Option "limits" "bucketsize" [16 16]\n' + extra_options + text, "tiled", cwd)
        finally:
            shutil.rmtree(work, ignore_errors=True)
        self.assertEqual(stat(s1, r"buckets: (\d+) of"), 1, s1)
        self.assertGreater(stat(s2, r"buckets: (\d+) of"), 100, s2)
        diff = np.abs(whole - tiled).max(axis=2)
        close = float(np.mean(diff <= ROUNDING))
        print(f"\n  {scene}{' ' + extra_options.strip() if extra_options else ''}: {close * 100:.3f} % of pixels within "
              f"{ROUNDING}, worst {diff.max():.4f}")
        self.assertGreaterEqual(close, MOST_PIXELS)
        self.assertLessEqual(float(diff.max()), WORST)
        self.assertGreater(float(whole[:, :, 3].mean()), 0.1)  # something was drawn
        return s1, s2

    def test_imager_scene_in_buckets(self):
        # Transparency (peeled layers), the imager per bucket, Exposure. Tiled, the buckets that the
        # transparent sphere does not reach draw and resolve one layer; the others peel.
        whole, tiled = self.compare("imager")
        self.assertEqual(stat(whole, r"samples \((\d+) with transparent layers"), 1, whole)
        layered, buckets = stat(tiled, r"samples \((\d+) with transparent layers"), stat(tiled, r"buckets: (\d+) of")
        self.assertGreater(layered, 0, tiled)
        self.assertLess(layered, buckets / 2, tiled)

    def test_a_wide_filter_reaches_across_bucket_borders(self):
        # A sinc 6 pixels wide, negative lobes and all, reaches 3 pixels into the neighbouring buckets.
        self.compare("quadrics", 'PixelFilter "sinc" 6 6\n')

    def test_elect_visits_only_where_the_draws_reach(self):
        # Elect looks at the samples of the rectangle a layer's draws reach in the bucket, not at the
        # whole bucket: quadrics' background buckets (16 x 16 samples) cost it nothing, and the
        # image still equals the one-bucket render (compare).
        _, tiled = self.compare("quadrics")
        visited, total = stat(tiled, r"elect: (\d+) of"), stat(tiled, r"elect: \d+ of (\d+)")
        print(f"  elect visited {visited} of {total} samples")
        self.assertGreater(visited, 0, tiled)
        self.assertLess(visited, total / 2, tiled)

    def test_textures_and_a_shadow_map_in_buckets(self):
        self.compare("spot_shadow")

    def test_displaced_patches_in_buckets(self):
        # A bucket draws only the displaced chunks whose bounds, grown by the displacementbound,
        # reach it. Ridges four times the scene's height move P far enough past the undisplaced
        # bounds that a chunk culled by those would leave gaps at the bucket borders.
        self.compare("displacement", edits=[('"sphere" [0.1]', '"sphere" [0.4]'),
                                            ('"float Km" [0.08] "float sfreq"', '"float Km" [0.32] "float sfreq"')])


class DepthPrepass(unittest.TestCase):
    # A bucket of opaque two-sided surfaces whose draws' bounds cover it at most twice over is drawn
    # without a depth pre-pass (docs/renderer.md, "Passes"): its G-buffer pass tests and writes the
    # depth itself. The image must be the pre-pass's to the bit (the same nearest surface, the last
    # drawn of equal depths); a one-sided surface keeps the pre-pass (its back faces are discarded
    # in the depth pass's fragment stage).
    def render(self, scene, extra=""):
        refscenes = os.path.join(ARGS.shared, "refscenes")
        with open(os.path.join(refscenes, "scenes", scene + ".rib")) as f:
            text = f.read()
        work = tempfile.mkdtemp(prefix="prepass_")
        try:
            cwd = os.path.join(work, "refscenes")
            shutil.copytree(refscenes, cwd, ignore=shutil.ignore_patterns("ref"))
            return render(extra + text, "frame", cwd)
        finally:
            shutil.rmtree(work, ignore_errors=True)

    def test_one_pass_draws_what_the_prepass_draws(self):
        tiles = 'Option "limits" "bucketsize" [32 32]\n'
        one, s1 = self.render("quadrics", tiles)
        two, s2 = self.render("quadrics", tiles + 'Option "shadetree" "int depthprepass" [1]\n')
        buckets = stat(s1, r"buckets: (\d+) of")
        self.assertGreater(buckets, 10, s1)
        self.assertEqual(stat(s1, r"(\d+) drawn without a depth pre-pass"), buckets, s1)
        self.assertEqual(stat(s2, r"(\d+) drawn without a depth pre-pass"), 0, s2)
        self.assertEqual(float(np.abs(one - two).max()), 0.0)
        self.assertGreater(float(one[:, :, 3].mean()), 0.1)  # something was drawn

    def test_one_sided_surfaces_keep_the_prepass(self):
        image, stdout = self.render("quadrics", "Sides 1\n")
        self.assertEqual(stat(stdout, r"(\d+) drawn without a depth pre-pass"), 0, stdout)
        self.assertGreater(float(image[:, :, 3].mean()), 0.05)


class ImageEdge(unittest.TestCase):
    # The pixel filter of an edge pixel reads the samples beyond the image, as RenderMan renderers
    # render them: an image equals the middle of a larger one whose screen window is grown by the
    # same pixels on every side (8 pixels: 16 samples at 2x2, so the shading cells line up too).
    def test_edge_pixels_filter_the_samples_beyond_the_image(self):
        refscenes = os.path.join(ARGS.shared, "refscenes")
        with open(os.path.join(refscenes, "scenes", "quadrics.rib")) as f:
            text = f.read()
        # A zoomed view, so that surfaces cross every edge; a sinc 6 wide reaches 3 pixels beyond it.
        self.assertIn("Format 320 240 1\n", text)
        self.assertIn('PixelFilter "gaussian" 2 2\n', text)
        text = text.replace('PixelFilter "gaussian" 2 2\n', 'PixelFilter "sinc" 6 6\n')
        w, h, pixel, grow = 160, 120, 1.0 / 120, 8
        def framed(width, height, x, y):
            return text.replace("Format 320 240 1\n", f"Format {width} {height} 1\nScreenWindow {-x} {x} {-y} {y}\n")
        work = tempfile.mkdtemp(prefix="edge_")
        try:
            cwd = os.path.join(work, "refscenes")
            shutil.copytree(refscenes, cwd, ignore=shutil.ignore_patterns("ref"))
            image, _ = render(framed(w, h, w / 2 * pixel, h / 2 * pixel), "image", cwd)
            larger, _ = render(framed(w + 2 * grow, h + 2 * grow, (w / 2 + grow) * pixel, (h / 2 + grow) * pixel),
                               "larger", cwd)
        finally:
            shutil.rmtree(work, ignore_errors=True)
        self.assertEqual(image.shape[:2], (h, w))
        middle = larger[grow:grow + h, grow:grow + w]
        diff = np.abs(image - middle).max(axis=2)
        border = np.zeros(diff.shape, bool)
        border[:3, :] = border[-3:, :] = border[:, :3] = border[:, -3:] = True  # the filter's reach
        close, edge = float(np.mean(diff <= ROUNDING)), float(np.mean(diff[border] <= ROUNDING))
        print(f"\n  {close * 100:.3f} % of pixels within {ROUNDING} ({edge * 100:.3f} % of the 3-pixel border), "
              f"worst {diff.max():.4f}")
        self.assertGreater(float(image[border][:, 3].mean()), 0.3)  # surfaces do cross the edges
        self.assertGreaterEqual(close, MOST_PIXELS)
        # A sample that rounds to the other side of a triangle edge (the two clip spaces differ, as
        # between buckets) moves every pixel the sinc reaches, up to 6x6 of them; the border's 1,644
        # pixels allow a few such. Where the filter stopped at the edge, half the border differed.
        self.assertGreaterEqual(edge, BORDER_PIXELS)
        self.assertLessEqual(float(diff.max()), WORST)


SHARING = """Option "searchpath" "string shader" ["{shaders}:&"]
Format 96 72 1
PixelSamples {samples} {samples}
ShadingRate {rate}
PixelFilter "box" 1 1
Quantize "rgba" 0 0 0 0
Display "out.exr" "exr" "rgba"
Projection "perspective" "fov" [40]
Translate 0 0 5
WorldBegin
  AttributeBegin
    {interpolation}
    Color [0.2 0.3 0.9]
    Surface "{surface}"
    Patch "bilinear" "P" [-4 -4 2  4 -4 2  -4 4 2  4 4 2]
  AttributeEnd
  AttributeBegin
    Color [0.9 0.6 0.1]
    Surface "constant"
    Disk 0 1 360
  AttributeEnd
WorldEnd
"""


class Sharing(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="sharing_")

    def tearDown(self):
        shutil.rmtree(self.dir, ignore_errors=True)

    def render(self, samples, rate, surface="constant", interpolation=""):
        text = SHARING.format(shaders=os.path.join(DATA, "shaders"), samples=samples, rate=rate, surface=surface,
                              interpolation=interpolation)
        image, stdout = render(text, f"s{samples}_r{rate}_{surface}", self.dir)
        return image, stat(stdout, r"shading points: (\d+)"), stat(stdout, r"\((\d+) where cells refined\)")

    def test_shading_points_follow_the_shading_rate_not_the_samples(self):
        pixels = 96 * 72
        _, at2, refined2 = self.render(2, 1)
        _, at4, refined4 = self.render(4, 1)
        _, quarter, _ = self.render(4, 0.25)
        print(f"\n  shading points at ShadingRate 1: {at2} (2x2 samples), {at4} (4x4); at 0.25: {quarter}; "
              f"{pixels} pixels")
        # Flat colours: nothing refines. One point per surface per pixel, more only at the disk's edge.
        self.assertEqual(refined2 + refined4, 0)
        for points in (at2, at4):
            self.assertGreaterEqual(points, pixels)
            self.assertLessEqual(points, pixels * 1.15)
        self.assertLess(at4, 16 * pixels / 4)  # far from one per sample
        self.assertGreaterEqual(quarter, 4 * pixels)
        self.assertLessEqual(quarter, 4 * pixels * 1.15)

    def test_edge_pixels_blend_both_surfaces(self):
        image, _, _ = self.render(4, 1)
        rgb = image[:, :, :3]
        disk, plane = np.array([0.9, 0.6, 0.1]), np.array([0.2, 0.3, 0.9])
        # Where a pixel is neither colour, its samples took their own surface's shading.
        t = (rgb - plane) @ (disk - plane) / float((disk - plane) @ (disk - plane))
        between = np.logical_and(t > 0.2, t < 0.8)
        self.assertGreater(int(between.sum()), 20)  # the disk's outline, about 2 pi r pixels
        along = rgb - plane - t[:, :, None] * (disk - plane)
        self.assertLess(float(np.abs(along[between]).max()), 0.05)  # mixtures of the two, nothing else

    def test_every_surface_of_a_cell_gets_its_own_point(self):
        # Eight flat triangles, a fan inside the image, meet inside one cell of 8 x 8 pixels
        # (ShadingRate 64, a sample a pixel, a 1-pixel box filter: each pixel is its one sample).
        # Every sample takes its own surface's point, so each covered pixel is one of the eight
        # colours; a surface that a cell missed would leave its samples empty (alpha 0) inside the
        # fan. Flat colours refine nothing, so the points are exactly the cells' distinct surfaces
        # (up to eight in a cell: the elect pass's rarer branches).
        centre, radius = np.array([0.07, 0.03]), 0.9
        colours = [((k * 37) % 8 / 8 + 0.1, (k * 53) % 8 / 8 + 0.05, (k * 11) % 8 / 8 + 0.02) for k in range(8)]
        fan = ""
        for k, c in enumerate(colours):
            a0, a1 = 2 * np.pi * k / 8, 2 * np.pi * (k + 1) / 8
            p0 = centre + radius * np.array([np.cos(a0), np.sin(a0)])
            p1 = centre + radius * np.array([np.cos(a1), np.sin(a1)])
            fan += (f'AttributeBegin\n Color [{c[0]} {c[1]} {c[2]}]\n Polygon "P" [{centre[0]} {centre[1]} 1  '
                    f'{p0[0]} {p0[1]} 1  {p1[0]} {p1[1]} 1]\nAttributeEnd\n')
        text = ('Format 64 64 1\nPixelSamples 1 1\nPixelFilter "box" 1 1\nShadingRate 64\nShadingInterpolation "constant"\n'
                'Quantize "rgba" 0 0 0 0\nDisplay "out.exr" "exr" "rgba"\nProjection "orthographic"\n'
                'ScreenWindow -1 1 -1 1\nWorldBegin\nSurface "constant"\n' + fan + 'WorldEnd\n')
        image, stdout = render(text, "fan", self.dir)
        # Pixel centres in screen space (y up); well inside the fan every pixel must be covered.
        x = (np.arange(64) + 0.5) / 32 - 1
        inside = np.hypot(x[None, :] - centre[0], -x[:, None] - centre[1]) < radius * np.cos(np.pi / 8) - 0.05
        covered = image[:, :, 3] > 0.5
        self.assertTrue(bool(covered[inside].all()), "samples inside the fan without their surface's shading")
        distance = np.abs(image[:, :, None, :3] - np.array(colours)[None, None, :, :]).max(axis=3)
        self.assertLess(float(distance.min(axis=2)[covered].max()), 1e-5)  # each a surface's own colour
        index = np.where(covered, distance.argmin(axis=2), -1)
        surfaces = [len(set(np.unique(index[y:y + 8, x:x + 8])) - {-1}) for y in range(0, 64, 8) for x in range(0, 64, 8)]
        print(f"\n  the fan's cells hold up to {max(surfaces)} surfaces, {sum(surfaces)} in all")
        self.assertGreaterEqual(max(surfaces), 5)
        self.assertEqual(stat(stdout, r"shading points: (\d+)"), sum(surfaces))
        self.assertEqual(stat(stdout, r"\((\d+) where cells refined\)"), 0)

    def test_constant_interpolation_holds_per_cell_smooth_blends(self):
        # ShadingRate 16 at one sample a pixel: cells of 4x4 pixels.
        constant, _, _ = self.render(1, 16, "ramp", 'ShadingInterpolation "constant"')
        smooth, _, _ = self.render(1, 16, "ramp", 'ShadingInterpolation "smooth"')
        row = 2  # above the disk
        steps_constant = np.count_nonzero(np.abs(np.diff(constant[row, :, 0])) > 1e-6)
        steps_smooth = np.count_nonzero(np.abs(np.diff(smooth[row, :, 0])) > 1e-6)
        print(f"\n  ramp row: {steps_constant} steps constant, {steps_smooth} smooth, of 95")
        self.assertLessEqual(steps_constant, 96 // 4 + 1)
        self.assertGreater(steps_smooth, 80)


def main():
    global ARGS
    parser = argparse.ArgumentParser()
    parser.add_argument("--slrender", required=True)
    parser.add_argument("--shared", required=True)
    ARGS, rest = parser.parse_known_args()
    ARGS.slrender = os.path.abspath(ARGS.slrender)
    ARGS.shared = os.path.abspath(ARGS.shared)
    unittest.main(argv=[sys.argv[0]] + rest, verbosity=2)


if __name__ == "__main__":
    main()
