"""glTF 2.0 models through slrender, each model written by assets/make_gltf.py
(no third-party assets) into a fresh folder, variants made by editing its JSON:

- sphere.glb under its directional light against glTF's BRDF at the exact
  sphere (tests/render/gltf_pbr_test.py's gltf_brdf), and the same model placed
  by a RIB's Geometry "gltf" with the same camera and light: the same image;
- point and spot lights' photometric intensities (candela at the distance,
  the spot's cone);
- cameras: a portrait and a landscape camera's image size, and where the
  objects land against a projection computed here from the glTF camera
  (left stays left, up stays up, the vertical fov becomes RenderMan's);
- the node hierarchy: each node's mesh where numpy's product of the node
  transforms puts it;
- alpha: MASK's hole shows what is behind, BLEND mixes by its alpha, a
  double-sided mask is seen from behind and a single-sided one is not;
- textures: sRGB base colour decoded to linear, the normal map's effect,
  tangents made where the file has none against the file's own;
- a model with no lights gets a default light, with a warning.

    gltf_test.py --slrender build/bin/slrender --shared ../shared
"""
import copy
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "render"))
import imagecompare  # noqa: E402
from gltf_pbr_test import gltf_brdf  # noqa: E402

sys.path.insert(0, os.path.join(HERE, "..", "support"))
import tool_tests  # noqa: E402

sys.path.insert(0, os.path.join(HERE, "..", "..", "assets"))
import make_gltf  # noqa: E402

ARGS = None
# The sphere against the analytic BRDF: the renderer shades the tessellated sphere (64 x 32
# segments: N interpolated between vertices) through a 2-pixel Gaussian filter over 2 x 2
# samples, which averages the radiance over about a pixel and a half; where N.V > 0.5 and away
# from the terminator that moves a rough lobe by well under 2 %. 4 % relative + 2e-3.
BRDF_RTOL, BRDF_ATOL = 0.04, 2e-3


def srgb_to_linear(c):
    c = np.asarray(c, dtype=np.float64)
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)


def camera_of(model):
    """The glTF camera's position (its node is a translated root), yfov and aspect."""
    for node in model["nodes"]:
        if "camera" in node:
            cam = model["cameras"][node["camera"]]["perspective"]
            return np.array(node.get("translation", [0, 0, 0]), dtype=np.float64), cam["yfov"], cam.get("aspectRatio")
    raise AssertionError("no camera node")


def project(model, point, width, height):
    """Pixel (x, y) of a glTF world point seen by the model's camera (looking down -Z, +Y up)."""
    eye, yfov, aspect = camera_of(model)
    q = np.asarray(point, dtype=np.float64) - eye
    k = math.tan(yfov / 2)
    x, y = q[0] / (-q[2] * k * aspect), q[1] / (-q[2] * k)
    return (x + 1) / 2 * width, (1 - y) / 2 * height


class Gltf(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.mkdtemp(prefix="gltf_test_")
        cls.models = os.path.join(cls.dir, "models")
        make_gltf.write_all(cls.models)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir, ignore_errors=True)

    def json(self, name):
        with open(os.path.join(self.models, name)) as f:
            return json.load(f)

    def variant(self, name, edit):
        """A copy of model `name` (beside it, so its files resolve) with `edit` made to its JSON."""
        model = copy.deepcopy(self.json(name))
        edit(model)
        path = os.path.join(self.models, f"variant{len(os.listdir(self.models))}_{name}")
        with open(path, "w") as f:
            json.dump(model, f)
        return os.path.basename(path)

    def render(self, name, *args, cwd=None):
        out = os.path.join(self.dir, f"render{len(os.listdir(self.dir))}.exr")
        r = subprocess.run([ARGS.slrender, name, "-o", out, *args], cwd=cwd or self.models, capture_output=True, text=True,
                           timeout=300, env=dict(os.environ, SHADETREE_VALIDATE="1"))
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertNotIn("validation", r.stderr)
        self.last_stderr, self.last_stdout = r.stderr, r.stdout
        return imagecompare.load_rgba(out)

    def sphere_pixels(self, image, model, light_dir, intensity, material):
        """Rendered and analytic radiance where N.V > 0.5 and the terminator is not near."""
        h, w = image.shape[:2]
        eye, yfov, aspect = camera_of(model)
        k = math.tan(yfov / 2)
        xs = ((np.arange(w) + 0.5) / w * 2 - 1) * k * aspect
        ys = (1 - (np.arange(h) + 0.5) / h * 2) * k
        x, y = np.meshgrid(xs, ys)
        d = np.stack([x, y, -np.ones_like(x)], axis=-1)
        d /= np.linalg.norm(d, axis=-1, keepdims=True)
        b = np.sum(d * eye, axis=-1)
        disc = b * b - (eye @ eye - 1)
        t = -b - np.sqrt(np.maximum(disc, 0))
        n = eye + d * t[..., None]
        v = -d
        l = np.broadcast_to(light_dir / np.linalg.norm(light_dir), n.shape)
        ndv, ndl = np.sum(n * v, axis=-1), np.sum(n * l, axis=-1)
        keep = (disc > 0) & (ndv > 0.5) & ((ndl > 0.2) | (ndl < -0.1))
        expected = gltf_brdf(n, v, l, material[0], material[1], material[2], intensity)
        return image[..., :3][keep], expected[keep], int(keep.sum())

    def test_the_sphere_is_lit_as_gltfs_brdf_says(self):
        model = self.json("sphere.gltf")
        image = self.render("sphere.glb")
        self.assertEqual(image.shape[:2], (480, 640))  # 640 wide, the camera's 4:3
        # The sun travels along its node's -Z: from (-1, 1, 1), 3 lux, onto terracotta.
        got, want, count = self.sphere_pixels(image, model, np.array([-1.0, 1.0, 1.0]), 3.0, ((0.8, 0.3, 0.2), 0.0, 0.5))
        self.assertGreater(count, 20000)
        worst = float(np.max(np.abs(got - want) / (np.abs(want) * BRDF_RTOL + BRDF_ATOL)))
        print(f"\n  sphere: {count} pixels, largest error {worst:.2f} of the tolerance")
        self.assertLessEqual(worst, 1.0)
        # The light's side is the upper left: left stays left, up stays up.
        lum = image[..., :3].sum(axis=-1)
        self.assertGreater(lum[120:240, 160:320].mean(), 2 * lum[240:360, 320:480].mean())

    def test_a_rib_places_the_model_as_it_renders_on_its_own(self):
        # The glTF camera (yfov 0.6 over the height of a 4:3 image: RenderMan's fov over the
        # shorter side is the same angle) and sun, written as RIB; the model through Geometry.
        shutil.copy(os.path.join(self.models, "sphere.glb"), os.path.join(self.dir, "sphere.glb"))
        rib = os.path.join(self.dir, "placed.rib")
        with open(rib, "w") as f:
            f.write(f"""Format 640 480 1
PixelSamples 2 2
Quantize "rgba" 0 0 0 0
Projection "perspective" "fov" [{math.degrees(0.6)}]
Translate 0 0 4
WorldBegin
  LightSource "distantlight" 1 "intensity" [3] "from" [0 0 0] "to" [1 -1 1]
  Geometry "gltf" "string filename" ["sphere.glb"]
WorldEnd
""")
        placed = self.render("placed.rib", cwd=self.dir)
        self.assertIn("sphere.glb: its 1 lights are not used: the RIB's lights light it", self.last_stderr)
        alone = self.render("sphere.glb")
        worst = float(np.abs(placed - alone).max())
        print(f"\n  placed by a RIB against the model alone: largest difference {worst:.2e}")
        self.assertLessEqual(worst, 1e-4)  # float rounding of the same transforms composed otherwise

    def test_a_rib_surface_replaces_the_materials_and_reads_their_values(self):
        # A surface of the RIB's own, whose parameters have gltf_pbr's names: the material's
        # values arrive as constant primitive variables.
        shutil.copy(os.path.join(self.models, "sphere.glb"), os.path.join(self.dir, "sphere.glb"))
        with open(os.path.join(self.dir, "readmaterial.sl"), "w") as f:
            f.write("surface readmaterial(color baseColorFactor = 0; float roughnessFactor = 0;) "
                    "{ Oi = 1; Ci = baseColorFactor * roughnessFactor; }\n")
        with open(os.path.join(self.dir, "replaced.rib"), "w") as f:
            f.write(f"""Format 160 120 1
Quantize "rgba" 0 0 0 0
Projection "perspective" "fov" [{math.degrees(0.6)}]
Translate 0 0 4
WorldBegin
  Surface "readmaterial"
  Geometry "gltf" "string filename" ["sphere.glb"]
WorldEnd
""")
        image = self.render("replaced.rib", cwd=self.dir)
        np.testing.assert_allclose(image[60, 80, :3], np.array([0.8, 0.3, 0.2]) * 0.5, atol=1e-6)

    def test_metal_roughness_grid(self):
        model = self.json("metal_rough_grid.gltf")
        image = self.render("metal_rough_grid.gltf")
        h, w = image.shape[:2]
        centre = {}
        for node in model["nodes"]:
            if "mesh" in node:
                pbr = model["materials"][model["meshes"][node["mesh"]]["primitives"][0]["material"]]["pbrMetallicRoughness"]
                x, y = project(model, node["translation"], w, h)
                centre[(pbr["metallicFactor"], pbr["roughnessFactor"])] = image[int(y), int(x), :3].sum()
        self.assertEqual(len(centre), 25)
        # At the roughest row the centre is mostly diffuse, which metal has none of: it darkens
        # as metallic grows.
        rough = max(r for _, r in centre)
        row = [centre[(m, rough)] for m in sorted({m for m, _ in centre})]
        print(f"\n  roughness {rough}: centre brightness by metallic {np.round(row, 3)}")
        self.assertTrue(all(a > b for a, b in zip(row, row[1:])), row)

    def test_point_and_spot_lights_are_photometric(self):
        # The sun replaced: a light 2 m in front of the sphere's nearest point, pointing at it.
        def with_light(light):
            def edit(m):
                m["extensions"]["KHR_lights_punctual"]["lights"] = [light]
                m["nodes"][2] = {"name": "lamp", "translation": [0, 0, 3], "extensions": {"KHR_lights_punctual": {"light": 0}}}
            return edit
        material = ((0.8, 0.3, 0.2), 0.0, 0.5)
        point = self.render(self.variant("sphere.gltf", with_light({"type": "point", "intensity": 20.0})))
        # The centre pixel: N = V = L = +Z, the light 2 m away: 20 cd / 4 m^2 = 5 lux.
        centre = point[240, 320, :3]
        n = np.array([[0.0, 0.0, 1.0]])
        want = gltf_brdf(n, n, n, *material, 20.0 / 4.0)[0]
        print(f"\n  point light at the centre: {centre} against {want}")
        np.testing.assert_allclose(centre, want, rtol=0.02)
        spot = self.render(self.variant("sphere.gltf", with_light(
            {"type": "spot", "intensity": 20.0, "spot": {"innerConeAngle": 0.15, "outerConeAngle": 0.25}})))
        # Inside the inner cone as the point light; outside the outer cone unlit (a point 0.6 m
        # off the axis is 0.29 rad from it at the lamp).
        np.testing.assert_allclose(spot[240, 320, :3], want, rtol=0.02)
        _, yfov, aspect = camera_of(self.json("sphere.gltf"))
        x, y = project(self.json("sphere.gltf"), [0.6, 0, math.sqrt(1 - 0.36)], 640, 480)
        self.assertGreater(point[int(y), int(x), :3].sum(), 0.02)
        self.assertLess(spot[int(y), int(x), :3].sum(), 1e-6)

    def test_portrait_and_landscape_cameras(self):
        for name, size in (("portrait_camera.gltf", (640, 480)), ("landscape_camera.gltf", (427, 640))):
            with self.subTest(name):
                model = self.json(name)
                image = self.render(name)
                self.assertEqual(image.shape[:2], size)
                h, w = size
                for node, channel in (("red_cube", 0), ("blue_sphere", 2)):
                    centre = next(n["translation"] for n in model["nodes"] if n.get("name") == node)
                    x, y = project(model, centre, w, h)
                    mask = image[..., channel] > 1.5 * np.maximum(image[..., 1], image[..., 2 - channel])
                    ys, xs = np.nonzero(mask)
                    print(f"\n  {name} {node}: seen at ({xs.mean():.1f}, {ys.mean():.1f}), projected ({x:.1f}, {y:.1f})")
                    # The shading shifts the lit part's centroid a little off the centre.
                    self.assertLess(math.hypot(xs.mean() - x, ys.mean() - y), 0.03 * w)

    def test_the_node_hierarchy_places_each_mesh(self):
        model = self.json("hierarchy.gltf")
        image = self.render("hierarchy.gltf")
        h, w = image.shape[:2]
        colours = {m["name"]: np.array(m["pbrMetallicRoughness"]["baseColorFactor"][:3]) for m in model["materials"]}
        for node, centre in make_gltf.hierarchy_world_positions().items():
            if node not in colours:
                continue
            x, y = project(model, centre, w, h)
            seen = image[int(y), int(x), :3]
            print(f"\n  {node}: at ({x:.0f}, {y:.0f}) {seen}, its colour {colours[node]}")
            self.assertEqual(int(np.argmax(seen)), int(np.argmax(colours[node])), node)
            self.assertGreater(seen.max(), 0.02, node)
        # The strip, the fan and the unindexed tetrahedron: each drawn, in its material's hue.
        rgb = image[..., :3]
        hue = rgb / np.maximum(rgb.sum(axis=-1, keepdims=True), 1e-6)
        for name in ("strip", "fan", "tetrahedron"):
            want = colours[name] / colours[name].sum()
            count = int(((np.abs(hue - want).max(axis=-1) < 0.03) & (rgb.sum(axis=-1) > 0.05)).sum())
            print(f"  {name}: {count} pixels of its hue")
            self.assertGreater(count, 300, name)

    def test_alpha_mask_blend_and_sides(self):
        def only(names):
            return lambda m: m["scenes"][0].update(nodes=[i for i, n in enumerate(m["nodes"]) if n.get("name") in names])
        keep = {"backdrop", "camera", "sun"}
        full = self.render("alpha.gltf")
        behind = self.render(self.variant("alpha.gltf", only(keep)))
        mask = self.render(self.variant("alpha.gltf", only(keep | {"mask"})), "--stats")
        # MASK is a cutout (gltf_pbr_mask): cut in the depth pre-pass, drawn with the opaque surfaces.
        self.assertIn("depth layers: 1\n", self.last_stdout)
        opaque_blend = self.render(self.variant("alpha.gltf", lambda m: (
            only(keep | {"blend"})(m), m["materials"][2].update(alphaMode="OPAQUE"))))
        one_sided = self.render(self.variant("alpha.gltf", lambda m: (
            only(keep | {"mask"})(m), m["materials"][1].update(doubleSided=False))))
        model = self.json("alpha.gltf")
        h, w = full.shape[:2]
        # The mask quad (seen from behind): centre -0.4, 0; its hole a circle in the middle.
        hx, hy = project(model, [-0.4, 0, 0], w, h)
        ex, ey = project(model, [-0.4 - 0.5, 0.5, 0], w, h)  # near its corner, outside the hole
        hole, edge = (int(hy), int(hx)), (int(ey), int(ex))
        np.testing.assert_allclose(mask[hole], behind[hole], atol=1e-5)  # the backdrop through the hole
        self.assertGreater(mask[edge][1], 1.5 * max(mask[edge][0], mask[edge][2]))  # green, facing away
        np.testing.assert_allclose(one_sided[edge], behind[edge], atol=1e-5)  # single-sided: culled
        # The blend quad alone over the backdrop (right of the mask): 0.4 of it, 0.6 of what is behind.
        bx, by = project(model, [0.4 + 0.45, -0.4, 0.5], w, h)
        b = (int(by), int(bx))
        red = opaque_blend[b][:3] * 0.4  # its premultiplied colour at alpha 0.4
        np.testing.assert_allclose(full[b][:3], red + 0.6 * behind[b][:3], rtol=0.02, atol=2e-3)
        self.assertGreater(full[b][0], behind[b][0])

    def test_srgb_textures_are_decoded_to_linear(self):
        # Only emission, from the base colour's checker (an sRGB PNG): the pixels are its texels
        # made linear. The lights at 0: emission alone.
        def edit(m):
            for light in m["extensions"]["KHR_lights_punctual"]["lights"]:
                light["intensity"] = 0.0
            mat = m["materials"][0]
            mat["emissiveTexture"] = {"index": mat["pbrMetallicRoughness"]["baseColorTexture"]["index"]}
            mat["emissiveFactor"] = [1, 1, 1]
            mat.pop("occlusionTexture", None)
            mat["pbrMetallicRoughness"] = {"baseColorFactor": [0, 0, 0, 1], "metallicFactor": 1, "roughnessFactor": 1}
        image = self.render(self.variant("textured_quad.gltf", edit))
        texels = imagecompare.load_rgba(os.path.join(self.models, "quad_basecolor.png"))[..., :3]
        colours = {tuple(np.round(c, 4)) for c in texels.reshape(-1, 3)}
        self.assertEqual(len(colours), 2)
        seen = image[..., :3].reshape(-1, 3)
        seen = seen[seen.sum(axis=1) > 1e-3]
        for c in colours:
            want = srgb_to_linear(c)
            near = np.abs(seen - want).max(axis=1) < 2e-3
            print(f"\n  sRGB {np.round(c, 3)}: linear {np.round(want, 4)}, {int(near.sum())} pixels that value")
            self.assertGreater(int(near.sum()), 5000)
            self.assertGreater(float(np.abs(np.array(c) - want).max()), 0.05)  # decoding matters for it

    def test_normal_maps_with_the_files_tangents_and_made_ones(self):
        given = self.render("textured_quad.gltf")
        made = self.render("textured_quad_notangent.gltf")
        self.assertIn("no TANGENT: tangents made from TEXCOORD_0", self.last_stderr)
        flat = self.render(self.variant("textured_quad.gltf", lambda m: m["materials"][0].pop("normalTexture")))
        bumps = float(np.abs(given - flat)[..., :3].mean())
        tangents = float(np.abs(given - made)[..., :3].mean())
        print(f"\n  normal map's effect {bumps:.4f} mean; made tangents against the file's {tangents:.5f} mean")
        # The quad's tangents are the same wherever they come from: a flat quad's per-vertex
        # tangents are exact. The map's effect is two orders larger.
        self.assertGreater(bumps, 0.01)
        self.assertLess(tangents, bumps / 100)

    def test_a_model_without_lights_gets_a_default_light(self):
        def edit(m):
            m.pop("extensions")
            m.pop("extensionsUsed", None)
            m["nodes"] = [n for n in m["nodes"] if "extensions" not in n]
            m["scenes"][0]["nodes"] = list(range(len(m["nodes"])))
        image = self.render(self.variant("sphere.gltf", edit))
        self.assertIn("the model has no lights (KHR_lights_punctual): a default distant light", self.last_stderr)
        self.assertGreater(float(image[240, 320, :3].sum()), 0.05)

    def test_a_model_without_a_camera_is_framed(self):
        def edit(m):
            m["nodes"] = [n for n in m["nodes"] if "camera" not in n]
            m["scenes"][0]["nodes"] = list(range(len(m["nodes"])))
        image = self.render(self.variant("metal_rough_grid.gltf", edit))
        seen = image[..., 3] > 0.5
        ys, xs = np.nonzero(seen)
        # The grid's 5 x 5 spheres, all in view and the frame's edges clear.
        self.assertFalse(seen[0].any() or seen[-1].any() or seen[:, 0].any() or seen[:, -1].any())
        self.assertGreater(xs.max() - xs.min(), image.shape[1] * 0.4)


if __name__ == "__main__":
    tool_tests.run(sys.modules[__name__], ["slrender"])
