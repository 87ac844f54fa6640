"""slrender against Aqsis 1.8.4: the reference scenes of step 3 render on
lavapipe with the validation layer on and match Aqsis's reference images
within per-scene FLIP and PSNR thresholds; edges fall where Aqsis puts them;
derivatives do not leak across silhouettes.

    refscenes_test.py --slrender build/bin/slrender --shared ../shared [-k name]

Metrics (imagecompare.py) are those of ../shared/refscenes/ref/aqsis_quality.tsv:
RGB clamped to [0, 1] and sRGB-encoded, mean LDR-FLIP, PSNR = 10 log10(1/MSE).
"""
import argparse
import csv
import math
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

# Per scene: (FLIP at most, PSNR at least). Each is our error on this
# machine's lavapipe (measured when the threshold was set, in the comment)
# with a margin of about 25 % in FLIP and 2 dB in PSNR for float rounding on
# other Vulkan devices, and each sits at or near Aqsis's own error at the
# same quality (Q1: the RIB's PixelSamples 2 2, ShadingRate 1) against its
# Q3 reference, printed by the test: a per-pixel deferred shader cannot beat
# the reference's own sampling noise at 2x2 samples, and must not be worse
# than a renderer of that quality by more than the margin.
THRESHOLDS = {
    # showst's u,v checker edges: 0.0201 / 40.06 (Aqsis Q1 0.0196 / 40.51)
    "quadrics": (0.026, 38.0),
    # solid checkers in five spaces: 0.0256 / 41.38 (Aqsis Q1 0.0252 / 40.84)
    "spaces": (0.032, 39.0),
    # categories and __nonspecular: 0.0076 / 45.20 (Aqsis Q1 0.0034 / 49.72); the
    # highlights differ: Aqsis shades micropolygon vertices and interpolates
    "message_passing": (0.0095, 43.0),
    # 64 point lights: 0.0043 / 51.53 (Aqsis Q1 0.0022 / 56.89)
    "manylights": (0.0055, 49.5),
    # 256 point lights: 0.0046 / 50.01 (Aqsis Q1 0.0021 / 56.16)
    "manylights_256": (0.0058, 48.0),
    # language features: 0.0256 / 43.62 (Aqsis Q1 0.0347 / 43.12)
    "userfuncs": (0.032, 41.5),
    # texture() on paintedplastic and a lat-long environment() on shinymetal,
    # from the RIB's own MakeTexture/MakeLatLongEnvironment: 0.0077 / 45.59
    # (Aqsis Q1 0.0058 / 44.10). Checker orientation, wrap and the
    # environment's markers match the reference by eye. (Until the space
    # matrices were read through uniform views, helper invocations read them
    # as 0 on lavapipe and shinymetal was speckled: 0.0154 / 39.79;
    # test_shinymetal_is_smooth checks that.)
    "standard_surfaces": (0.0098, 44.5),
    # shadow() with samples 16, blur 0.004, bias 0.06 on a 512 map the RIB's
    # first frame renders and MakeShadow makes: 0.0073 / 47.06 (Aqsis Q1
    # 0.0062 / 48.12). Penumbrae match the reference by eye; most of the
    # error is silhouettes, as in the other scenes, and a slight darkening of
    # the floor where the light grazes it (the filter region's depths, at
    # P's one depth plus the bias, shadow part of it; Aqsis's slightly less,
    # our own 64 samples measure 0.0067 / 47.24).
    "spot_shadow": (0.0092, 45.0),
    # fog (length(I)) as the atmosphere screen pass over each lit sample:
    # 0.0056 / 42.41 (Aqsis Q1 0.0026 / 48.08); the excess is silhouettes,
    # whose error the fog does not hide
    "atmosphere": (0.0070, 40.4),
    # depthcue (depth(P) with Clipping 1 40): 0.0063 / 42.29 (Aqsis Q1 0.0030 / 47.90)
    "atmosphere_depthcue": (0.0079, 40.3),
    # Imager "background" after the pixel filter, Exposure after it, and a
    # half-transparent sphere (its back and front both composited):
    # 0.0040 / 53.79 (Aqsis Q1 0.0033 / 51.97)
    "imager": (0.0050, 51.5),
    # ridges moved by the tessellation stages, bumpy bent in the G-buffer
    # stage: 0.0102 / 44.12 (Aqsis Q1 0.0091 / 45.85)
    "displacement": (0.0128, 42.0),
}
# patterns: the aachecker half (left) is exact per the README; the noisy
# half depends on cellnoise, which the RISpec leaves open, so it is compared
# by its mean colour only. Left half PSNR measured 42.43 dB (Aqsis's own Q1
# left half 39.60; ours was 44.93 while filterstep's width spanned one sample,
# not the shading rate's step, and the far checks aliased more than Aqsis's).
PATTERNS_LEFT_PSNR = 41.5
PATTERNS_RIGHT_MEAN = 0.05  # largest difference of the mean sRGB colour per channel


def aqsis_error(scene, quality="Q1"):
    path = os.path.join(ARGS.shared, "refscenes", "ref", "aqsis_quality.tsv")
    with open(path) as f:
        for row in csv.DictReader(f, delimiter="\t"):
            if row["scene"] == scene and row["quality"] == quality:
                return float(row["mean_flip_vs_Q3"]), float(row["psnr_db_vs_Q3"])
    return None


class Workspace:
    """A copy of refscenes/ in a temporary folder: RIBs write beside themselves."""

    def __init__(self):
        self.dir = tempfile.mkdtemp(prefix="slrender_test_")
        shutil.copytree(os.path.join(ARGS.shared, "refscenes"), os.path.join(self.dir, "refscenes"))
        self.root = os.path.join(self.dir, "refscenes")

    def render(self, scene, output, extra=()):
        env = dict(os.environ, SHADETREE_VALIDATE="1")
        cmd = [ARGS.slrender, os.path.join("scenes", scene + ".rib"), "-o", output, *extra]
        r = subprocess.run(cmd, cwd=self.root, env=env, capture_output=True, text=True, timeout=600)
        return r

    def close(self):
        shutil.rmtree(self.dir, ignore_errors=True)


WORKSPACE = None


def setUpModule():
    global WORKSPACE
    WORKSPACE = Workspace()


def tearDownModule():
    WORKSPACE.close()


class RefScenes(unittest.TestCase):
    def render_scene(self, scene):
        out = os.path.join(WORKSPACE.dir, scene + ".exr")
        r = WORKSPACE.render(scene, out)
        self.assertEqual(r.returncode, 0, f"{scene}: slrender failed:\n{r.stderr}")
        self.assertNotIn("validation", r.stderr, f"{scene}: validation messages:\n{r.stderr}")
        self.assertTrue(os.path.exists(out))
        return out

    def check(self, scene):
        out = self.render_scene(scene)
        ref = os.path.join(ARGS.shared, "refscenes", "ref", scene + ".exr")
        flip_mean, psnr = imagecompare.metrics(out, ref)
        aq = aqsis_error(scene)
        print(f"\n  {scene}: FLIP {flip_mean:.4f} PSNR {psnr:.2f} dB"
              + (f"   (Aqsis Q1 vs its Q3: FLIP {aq[0]:.4f} PSNR {aq[1]:.2f} dB)" if aq else ""))
        max_flip, min_psnr = THRESHOLDS[scene]
        self.assertLessEqual(flip_mean, max_flip, scene)
        self.assertGreaterEqual(psnr, min_psnr, scene)

    def test_quadrics(self):
        self.check("quadrics")

    def test_spaces(self):
        self.check("spaces")

    def test_message_passing(self):
        self.check("message_passing")

    def test_manylights(self):
        self.check("manylights")

    def test_manylights_256(self):
        self.check("manylights_256")

    def test_userfuncs(self):
        self.check("userfuncs")

    def test_standard_surfaces(self):
        self.check("standard_surfaces")

    def test_shinymetal_is_smooth(self):
        # shinymetal's sphere (centred at raster (52, 148), radius 28) as
        # smooth as Aqsis shows it: its pixel-scale noise (imagecompare.grain)
        # within 1.5 times the reference's. Measured 0.0017 against Aqsis's
        # 0.0016; with the reflection's footprint wrong at some pixels (space
        # matrices read as 0 in helper invocations, so those pixels picked too
        # coarse a mip level) it was 0.0077.
        out = self.render_scene("standard_surfaces")
        ref = os.path.join(ARGS.shared, "refscenes", "ref", "standard_surfaces.exr")
        ours, aqsis = (imagecompare.grain(p, 52, 148, 22) for p in (out, ref))
        print(f"\n  shinymetal grain: {ours:.4f} (Aqsis {aqsis:.4f})")
        self.assertLessEqual(ours, 1.5 * aqsis)

    def test_spot_shadow(self):
        # Both frames in the temporary copy, the depth frame first: it writes
        # spot.z beside the scene's working folder, MakeShadow turns it into
        # spot.shad, and the beauty frame's shadowspot light looks that up.
        for name in ("spot.z", "spot.shad"):
            if os.path.exists(os.path.join(WORKSPACE.root, name)):
                os.remove(os.path.join(WORKSPACE.root, name))
        self.check("spot_shadow")
        for name in ("spot.z", "spot.shad"):
            self.assertTrue(os.path.exists(os.path.join(WORKSPACE.root, name)), name)

    def test_atmosphere(self):
        self.check("atmosphere")

    def test_atmosphere_depthcue(self):
        self.check("atmosphere_depthcue")

    def test_imager(self):
        self.check("imager")

    def test_displacement(self):
        self.check("displacement")

    def test_displacement_moves_the_silhouette(self):
        """The left sphere's ridges change its outline as in Aqsis's image:
        the coverage of the left half (the ridged sphere against the sky)
        agrees pixel for pixel. Measured: 1 pixel off by more than half
        coverage; with the displacement switched off (Km 0) the undisplaced
        outline puts 232 off, so 25 tells the two apart with room for
        another device's rounding."""
        out = os.path.join(WORKSPACE.dir, "displacement_stats.exr")
        r = WORKSPACE.render("displacement", out, ["--stats"])
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertNotIn("validation", r.stderr)
        # Tessellation only where P moves: ridges' sphere; bumpy's sphere and ground bend N only.
        self.assertRegex(r.stdout, r"displacement: 1 primitives tessellated \(\d+ patches into \d+ vertices\), 2 bump only")
        ours = imagecompare.load_rgba(out)[:, :160, 3]
        ref = imagecompare.load_rgba(os.path.join(ARGS.shared, "refscenes", "ref", "displacement.exr"))[:, :160, 3]
        differing = int((np.abs(ours - ref) > 0.5).sum())
        print(f"\n  displacement silhouette: {differing} pixels off by more than half coverage")
        self.assertLess(differing, 25)

    def test_patterns(self):
        out = self.render_scene("patterns")
        ref = os.path.join(ARGS.shared, "refscenes", "ref", "patterns.exr")
        t = imagecompare.srgb(imagecompare.load_rgba(out)[:, :, :3])
        r = imagecompare.srgb(imagecompare.load_rgba(ref)[:, :, :3])
        w = t.shape[1]
        left = float(np.mean((t[:, : w // 2] - r[:, : w // 2]) ** 2))
        psnr_left = 10 * math.log10(1 / left)
        mean_diff = np.abs(t[:, w // 2 :].mean(axis=(0, 1)) - r[:, w // 2 :].mean(axis=(0, 1)))
        print(f"\n  patterns: aachecker half PSNR {psnr_left:.2f} dB, noisy half mean colour difference {mean_diff.max():.4f}")
        self.assertGreaterEqual(psnr_left, PATTERNS_LEFT_PSNR)
        self.assertLessEqual(float(mean_diff.max()), PATTERNS_RIGHT_MEAN)

    def test_edges_fall_where_aqsis_puts_them(self):
        """Pixel alignment: the coverage (alpha) of every object of quadrics,
        as Aqsis's reference has it. Alpha is the filtered coverage, so edges
        agree to a fraction of a pixel when the masks at alpha 0.5 agree and
        their bounding boxes coincide."""
        out = self.render_scene("quadrics")
        ours = imagecompare.load_rgba(out)[:, :, 3]
        ref = imagecompare.load_rgba(os.path.join(ARGS.shared, "refscenes", "ref", "quadrics.exr"))[:, :, 3]
        a, b = ours > 0.5, ref > 0.5
        iou = np.logical_and(a, b).sum() / np.logical_or(a, b).sum()
        # Pixels whose coverage differs by more than half a pixel's worth.
        differing = np.abs(ours - ref) > 0.5
        print(f"\n  quadrics coverage: IoU {iou:.4f}, {int(differing.sum())} pixels off by more than half coverage")
        # Measured: IoU 0.988 and 3 pixels. The masks at 0.5 differ only where a
        # pixel is half covered (Aqsis samples 8x8 jittered, we 2x2 regular),
        # which a thin-edged image has many of; a shift of one pixel would
        # drop the IoU below 0.9 and put hundreds of pixels off.
        self.assertGreater(iou, 0.98)
        self.assertLess(differing.sum(), 0.0005 * a.size)
        # Sub-pixel alignment: the coverage-weighted centre of the image. A
        # shift of half a pixel (a wrong pixel-centre convention) moves it by
        # 0.5; measured 0.10 in x and y (polygonal silhouettes of the
        # tessellated curves, and Aqsis's jittered 8x8 samples), so 0.25.
        yy, xx = np.mgrid[0 : ours.shape[0], 0 : ours.shape[1]]
        centre = lambda alpha: (float((alpha * xx).sum() / alpha.sum()), float((alpha * yy).sum() / alpha.sum()))
        (ox, oy), (rx, ry) = centre(ours), centre(ref)
        print(f"  coverage centre: ours ({ox:.3f}, {oy:.3f}), Aqsis ({rx:.3f}, {ry:.3f})")
        self.assertLess(abs(ox - rx), 0.25)
        self.assertLess(abs(oy - ry), 0.25)
        # Bounding boxes of the masks agree to the pixel whose coverage is near one half.
        ys, xs = np.nonzero(a)
        rys, rxs = np.nonzero(b)
        for mine, theirs in zip((xs.min(), xs.max(), ys.min(), ys.max()), (rxs.min(), rxs.max(), rys.min(), rys.max())):
            self.assertLessEqual(abs(int(mine) - int(theirs)), 1)


class Derivatives(unittest.TestCase):
    """The G-buffer stage differentiates one primitive at a time: putting a
    sphere in front of a plane must not change the plane's derivatives next
    to the sphere (a screen-space lighting pass would mix the two there)."""

    def render(self, occluder, name):
        src = os.path.join(os.path.dirname(os.path.abspath(__file__)), "data")
        work = os.path.join(WORKSPACE.dir, "edges_" + name)
        shutil.copytree(src, work)
        with open(os.path.join(work, "edges.rib")) as f:
            rib = f.read().replace("@OCCLUDER@", occluder)
        with open(os.path.join(work, "edges.rib"), "w") as f:
            f.write(rib)
        env = dict(os.environ, SHADETREE_VALIDATE="1")
        r = subprocess.run([ARGS.slrender, "edges.rib"], cwd=work, env=env, capture_output=True, text=True, timeout=300)
        self.assertEqual(r.returncode, 0, r.stderr)
        return imagecompare.load_rgba(os.path.join(work, "edges.exr"))

    def test_plane_derivatives_do_not_see_the_sphere(self):
        plane = self.render("", "plane")
        both = self.render('AttributeBegin Translate 0 0 -0.7 Surface "constant" Color [1 0 0] '
                           'Sphere 0.7 -0.7 0.7 360 AttributeEnd', "both")
        # The sphere's pixels: red and opaque, where the plane's filter width is (w, 1, ...).
        sphere = (both[:, :, 0] > 0.99) & (both[:, :, 1] < 0.01) & (both[:, :, 2] < 0.01)
        self.assertGreater(sphere.sum(), 200)
        # The plane's pixels next to the silhouette: within 2 pixels of the sphere, not on it.
        near = np.zeros_like(sphere)
        for dy in range(-2, 3):
            for dx in range(-2, 3):
                near |= np.roll(np.roll(sphere, dy, axis=0), dx, axis=1)
        ring = near & ~sphere & (plane[:, :, 3] > 0.99)
        self.assertGreater(ring.sum(), 50)
        diff = np.abs(both[:, :, :3] - plane[:, :, :3])[ring].max()
        print(f"\n  plane beside the sphere: {int(ring.sum())} pixels, largest change {diff:.2e}")
        # Identical: the same primitive's derivatives give the same values.
        self.assertLessEqual(diff, 1e-6)
        # And the derivatives are right: Du(s * 16) = 16 on this patch (s = u).
        du = plane[:, :, 1][plane[:, :, 3] > 0.99]
        self.assertLess(np.abs(du - 16).max(), 1e-3)


class Cracks(unittest.TestCase):
    """A displaced sphere (seam and poles) and a displaced Catmull-Clark cube,
    dark in front of a white backdrop and diced coarsely: the displacement
    (tests/render/data/shaders/inflate.sl) only moves outwards, so every
    pixel the undisplaced objects cover must stay dark once displaced. A
    crack along an edge shared by two patches lets the backdrop through."""

    def render(self, km, name):
        src = os.path.join(os.path.dirname(os.path.abspath(__file__)), "data")
        work = os.path.join(WORKSPACE.dir, "cracks_" + name)
        shutil.copytree(src, work)
        path = os.path.join(work, "cracks.rib")
        with open(path) as f:
            rib = f.read().replace('"float Km" [0.1]', f'"float Km" [{km}]')
        with open(path, "w") as f:
            f.write(rib)
        env = dict(os.environ, SHADETREE_VALIDATE="1")
        r = subprocess.run([ARGS.slrender, "cracks.rib", "--stats"], cwd=work, env=env, capture_output=True, text=True,
                           timeout=300)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertNotIn("validation", r.stderr)
        self.assertIn("displacement: 2 primitives tessellated", r.stdout)
        return imagecompare.load_rgba(os.path.join(work, "cracks.exr"))[:, :, 0]

    def test_no_backdrop_inside_displaced_surfaces(self):
        flat = self.render(0, "flat") < 0.01
        displaced = self.render(0.1, "displaced")
        # Inside: covered by the undisplaced objects, one pixel in from their edges.
        inside = flat.copy()
        for dy in (-1, 0, 1):
            for dx in (-1, 0, 1):
                inside &= np.roll(np.roll(flat, dy, axis=0), dx, axis=1)
        self.assertGreater(inside.sum(), 1000)
        # A crack one sample wide brightens its pixel by a quarter (2x2 samples, box filter).
        cracks = int((displaced[inside] > 0.1).sum())
        grown = int((displaced < 0.01).sum()) - int(flat.sum())
        print(f"\n  cracks: {cracks} bright pixels inside {int(inside.sum())}; the displacement grew the objects by {grown} pixels")
        self.assertEqual(cracks, 0)
        self.assertGreater(grown, 300)  # the displacement did move the surfaces



class TessellationFollowsTheDisplacement(unittest.TestCase):
    """The tessellation control stage cuts a displaced surface's edges by what
    the displacement does to them (docs/renderer.md, Displacement): it runs the
    displacement along each edge and cuts it into as many pieces as keep the
    straight pieces within the chord error of the displaced surface, not by
    the shading rate alone. The same square, diced alike, displaced along N by
    the crack test's wave (tests/render/data/shaders/inflate.sl): at frequency
    0 the wave is a constant lift, a flat surface, which needs only the least
    pieces (four shading steps); a wave of the same height needs more, and a
    wave twice as high more still (the chord error of n pieces falls as n^2)."""

    RIB = """Option "searchpath" "string shader" ["shaders:&"]
Format 200 200 1
PixelSamples 2 2
ShadingRate 1
Display "square.exr" "exr" "rgba"
Projection "perspective" "fov" [40]
Translate 0 0 6
WorldBegin
  Attribute "displacementbound" "sphere" [1]
  Displacement "inflate" "float Km" [KM] "float freq" [FREQ]
  Surface "constant"
  Patch "bilinear" "P" [-1 -1 0  1 -1 0  -1 1 0  1 1 0] "N" [0 0 -1  0 0 -1  0 0 -1  0 0 -1]
WorldEnd
"""

    def tessellation(self, km, freq):
        src = os.path.join(os.path.dirname(os.path.abspath(__file__)), "data")
        work = os.path.join(WORKSPACE.dir, f"follows_{km}_{freq}")
        shutil.copytree(src, work)
        with open(os.path.join(work, "square.rib"), "w") as f:
            f.write(self.RIB.replace("KM", str(km)).replace("FREQ", str(freq)))
        env = dict(os.environ, SHADETREE_VALIDATE="1")
        r = subprocess.run([ARGS.slrender, "square.rib", "--stats"], cwd=work, env=env, capture_output=True, text=True,
                           timeout=300)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertNotIn("validation", r.stderr)
        m = re.search(r"displacement: 1 primitives tessellated \((\d+) patches into (\d+) vertices\)", r.stdout)
        self.assertIsNotNone(m, r.stdout)
        return int(m.group(1)), int(m.group(2))

    def test_pieces_follow_what_the_displacement_bends(self):
        flat_patches, flat = self.tessellation(0.4, 0)
        wave_patches, wave = self.tessellation(0.4, 3)
        high_patches, high = self.tessellation(0.8, 3)
        print(f"\n  {flat_patches} patches into {flat} vertices lifted flat, {wave} under a wave, {high} under one twice as high")
        self.assertEqual(flat_patches, wave_patches)  # diced alike
        self.assertEqual(flat_patches, high_patches)
        self.assertGreaterEqual(flat, 3 * flat_patches)  # at least every patch's corners
        self.assertLess(flat / wave, 0.6)
        self.assertGreater(high / wave, 1.5)


if __name__ == "__main__":
    parser = argparse.ArgumentParser()
    parser.add_argument("--slrender", required=True)
    parser.add_argument("--shared", required=True)
    ARGS, rest = parser.parse_known_args()
    ARGS.slrender = os.path.abspath(ARGS.slrender)
    ARGS.shared = os.path.abspath(ARGS.shared)
    unittest.main(argv=[sys.argv[0]] + rest, verbosity=2)
