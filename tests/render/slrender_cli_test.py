"""slrender's command line: located errors for bad scenes, exit codes, no
half-written images, --stats, and the same bytes from the same scene.

    slrender_cli_test.py --slrender build/bin/slrender --shared ../shared
"""
import argparse
import glob
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
import unittest

import numpy as np

ARGS = None

SCENE = """Format 32 24 1
PixelSamples 1 1
Quantize "rgba" 0 0 0 0
Display "out.exr" "exr" "rgba"
Projection "perspective" "fov" [40]
Translate 0 0 4
WorldBegin
  LightSource "distantlight" 1
  Surface "{surface}"
  Sphere 1 -1 1 360
WorldEnd
"""


# A surface with an output variable (mask: s, t and a constant) and a flat colour.
AOVS_SL = "surface aovs(output varying color mask = 0)\n{\n    mask = color(s, t, 0.25);\n    Ci = Cs * 0.5;\n}\n"


class Cli(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="slrender_cli_")

    def tearDown(self):
        shutil.rmtree(self.dir, ignore_errors=True)

    def write(self, name, text):
        path = os.path.join(self.dir, name)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "w") as f:
            f.write(text)
        return path

    def run_slrender(self, *args, own_cache=False):
        """own_cache: a disk cache of this test's own (the shared one may hold textures made by other tests)."""
        env = dict(os.environ, SHADETREE_VALIDATE="1")
        if own_cache:
            env["SHADETREE_CACHE_DIR"] = os.path.join(self.dir, "cache")
        return subprocess.run([ARGS.slrender, *args], cwd=self.dir, env=env, capture_output=True, text=True, timeout=300)

    def leftovers(self):
        return [f for f in os.listdir(self.dir) if f.endswith(".tmp.exr") or f.endswith(".tmp")]

    def test_renders_and_writes_the_display(self):
        self.write("ok.rib", SCENE.format(surface="plastic"))
        r = self.run_slrender("ok.rib")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertTrue(os.path.exists(os.path.join(self.dir, "out.exr")))
        self.assertEqual(self.leftovers(), [])

    def test_computed_defaults_are_left_out_only_where_no_instance_asks_for_them(self):
        # pointlight's "from" defaults to the shader space's origin, computed by the light's code when
        # an instance does not give it. A stage whose instances all give it leaves that code out
        # (llvmpipe would run it for every light, taken or not); one instance without it keeps it.
        import flip_evaluator
        given = '  LightSource "pointlight" {n} "intensity" [4] "from" [{x} 1 -2]\n'
        translated = '  TransformBegin\n    Translate {x} 1 -2\n    LightSource "pointlight" {n} "intensity" [4]\n  TransformEnd\n'
        def scene(second):
            return SCENE.format(surface="matte").replace(
                '  LightSource "distantlight" 1\n', given.format(n=1, x=-2) + second.format(n=2, x=2))
        images = {}
        for name, second in [("both_given", given), ("one_default", translated)]:
            stages = os.path.join(self.dir, name + "_stages")
            os.makedirs(stages)
            self.write(name + ".rib", scene(second))
            env = dict(os.environ, SHADETREE_VALIDATE="1", SHADETREE_DUMP_STAGES=stages)
            r = subprocess.run([ARGS.slrender, name + ".rib", "-o", name + ".exr"], cwd=self.dir, env=env,
                               capture_output=True, text=True, timeout=300)
            self.assertEqual(r.returncode, 0, r.stderr)
            with open(os.path.join(stages, "lighting_stage_of__matte_.comp.glsl")) as f:
                lighting = f.read()
            self.assertIn("#define L0_RSL_DEFAULTS_USED " + ("0u" if name == "both_given" else "1u"), lighting)
            images[name] = flip_evaluator.load(os.path.join(self.dir, name + ".exr"))
        diff = float(abs(images["both_given"] - images["one_default"]).max())
        self.assertLess(diff, 1e-5)  # the translated light's computed "from" is where the given one is
        self.assertGreater(float(images["one_default"][:, :, :3].max()), 0.2)  # lit

    def test_an_orthographic_camera_sees_the_nearest_surface_whatever_the_order(self):
        # Orthographic depth is linear in z up to the far clip; RenderMan's default far clip
        # (RI_INFINITY) left every z the same depth, and the surface drawn last was seen. The
        # nearer square (z 4) must cover the farther one (z 5) in either order of the RIB.
        near = 'Color [1 0.5 0]\n  Polygon "P" [-0.5 -0.5 4  0.5 -0.5 4  0.5 0.5 4  -0.5 0.5 4]\n'
        far = 'Color [0.1 0.2 0.3]\n  Polygon "P" [-2 -2 5  2 -2 5  2 2 5  -2 2 5]\n'
        for order, body in (("near first", near + far), ("far first", far + near)):
            self.write("ortho.rib", 'Format 32 24 1\nPixelSamples 2 2\nQuantize "rgba" 0 0 0 0\nDisplay "ortho.exr" "exr" "rgba"\n'
                                    'Projection "orthographic"\nWorldBegin\n  Surface "constant"\n  ' + body + 'WorldEnd\n')
            r = self.run_slrender("ortho.rib")
            self.assertEqual(r.returncode, 0, r.stderr)
            centre = self.pixels("ortho.exr")[12 * 32 + 16]
            for got, want in zip(centre, [1, 0.5, 0, 1]):
                self.assertAlmostEqual(got, want, delta=1e-5, msg="%s: %s" % (order, centre))

    def test_a_surface_that_never_sets_oi_is_opaque(self):
        # Aqsis starts a shading point with Ci black and Oi opaque; a shader that only sets Ci
        # (a tenth of classic surface shaders) renders opaque, in its colour. One that sets Oi 0.5
        # shows the sphere's far side through its near side: 0.5 + 0.5 * 0.5 of coverage.
        for name, body, alpha in (("flat", "Ci = Cs;", 1.0), ("half", "Ci = Cs * 0.5; Oi = 0.5;", 0.75)):
            self.write(name + ".sl", "surface %s() { %s }\n" % (name, body))
            scene = SCENE.replace('Surface "{surface}"', 'Color [0.8 0.4 0.2]\n  Surface "{surface}"')
            self.write(name + ".rib", 'Option "searchpath" "string shader" [".:&"]\n' + scene.format(surface=name))
            r = self.run_slrender(name + ".rib", "-o", name + ".exr")
            self.assertEqual(r.returncode, 0, r.stderr)
            centre = self.pixels(name + ".exr")[12 * 32 + 16]
            want = [0.8 * alpha, 0.4 * alpha, 0.2 * alpha, alpha]
            for got, w in zip(centre, want):
                self.assertAlmostEqual(got, w, delta=2e-3, msg="%s: %s" % (name, centre))

    def test_a_shader_that_makes_its_own_transparency_shows_what_is_behind(self):
        # A glow sets Oi from the view angle on a primitive whose Opacity is 1: it is peeled like a
        # transparent one, so the blue card behind shows through its rim (Aqsis 1.8 gives
        # 0.39 0.45 0.81 at pixel (44, 24) of this scene; drawn opaque it would be the rim's own
        # dim orange over nothing).
        self.write("glow.sl", "surface glow() { float d = pow(abs(normalize(N) . normalize(-I)), 2);"
                              " Oi = Os * d; Ci = Cs * Oi; }\n")
        self.write("glow.rib", '''Option "searchpath" "string shader" [".:&"]
Format 64 48 1
PixelSamples 2 2
Quantize "rgba" 0 0 0 0
Display "glow.exr" "exr" "rgba"
Projection "perspective" "fov" 40
Translate 0 0 5
WorldBegin
LightSource "ambientlight" 1 "intensity" [1]
AttributeBegin
Translate 0 0 2
Color [0.2 0.4 1]
Surface "matte"
Polygon "P" [-4 -3 0  4 -3 0  4 3 0  -4 3 0]
AttributeEnd
Color [1 0.6 0.2]
Surface "glow"
Sphere 1 -1 1 360
WorldEnd
''')
        r = self.run_slrender("glow.rib", "--stats")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("depth layers: 3", r.stdout)  # the opaque card, the glow's front and back
        px = self.pixels("glow.exr")
        centre, rim = px[24 * 64 + 32], px[24 * 64 + 44]
        for got, want in zip(centre, [1.0, 0.6, 0.2, 1.0]):  # facing the eye: Oi 1
            self.assertAlmostEqual(got, want, delta=0.01, msg=str(centre))
        self.assertAlmostEqual(rim[3], 1.0, delta=1e-3, msg=str(rim))
        self.assertGreater(rim[2], 0.7, msg="the card shows through the rim: %s" % rim)
        self.assertGreater(rim[0], 0.3, msg="and the glow over it: %s" % rim)

    HOLED_SL = ("surface holed{kind}(float radius = 0.3) {{"
                " float d = (s - 0.5) * (s - 0.5) + (t - 0.5) * (t - 0.5);"
                " Oi = d < radius * radius ? 0 : {outside}; Ci = Oi * Cs; }}\n")

    def write_holed_shaders(self):
        """holedcut, a card with a round hole in (s, t) (a cutout: Oi 0 or Os), and holedpeel, the same
        with Oi = Os * 1 outside the hole, which the compiler cannot tell from a computed opacity."""
        self.write("holedcut.sl", self.HOLED_SL.format(kind="cut", outside="Os"))
        self.write("holedpeel.sl", self.HOLED_SL.format(kind="peel", outside="Os * 1"))

    def test_a_cutout_casts_a_shadow_with_its_hole(self):
        # A holed card 2 units above a floor, a shadowed spotlight straight above at 6: the card's
        # shadow is 1.5 times the card, its hole's shadow lit, centred below the card. The shadow
        # map's frame draws the cutout's depth stage too; a peeled surface's depth is drawn whole.
        self.write_holed_shaders()
        shutil.copy(os.path.join(ARGS.shared, "refscenes", "shaders", "shadowspot.sl"), self.dir)
        scene = '''Option "searchpath" "string shader" [".:&"]
FrameBegin 1
Display "top.z" "zfile" "z"
Format 128 128 1
PixelSamples 1 1
PixelFilter "box" 1 1
Projection "perspective" "fov" [60]
Rotate -90 1 0 0
Translate 0 -6 0
WorldBegin
Polygon "P" [-6 0 -6  -6 0 6  6 0 6  6 0 -6]
{card}
WorldEnd
FrameEnd
MakeShadow "top.z" "top.shad"
FrameBegin 2
Display "{name}.exr" "exr" "rgba"
Format 64 48 1
PixelSamples 2 2
Quantize "rgba" 0 0 0 0
Projection "perspective" "fov" [40]
Rotate -35 1 0 0
Translate 0 -5 9
WorldBegin
LightSource "shadowspot" 1 "intensity" [60] "from" [0 6 0] "to" [0 0 0] "coneangle" [0.6]
    "string shadowname" ["top.shad"] "float samples" [16] "float bias" [0.05]
Surface "matte"
Polygon "P" [-6 0 -6  -6 0 6  6 0 6  6 0 -6]
{card}
WorldEnd
FrameEnd
'''
        card = '''AttributeBegin
Translate 0 2 0
Rotate 90 1 0 0
Surface "holed{kind}"
Polygon "P" [-1.5 -1.5 0  1.5 -1.5 0  1.5 1.5 0  -1.5 1.5 0] "st" [0 0  1 0  1 1  0 1]
AttributeEnd'''
        lit = {}
        for kind in ("cut", "peel"):
            self.write(kind + ".rib", scene.format(name=kind, card=card.format(kind=kind)))
            r = self.run_slrender(kind + ".rib")
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertNotIn("validation", r.stderr)
            px = np.array(self.pixels(kind + ".exr")).reshape(48, 64, 4)
            # The floor's origin (below the hole) is pixel (32, 17); (1.8, 0, 0), in the card's
            # shadow outside the hole's, is pixel (43, 17); neither is behind the card.
            lit[kind] = (float(px[17, 32, 0]), float(px[17, 43, 0]))
        print(f"\n  floor below the hole, and in the card's shadow: cutout {lit['cut']}, peeled {lit['peel']}")
        self.assertGreater(lit["cut"][0], 0.3)
        self.assertLess(lit["cut"][1], 0.02)
        self.assertLess(lit["peel"][0], 0.02)  # the limit the cutout lifts

    def test_a_cutout_shader_is_cut_in_the_depth_pass_not_peeled(self):
        # A card with a round hole (Oi 0 inside, Os outside: a cutout, as glTF's MASK) before a
        # sphere on a backdrop; and the same card with Oi = Os * 1 outside, which the compiler
        # cannot tell from a computed opacity, so it is peeled through the transparency layers.
        # The cutout is one layer, the hole shows the sphere, and the images agree but at the
        # hole's rim (the peeled card's shading points there blend with points of Oi 0).
        self.write_holed_shaders()
        scene = '''Option "searchpath" "string shader" [".:&"]
Format 64 48 1
PixelSamples 2 2
Quantize "rgba" 0 0 0 0
Display "{name}.exr" "exr" "rgba"
Projection "perspective" "fov" 40
Translate 0 0 5
WorldBegin
LightSource "ambientlight" 1 "intensity" [1]
AttributeBegin
Translate 0 0 3
Color [0.2 0.4 1]
Surface "matte"
Polygon "P" [-6 -4 0  6 -4 0  6 4 0  -6 4 0]
AttributeEnd
AttributeBegin
Translate 0 0 1.5
Color [1 0.6 0.2]
Surface "matte"
Sphere 0.8 -0.8 0.8 360
AttributeEnd
Color [0.9 0.9 0.9]
Surface "holed{name}"
Polygon "P" [-1.5 1.5 0  1.5 1.5 0  1.5 -1.5 0  -1.5 -1.5 0] "st" [0 0  1 0  1 1  0 1]
WorldEnd
'''
        layers = {}
        for name in ("cut", "peel"):
            self.write(name + ".rib", scene.format(name=name))
            r = self.run_slrender(name + ".rib", "--stats")
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertNotIn("validation", r.stderr)
            layers[name] = re.search(r"depth layers: (\d+)", r.stdout).group(1)
        self.assertEqual(layers, {"cut": "1", "peel": "2"})
        cut = np.array(self.pixels("cut.exr")).reshape(48, 64, 4)
        peel = np.array(self.pixels("peel.exr")).reshape(48, 64, 4)
        # The hole's centre shows the sphere (orange), the card's corner is the card's grey.
        self.assertGreater(cut[24, 32, 0], 2 * cut[24, 32, 2], msg=str(cut[24, 32]))
        np.testing.assert_allclose(cut[8, 20, :3], [0.9, 0.9, 0.9], atol=2e-3)
        # Pixel centres' distance from the hole's circle, in pixels (the card spans 3 units at
        # distance 5 through a 40-degree field 48 pixels tall).
        per_unit = 48 / (2 * 5 * math.tan(math.radians(20)))
        ys, xs = np.mgrid[0:48, 0:64] + 0.5
        from_rim = np.abs(np.hypot(xs - 32, ys - 24) - 0.3 * 3 * per_unit)
        away = from_rim > 2.5
        diff = np.abs(cut - peel).max(axis=2)
        print(f"\n  cutout against peeled: largest difference {diff[away].max():.2g} away from the rim,"
              f" {diff.max():.2g} at it")
        self.assertLess(float(diff[away].max()), 1e-4)

    IMAGER_SCENE = '''Option "searchpath" "string shader" [".:&"]
Format 64 48 1
PixelSamples 2 2
Quantize "rgba" 0 0 0 0
Display "im.exr" "exr" "rgba"
Imager "{imager}"
Projection "perspective" "fov" 40
Translate 0 0 5
WorldBegin
LightSource "ambientlight" 1 "intensity" [1]
Surface "matte"
Sphere 0.5 -0.5 0.5 360
WorldEnd
'''

    def test_an_imager_paints_the_empty_background_and_its_oi_is_the_alpha(self):
        # A ramp painted where alpha is 0 shows in the colour; the pixel's alpha after the imager is
        # the mean of its Oi, as Aqsis writes it (alpha is an imager's input; its outputs are Ci and
        # Oi), so a ramp that leaves Oi leaves the background's alpha 0 and the sphere's its
        # coverage, and alpha written by the imager changes nothing. s and t are Aqsis's extension
        # in imagers: the pixel's raster position plus 0.5, like P.
        self.write("ramp.sl", "imager ramp() { Ci += (1 - alpha) * color(s / 64, t / 48, xcomp(P) / 64); alpha = 1; }\n")
        self.write("ramp.rib", self.IMAGER_SCENE.format(imager="ramp"))
        r = self.run_slrender("ramp.rib")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertRegex(r.stderr, r"ramp.sl:1:\d+: warning: 's' in an imager shader is an extension of Aqsis")
        px = self.pixels("im.exr")
        for x, y in ((0, 0), (63, 0), (10, 40)):
            got = px[y * 64 + x]
            want = [(x + 0.5) / 64, (y + 0.5) / 48, (x + 0.5) / 64, 0.0]
            for g, w in zip(got, want):
                self.assertAlmostEqual(g, w, delta=1e-4, msg="pixel (%d, %d): %s" % (x, y, got))
        self.assertAlmostEqual(px[24 * 64 + 32][3], 1.0, delta=1e-4)  # the sphere's middle: covered
        # One that sets Oi sets the alpha: the mean of its channels.
        self.write("half.sl", "imager half() { Ci += (1 - alpha) * color(0, 0, 1); Oi = color(0.2, 0.5, 0.8); }\n")
        self.write("half.rib", self.IMAGER_SCENE.format(imager="half"))
        r = self.run_slrender("half.rib")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertAlmostEqual(self.pixels("im.exr")[0][3], 0.5, delta=1e-4)

    def test_a_displacements_varying_parameters_come_per_vertex(self):
        # A displacement's varying parameter takes the primitive variable of its name, else the
        # instance's value, as a surface's does; an output varying one compiles (it was an internal
        # error). The two ways of giving amp 0.2 make the same image, which covers nearly what a
        # sphere 0.2 larger covers (the displaced micropolygons' chords lie inside the true
        # silhouette: 4.5 % less here, at a silhouette 13 pixels from the centre).
        self.write("grow.sl", "displacement grow(varying float amp = 0; output varying float height = 0)\n"
                              "{ height = amp; P += amp * normalize(N); N = calculatenormal(P); }\n")
        def coverage(sphere):
            scene = ('Option "searchpath" "string shader" [".:&"]\nFormat 64 48 1\nPixelSamples 2 2\n'
                     'Quantize "rgba" 0 0 0 0\nDisplay "g.exr" "exr" "rgba"\nProjection "perspective" "fov" 40\n'
                     'Translate 0 0 6\nWorldBegin\nSurface "constant"\n'
                     'Attribute "displacementbound" "float sphere" [0.3]\n' + sphere + '\nWorldEnd\n')
            self.write("g.rib", scene)
            r = self.run_slrender("g.rib")
            self.assertEqual(r.returncode, 0, r.stderr)
            return sum(p[3] for p in self.pixels("g.exr"))
        larger = coverage("Sphere 1.2 -1.2 1.2 360")
        by_instance = coverage('Displacement "grow" "float amp" [0.2]\nSphere 1 -1 1 360')
        instance_image = self.pixels("g.exr")
        by_variable = coverage('Displacement "grow"\nSphere 1 -1 1 360 "varying float amp" [0.2 0.2 0.2 0.2]')
        self.assertEqual(self.pixels("g.exr"), instance_image)
        self.assertEqual(by_variable, by_instance)
        self.assertAlmostEqual(by_instance / larger, 1.0, delta=0.06)
        self.assertLess(coverage('Displacement "grow"\nSphere 1 -1 1 360') / larger, 0.8)  # amp 0: not grown

    def test_the_background_imager_takes_bgcolor_and_background(self):
        # The standard background imager paints bgcolor * background (BMRT's and Aqsis's bgcolor,
        # the RISpec's background) where nothing covers the pixel, and makes it opaque.
        scene = self.IMAGER_SCENE.replace('Option "searchpath" "string shader" [".:&"]\n', "")
        for params, want in (('"color bgcolor" [0.2 0.3 0.6]', [0.2, 0.3, 0.6, 1.0]),
                             ('"color background" [0.5 0.5 0.5]', [0.5, 0.5, 0.5, 1.0]),
                             ('"color bgcolor" [0.2 0.4 0.6] "color background" [0.5 0.5 0.5]', [0.1, 0.2, 0.3, 1.0])):
            self.write("bg.rib", scene.replace('Imager "{imager}"', 'Imager "background" ' + params))
            r = self.run_slrender("bg.rib")
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertNotIn("warning", r.stderr)
            for got, w in zip(self.pixels("im.exr")[0], want):
                self.assertAlmostEqual(got, w, delta=1e-5, msg=params)

    def test_the_far_clipping_plane_cuts_what_crosses_it(self):
        # Clipping's far plane cuts a perspective frame's primitives where they cross it (their
        # depth has its far plane at infinity, so a clip distance does it): a floor from z 1 to
        # 100 under a camera with fov 90 covers row 32 + 32 / z, so with far at 10 the rows above
        # 35.2 are empty and those below covered (a box filter: no pixel sees its neighbours);
        # without Clipping, the rows up to 32.3 are.
        def alpha_of_rows(clipping):
            self.write("far.rib", "Format 64 64 1\nPixelSamples 2 2\nPixelFilter \"box\" 1 1\nQuantize \"rgba\" 0 0 0 0\n"
                                  "Display \"far.exr\" \"exr\" \"rgba\"\nProjection \"perspective\" \"fov\" [90]\n" + clipping +
                                  "WorldBegin\nSurface \"constant\"\n"
                                  "Polygon \"P\" [-100 -1 1  100 -1 1  100 -1 100  -100 -1 100]\nWorldEnd\n")
            r = self.run_slrender("far.rib")
            self.assertEqual(r.returncode, 0, r.stderr)
            px = self.pixels("far.exr")
            return [px[row * 64 + 32][3] for row in range(64)]
        clipped = alpha_of_rows("Clipping 0.1 10\n")
        for row in (33, 34):
            self.assertEqual(clipped[row], 0.0, row)
        for row in (36, 40, 63):
            self.assertEqual(clipped[row], 1.0, row)
        whole = alpha_of_rows("")
        for row in (33, 34, 36, 63):
            self.assertEqual(whole[row], 1.0, row)

    def test_option_answers_from_the_frame(self):
        # option() (RISpec 3.2 section 15.8) gives the frame's Format, FrameAspectRatio, CropWindow
        # and Clipping, each into a value of its size, and returns 1 for them; 0 for another name
        # or size, leaving the value. The classic background ramp divides by Format's yres.
        self.write("opts.sl", "imager opts() {\n"
                   "    float f[3], a = -1, cw[4], c[2], wrong[2] = {7, 7};\n"
                   "    float ok = option(\"Format\", f) + option(\"FrameAspectRatio\", a) + option(\"CropWindow\", cw)\n"
                   "        + option(\"Clipping\", c);\n"
                   "    float none = option(\"Nosuch\", a) + option(\"Format\", wrong);\n"
                   "    if (xcomp(P) < 32) Ci = color(f[0] / 100, f[1] / 100, f[2]);\n"
                   "    else Ci = color(a, cw[1] + cw[3], c[0] * 10 + c[1] / 100);\n"
                   "    Oi = color(ok / 4, none + wrong[0] / 7, 1);\n}\n")
        scene = self.IMAGER_SCENE.format(imager="opts").replace("Projection", "Clipping 0.5 20\nProjection")
        self.write("opts.rib", scene.replace("Format 64 48 1", "Format 64 48 1\nCropWindow 0 1 0 1"))
        r = self.run_slrender("opts.rib")
        self.assertEqual(r.returncode, 0, r.stderr)
        px = self.pixels("im.exr")
        for got, want in zip(px[0], [0.64, 0.48, 1.0, (1.0 + 1.0 + 1.0) / 3]):  # ok = 4, none = 0, wrong kept
            self.assertAlmostEqual(got, want, delta=1e-5, msg=str(px[0]))
        for got, want in zip(px[63], [64 / 48, 2.0, 5.2]):
            self.assertAlmostEqual(got, want, delta=1e-5, msg=str(px[63]))

    def test_a_lights_p_is_its_origin_and_an_area_light_lights_from_there(self):
        # A light shader's P is the origin of its shader space (as Aqsis gives it): illuminate(P)
        # from a translated light lights as illuminate(from) with that point. An AreaLightSource,
        # which is not rendered as an area, lights the same way and says so.
        self.write("atp.sl", "light atp() { illuminate(P) { Cl = 4 / (L . L); } }\n")
        self.write("atfrom.sl", "light atfrom(point from = point \"shader\" (0, 0, 0)) { illuminate(from) { Cl = 4 / (L . L); } }\n")
        def render(light):
            self.write("l.rib", 'Option "searchpath" "string shader" [".:&"]\nFormat 48 32 1\nPixelSamples 2 2\n'
                                'Quantize "rgba" 0 0 0 0\nDisplay "l.exr" "exr" "rgba"\nProjection "perspective" "fov" 50\n'
                                'Translate 0 0 5\nWorldBegin\n' + light + '\nSurface "matte"\n'
                                'Polygon "P" [-3 -1 -2  3 -1 -2  3 -1 3  -3 -1 3]\nWorldEnd\n')
            r = self.run_slrender("l.rib")
            self.assertEqual(r.returncode, 0, r.stderr)
            return self.pixels("l.exr"), r.stderr
        want, _ = render('LightSource "atfrom" 1 "point from" [0.5 1.5 0]')
        self.assertGreater(max(p[0] for p in want), 0.3)
        got, _ = render('AttributeBegin\nTranslate 0.5 1.5 0\nLightSource "atp" 1\nAttributeEnd\nIlluminate 1 1')
        self.assert_close(got, want, 1e-5, "illuminate(P)")
        got, err = render('AttributeBegin\nTranslate 0.5 1.5 0\nAreaLightSource "atp" 1\nDisk 0 0.2 360\nAttributeEnd\n'
                          'Illuminate 1 1')
        self.assertIn('l.rib:11: warning: AreaLightSource "atp": area lights are not rendered', err)
        self.assertGreater(sum(p[0] for p in got), 0.9 * sum(p[0] for p in want))  # lit as the point light (and the disk drawn)

    def test_a_light_reads_the_surfaces_parameters(self):
        # surface("name", v) in a light reads the parameter of the surface being lit (as bound), and
        # returns 1; a surface without it gives 0 and leaves v.
        self.write("askkd.sl", "light askkd() { float kd = -1; float ok = surface(\"Kd\", kd);\n"
                               "  solar() { Cl = color(ok, kd, 0); } }\n")
        self.write("withkd.sl", "surface withkd(float Kd = 0.5) { color c = 0; illuminance(P, N, PI) { c += Cl; }"
                                " Ci = c; Oi = 1; }\n")
        self.write("nokd.sl", "surface nokd() { color c = 0; illuminance(P, N, PI) { c += Cl; } Ci = c; Oi = 1; }\n")
        self.write("kd.rib", 'Option "searchpath" "string shader" [".:&"]\nFormat 48 16 1\nPixelSamples 1 1\n'
                             'Quantize "rgba" 0 0 0 0\nDisplay "kd.exr" "exr" "rgba"\nProjection "orthographic"\n'
                             'ScreenWindow -3 3 -1 1\nTranslate 0 0 5\nWorldBegin\nLightSource "askkd" 1\n'
                             'AttributeBegin\nTranslate -2 0 0\nSurface "withkd" "float Kd" [0.25]\nSphere 0.9 -0.9 0.9 360\nAttributeEnd\n'
                             'AttributeBegin\nSurface "withkd" "float Kd" [0.75]\nSphere 0.9 -0.9 0.9 360\nAttributeEnd\n'
                             'AttributeBegin\nTranslate 2 0 0\nSurface "nokd"\nSphere 0.9 -0.9 0.9 360\nAttributeEnd\nWorldEnd\n')
        r = self.run_slrender("kd.rib")
        self.assertEqual(r.returncode, 0, r.stderr)
        px = self.pixels("kd.exr")
        for x, want in ((8, [1.0, 0.25, 0.0]), (24, [1.0, 0.75, 0.0]), (40, [0.0, -1.0, 0.0])):
            for got, w in zip(px[8 * 48 + x], want):
                self.assertAlmostEqual(got, w, delta=1e-5, msg="x %d: %s" % (x, px[8 * 48 + x]))
        # In a volume shader surface() is not answered: it says so, and the frame renders (its hook
        # was named as the G-buffer's object buffer: an internal error).
        self.write("vq.sl", "volume vq() { float kd = 0.5; if (surface(\"Kd\", kd) != 0) Ci *= 0; Ci *= kd; }\n")
        self.write("vq.rib", 'Option "searchpath" "string shader" [".:&"]\n' +
                   SCENE.replace('Surface "{surface}"', 'Atmosphere "vq"\nSurface "matte"'))
        r = self.run_slrender("vq.rib")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("vq.sl:1:35: warning: 'surface' is not answered here", r.stderr)

    def test_a_light_reads_i_and_ns_as_aqsis_gives_them(self):
        # Extensions in light shaders: Ns, Aqsis's normal of the point being lit, and I, which aqsl
        # accepts (Aqsis leaves it 0) and which is here the direction from the eye to that point.
        # |I . Ns| is 1 at the middle of a sphere facing the eye and falls to 0 at its rim.
        self.write("eyelight.sl", "light eyelight() { solar() { Cl = abs(normalize(I) . normalize(Ns)); } }\n")
        self.write("sumcl.sl", "surface sumcl() { color c = 0; illuminance(P, normalize(N), PI) { c += Cl; }"
                               " Ci = c; Oi = 1; }\n")
        self.write("eye.rib", '''Option "searchpath" "string shader" [".:&"]
Format 64 48 1
PixelSamples 2 2
Quantize "rgba" 0 0 0 0
Display "eye.exr" "exr" "rgba"
Projection "perspective" "fov" 40
Translate 0 0 5
WorldBegin
LightSource "eyelight" 1
Surface "sumcl"
Sphere 1 -1 1 360
WorldEnd
''')
        r = self.run_slrender("eye.rib")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertRegex(r.stderr, r"eyelight.sl:1:\d+: warning: 'I' in a light shader is an extension that aqsl accepts")
        self.assertRegex(r.stderr, r"eyelight.sl:1:\d+: warning: 'Ns' in a light shader is an extension of Aqsis")
        px = self.pixels("eye.exr")
        # (The pixel's centre lies half a pixel off the sphere's middle: 0.997, not 1.)
        self.assertAlmostEqual(px[24 * 64 + 32][0], 1.0, delta=0.01, msg=str(px[24 * 64 + 32]))
        # 11 pixels right of the middle (the rim is 13.2 pixels out): the normal turns away.
        self.assertLess(px[24 * 64 + 43][0], 0.75, msg=str(px[24 * 64 + 43]))
        self.assertGreater(px[24 * 64 + 43][0], 0.05, msg=str(px[24 * 64 + 43]))

    def test_a_light_starts_with_cl_and_ol_black(self):
        # A light's Cl and Ol start at 0 (the RISpec leaves them to the light; Aqsis 1.8 gives 0 for
        # Ol, and for Cl a value that is not 0 and not documented, 0.23 in this scene): what a light
        # adds to Cl, or copies from Ol, is all a surface sees.
        self.write("sumcl.sl", "surface sumcl() { color c = 0; illuminance(P) { c += Cl; } Ci = c; Oi = 1; }\n")
        for name, body, want in (("adds", "Cl = Cl + color(0.25);", 0.25), ("copies", "Cl = Ol;", 0.0)):
            self.write(name + ".sl", "light %s() { illuminate(P) { %s } }\n" % (name, body))
            self.write(name + ".rib", SCENE.replace('LightSource "distantlight" 1', 'LightSource "%s" 1' % name)
                       .replace('Display "out.exr"', 'Option "searchpath" "string shader" [".:&"]\nDisplay "out.exr"')
                       .format(surface="sumcl"))
            r = self.run_slrender(name + ".rib")
            self.assertEqual(r.returncode, 0, r.stderr)
            centre = self.pixels("out.exr")[12 * 32 + 16]
            for got in centre[:3]:
                self.assertAlmostEqual(got, want, delta=1e-3, msg="%s: %s" % (name, centre))

    def test_the_atmosphere_runs_at_the_shading_points(self):
        # As REYES shades the atmosphere on the grid after the surface, the volume shader runs at the
        # shading points and the samples take their points' colours. A plane filling the frame, one
        # sample a pixel, a box filter, cells of 4x4 pixels (ShadingRate 16) and "constant"
        # interpolation; the volume's colour follows camera-space x. Per shading point a row of 32
        # pixels holds at most 9 colours (cells at least 4 pixels across, one cut by the edge); run
        # per sample it would hold 32. The surface is constant, so no cell refines.
        self.write("xfog.sl", "volume xfog() { Ci = color(0.5 + 0.1 * xcomp(P), 0.5 + 0.1 * ycomp(P), 0.5); }\n")
        scene = ('Option "searchpath" "string shader" [".:&"]\nFormat 32 24 1\nPixelSamples 1 1\n'
                 'PixelFilter "box" 1 1\nQuantize "rgba" 0 0 0 0\nDisplay "fog.exr" "exr" "rgba"\n'
                 'Projection "perspective" "fov" [40]\nShadingRate 16\nShadingInterpolation "constant"\n'
                 'Translate 0 0 4\nWorldBegin\n  Atmosphere "xfog"\n  Surface "constant"\n'
                 '  Polygon "P" [-4 -4 0  4 -4 0  4 4 0  -4 4 0]\nWorldEnd\n')
        self.write("fog.rib", scene)
        r = self.run_slrender("fog.rib", "--stats")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("(0 where cells refined)", r.stdout + r.stderr)
        px = self.pixels("fog.exr")
        for y in range(24):
            row = [px[y * 32 + x][0] for x in range(32)]
            self.assertLessEqual(len(set(row)), 9, "row %d: %s" % (y, row))
            self.assertGreater(row[31] - row[0], 0.05, "row %d: the colour follows x" % y)

    def test_displacement_and_volume_outputs_start_as_what_they_are_given(self):
        # P and N of a displacement start as the surface's, and Ci and Oi of a volume as the lit
        # colour it is given (RISpec 3.2, Aqsis): shaders that write them back unchanged change
        # nothing. The volume's image is the same to the bit; a displaced surface is diced by
        # length, not by geometric error, so its silhouette's samples and interpolated normals
        # differ a little: inside it the colour agrees to 1.5e-2 (0.94e-2 seen: the displaced path's
        # normals, interpolated over coarser patches at 32x24), and its coverage to 3 % (1.9 % less
        # seen: its coarser silhouette lies inside the sphere's).
        self.write("keepdisp.sl", "displacement keepdisp() { P = P; N = N; }\n")
        self.write("keepvol.sl", "volume keepvol() { Ci = Ci; Oi = Oi; }\n")
        scene = SCENE.replace('Display "out.exr"', 'Option "searchpath" "string shader" [".:&"]\nDisplay "out.exr"')
        images = {}
        for name, extra in (("plain", ""), ("disp", 'Displacement "keepdisp"\n  Attribute "displacementbound" "sphere" [0.1]\n  '),
                            ("vol", 'Atmosphere "keepvol"\n  ')):
            self.write(name + ".rib", scene.replace('Surface "{surface}"', extra + 'Surface "{surface}"').format(surface="matte"))
            r = self.run_slrender(name + ".rib", "-o", name + ".exr")
            self.assertEqual(r.returncode, 0, r.stderr)
            images[name] = self.pixels(name + ".exr")
        worst = max(abs(a - b) for pa, pb in zip(images["vol"], images["plain"]) for a, b in zip(pa, pb))
        self.assertEqual(worst, 0.0, "volume")
        # Inside: within 5 pixels of the middle (the sphere's radius is 8.2 pixels), away from where
        # the two silhouettes' samples differ.
        inside = [(images["disp"][k], images["plain"][k]) for k in range(32 * 24)
                  if (k % 32 + 0.5 - 16) ** 2 + (k // 32 + 0.5 - 12) ** 2 < 25]
        self.assertGreater(len(inside), 60)
        worst = max(abs(a - b) for pa, pb in inside for a, b in zip(pa[:3], pb[:3]))
        self.assertLessEqual(worst, 1.5e-2, "displacement, inside the silhouette")
        coverage = [sum(p[3] for p in images[n]) for n in ("disp", "plain")]
        self.assertAlmostEqual(coverage[0] / coverage[1], 1.0, delta=0.03)

    def test_scene_buffers_beyond_their_uniform_views_give_the_same_image(self):
        # The stages read the objects' matrices through a 64 KiB uniform view (stage_abi.h) while
        # they fit, 512 objects; past that, from the storage buffer. A sphere shaded by its
        # object-space P under a point light, alone and then beside 600 spheres out of sight
        # (behind the camera): the same pixels.
        self.write("objspace.sl", 'surface objspace() { point Po = transform("object", P);\n'
                   '  Ci = (color(0.5 + 0.5 * xcomp(Po), 0.5 + 0.5 * ycomp(Po), 0.5) + diffuse(normalize(N))) * 0.5; }\n')
        hidden = "".join("  AttributeBegin\n  Translate %d %d -20\n  Sphere 0.1 -0.1 0.1 360\n  AttributeEnd\n"
                         % (k % 30, k // 30) for k in range(600))
        scene = SCENE.replace('LightSource "distantlight" 1', 'LightSource "pointlight" 1 "from" [2 2 -3] "intensity" [12]')
        scene = 'Option "searchpath" "string shader" [".:&"]\n' + scene.format(surface="objspace")
        self.write("one.rib", scene.replace("out.exr", "one.exr"))
        self.write("many.rib", scene.replace("out.exr", "many.exr").replace("WorldEnd", hidden + "WorldEnd"))
        for name in ("one", "many"):
            r = self.run_slrender(name + ".rib")
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertNotIn("validation", r.stderr)
        one, many = self.pixels("one.exr"), self.pixels("many.exr")
        self.assertGreater(max(p[0] for p in one), 0.3)  # the sphere is there and lit
        self.assert_close(many, one, 1e-6, "600 more objects")

    def test_what_cannot_reach_the_image_is_not_diced(self):
        # A sphere behind the eye, one far to the side and one 15 pixels beyond the right edge
        # are not diced. One across the right edge (the image ends at x = 1.94 at its
        # distance) is diced and shows in the last columns.
        extra = {"behind": "Translate 0 0 -6", "far side": "Translate 40 0 0", "right": "Translate 4 0 0",
                 "across the edge": "Translate 2.0 0 0"}
        blocks = "".join("  AttributeBegin\n  %s\n  Sphere 0.2 -0.2 0.2 360\n  AttributeEnd\n" % t for t in extra.values())
        scene = SCENE.replace('Display "out.exr"', 'PixelFilter "gaussian" 2 2\nDisplay "out.exr"').format(surface="matte")
        self.write("alone.rib", scene.replace("out.exr", "alone.exr").replace("  Sphere 1 -1 1 360\n", ""))
        self.write("beside.rib", scene.replace("out.exr", "beside.exr").replace("  Sphere 1 -1 1 360\n", blocks))
        r = self.run_slrender("beside.rib", "--stats")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("meshes: 1 tessellated, 0 kept from earlier frames, 3 out of sight", r.stdout)
        self.assertEqual(self.run_slrender("alone.rib").returncode, 0)
        alone, beside = self.pixels("alone.exr"), self.pixels("beside.exr")
        self.assertEqual(max(p[3] for p in alone), 0.0)
        self.assertGreater(max(p[3] for p in beside), 0.5)  # the sphere across the edge

    FBM_BUMP = """displacement fbmbump(float Km = 0.04; float freq = 6; float octaves = 10)
{
    point Pshad = transform("shader", P) * freq;
    float fw = sqrt(area(Pshad));
    float sum = 0, amp = 1, i;
    point pp = Pshad;
    for (i = 0; i < octaves && fw < 0.5; i += 1) {
        sum += amp * (2 * noise(pp) - 1);
        amp *= 0.5;
        pp *= 2;
        fw *= 2;
    }
    P += Km * sum * normalize(N);
    N = calculatenormal(P);
}
"""

    def footprint_scene(self, name, samples, displacement, surface):
        return """Option "searchpath" "string shader" [".:&"]
Display "%s.exr" "exr" "rgba"
Quantize "rgba" 0 0 0 0
Format 160 120 1
PixelSamples %d %d
ShadingRate 1
Projection "perspective" "fov" [30]
Translate 0 0 5
WorldBegin
  LightSource "distantlight" 1 "from" [-1 1 -1] "to" [0 0 0]
  LightSource "ambientlight" 2 "intensity" [0.05]
  Attribute "displacementbound" "float sphere" [0.1]
  %s
  Surface "%s"
  Sphere 1 -1 1 360
WorldEnd
""" % (name, samples, samples, displacement, surface)

    def test_filter_widths_follow_the_shading_rate_not_the_pixel_samples(self):
        # du, dv, area and filter widths (RISpec's |Du(s) du| + |Dv(s) dv|) span a shading point's step (sqrt(ShadingRate) pixels), as
        # on a REYES grid, whatever PixelSamples is: at ShadingRate 1 they are the same at 2x2
        # and 8x8 samples. (They followed the samples: 4 times smaller at 8x8.)
        self.write("widths.sl", "surface widths() { float fw = abs(Du(s) * du) + abs(Dv(s) * dv);\n"
                   "  Ci = color(du * 40, fw * 40, sqrt(area(P)) * 20); Oi = 1; }\n")
        means = []
        for samples in (2, 8):
            name = "widths%d" % samples
            self.write(name + ".rib", self.footprint_scene(name, samples, "", "widths"))
            r = self.run_slrender(name + ".rib")
            self.assertEqual(r.returncode, 0, r.stderr)
            inside = [p for p in self.pixels(name + ".exr") if p[3] > 0.999]
            means.append([sum(p[c] for p in inside) / len(inside) for c in range(3)])
        for c, what in enumerate(("du", "filter width of s", "area(P)")):
            self.assertGreater(means[0][c], 0.02, what)
            self.assertAlmostEqual(means[1][c] / means[0][c], 1.0, delta=0.05, msg=what)

    def test_bump_detail_does_not_sharpen_with_more_pixel_samples(self):
        # Dents from fBm whose octaves stop at the filter width (Advanced RenderMan's way): at 8x8
        # samples they look as at 2x2, as in Aqsis (its own 2x2 and 8x8 images of this scene
        # differ by FLIP 0.008). Ours differ by 0.020; with the footprint one sample wide, 8x8
        # added finer, harsher octaves and they differed by 0.044. (Against Aqsis's 8x8 image,
        # with plastic: 0.033, was 0.051; our noise() is not Aqsis's, so the two never match
        # closely.)
        self.write("fbmbump.sl", self.FBM_BUMP)
        for samples in (2, 8):
            name = "bump%d" % samples
            self.write(name + ".rib", self.footprint_scene(name, samples, 'Displacement "fbmbump"', "matte"))
            r = self.run_slrender(name + ".rib")
            self.assertEqual(r.returncode, 0, r.stderr)
        sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
        import imagecompare
        flip_mean, _ = imagecompare.metrics(os.path.join(self.dir, "bump8.exr"), os.path.join(self.dir, "bump2.exr"))
        self.assertLess(flip_mean, 0.022)

    def test_output_variables_write_their_values_through_the_pixel_filter(self):
        # Display "+name" with a mode naming a value: an output parameter of the surface, a
        # global it reads (s) and one it does not (N), each an image of its own beside the colour.
        self.write("aovs.sl", AOVS_SL)
        displays = ('Display "beauty.exr" "exr" "rgba"\nDisplay "+mask.exr" "exr" "color mask"\n'
                    'Display "+n.exr" "exr" "normal N"\nDisplay "+s.exr" "exr" "float s"\n'
                    'Display "+typo.exr" "exr" "float mask2"\n')
        scene = SCENE.replace('Display "out.exr" "exr" "rgba"\n', displays).format(surface="aovs")
        self.write("aov.rib", 'Option "searchpath" "string shader" [".:&"]\n' + scene)
        r = self.run_slrender("aov.rib")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("aov.rib:9: warning: the output variable 'mask2' is no global and no output parameter", r.stderr)
        centre = 12 * 32 + 16
        beauty, mask, n, st, typo = (self.pixels(f)[centre] for f in ("beauty.exr", "mask.exr", "n.exr", "s.exr", "typo.exr"))
        self.assertAlmostEqual(beauty[0], 0.5, delta=1e-5)
        self.assertAlmostEqual(mask[2], 0.25, delta=1e-5)  # a constant, filtered where the sphere covers all
        self.assertAlmostEqual(mask[0], st[0], delta=1e-5)  # mask's red is s
        self.assertGreater(mask[0], 0.5)
        self.assertLess(mask[0], 1.0)
        self.assertLess(abs(n[0]) + abs(n[1]), 0.15)  # N at the centre faces the eye (camera space: -z)
        self.assertLess(n[2], -0.98)
        self.assertEqual(typo, [0.0, 0.0, 0.0])
        self.assertEqual(len(self.pixels("n.exr")[0]), 3)  # R, G, B

    def test_output_variables_light_the_colours_g_buffer_again(self):
        # A frame of one bucket keeps its G-buffer: each variable's render lights it again (its
        # depth and G-buffer passes do not run), N stored for it though the surface does not read
        # N. The images equal those of frames drawn whole for each variable (buckets of 16 pixels:
        # a frame of several buckets keeps nothing), to within the float rounding of a bucket's
        # own clip space (docs/stability.md, "Tile borders").
        self.write("aovs.sl", AOVS_SL)
        displays = ('Display "beauty.exr" "exr" "rgba"\nDisplay "+mask.exr" "exr" "color mask"\n'
                    'Display "+n.exr" "exr" "normal N"\nDisplay "+s.exr" "exr" "float s"\n')
        scene = SCENE.replace('Display "out.exr" "exr" "rgba"\n', displays).format(surface="aovs")
        self.write("aov.rib", 'Option "searchpath" "string shader" [".:&"]\n' + scene)
        images = ("beauty.exr", "mask.exr", "n.exr", "s.exr")
        r = self.run_slrender("aov.rib", "--stats", "--bucket-size", "16", "16")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(r.stdout.count("relit:"), 0, r.stdout)
        whole = {f: self.pixels(f) for f in images}
        r = self.run_slrender("aov.rib", "--stats")
        self.assertEqual(r.returncode, 0, r.stderr)
        frames = r.stdout.split("frame 0:")[1:]
        self.assertEqual(len(frames), 4, r.stdout)
        self.assertNotIn("relit:", frames[0])  # the colour's frame draws the G-buffer
        for f in frames[1:]:
            self.assertIn("relit:", f)
            self.assertIn("G-buffer: ", f)
            self.assertIn(" N ", f.split("G-buffer: ", 1)[1].splitlines()[0])  # stored for the variable
        for f in images:
            got = self.pixels(f)
            differing = sum(1 for g, w in zip(got, whole[f]) if max(abs(a - b) for a, b in zip(g, w)) > 1e-5)
            self.assertEqual(len(got), len(whole[f]), f)
            self.assertEqual(differing, 0, f)

    def test_display_channels_name_what_a_display_writes(self):
        # DisplayChannel (PRMan's request) declares a channel; a Display whose mode names it writes
        # the channel's variable, or its "source". "exclusive" says that it is not applied; a
        # declaration without a type is a located error.
        self.write("aovs.sl", AOVS_SL)
        channels = ('DisplayChannel "color m" "string source" ["color mask"]\n'
                    'DisplayChannel "normal N" "int exclusive" [1]\n')
        displays = ('Display "beauty.exr" "exr" "rgba"\nDisplay "+m.exr" "exr" "m"\n'
                    'Display "+inline.exr" "exr" "color mask"\nDisplay "+n.exr" "exr" "N"\n')
        scene = SCENE.replace('Display "out.exr" "exr" "rgba"\n', displays).format(surface="aovs")
        self.write("channels.rib", 'Option "searchpath" "string shader" [".:&"]\n' + channels + scene)
        r = self.run_slrender("channels.rib")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn('channels.rib:3: warning: DisplayChannel "N": "exclusive" is not applied', r.stderr)
        self.assertNotIn("unknown request", r.stderr)
        centre = 12 * 32 + 16
        m, inline, n = (self.pixels(f)[centre] for f in ("m.exr", "inline.exr", "n.exr"))
        self.assertEqual(m, inline)  # the channel's source, as an inline declaration writes it
        self.assertAlmostEqual(m[2], 0.25, delta=1e-5)
        self.assertLess(n[2], -0.98)  # N at the centre faces the eye
        self.write("badchannel.rib", 'DisplayChannel "m"\n' + SCENE.format(surface="plastic"))
        r = self.run_slrender("badchannel.rib", "-o", "bad.exr")
        self.assertEqual(r.returncode, 1)
        self.assertIn('badchannel.rib:1: error: DisplayChannel: "m" is no "type name"', r.stderr)
        self.assertFalse(os.path.exists(os.path.join(self.dir, "bad.exr")))

    def test_a_display_channel_has_its_own_filter_and_quantization(self):
        # A channel's "filter" and "filterwidth" filter its display as the frame's PixelFilter would:
        # its image equals the frame rendered with that filter, and differs from the frame's own
        # (a gaussian 2 wide) at the sphere's edge. Its "quantize" and "dither" write 8-bit values.
        box = ('DisplayChannel "color cs" "string source" ["color Cs"] "string filter" ["box"] '
               '"float[2] filterwidth" [1 1]\n'
               'DisplayChannel "color q" "string source" ["color Cs"] "float[4] quantize" [0 255 0 255] '
               '"float dither" [0]\n')
        displays = ('Display "beauty.exr" "exr" "rgba"\nDisplay "+box.exr" "exr" "cs"\n'
                    'Display "+frame.exr" "exr" "color Cs"\nDisplay "+q.tif" "tiff" "q"\n')
        scene = SCENE.replace("PixelSamples 1 1", "PixelSamples 4 4").replace("Surface", 'Color [0.8 0.4 0.2]\n  Surface')
        self.write("channel.rib", box + scene.replace('Display "out.exr" "exr" "rgba"\n', displays).format(surface="plastic"))
        r = self.run_slrender("channel.rib")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertNotIn("not applied", r.stderr)
        ref = scene.replace('Display "out.exr" "exr" "rgba"', 'PixelFilter "box" 1 1\nDisplay "ref.exr" "exr" "color Cs"')
        self.write("ref.rib", ref.format(surface="plastic"))
        r = self.run_slrender("ref.rib")
        self.assertEqual(r.returncode, 0, r.stderr)
        channel, reference, frame = (self.pixels(f) for f in ("box.exr", "ref.exr", "frame.exr"))
        self.assertEqual(channel, reference)  # the channel's box filter, exactly
        self.assertGreater(max(abs(a - b) for p, q in zip(channel, frame) for a, b in zip(p, q)), 0.05)  # the edge
        info = subprocess.run(["oiiotool", "--info", "-v", os.path.join(self.dir, "q.tif")], capture_output=True,
                              text=True).stdout
        self.assertIn("uint8", info)
        centre = self.pixels("q.tif")[12 * 32 + 16]
        for got, want in zip(centre, [0.8, 0.4, 0.2]):
            self.assertAlmostEqual(got, round(want * 255) / 255, delta=1e-6)

    def test_a_display_takes_its_drivers_parameters_and_a_channels_own(self):
        # A Display's "filter", "filterwidth", "quantize" and "dither" (PRMan's) are those of a
        # DisplayChannel with them: the same images. "exrcompression" (PRMan's and Aqsis's) and
        # TIFF's "compression" choose the file's compression; a value the driver does not have,
        # and a parameter it does not read, are located warnings naming what is used instead.
        channels = ('DisplayChannel "color cs" "string source" ["color Cs"] "string filter" ["box"] '
                    '"float[2] filterwidth" [1 1]\n'
                    'DisplayChannel "color q" "string source" ["color Cs"] "float[4] quantize" [0 255 0 255] '
                    '"float dither" [0]\n')
        displays = ('Display "beauty.exr" "exr" "rgba" "string exrcompression" ["PIZ"]\n'
                    'Display "+box.exr" "exr" "cs"\n'
                    'Display "+ownbox.exr" "exr" "color Cs" "string filter" ["box"] "float[2] filterwidth" [1 1]\n'
                    'Display "+q.tif" "tiff" "q"\n'
                    'Display "+ownq.tif" "tiff" "color Cs" "float[4] quantize" [0 255 0 255] "float dither" [0] '
                    '"string compression" ["lzw"]\n'
                    'Display "+odd.exr" "exr" "rgba" "string exrcompression" ["lzma"] "int merge" [0]\n')
        scene = SCENE.replace("PixelSamples 1 1", "PixelSamples 4 4").replace("Surface", 'Color [0.8 0.4 0.2]\n  Surface')
        self.write("params.rib", channels + scene.replace('Display "out.exr" "exr" "rgba"\n', displays).format(
            surface="plastic"))
        r = self.run_slrender("params.rib")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(self.pixels("ownbox.exr"), self.pixels("box.exr"))
        self.assertEqual(self.pixels("ownq.tif"), self.pixels("q.tif"))
        self.assertIn("uint8 tiff", self.format_line("ownq.tif"))
        self.assertIn('compression: "piz"', self.info("beauty.exr"))
        self.assertIn('compression: "lzw"', self.info("ownq.tif"))
        self.assertIn('compression: "zip"', self.info("odd.exr"))  # the default
        self.assertEqual(self.pixels("odd.exr"), self.pixels("beauty.exr"))
        self.assertIn('params.rib:11: warning: Display "odd.exr": "exrcompression" must be one string of zip, none, rle',
                      r.stderr)
        self.assertIn('; zip is used', r.stderr)
        self.assertIn('params.rib:11: warning: Display "odd.exr": its driver (OpenEXR) reads no parameter "merge" '
                      '(it reads exrpixeltype, exrcompression); it is ignored', r.stderr)
        self.assertEqual(r.stderr.count("warning:"), 2, r.stderr)

    def test_a_matte_object_is_a_holdout(self):
        # Matte 1 (RISpec): the object hides what is behind it and shows as nothing (colour and
        # alpha 0); where it covers nothing else the image is as without it but for its own pixels.
        def render(matte):
            self.write("m.rib", "Format 48 32 1\nPixelSamples 2 2\nPixelFilter \"box\" 1 1\nQuantize \"rgba\" 0 0 0 0\n"
                                "Display \"m.exr\" \"exr\" \"rgba\"\nProjection \"orthographic\"\nScreenWindow -3 3 -2 2\n"
                                "Translate 0 0 5\nWorldBegin\nLightSource \"ambientlight\" 1 \"intensity\" [1]\n"
                                "Surface \"matte\"\nAttributeBegin\nTranslate 0 0 1\nSphere 1.5 -1.5 1.5 360\nAttributeEnd\n" +
                                ("AttributeBegin\nMatte 1\nTranslate 1.5 0 0\nSphere 0.8 -0.8 0.8 360\nAttributeEnd\n" if matte else "") +
                                "WorldEnd\n")
            r = self.run_slrender("m.rib")
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertNotIn("warning", r.stderr)
            return self.pixels("m.exr")
        plain, held = render(False), render(True)
        at = lambda px, x, y: px[y * 48 + x]  # 8 pixels a unit, the centre at (24, 16)
        self.assertEqual(at(held, 33, 16), [0.0, 0.0, 0.0, 0.0])  # the matte over the sphere: nothing shows
        self.assertEqual(at(plain, 33, 16)[3], 1.0)
        self.assertEqual(at(held, 41, 16), [0.0, 0.0, 0.0, 0.0])  # the matte over the background
        self.assertEqual(at(held, 14, 16), at(plain, 14, 16))      # the sphere away from the matte
        self.assertGreater(at(plain, 14, 16)[0], 0.5)

    def test_a_crop_window_writes_its_part_of_the_image(self):
        # CropWindow 0.25 0.75 0.1 0.6 of 32 x 24: the pixels from ceil(32 * 0.25) = 8 to before
        # ceil(32 * 0.75) = 24 across, ceil(2.4) = 3 to before ceil(14.4) = 15 down (as Aqsis
        # writes them), the same values as the whole image's there; OpenEXR places them in the
        # whole image (data and display windows), TIFF holds them alone.
        whole_rib = SCENE.format(surface="plastic").replace('Display "out.exr" "exr" "rgba"',
                                                            'Display "whole.exr" "exr" "rgba"')
        self.write("whole.rib", whole_rib)
        r = self.run_slrender("whole.rib")
        self.assertEqual(r.returncode, 0, r.stderr)
        whole = self.pixels("whole.exr")
        self.write("crop.rib", "CropWindow 0.25 0.75 0.1 0.6\n" + whole_rib.replace(
            'Display "whole.exr" "exr" "rgba"', 'Display "crop.exr" "exr" "rgba"\nDisplay "+crop.tif" "tiff" "rgba"'))
        r = self.run_slrender("crop.rib")
        self.assertEqual(r.returncode, 0, r.stderr)
        want = [whole[y * 32 + x] for y in range(3, 15) for x in range(8, 24)]
        self.assertGreater(max(p[3] for p in want), 0.5)  # the sphere is in it
        info = self.info("crop.exr")
        self.assertIn("16 x   12", self.format_line("crop.exr"))
        self.assertIn("pixel data origin: x=8, y=3", info)
        self.assertIn("full/display size: 32 x 24", info)
        self.assertEqual(self.pixels("crop.exr"), want)
        self.assertIn("16 x   12", self.format_line("crop.tif"))
        self.assertEqual(self.pixels("crop.tif"), want)
        self.write("nocrop.rib", "CropWindow 0.5 0.5 0 1\n" + whole_rib)
        r = self.run_slrender("nocrop.rib")
        self.assertEqual(r.returncode, 1)
        self.assertIn("nocrop.rib:1: error: CropWindow: each min must be below its max", r.stderr)

    def test_malformed_rib_is_a_located_error_and_writes_nothing(self):
        self.write("bad.rib", SCENE.format(surface="plastic").replace("Sphere 1 -1 1 360", 'Sphere 1 -1 "one" 360'))
        r = self.run_slrender("bad.rib")
        self.assertEqual(r.returncode, 1)
        self.assertIn("bad.rib:10:", r.stderr)
        self.assertFalse(os.path.exists(os.path.join(self.dir, "out.exr")))

    def test_truncated_rib_is_a_located_error(self):
        text = SCENE.format(surface="plastic")
        self.write("cut.rib", text[: text.index("Sphere") + 9])
        r = self.run_slrender("cut.rib")
        self.assertEqual(r.returncode, 1)
        self.assertIn("cut.rib:", r.stderr)
        self.assertFalse(os.path.exists(os.path.join(self.dir, "out.exr")))

    def test_unknown_shader_names_the_request(self):
        self.write("unknown.rib", SCENE.format(surface="nosuchshader"))
        r = self.run_slrender("unknown.rib")
        self.assertEqual(r.returncode, 1)
        self.assertIn("unknown.rib:9:", r.stderr)
        self.assertIn("nosuchshader", r.stderr)
        self.assertFalse(os.path.exists(os.path.join(self.dir, "out.exr")))

    def test_shader_with_errors_shows_the_compiler_diagnostics(self):
        self.write("shaders/broken.sl", "surface broken()\n{\n    Ci = undefinedthing;\n}\n")
        self.write("broken.rib", 'Option "searchpath" "string shader" ["shaders:&"]\n' + SCENE.format(surface="broken"))
        r = self.run_slrender("broken.rib")
        self.assertEqual(r.returncode, 1)
        self.assertIn("broken.sl:3:10: error: use of undeclared identifier 'undefinedthing'", r.stderr)

    def test_a_spline_longer_than_the_prelude_holds_fails_the_shader(self):
        # The prelude holds at most 64 values: a spline of 65 is the checker's error, named with its
        # place, and no image (the renderer once used the first 64 values).
        values = ", ".join("%g" % (k % 7 / 7) for k in range(65))
        self.write("shaders/long.sl", "surface long() {\n    Ci = spline(s, %s);\n}\n" % values)
        self.write("long.rib", 'Option "searchpath" "string shader" ["shaders:&"]\n' + SCENE.format(surface="long"))
        r = self.run_slrender("long.rib")
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertIn("long.sl:2:10: error: 'spline' takes at most 64 values here", r.stderr)
        self.assertEqual(r.stderr.count("error: 'spline'"), 1)
        self.assertFalse(os.path.exists(os.path.join(self.dir, "out.exr")))

    def test_missing_scene_file(self):
        r = self.run_slrender("nowhere.rib")
        self.assertEqual(r.returncode, 1)
        self.assertIn("nowhere.rib", r.stderr)

    def test_unwritable_output_leaves_nothing(self):
        self.write("ok.rib", SCENE.format(surface="plastic"))
        r = self.run_slrender("ok.rib", "-o", os.path.join(self.dir, "missing", "folder", "x.exr"))
        self.assertEqual(r.returncode, 1)
        self.assertIn("cannot write", r.stderr)
        self.assertEqual(self.leftovers(), [])

    def test_bad_flags_are_usage_errors(self):
        self.assertEqual(self.run_slrender().returncode, 2)
        self.assertEqual(self.run_slrender("x.rib", "--width", "0").returncode, 2)
        self.assertEqual(self.run_slrender("x.rib", "--no-such-flag").returncode, 2)

    def test_stats_show_a_gbuffer_of_only_what_the_shaders_read(self):
        work = os.path.join(self.dir, "refscenes")
        shutil.copytree(os.path.join(ARGS.shared, "refscenes"), work)
        env = dict(os.environ, SHADETREE_VALIDATE="1")
        r = subprocess.run([ARGS.slrender, "scenes/quadrics.rib", "-o", "q.exr", "--stats"], cwd=work, env=env,
                           capture_output=True, text=True, timeout=300)
        self.assertEqual(r.returncode, 0, r.stderr)
        line = next(l for l in r.stdout.splitlines() if "G-buffer:" in l)
        fields = line.split(":", 2)[2].split()
        # showst reads Os, N, u, v, s, t and I (I comes from P); nothing else is stored.
        self.assertEqual(fields, ["object", "P", "Os", "N", "u", "v", "s", "t"], line)
        self.assertIn("pipelines:", r.stdout)
        # Nothing displaced, nothing transparent, no shadow(): no tessellation, one layer, no shadow maps.
        self.assertIn("displacement: 0 primitives tessellated (0 patches), 0 bump only", r.stdout)
        self.assertIn("depth layers: 1", r.stdout)
        self.assertIn("shadow maps: none", r.stdout)

    def test_illuminate_switches_a_light_off_per_object(self):
        import flip_evaluator
        self.write("illum.rib", """Format 32 24 1
PixelSamples 1 1
Quantize "rgba" 0 0 0 0
Projection "perspective" "fov" [40]
Translate 0 0 4
WorldBegin
  LightSource "distantlight" 1 "from" [0 0 -1] "to" [0 0 0]
  AttributeBegin
    Illuminate 1 0
    Translate -0.6 0 0
    Surface "matte"
    Sphere 0.5 -0.5 0.5 360
  AttributeEnd
  Surface "matte"
  Translate 0.6 0 0
  Sphere 0.5 -0.5 0.5 360
WorldEnd
""")
        r = self.run_slrender("illum.rib", "-o", "illum.exr")
        self.assertEqual(r.returncode, 0, r.stderr)
        img = flip_evaluator.load(os.path.join(self.dir, "illum.exr"))
        self.assertLess(float(img[12, 9].max()), 1e-6)  # the light is off for the left sphere
        self.assertGreater(float(img[12, 22].min()), 0.5)  # and on for the right one

    def test_missing_texture_is_a_located_warning_and_the_render_goes_on(self):
        # Line 9 is the Surface request that names the texture.
        self.write("tex.rib", SCENE.format(surface="paintedplastic").replace('"paintedplastic"', '"paintedplastic" "texturename" ["nosuch.tex"]'))
        r = self.run_slrender("tex.rib")
        self.assertEqual(r.returncode, 0, r.stderr)
        warning = next((l for l in r.stderr.splitlines() if "nosuch.tex" in l), "")
        self.assertIn("tex.rib:9:", warning, r.stderr)
        self.assertIn("warning", warning)
        self.assertIn("paintedplastic", warning)
        self.assertNotIn("validation", r.stderr)
        self.assertTrue(os.path.exists(os.path.join(self.dir, "out.exr")))

    def test_make_texture_writes_a_mipmapped_texture(self):
        os.makedirs(os.path.join(self.dir, "textures"))
        shutil.copy(os.path.join(ARGS.shared, "refscenes", "textures", "checker.tif"), os.path.join(self.dir, "textures"))
        self.write("make.rib", 'MakeTexture "textures/checker.tif" "textures/checker.tex" "periodic" "clamp" "gaussian" 2 2\n'
                   + SCENE.format(surface="paintedplastic").replace('"paintedplastic"', '"paintedplastic" "texturename" ["textures/checker.tex"]'))
        r = self.run_slrender("make.rib")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertNotIn("warning", r.stderr)
        tex = os.path.join(self.dir, "textures", "checker.tex")
        self.assertTrue(os.path.exists(tex))
        self.assertEqual([f for f in os.listdir(os.path.join(self.dir, "textures")) if "tmp" in f], [])
        info = subprocess.run(["oiiotool", "--info", "-v", tex], capture_output=True, text=True).stdout
        # 256x256 down to 1x1: nine levels, tiled, with the request's wrap modes.
        levels = next(l for l in info.splitlines() if "MIP-map levels" in l)
        self.assertEqual(len(levels.split(":", 1)[1].split()), 9, info)
        self.assertIn('wrapmodes: "periodic,clamp"', info)
        self.assertIn("tile", info)

    def test_textureinfo_gives_a_textures_resolution(self):
        # textureinfo(name, "resolution", float[2]) gives the bound texture's size and returns 1;
        # other data return 0 and leave the value (and warn, at the call).
        subprocess.run(["oiiotool", "--pattern", "constant:color=0.5,0.5,0.5", "64x32", "3", "-o",
                        os.path.join(self.dir, "wide.tif")], check=True)
        self.write("res.sl", "surface res(string map = \"\") {\n"
                             "    float r[2] = {0, 0}, ch = -1;\n"
                             "    float ok = textureinfo(map, \"resolution\", r);\n"
                             "    float other = textureinfo(map, \"channels\", ch);\n"
                             "    color c = texture(map, s, t);\n"
                             "    Ci = color(r[0] / 100, r[1] / 100, ok + other + ch) + 0 * c; Oi = 1;\n}\n")
        scene = SCENE.replace('Surface "{surface}"', 'Surface "res" "string map" ["wide.tex"]')
        self.write("res.rib", 'Option "searchpath" "string shader" [".:&"]\nMakeTexture "wide.tif" "wide.tex" "periodic" '
                              '"periodic" "box" 1 1\n' + scene)
        r = self.run_slrender("res.rib")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("res.sl:4:19: warning: 'textureinfo' is not answered here", r.stderr)
        for got, want in zip(self.pixels("out.exr")[12 * 32 + 16], [0.64, 0.32, 0.0]):  # ok + other + ch = 1 + 0 - 1
            self.assertAlmostEqual(got, want, delta=1e-5)

    def test_make_cube_face_environment_puts_each_face_where_its_axis_points(self):
        # Six flat faces of different colours; the lat-long map it makes has each
        # axis's face at that axis's texel: +x at (s, t) = (0.5, 0.5), +y at
        # (0.75, 0.5), -x at (0, 0.5), -y at (0.25, 0.5), +z on the top row, -z on the bottom.
        colours = {"px": (1, 0, 0), "nx": (0, 1, 1), "py": (0, 1, 0), "ny": (1, 0, 1), "pz": (0, 0, 1), "nz": (1, 1, 0)}
        for face, c in colours.items():
            subprocess.run(["oiiotool", "--pattern", "constant:color=%g,%g,%g" % c, "16x16", "3", "-d", "float",
                            "-o", os.path.join(self.dir, face + ".tif")], check=True)
        self.write("cube.rib", 'MakeCubeFaceEnvironment "px.tif" "nx.tif" "py.tif" "ny.tif" "pz.tif" "nz.tif" '
                   '"cube.tex" 90 "gaussian" 2 2\n' + SCENE.format(surface="plastic"))
        r = self.run_slrender("cube.rib")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertNotIn("warning", r.stderr)
        tex = os.path.join(self.dir, "cube.tex")
        info = subprocess.run(["oiiotool", "--info", "-v", tex], capture_output=True, text=True).stdout
        self.assertIn("MIP-map levels", info)
        self.assertIn('textureformat: "LatLong Environment"', info)
        width, height = 64, 32
        def texel(s, t):
            out = subprocess.run(["oiiotool", tex, "--subimage", "0", "--cut", "1x1+%d+%d" % (int(s * (width - 1)), int(t * (height - 1))),
                                  "-d", "float", "--printstats"], capture_output=True, text=True).stdout
            line = next(l for l in out.splitlines() if "Stats Avg" in l)
            return tuple(round(float(v), 2) for v in line.split(":")[1].split()[:3])
        self.assertEqual(texel(0.5, 0.5), colours["px"])
        self.assertEqual(texel(0.75, 0.5), colours["py"])
        self.assertEqual(texel(0.0, 0.5), colours["nx"])
        self.assertEqual(texel(0.25, 0.5), colours["ny"])
        self.assertEqual(texel(0.5, 0.0), colours["pz"])
        self.assertEqual(texel(0.5, 1.0), colours["nz"])

    def test_missing_texture_input_is_a_located_error(self):
        self.write("nosrc.rib", 'MakeTexture "nosuch.tif" "nosuch.tex" "periodic" "periodic" "gaussian" 2 2\n'
                   + SCENE.format(surface="plastic"))
        r = self.run_slrender("nosrc.rib")
        self.assertEqual(r.returncode, 1)
        self.assertIn("nosrc.rib:1:", r.stderr)
        self.assertIn("nosuch.tif", r.stderr)
        self.assertFalse(os.path.exists(os.path.join(self.dir, "nosuch.tex")))

    def test_sides_1_drops_surfaces_facing_away(self):
        import flip_evaluator
        square = "Polygon \"P\" [{}]"
        facing = square.format("-0.4 -0.4 0  -0.4 0.4 0  0.4 0.4 0  0.4 -0.4 0")  # clockwise as seen: faces the eye
        away = square.format("-0.4 -0.4 0  0.4 -0.4 0  0.4 0.4 0  -0.4 0.4 0")
        scene = SCENE.split("WorldBegin")[0] + "WorldBegin\n  Surface \"constant\"\n" + "".join(
            f"  AttributeBegin\n    Sides {sides}\n    Translate {x} {y} 0\n    {poly}\n  AttributeEnd\n"
            for sides, x, y, poly in [(1, -0.6, 0.5, away), (1, 0.6, 0.5, facing), (2, -0.6, -0.5, away)]) + "WorldEnd\n"
        self.write("sides.rib", scene)
        r = self.run_slrender("sides.rib", "-o", "sides.exr")
        self.assertEqual(r.returncode, 0, r.stderr)
        img = flip_evaluator.load(os.path.join(self.dir, "sides.exr"))
        h, w = img.shape[0], img.shape[1]
        at = lambda x, y: float(img[int(h / 2 - y * h / 2.2), int(w / 2 + x * w / 2.9)].max())
        self.assertLess(at(-0.6, 0.5), 1e-6)    # one-sided, facing away: not drawn
        self.assertGreater(at(0.6, 0.5), 0.5)   # one-sided, facing the eye
        self.assertGreater(at(-0.6, -0.5), 0.5)  # two-sided, facing away: drawn

    def test_interior_volumes_warn(self):
        self.write("interior.rib", SCENE.format(surface="plastic").replace("Sphere", 'Interior "fog"\n  Sphere'))
        r = self.run_slrender("interior.rib", "-o", "i.exr")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("interior.rib:10:", r.stderr)
        self.assertIn("ray paths", r.stderr)

    def test_textures_are_found_along_the_texture_search_path(self):
        os.makedirs(os.path.join(self.dir, "maps"))
        subprocess.run(["oiiotool", "--pattern", "checker", "16x16", "3", "-d", "uint8", "-o",
                        os.path.join(self.dir, "maps", "src.tif")], check=True, capture_output=True)
        rib = ('Option "searchpath" "string texture" ["maps"]\n'
               'MakeTexture "maps/src.tif" "maps/grid.tex" "periodic" "periodic" "box" 1 1\n'
               + SCENE.format(surface="paintedplastic").replace(
                   'Surface "paintedplastic"', 'Surface "paintedplastic" "texturename" ["grid.tex"]'))
        self.write("found.rib", rib)
        r = self.run_slrender("found.rib", "-o", "found.exr", own_cache=True)  # made here, not restored
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertNotIn("cannot be read", r.stderr)
        self.assertTrue(os.path.exists(os.path.join(self.dir, "maps", "grid.tex")))

    def test_constant_primitive_variables_override_uniform_parameters(self):
        import flip_evaluator
        scene = SCENE.format(surface="matte").replace(
            "  Sphere 1 -1 1 360\n",
            '  AttributeBegin\n    Translate -0.6 0 0\n    Sphere 0.5 -0.5 0.5 360 "constant float Kd" [0]\n  AttributeEnd\n'
            "  AttributeBegin\n    Translate 0.6 0 0\n    Sphere 0.5 -0.5 0.5 360\n  AttributeEnd\n")
        self.write("override.rib", scene)
        r = self.run_slrender("override.rib", "-o", "override.exr")
        self.assertEqual(r.returncode, 0, r.stderr)
        img = flip_evaluator.load(os.path.join(self.dir, "override.exr"))
        self.assertLess(float(img[12, 9].max()), 1e-6)    # Kd = 0 on the left sphere: black
        self.assertGreater(float(img[12, 22].min()), 0.3)  # the shader's Kd on the right one

    # A point light whose shadow() reads a map: its own shader, so the test needs nothing outside it.
    SHADOW_LIGHT = """light shadowpoint(float intensity = 1; point from = point "shader" (0, 0, 0); string shadowname = "")
{
    illuminate(from) {
        Cl = intensity / (L . L) * (1 - shadow(shadowname, Ps, "samples", 16, "blur", 0.01, "bias", 0.05));
    }
}
"""
    # Frame 1: the depth of the scene from the light at (-1 0 -4), looking down +z.
    DEPTH_FRAME = """FrameBegin 1
  Display "sm.z" "zfile" "z"
  Format 64 64 1
  PixelSamples 1 1
  PixelFilter "box" 1 1
  Projection "perspective" "fov" [90]
  Translate 1 0 4
  WorldBegin
@GEOMETRY@  WorldEnd
FrameEnd
MakeShadow "sm.z" "sm.shad"
"""
    # Frame 2: seen from (0 0 -4); the sphere at (0 0.5 -2) shadows the plane z = 0 around (1 1 0).
    BEAUTY_FRAME = """FrameBegin 2
  Display "beauty.exr" "exr" "rgba"
  Format 64 48 1
  PixelSamples 1 1
  Quantize "rgba" 0 0 0 0
  Projection "perspective" "fov" [40]
  Translate 0 0 4
  WorldBegin
    LightSource "shadowpoint" 1 "intensity" [16] "from" [-1 0 -4] "string shadowname" ["@MAP@"]
    LightSource "distantlight" 2 "intensity" [0.2] "from" [0 0 -1] "to" [0 0 0]
    Surface "matte"
@GEOMETRY@  WorldEnd
FrameEnd
"""
    GEOMETRY = """    Polygon "P" [-3 -3 0  -3 3 0  3 3 0  3 -3 0]
    AttributeBegin
      Translate 0 0.5 -2
      Sphere 0.25 -0.25 0.25 360
    AttributeEnd
"""

    def shadow_scene(self, name, depth=True, map_name="sm.shad", before=""):
        self.write("shaders/shadowpoint.sl", self.SHADOW_LIGHT)
        rib = 'Option "searchpath" "string shader" ["shaders:&"]\n' + before
        if depth:
            rib += self.DEPTH_FRAME
        rib += self.BEAUTY_FRAME.replace("@MAP@", map_name)
        self.write(name, rib.replace("@GEOMETRY@", self.GEOMETRY))
        return rib.replace("@GEOMETRY@", self.GEOMETRY)

    def shadow_and_lit(self, path):
        """The plane at (1 1 0), in the sphere's shadow, and at (1 -1 0), lit (the same light reaches both)."""
        import flip_evaluator
        img = flip_evaluator.load(path)
        # (x, y) on the plane z = 0 -> pixel: 24 / tan(20 deg) / 4 pixels per unit from the centre (32, 24).
        scale = 24 / 0.36397 / 4
        at = lambda x, y: float(img[int(24 - y * scale), int(32 + x * scale)].mean())
        return at(1, 1), at(1, -1)

    def test_option_shadow_bias_is_the_bias_where_a_lookup_gives_none(self):
        # Option "shadow" "float bias" (Aqsis's and PRMan's) is shadow()'s bias where the call gives
        # none: the same image as the bias given in the call; bias0 and bias1 give their mean; a
        # call's own bias stands over the option.
        self.shadow_scene("inline.rib")
        r = self.run_slrender("inline.rib")
        self.assertEqual(r.returncode, 0, r.stderr)
        want = self.pixels("beauty.exr")
        unbiased = self.SHADOW_LIGHT.replace(', "bias", 0.05', "")
        for option in ('Option "shadow" "float bias" [0.05]\n', 'Option "shadow" "float bias0" [0.04] "float bias1" [0.06]\n'):
            self.shadow_scene("option.rib", before=option)
            self.write("shaders/shadowpoint.sl", unbiased)
            r = self.run_slrender("option.rib")
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertEqual(self.pixels("beauty.exr"), want, option)
        self.shadow_scene("both.rib", before='Option "shadow" "float bias" [3]\n')  # the call's 0.05 stands
        r = self.run_slrender("both.rib")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(self.pixels("beauty.exr"), want)
        self.shadow_scene("none.rib")
        self.write("shaders/shadowpoint.sl", unbiased)
        r = self.run_slrender("none.rib")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertNotEqual(self.pixels("beauty.exr"), want)  # no bias at all: self-shadowing

    def test_shadow_maps_shadow_what_the_light_cannot_see(self):
        self.shadow_scene("shadow.rib")
        r = self.run_slrender("shadow.rib", "--stats")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertNotIn("warning", r.stderr)
        self.assertNotIn("validation", r.stderr)
        info = subprocess.run(["oiiotool", "--info", "-v", os.path.join(self.dir, "sm.shad")],
                              capture_output=True, text=True).stdout
        self.assertIn('textureformat: "Shadow"', info)
        self.assertIn("worldtocamera: 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 0, 4, 1", info)
        self.assertIn("worldtoscreen:", info)
        dark, lit = self.shadow_and_lit(os.path.join(self.dir, "beauty.exr"))
        # In the shadow only the dim distant light (0.2) is left; the lit point has the point light too.
        self.assertGreater(lit, 0.5)
        self.assertLess(dark, 0.3 * lit, (dark, lit))
        # --stats: the depth frame looks up no shadow map; the beauty frame's shadowpoint does, distantlight none.
        lines = [l.strip() for l in r.stdout.splitlines() if "shadow maps:" in l]
        self.assertEqual(lines, ["shadow maps: none", "shadow maps: sm.shad (light 'shadowpoint')"], r.stdout)

    def test_the_four_point_shadow_form_filters_over_its_region(self):
        # shadow(name, P1, P2, P3, P4) filters the map over the quadrilateral (RISpec 15.7): a small
        # region around Ps shadows and lights as the one-point form does; a wider one averages the
        # shadow with the light around it, so the shadowed point is lit in part.
        def render(half):
            light = self.SHADOW_LIGHT.replace(
                'shadow(shadowname, Ps, "samples", 16',
                'shadow(shadowname, Ps + vector(-%g, -%g, 0), Ps + vector(%g, -%g, 0), Ps + vector(-%g, %g, 0),'
                ' Ps + vector(%g, %g, 0), "samples", 64' % ((half,) * 8))
            self.shadow_scene("four.rib")
            self.write("shaders/shadowpoint.sl", light)
            r = self.run_slrender("four.rib")
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertNotIn("warning", r.stderr)
            return self.shadow_and_lit(os.path.join(self.dir, "beauty.exr"))
        shadowed, lit = render(0.01)
        self.assertLess(shadowed, 0.5 * lit)
        # Wider regions take in more of the lit plane around the sphere's shadow (its radius is
        # about 0.3 there): measured 0.23 at a half-width of 0.3, 0.59 at 0.6, 0.77 at 1.
        half_shadowed, _ = render(0.6)
        self.assertGreater(half_shadowed, shadowed + 0.2 * (lit - shadowed))
        self.assertLess(half_shadowed, lit - 0.1 * (lit - shadowed))

    def test_a_broken_shadow_map_is_a_located_warning_and_renders_lit(self):
        self.shadow_scene("broken.rib", depth=False)
        with open(os.path.join(self.dir, "sm.shad"), "wb") as f:
            f.write(b"this is not a shadow map\0\1\2\3" * 20)
        r = self.run_slrender("broken.rib")
        self.assertEqual(r.returncode, 0, r.stderr)
        # Line 10 is the LightSource that names the map.
        warning = next((l for l in r.stderr.splitlines() if "sm.shad" in l), "")
        self.assertIn("broken.rib:10:", warning, r.stderr)
        self.assertIn("warning", warning)
        self.assertIn("shadowpoint", warning)
        self.assertIn("lit", warning)
        dark, lit = self.shadow_and_lit(os.path.join(self.dir, "beauty.exr"))
        self.assertGreater(lit, 0.5)
        self.assertGreater(dark, 0.8 * lit, (dark, lit))  # no shadow: both points see the light alike

    def test_make_shadow_without_its_input_warns_and_renders_lit(self):
        self.shadow_scene("noinput.rib", depth=False, before='MakeShadow "nosuch.z" "sm.shad"\n')
        r = self.run_slrender("noinput.rib")
        self.assertEqual(r.returncode, 0, r.stderr)
        warning = next((l for l in r.stderr.splitlines() if "nosuch.z" in l), "")
        self.assertIn("noinput.rib:2:", warning, r.stderr)
        self.assertIn("warning", warning)
        self.assertIn("MakeShadow", warning)
        self.assertFalse(os.path.exists(os.path.join(self.dir, "sm.shad")))
        self.assertIn("sm.shad", "".join(l for l in r.stderr.splitlines() if "shadowpoint" in l), r.stderr)
        dark, lit = self.shadow_and_lit(os.path.join(self.dir, "beauty.exr"))
        self.assertGreater(dark, 0.8 * lit, (dark, lit))

    def test_shadow_of_a_texture_that_is_no_shadow_map_warns_once_and_is_lit(self):
        # The zfile itself: a depth image, but no shadow map (MakeShadow has not made it one).
        self.shadow_scene("plain.rib", map_name="sm.z")
        r = self.run_slrender("plain.rib")
        self.assertEqual(r.returncode, 0, r.stderr)
        warnings = [l for l in r.stderr.splitlines() if "not a shadow map" in l]
        self.assertEqual(len(warnings), 1, r.stderr)
        self.assertIn("'sm.z'", warnings[0])
        self.assertIn("shadowpoint", warnings[0])
        dark, lit = self.shadow_and_lit(os.path.join(self.dir, "beauty.exr"))
        self.assertGreater(dark, 0.8 * lit, (dark, lit))

    def image_size(self, name):
        info = subprocess.run(["oiiotool", "--info", os.path.join(self.dir, name)], capture_output=True, text=True).stdout
        size = info.split(":", 1)[1].split(",")[0].split("x")
        return int(size[0]), int(size[1])

    def frame_stats(self, stdout):
        """Per frame of --stats: (triangles, "AxB" samples per pixel)."""
        frames = {}
        for line in stdout.splitlines():
            if line.startswith("frame "):
                number = int(line.split()[1].rstrip(":"))
                words = line.replace(",", "").split()
                frames[number] = (int(words[words.index("triangles") - 1]), words[words.index("samples") - 1])
        return frames

    def test_size_and_quality_flags_leave_the_depth_frame_alone(self):
        # The depth frame is 64x64 at 1x1 samples, the beauty frame 64x48 at 1x1.
        self.shadow_scene("flags.rib")
        plain = self.run_slrender("flags.rib", "--stats")
        self.assertEqual(plain.returncode, 0, plain.stderr)
        r = self.run_slrender("flags.rib", "--stats", "--width", "96", "--height", "40", "--pixel-samples", "3", "2",
                              "--shading-rate", "16")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertNotIn("warning", r.stderr)
        self.assertEqual(self.image_size("sm.z"), (64, 64))
        self.assertEqual(self.image_size("beauty.exr"), (96, 40))
        before, after = self.frame_stats(plain.stdout), self.frame_stats(r.stdout)
        self.assertEqual(before[1][1], "1x1", plain.stdout)
        self.assertEqual(after[1], before[1], r.stdout)  # the depth frame: the same triangles and samples
        self.assertEqual(after[2][1], "3x2", r.stdout)
        # ShadingRate 16 (from the default 1) dices the sphere and plane coarser.
        self.assertLess(after[2][0], before[2][0], (plain.stdout, r.stdout))

    def test_one_size_flag_keeps_the_aspect(self):
        self.write("ok.rib", SCENE.format(surface="plastic"))
        self.assertEqual(self.run_slrender("ok.rib", "--height", "96").returncode, 0)
        self.assertEqual(self.image_size("out.exr"), (128, 96))
        self.assertEqual(self.run_slrender("ok.rib", "--width", "48").returncode, 0)
        self.assertEqual(self.image_size("out.exr"), (48, 36))

    def test_a_wider_image_shows_more_to_the_sides(self):
        # The fov spans the shorter side (RISpec 3.2), so at 96x24 the sphere
        # is as tall in pixels as at 32x24, centred, with more space to the sides.
        import flip_evaluator
        self.write("ok.rib", SCENE.format(surface="constant"))
        spans = {}
        for width in (32, 96):
            r = self.run_slrender("ok.rib", "-o", f"w{width}.exr", "--width", str(width), "--height", "24")
            self.assertEqual(r.returncode, 0, r.stderr)
            img = flip_evaluator.load(os.path.join(self.dir, f"w{width}.exr"))
            self.assertEqual(img.shape[:2], (24, width))
            covered = img.max(axis=2) > 0.5
            rows, cols = covered.any(axis=1).nonzero()[0], covered.any(axis=0).nonzero()[0]
            spans[width] = (rows.min(), rows.max(), cols.min() - width / 2, cols.max() - width / 2)
        self.assertEqual(spans[96], spans[32], spans)

    def test_bad_quality_flags_are_usage_errors(self):
        self.write("ok.rib", SCENE.format(surface="plastic"))
        for flag, *values in [("--pixel-samples", "0", "2"), ("--pixel-samples", "2", "17"), ("--pixel-samples", "2"),
                              ("--shading-rate", "0"), ("--shading-rate", "-1"), ("--shading-rate", "inf"),
                              ("--shading-rate", "fine")]:
            r = self.run_slrender("ok.rib", flag, *values)
            self.assertEqual(r.returncode, 2, (flag, values, r.stderr))
            self.assertIn(flag, r.stderr)
            self.assertFalse(os.path.exists(os.path.join(self.dir, "out.exr")))

    FOREVER = ("surface forever() { float x = 0; while (x != -1) { float y = 0; "
               "while (y != -1) { y = y * 1.0001 + s + 1; } x = x + y; } Ci = x; }\n")

    def test_the_watchdog_stops_gpu_work_that_runs_too_long(self):
        # Loops that end only when a value that only grows comes back to -1. Lavapipe
        # bounds loops (about 65535 iterations), so at 320x240 they still take it about
        # 0.9 s; other drivers never finish them. Either way SHADETREE_GPU_TIMEOUT of
        # 20 ms ends the process before any output.
        self.write("forever.sl", self.FOREVER)
        self.write("forever.rib", SCENE.format(surface="forever"))
        env = dict(os.environ, SHADETREE_VALIDATE="1", SHADETREE_GPU_TIMEOUT="0.02", SHADETREE_CACHE="0")
        r = subprocess.run([ARGS.slrender, "forever.rib", "--width", "320", "--height", "240"], cwd=self.dir, env=env,
                           capture_output=True, text=True, timeout=300)
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertIn("did not finish within 0.02 s (SHADETREE_GPU_TIMEOUT)", r.stderr)
        self.assertFalse(os.path.exists(os.path.join(self.dir, "out.exr")))
        self.assertEqual(self.leftovers(), [])

    def test_a_shader_loop_that_never_ends_does_not_hang(self):
        # Either the driver bounds the loops and the render finishes (lavapipe), or the
        # watchdog stops it with its message; within the watchdog's 20 s either way.
        self.write("forever.sl", self.FOREVER)
        self.write("forever.rib", SCENE.format(surface="forever"))
        env = dict(os.environ, SHADETREE_VALIDATE="1", SHADETREE_GPU_TIMEOUT="20")
        r = subprocess.run([ARGS.slrender, "forever.rib"], cwd=self.dir, env=env, capture_output=True, text=True, timeout=120)
        if r.returncode == 0:
            self.assertTrue(os.path.exists(os.path.join(self.dir, "out.exr")))
        else:
            self.assertEqual(r.returncode, 1, r.stderr)
            self.assertIn("did not finish within 20 s", r.stderr)
            self.assertFalse(os.path.exists(os.path.join(self.dir, "out.exr")))
        self.assertEqual(self.leftovers(), [])

    # ------------------------------------------------------------ display drivers, OpenImageIO on demand

    def pixels(self, name):
        """A file's samples as floats in [0, 1] for integer files, through oiiotool (an independent reader)."""
        out = subprocess.run(["oiiotool", "--dumpdata", os.path.join(self.dir, name)], capture_output=True, text=True).stdout
        values = []
        for line in out.splitlines():
            if "Pixel (" not in line:
                continue
            data = line.split(":", 1)[1]
            if "(" in data:  # integer files: the stored values, then (normalised)
                data = data[data.index("(") + 1:data.index(")")]
            values.append([float(v) for v in data.split()])
        self.assertTrue(values, name + ": " + out)
        return values

    def info(self, name):
        return subprocess.run(["oiiotool", "--info", "-v", os.path.join(self.dir, name)], capture_output=True, text=True).stdout

    def format_line(self, name):
        """oiiotool's line 'name : W x H, N channel, type format'."""
        return next((l for l in self.info(name).splitlines() if " channel, " in l), "")

    def assert_close(self, got, want, tolerance, name):
        self.assertEqual(len(got), len(want), name)
        # Equal samples differ by 0, infinities too (the background's depth).
        worst = max(0.0 if g == w else abs(g - w) for gp, wp in zip(got, want) for g, w in zip(gp, wp))
        self.assertLessEqual(worst, tolerance, name)

    DRIVERS = """FrameBegin 1
  Format 16 12 1
  PixelSamples 1 1
  Quantize "rgba" 0 0 0 0
  Display "f.exr" "exr" "rgbaz"
  Display "+f.tif" "tiff" "rgbaz"
  Display "+h.exr" "openexr" "rgba" "string exrpixeltype" ["half"]
  Display "+f16.png" "png" "rgba"
  Display "+d.z" "zfile" "z"
  Display "+window" "framebuffer" "rgb"
  Display "+u.tif" "nosuchdriver" "rgba"
  Projection "perspective" "fov" [40]
  Translate 0 0 4
  WorldBegin
    LightSource "distantlight" 1
    Surface "plastic"
    Sphere 1 -1 1 360
  WorldEnd
FrameEnd
FrameBegin 2
  Format 16 12 1
  PixelSamples 1 1
  Display "q.tif" "file" "rgba"
  Display "+q.png" "png" "rgba"
  Display "+q.exr" "exr" "rgba"
  Projection "perspective" "fov" [40]
  Translate 0 0 4
  WorldBegin
    LightSource "distantlight" 1
    Surface "plastic"
    Sphere 1 -1 1 360
  WorldEnd
FrameEnd
"""

    def test_each_display_driver_writes_the_render_and_its_camera(self):
        self.write("drivers.rib", self.DRIVERS)
        r = self.run_slrender("drivers.rib")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(self.leftovers(), [])
        # The framebuffer (slrender opens no window) writes nothing and says so, located, before the render.
        self.assertFalse(os.path.exists(os.path.join(self.dir, "window")))
        self.assertRegex(r.stderr, r'drivers.rib:10: warning: Display "window" "framebuffer".*nothing is written')
        # A type this renderer does not have: located, and written as TIFF.
        self.assertRegex(r.stderr, r'drivers.rib:11: warning: Display "u.tif": no display type "nosuchdriver".*TIFF')
        self.assertIn("tiff", self.format_line("u.tif"))

        ref = self.pixels("f.exr")  # float R G B A Z
        rgba = [p[:4] for p in ref]
        clamped = [[min(max(v, 0.0), 1.0) for v in p] for p in rgba]
        self.assertGreater(max(p[0] for p in rgba), 0.2)  # the sphere is lit: the comparisons below see it
        # Float TIFF: the same floats (oiiotool prints both alike).
        self.assert_close(self.pixels("f.tif"), ref, 1e-6, "f.tif")
        # Half: 11 significant bits, a relative error of at most 2^-11 (values here are below 2).
        self.assert_close(self.pixels("h.exr"), rgba, 2.0 / 2048, "h.exr")
        # PNG without Quantize: 16 bits over [0, 1]. PNG's colour is not premultiplied: it is stored
        # divided by alpha and read back multiplied by the stored alpha, so rounding in both adds up (two steps).
        self.assert_close(self.pixels("f16.png"), clamped, 2.0 / 65535 + 1e-6, "f16.png")
        self.assert_close(self.pixels("d.z"), [[p[4]] for p in ref], 1e-6, "d.z")
        # Frame 2's default Quantize (255, dither 0.5): one step at most (half a step of dither,
        # half of rounding); OpenEXR stores the 8-bit value over 255 as half.
        self.assert_close(self.pixels("q.tif"), clamped, 1.0 / 255 + 1e-6, "q.tif")
        self.assert_close(self.pixels("q.png"), clamped, 2.0 / 255 + 1e-6, "q.png")  # and as f16.png: two steps
        self.assert_close(self.pixels("q.exr"), clamped, 1.0 / 255 + 1.0 / 2048, "q.exr")
        self.assertIn("uint8 tiff", self.format_line("q.tif"))
        self.assertIn("half openexr", self.format_line("h.exr"))

        # The camera, as OpenImageIO reads it from TIFF's Pixar tags and OpenEXR's attributes:
        # world to camera is Translate 0 0 4; world to screen scales x and y by
        # cot(fov / 2) over the shorter side's half (1) and the longer's (16 / 12).
        cot = 1 / math.tan(math.radians(20))
        for name in ["f.tif", "f.exr", "d.z"]:
            info = self.info(name).lower()  # OpenEXR's names are worldToCamera and so on
            self.assertIn("worldtocamera: 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 4, 1", info, name)
            screen = next(l for l in info.splitlines() if "worldtoscreen:" in l)
            m = [float(v) for v in screen.split(":")[1].split(",")]
            self.assertAlmostEqual(m[0], cot * 12 / 16, places=4)
            self.assertAlmostEqual(m[5], cot, places=4)
            self.assertEqual(m[11], 1.0)  # w is the camera's z
        self.assertIn("worldToNDC:", self.info("f.exr"))

    def test_a_shadow_display_is_a_shadow_map(self):
        self.shadow_scene("direct.rib", depth=False, before=self.DEPTH_FRAME.replace(
            'Display "sm.z" "zfile" "z"', 'Display "sm.shad" "shadow" "z"').replace('MakeShadow "sm.z" "sm.shad"\n', ""))
        r = self.run_slrender("direct.rib")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertNotIn("warning", r.stderr)
        self.assertIn('textureformat: "Shadow"', self.info("sm.shad"))
        dark, lit = self.shadow_and_lit(os.path.join(self.dir, "beauty.exr"))
        self.assertGreater(lit, 0.5)
        self.assertLess(dark, 0.3 * lit, (dark, lit))

    def test_a_depth_only_frame_shades_nothing_and_has_the_depths_of_a_shaded_one(self):
        # A frame whose displays write depth alone (a shadow map's) draws depth and positions, and
        # resolves the nearest depth per pixel: no shading points, no lighting pipelines. Its depths
        # equal, to the bit, those of the same frame shaded and written with its colours (rgbaz).
        frame = """Format 64 48 1
PixelSamples 2 2
Projection "perspective" "fov" [40]
Translate 0 0 4
WorldBegin
  LightSource "distantlight" 1
  Surface "plastic"
  Sphere 1 -1 1 360
  Translate 0.6 0.2 -1.5
  Sphere 0.4 -0.4 0.4 360
WorldEnd
"""
        self.write("z.rib", 'Display "z.exr" "exr" "z"\n' + frame)
        self.write("rgbaz.rib", 'Display "rgbaz.exr" "exr" "rgbaz" "string exrpixeltype" "float"\n'
                   'Quantize "rgba" 0 0 0 0\n' + frame)
        depth = self.run_slrender("z.rib", "--stats")
        self.assertEqual(depth.returncode, 0, depth.stderr)
        self.assertIn("shading points: 0 (", depth.stdout)
        self.assertIn("2 graphics, 2 compute", depth.stdout)  # the depth draws and the two resolve passes
        shaded = self.run_slrender("rgbaz.rib", "--stats")
        self.assertEqual(shaded.returncode, 0, shaded.stderr)
        self.assertNotIn("shading points: 0 (", shaded.stdout)
        subprocess.run(["oiiotool", os.path.join(self.dir, "rgbaz.exr"), "--ch", "Z", "-o",
                        os.path.join(self.dir, "shaded_z.exr")], check=True, capture_output=True)
        same = subprocess.run(["idiff", "-fail", "0", "-failpercent", "0", os.path.join(self.dir, "z.exr"),
                               os.path.join(self.dir, "shaded_z.exr")], capture_output=True, text=True)
        self.assertEqual(same.returncode, 0, same.stdout)
        stats = subprocess.run(["oiiotool", os.path.join(self.dir, "z.exr"), "--printstats"],
                               capture_output=True, text=True).stdout
        self.assertIn("InfCount: ", stats)  # background pixels: nothing there
        self.assertNotIn("InfCount: 0 ", stats)
        self.assertIn("Stats Min: 2.", stats)  # the small sphere's nearest point, 2.1 from the eye

    def loaded_libraries(self, *args, env_extra=None):
        """slrender's run, with the shared libraries the dynamic loader opened (LD_DEBUG=libs)."""
        env = dict(os.environ, SHADETREE_VALIDATE="1", LD_DEBUG="libs", **(env_extra or {}))
        r = subprocess.run([ARGS.slrender, *args], cwd=self.dir, env=env, capture_output=True, text=True, timeout=300)
        opened = {l.split("calling init:")[1].strip() for l in r.stderr.splitlines() if "calling init:" in l}
        return r, opened

    def test_a_plain_scene_does_not_load_openimageio(self):
        self.write("ok.rib", SCENE.format(surface="plastic"))
        r, opened = self.loaded_libraries("ok.rib", "--stats")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertTrue(any("libvulkan" in l for l in opened), opened)  # the check sees what is loaded
        self.assertEqual([l for l in opened if "OpenImageIO" in l or "shadetree_oiio" in l], [])
        self.assertIn("OpenImageIO: not loaded", r.stdout)

    def test_without_a_gpu_node_only_the_cpu_drivers_are_opened(self):
        # The loader opens every installed driver unless told otherwise; with no GPU device node
        # only a CPU driver can give a device, so slrender asks for those alone, unless the user
        # chose drivers (then all that were named open).
        drivers = sorted(glob.glob("/usr/share/vulkan/icd.d/*.json"))
        hardware = [d for d in drivers if "lvp" not in os.path.basename(d) and "swiftshader" not in os.path.basename(d)]
        self.assertTrue(hardware, "mesa-vulkan-drivers installs hardware drivers beside lavapipe: " + str(drivers))
        gpu_node = bool(glob.glob("/dev/dri/renderD*") or glob.glob("/dev/nvidia*") or os.path.exists("/dev/dxg"))
        self.write("ok.rib", SCENE.format(surface="plastic"))
        r, opened = self.loaded_libraries("ok.rib")
        self.assertEqual(r.returncode, 0, r.stderr)
        icds = {os.path.basename(l) for l in opened if os.path.basename(l).startswith("libvulkan_")}
        self.assertIn("libvulkan_lvp.so", icds)
        if gpu_node:
            self.assertGreater(len(icds), 1, "a machine with a GPU keeps every driver: " + str(icds))
        else:
            self.assertEqual(icds, {"libvulkan_lvp.so"})
        # The user's choice stands: every driver named is opened.
        r, opened = self.loaded_libraries("ok.rib", env_extra={"VK_DRIVER_FILES": ":".join(drivers)})
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertGreater(len({l for l in opened if os.path.basename(l).startswith("libvulkan_")}), 1, opened)

    def test_a_png_texture_loads_openimageio_when_it_is_read(self):
        subprocess.run(["oiiotool", "--pattern", "checker", "16x16", "3", "-d", "uint8", "-o",
                        os.path.join(self.dir, "grid.png")], check=True, capture_output=True)
        self.write("png.rib", SCENE.format(surface="paintedplastic").replace(
            'Surface "paintedplastic"', 'Surface "paintedplastic" "texturename" ["grid.png"]'))
        r, opened = self.loaded_libraries("png.rib", "--stats")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertNotIn("cannot be read", r.stderr)
        self.assertTrue(any("libOpenImageIO.so" in l for l in opened), opened)
        self.assertIn("OpenImageIO: loaded", r.stdout)

    def test_a_tiff_of_another_layout_is_read_through_openimageio(self):
        # libtiff's reader takes interleaved channels; a TIFF with one plane per channel goes to OpenImageIO.
        subprocess.run(["oiiotool", "--pattern", "checker", "16x16", "3", "-d", "uint8", "--planarconfig", "separate",
                        "-o", os.path.join(self.dir, "planes.tif")], check=True, capture_output=True)
        self.write("planes.rib", SCENE.format(surface="paintedplastic").replace(
            'Surface "paintedplastic"', 'Surface "paintedplastic" "texturename" ["planes.tif"]'))
        r = self.run_slrender("planes.rib", "--stats")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertNotIn("cannot be read", r.stderr)
        self.assertIn("OpenImageIO: loaded", r.stdout)

    def test_a_module_that_cannot_be_loaded_is_named(self):
        shutil.copy(os.path.join(ARGS.shared, "refscenes", "textures", "checker.tif"), self.dir)
        self.write("make.rib", 'MakeTexture "checker.tif" "checker.tex" "periodic" "periodic" "box" 1 1\n'
                   + SCENE.format(surface="plastic"))
        env = dict(os.environ, SHADETREE_VALIDATE="1", SHADETREE_OIIO_MODULE=os.path.join(self.dir, "nosuch.so"),
                   SHADETREE_CACHE="0")
        r = subprocess.run([ARGS.slrender, "make.rib"], cwd=self.dir, env=env, capture_output=True, text=True, timeout=300)
        self.assertEqual(r.returncode, 1)
        self.assertIn("make.rib:1: MakeTexture: cannot load the OpenImageIO module libshadetree_oiio.so", r.stderr)
        self.assertIn("nosuch.so", r.stderr)
        self.assertFalse(os.path.exists(os.path.join(self.dir, "checker.tex")))

    def test_an_unchanged_texture_request_is_not_made_again(self):
        shutil.copy(os.path.join(ARGS.shared, "refscenes", "textures", "checker.tif"), os.path.join(self.dir, "src.tif"))
        request = 'MakeTexture "src.tif" "made.tex" "periodic" "{t}" "gaussian" 2 2\n'
        scene = SCENE.format(surface="paintedplastic").replace(
            'Surface "paintedplastic"', 'Surface "paintedplastic" "texturename" ["made.tex"]')
        made = os.path.join(self.dir, "made.tex")
        def run(t="clamp"):
            self.write("make.rib", request.format(t=t) + scene)
            r = self.run_slrender("make.rib", "--stats", own_cache=True)
            self.assertEqual(r.returncode, 0, r.stderr)
            return r.stdout
        first = run()
        self.assertNotIn("up to date", first)
        os.utime(made, (1e9, 1e9))  # an old time: a remade file gets a new one
        # The same input and options: not made, and OpenImageIO not even loaded (the key is read with libtiff).
        second = run()
        self.assertIn("make.rib:1: 'made.tex' is up to date", second)
        self.assertIn("OpenImageIO: not loaded", second)
        self.assertEqual(os.path.getmtime(made), 1e9)
        # Another option: made again.
        self.assertNotIn("up to date", run(t="periodic"))
        self.assertNotEqual(os.path.getmtime(made), 1e9)
        self.assertIn('wrapmodes: "periodic,periodic"', self.info("made.tex"))
        # A changed input (the same name, other bytes): made again.
        os.utime(made, (1e9, 1e9))
        subprocess.run(["oiiotool", "--pattern", "constant:color=1,0,0", "256x256", "3", "-d", "uint8", "-o",
                        os.path.join(self.dir, "src.tif")], check=True, capture_output=True)
        self.assertNotIn("up to date", run(t="periodic"))
        self.assertNotEqual(os.path.getmtime(made), 1e9)
        self.assertEqual(self.pixels("made.tex")[0], [1.0, 0.0, 0.0])

    def test_a_deleted_made_texture_comes_back_from_the_cache(self):
        shutil.copy(os.path.join(ARGS.shared, "refscenes", "textures", "checker.tif"), os.path.join(self.dir, "src.tif"))
        self.write("make.rib", 'MakeTexture "src.tif" "made.tex" "periodic" "periodic" "gaussian" 2 2\n' +
                   SCENE.format(surface="paintedplastic").replace(
                       'Surface "paintedplastic"', 'Surface "paintedplastic" "texturename" ["made.tex"]'))
        made = os.path.join(self.dir, "made.tex")
        def run():
            r, opened = self.loaded_libraries("make.rib", "--stats", "-o", "out.exr",
                                              env_extra={"SHADETREE_CACHE_DIR": os.path.join(self.dir, "cache")})
            self.assertEqual(r.returncode, 0, r.stderr)
            return r.stdout, any("shadetree_oiio" in l for l in opened)
        first, loaded = run()
        self.assertNotIn("up to date", first)
        self.assertTrue(loaded)
        with open(made, "rb") as f:
            made_bytes = f.read()
        image = self.pixels("out.exr")
        # Deleted: the cache's copy comes back, byte for byte, without OpenImageIO.
        os.remove(made)
        second, loaded = run()
        self.assertIn("make.rib:1: 'made.tex' is up to date (made from the same inputs and options, copied from the cache)", second)
        self.assertFalse(loaded)
        with open(made, "rb") as f:
            self.assertEqual(f.read(), made_bytes)
        self.assertEqual(self.pixels("out.exr"), image)
        # A damaged copy in the cache is not used: the texture is made again.
        os.remove(made)
        for entry in glob.glob(os.path.join(self.dir, "cache", "textures", "*.tif")):
            with open(entry, "wb") as f:
                f.write(b"II*\0 not a texture")
        third, loaded = run()
        self.assertNotIn("up to date", third)
        self.assertTrue(loaded)
        self.assertEqual(self.pixels("out.exr"), image)
        self.assertEqual(self.leftovers(), [])

    def test_stats_time_the_passes_with_gpu_timestamps(self):
        # With the depth pre-pass kept (one sphere would be drawn without it): every pass runs.
        self.write("ok.rib", 'Option "shadetree" "int depthprepass" [1]\n' + SCENE.format(surface="plastic"))
        started = time.monotonic()
        r = self.run_slrender("ok.rib", "--stats")
        wall_ms = (time.monotonic() - started) * 1000
        self.assertEqual(r.returncode, 0, r.stderr)
        # lavapipe's queue has timestamps: the passes are timed by them.
        self.assertIn("pass times: GPU timestamps; submitting and waiting took", r.stdout)
        times = next(l for l in r.stdout.splitlines() if "times (ms):" in l).split(":", 1)[1]
        ms = {name: float(value) for name, _, value in (t.strip().rpartition(" ") for t in times.split(","))}
        for name in ("depth", "G-buffer", "sharing", "lighting", "resolve"):
            self.assertGreater(ms[name], 0.0, (name, times))
        self.assertLess(sum(ms.values()), wall_ms, times)
        # Each pass on its own, the groups above split: they add up to their group (to rounding).
        line = next(l for l in r.stdout.splitlines() if "passes (ms):" in l).split(":", 1)[1]
        passes = {name: float(value) for name, _, value in (t.strip().rpartition(" ") for t in line.split(","))}
        groups = {"sharing": ("elect", "scatter", "contrast", "refine", "spread"),
                  "resolve": ("resolve rows", "resolve columns"), "depth": ("depth",), "G-buffer": ("G-buffer",),
                  "lighting": ("lighting",)}
        for group, names in groups.items():
            for name in names:
                self.assertGreater(passes[name], 0.0, (name, line))
            self.assertAlmostEqual(sum(passes[n] for n in names), ms[group], delta=0.05 * len(names) + 0.05,
                                   msg=(group, line, times))

    def test_later_frames_keep_the_pipelines_of_earlier_ones(self):
        frame = """FrameBegin {n}
Format 32 24 1
PixelSamples 2 2
Display "f{n}.exr" "exr" "rgba"
Projection "perspective" "fov" [40]
Translate 0 0 4
WorldBegin
  LightSource "distantlight" 1
  Surface "plastic" "Kd" [{kd}]
  Sphere 1 -1 1 360
WorldEnd
FrameEnd
"""
        self.write("frames.rib", frame.format(n=1, kd=0.5) + frame.format(n=2, kd=0.5) + frame.format(n=3, kd=1.0)
                   + frame.replace("Format 32 24", "Format 48 24").format(n=4, kd=1.0))
        r = self.run_slrender("frames.rib", "--stats")
        self.assertEqual(r.returncode, 0, r.stderr)
        made = [l.split("(")[1].split(")")[0] for l in r.stdout.splitlines() if "pipelines:" in l]
        self.assertEqual(len(made), 4, r.stdout)
        self.assertTrue(made[0].endswith(" made, 0 kept from earlier frames"), made)
        # The same frame again, and one whose parameters differ (they are uniforms, not code): nothing made.
        self.assertTrue(made[1].startswith("0 made"), made)
        self.assertTrue(made[2].startswith("0 made"), made)
        # Another image width: the geometry passes' viewport differs, so their pipelines are made again
        # (one: a sphere's bucket is drawn without a depth pre-pass).
        graphics = [int(l.split("pipelines:")[1].split()[0]) for l in r.stdout.splitlines() if "pipelines:" in l]
        self.assertEqual(graphics[3], 1, r.stdout)
        self.assertTrue(made[3].startswith("1 made"), made)
        self.assertEqual(self.pixels("f1.exr"), self.pixels("f2.exr"))
        self.assertNotEqual(self.pixels("f2.exr"), self.pixels("f3.exr"))
        # A kept pipeline renders what a new one does: frame 3 against the same frame rendered alone.
        self.write("alone.rib", frame.format(n=3, kd=1.0).replace('"f3.exr"', '"alone.exr"'))
        self.assertEqual(self.run_slrender("alone.rib").returncode, 0)
        self.assertEqual(self.pixels("f3.exr"), self.pixels("alone.exr"))

    def test_later_frames_keep_meshes_and_buffers_where_nothing_they_depend_on_changed(self):
        self.write("world.rib", 'Surface "plastic"\nSphere 1 -1 1 360\nTranslate 1 0 1\nCylinder 0.5 -0.5 0.5 360\n')
        frame = """FrameBegin {n}
Format 48 32 1
Display "f{n}.exr" "exr" "rgba"
Projection "perspective" "fov" [40]
Translate 0 0 {z}
WorldBegin
  LightSource "{light}" 1
  ReadArchive "world.rib"
WorldEnd
FrameEnd
"""
        frames = [frame.format(n=1, z=5, light="distantlight"), frame.format(n=2, z=5, light="pointlight"),
                  frame.format(n=3, z=6, light="pointlight")]
        self.write("frames.rib", "".join(frames))
        r = self.run_slrender("frames.rib", "--stats")
        self.assertEqual(r.returncode, 0, r.stderr)
        meshes = [l.strip() for l in r.stdout.splitlines() if l.strip().startswith("meshes:")]
        buffers = [l.strip() for l in r.stdout.splitlines() if l.strip().startswith("buffers:")]
        self.assertEqual(meshes[0], "meshes: 2 tessellated, 0 kept from earlier frames, 0 out of sight")
        # Another light, the same primitives and camera: the meshes are kept.
        self.assertEqual(meshes[1], "meshes: 0 tessellated, 2 kept from earlier frames, 0 out of sight")
        # The camera moved: diced again.
        self.assertEqual(meshes[2], "meshes: 2 tessellated, 0 kept from earlier frames, 0 out of sight")
        self.assertTrue(buffers[0].endswith(" made, 0 kept from the frame before"), buffers)
        kept = int(buffers[1].split(",")[1].split()[0])
        self.assertGreater(kept, 10, buffers)  # the per-sample buffers, of the same sizes
        # What kept meshes and buffers render is what fresh ones do.
        self.write("alone.rib", frames[1].replace('"f2.exr"', '"alone.exr"'))
        self.assertEqual(self.run_slrender("alone.rib").returncode, 0)
        self.assertEqual(self.pixels("f2.exr"), self.pixels("alone.exr"))

    def test_later_frames_keep_the_textures_whose_files_did_not_change(self):
        # Three frames of a textured sphere; before the third a MakeTexture writes the file again
        # (another filter): frame 2 uploads nothing, frame 3 the new file, which it shows.
        shutil.copy(os.path.join(ARGS.shared, "refscenes", "textures", "checker.tif"), self.dir)
        scene = SCENE.format(surface="paintedplastic").replace('"paintedplastic"', '"paintedplastic" "texturename" ["checker.tex"]')
        frame = "FrameBegin {n}\n" + scene.replace('"out.exr"', '"f{n}.exr"') + "FrameEnd\n"
        make = 'MakeTexture "checker.tif" "checker.tex" "periodic" "periodic" "{f}" {w} {w}\n'
        self.write("frames.rib", make.format(f="box", w=1) + frame.format(n=1) + frame.format(n=2) +
                   make.format(f="gaussian", w=16) + frame.format(n=3))
        r = self.run_slrender("frames.rib", "--stats")
        self.assertEqual(r.returncode, 0, r.stderr)
        textures = [l.strip() for l in r.stdout.splitlines() if l.strip().startswith("textures:")]
        self.assertEqual(textures, ["textures: 1 made, 0 kept from the frame before",
                                    "textures: 0 made, 1 kept from the frame before",
                                    "textures: 1 made, 0 kept from the frame before"])
        self.assertEqual(self.pixels("f1.exr"), self.pixels("f2.exr"))
        self.assertNotEqual(self.pixels("f2.exr"), self.pixels("f3.exr"))
        # What a kept texture renders is what a fresh one does: frame 2 rendered alone.
        self.write("alone.rib", make.format(f="box", w=1) + scene.replace('"out.exr"', '"alone.exr"'))
        self.assertEqual(self.run_slrender("alone.rib").returncode, 0)
        self.assertEqual(self.pixels("f2.exr"), self.pixels("alone.exr"))

    def test_the_same_scene_gives_the_same_bytes(self):
        self.write("ok.rib", SCENE.format(surface="plastic"))
        self.assertEqual(self.run_slrender("ok.rib", "-o", "a.exr").returncode, 0)
        self.assertEqual(self.run_slrender("ok.rib", "-o", "b.exr").returncode, 0)
        with open(os.path.join(self.dir, "a.exr"), "rb") as a, open(os.path.join(self.dir, "b.exr"), "rb") as b:
            self.assertEqual(a.read(), b.read())


if __name__ == "__main__":
    parser = argparse.ArgumentParser()
    parser.add_argument("--slrender", required=True)
    parser.add_argument("--shared", required=True)
    ARGS, rest = parser.parse_known_args()
    ARGS.slrender = os.path.abspath(ARGS.slrender)
    ARGS.shared = os.path.abspath(ARGS.shared)
    unittest.main(argv=[sys.argv[0]] + rest, verbosity=2)
