"""shaders/gltf_pbr.sl against glTF 2.0's metallic-roughness BRDF (glTF 2.0
specification, appendix B), evaluated here in float64. The scene is a unit
sphere under one distantlight (and at times an ambientlight), seen by a
perspective camera with one sample a pixel, a 1-pixel box filter and constant
shading interpolation, so each pixel is one shading point at its centre.

    gltf_pbr_test.py --slrender build/bin/slrender --shared ../shared

Each lit image is compared twice:
- At the renderer's own N and P (written by the same render as output
  variables), over every pixel the sphere covers: this checks the shader's
  arithmetic alone. Tolerance 1e-4 relative + 1e-5: float32 against float64
  (measured: at most 4e-5 relative, at the metal's and the rim light's
  highlights).
- At the exact sphere: each pixel's N and V from the pixel centre's ray
  against the sphere, at four named pixels (centre, highlight peak, nearest
  the terminator, off-centre) and over every pixel where N.V > 0.5 (two or
  more pixels inside the silhouette) and N.L > 0.2 or < -0.1 (away from the
  terminator). Tolerance 4 % relative + 1e-3: the renderer shades the
  tessellated sphere (P on its chords, N interpolated between the vertices'
  exact normals; the mesh is within 0.2 pixels of the surface), whose N is
  off the exact one by 0.13 degrees on average and by a few tenths inside
  that region. That is well under 1 % of a rough lobe but up to 3.5 % on
  the flanks of the sharper highlights (measured: metal, roughness 0.35,
  2.4 %; rim-lit dielectric 3.5 %; the textured one 2.7 %; the others under
  1 %). The absolute part is for pixels near black.
Flat colours (emissive, the alpha modes) must match to 1e-6 where N.V > 0.2.
"""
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

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
import tool_tests  # noqa: E402

ARGS = None

OWN_RTOL, OWN_ATOL = 1e-4, 1e-5
RTOL, ATOL = 0.04, 1e-3
FLAT_TOL = 1e-6
SIZE = 128
FOV = 30.0
DISTANCE = 5.0  # the sphere's centre, on the camera's +z axis; radius 1

SCENE = """{header}
Format {size} {size} 1
PixelSamples 1 1
PixelFilter "box" 1 1
ShadingRate 1
ShadingInterpolation "constant"
Quantize "rgba" 0 0 0 0
{displays}
Projection "perspective" "fov" [{fov}]
Translate 0 0 {distance}
WorldBegin
{lights}
  Sides {sides}
  Color [{cs}]
  Surface "gltf_pbr" {params}
  Sphere 1 -1 1 360 {primvars}
WorldEnd
"""

# Textures: (name, the value the material should read, the value in the left half of the
# "_halves" variant, which TexCoord 1 at s1 = 0.75 must not read).
NORMAL_TS = np.array([0.4, -0.2, 1.0]) / np.linalg.norm([0.4, -0.2, 1.0])
TEXTURES = {
    "base": ((0.5, 0.25, 1.0, 0.6), (1.0, 1.0, 0.0, 1.0)),
    "mr": ((0.0, 0.5, 1.0), (0.0, 1.0, 0.0)),          # G roughness, B metallic
    "occlusion": ((0.5, 0.0, 0.0), (1.0, 1.0, 1.0)),   # R
    "emissive": ((1.0, 0.5, 0.25), (0.0, 1.0, 1.0)),
    "normal": (tuple(NORMAL_TS * 0.5 + 0.5), (1.0, 0.5, 0.5)),
}


def normalize(v):
    with np.errstate(invalid="ignore", divide="ignore"):  # background pixels: zero vectors
        return v / np.linalg.norm(v, axis=-1, keepdims=True)


def dot(a, b):
    return np.sum(a * b, axis=-1, keepdims=True)


def vec(v):
    return " ".join(str(float(x)) for x in v)


def sphere_geometry():
    """Per pixel: the hit (mask), N and V at the exact sphere through the pixel centre, in camera
    space (left-handed, +y up, looking down +z; raster y down)."""
    k = math.tan(math.radians(FOV) / 2)
    c = (np.arange(SIZE) + 0.5) / SIZE * 2 - 1
    x, y = np.meshgrid(c * k, -c * k)
    d = normalize(np.stack([x, y, np.ones_like(x)], axis=-1))
    centre = np.array([0.0, 0.0, DISTANCE])
    b = dot(d, centre)[..., 0]
    disc = b * b - (DISTANCE * DISTANCE - 1)
    hit = disc > 0
    t = b - np.sqrt(np.maximum(disc, 0))
    p = d * t[..., None]
    n = normalize(p - centre)
    return hit, n, -d


def gltf_brdf(n, v, l, base, metallic, roughness, light):
    """Radiance of a distant light reflected toward v: appendix B of the glTF 2.0 specification."""
    base = np.asarray(base, dtype=np.float64)
    a = max(roughness, 0.03) ** 2
    a2 = a * a
    h = normalize(l + v)
    ndl = np.clip(dot(n, l), 0, 1)
    ndv = np.clip(dot(n, v), 0, 1)
    ndh = np.clip(dot(n, h), 0, 1)
    vdh = np.clip(dot(v, h), 0, 1)
    c_diff = base * (1 - metallic)
    f0 = 0.04 * (1 - metallic) + base * metallic
    f = f0 + (1 - f0) * (1 - vdh) ** 5
    d = a2 / (math.pi * (ndh * ndh * (a2 - 1) + 1) ** 2)
    with np.errstate(invalid="ignore", divide="ignore"):
        vis = 0.5 / (ndl * np.sqrt(ndv * ndv * (1 - a2) + a2) + ndv * np.sqrt(ndl * ndl * (1 - a2) + a2))
        return np.where(ndl > 0, ((1 - f) * c_diff / math.pi + f * d * vis) * light * ndl, 0.0)


def rib_params(params):
    out = []
    for name, value in params.items():
        if isinstance(value, str):
            out.append(f'"string {name}" ["{value}"]')
        elif isinstance(value, (list, tuple)):
            out.append(f'"color {name}" [{vec(value)}]')
        else:
            out.append(f'"float {name}" [{value}]')
    return " ".join(out)


class GltfPbr(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.mkdtemp(prefix="gltf_pbr_")
        cls.geometry = sphere_geometry()
        # Float TIFFs, the left half of each "_halves" one its second value (8x8, checks 4 wide).
        for name, (value, left) in TEXTURES.items():
            nc = len(value)
            for file, spec in ((name, f"constant:color={','.join(map(str, value))}"),
                               (name + "_halves", f"checker:width=4:height=8:color1={','.join(map(str, left))}"
                                                  f":color2={','.join(map(str, value))}")):
                subprocess.run(["oiiotool", "--pattern", spec, "8x8", str(nc), "-d", "float", "-o",
                                os.path.join(cls.dir, file + ".tif")], check=True, capture_output=True)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir, ignore_errors=True)

    def render(self, name, params, lights="", sides=2, aovs=False, cs=(1, 1, 1), primvars="", header=""):
        """The image, and with aovs the renderer's own N and P at each pixel (output variables)."""
        displays = f'Display "{name}.exr" "exr" "rgba"'
        if aovs:
            displays += f'\nDisplay "+{name}_N.exr" "exr" "normal N"\nDisplay "+{name}_P.exr" "exr" "point P"'
        rib = SCENE.format(header=header, size=SIZE, displays=displays, fov=FOV, distance=DISTANCE, lights=lights,
                           sides=sides, cs=vec(cs), params=rib_params(params), primvars=primvars)
        with open(os.path.join(self.dir, name + ".rib"), "w") as f:
            f.write(rib)
        env = dict(os.environ, SHADETREE_VALIDATE="1")
        r = subprocess.run([ARGS.slrender, name + ".rib"], cwd=self.dir, env=env, capture_output=True, text=True,
                           timeout=300)
        self.assertEqual(r.returncode, 0, f"{name}: slrender failed:\n{r.stderr}")
        self.assertNotIn("validation", r.stderr, f"{name}: validation messages:\n{r.stderr}")
        self.assertNotIn("warning", r.stderr, f"{name}:\n{r.stderr}")
        image = imagecompare.load_rgba(os.path.join(self.dir, name + ".exr"))
        if not aovs:
            return image
        n, p = (imagecompare.load_rgba(os.path.join(self.dir, f"{name}_{v}.exr"))[..., :3] for v in "NP")
        return image, n, p

    def interior(self, n_dot_v):
        hit, n, v = self.geometry
        return hit & (dot(n, v)[..., 0] > n_dot_v)

    def assert_within(self, label, got, expected, keep, rtol, atol):
        err = np.abs(got - expected)
        bad = (keep[..., None] & (err > rtol * expected + atol)).any(axis=-1)
        rel = np.where(expected > 0.01, err / np.maximum(expected, 1e-12), 0)
        print(f"    {label}: {int(keep.sum())} pixels, largest error {err[keep].max():.2e}, "
              f"largest relative error {rel[keep].max():.2e} (where > 0.01)")
        if bad.any():
            y, x = np.argwhere(bad)[0]
            self.fail(f"{label}: {int(bad.sum())} pixels outside the tolerance, the first (x, y) = ({x}, {y}): "
                      f"rendered {got[y, x]}, expected {expected[y, x]}")

    def check_lit(self, name, params, to_light, intensity, ambient=0.0, cs=(1, 1, 1), primvars="", header="",
                  **material):
        """The rendered colours against the BRDF, at the renderer's own N and P and at the exact
        sphere. material overrides what the factors alone give: base, metallic, roughness,
        occlusion, emissive, and normal (the tangent-space normal, scaled) with tangent (T, B)."""
        m = {"base": np.asarray(params.get("baseColorFactor", (1, 1, 1)), dtype=np.float64) * cs,
             "metallic": params.get("metallicFactor", 1.0), "roughness": params.get("roughnessFactor", 1.0),
             "occlusion": 1.0, "emissive": np.asarray(params.get("emissiveFactor", (0, 0, 0)), dtype=np.float64)}
        m.update(material)
        l = normalize(np.asarray(to_light, dtype=np.float64))
        lights = f'  LightSource "distantlight" 1 "intensity" [{intensity}] "from" [{vec(to_light)}] "to" [0 0 0]'
        if ambient:
            lights += f'\n  LightSource "ambientlight" 2 "intensity" [{ambient}]'
        image, own_n, own_p = self.render(name, params, lights, aovs=True, cs=cs, primvars=primvars, header=header)
        got = image[..., :3]
        print(f"\n  {name}:")

        def shade(n, v):
            if "normal" in m:
                t, b = (np.asarray(x, dtype=np.float64) for x in m["tangent"])
                k = m["normal"]
                n = normalize(normalize(t) * k[0] + normalize(b) * k[1] + n * k[2])
            c = gltf_brdf(n, v, l, m["base"], m["metallic"], m["roughness"], intensity)
            return c + ambient * m["base"] * (1 - m["metallic"]) * m["occlusion"] + m["emissive"], n

        covered = image[..., 3] > 0.5
        own, _ = shade(normalize(own_n), -normalize(own_p))
        self.assert_within("at the renderer's N and P", got, own, covered, OWN_RTOL, OWN_ATOL)

        hit, n, v = self.geometry
        expected, ns = shade(n, v)
        ndl = dot(ns, l)[..., 0]
        keep = self.interior(0.5) & ((ndl > 0.2) | (ndl < -0.1))
        self.assert_within("at the exact sphere", got, expected, keep, RTOL, ATOL)

        # Named pixels: the centre, the peak of the highlight, the lit one nearest the terminator, one off-centre.
        spec = np.where(keep, dot(ns, normalize(l + v))[..., 0], -2)
        near_term = np.where(keep & (ndl > 0), -ndl, -2)
        picks = {
            "centre": (SIZE // 2, SIZE // 2),
            "highlight": np.unravel_index(np.argmax(spec), spec.shape),
            "terminator": np.unravel_index(np.argmax(near_term), near_term.shape),
            "off-centre": (int(SIZE * 0.42), int(SIZE * 0.61)),
        }
        for label, (y, x) in picks.items():
            self.assertTrue(self.interior(0.3)[y, x], f"{name}: {label} pixel ({x}, {y}) is not inside the sphere")
            e, g = expected[y, x], got[y, x]
            print(f"    {label:10s} ({x:3d}, {y:3d}) N.L {ndl[y, x]:+.3f}: rendered {np.round(g, 5)} "
                  f"expected {np.round(e, 5)}")
            np.testing.assert_allclose(g, e, rtol=RTOL, atol=ATOL, err_msg=f"{name}: {label} pixel ({x}, {y})")
        np.testing.assert_array_equal(image[..., 3][covered], 1.0)  # opaque
        return image

    def test_rough_dielectric(self):
        # Light from the upper left in front.
        self.check_lit("dielectric", {"baseColorFactor": (0.8, 0.3, 0.2), "metallicFactor": 0.0,
                                      "roughnessFactor": 0.7}, (-1, 1, -1), 3.0)

    def test_dielectric_rim_light(self):
        # Light from the side and behind: V.H is about 0.45, so Schlick's Fresnel term doubles F.
        self.check_lit("rim", {"baseColorFactor": (0.2, 0.5, 0.8), "metallicFactor": 0.0,
                               "roughnessFactor": 0.5}, (1, 0.3, 0.8), 4.0)

    def test_smooth_metal(self):
        self.check_lit("metal", {"baseColorFactor": (0.95, 0.64, 0.54), "metallicFactor": 1.0,
                                 "roughnessFactor": 0.35}, (-1, 1, -1), 2.0)

    def test_half_metallic_with_vertex_colour_and_ambient(self):
        # Cs (COLOR_0's rgb) multiplies baseColorFactor; ambient() lights c_diff, with no 1/PI.
        self.check_lit("half_metal", {"baseColorFactor": (0.3, 0.8, 0.4), "metallicFactor": 0.5,
                                      "roughnessFactor": 0.5}, (1.5, 0.5, -1), 2.5, ambient=0.2,
                       cs=(1.0, 0.5, 0.8))

    def test_one_lux_on_white_gives_one_over_pi(self):
        # glTF's photometric units: 1 lux head-on on a white Lambertian is radiance 1/PI; here the
        # material's diffuse is (1 - F) / PI, with F = 0.04 head-on.
        image = self.check_lit("lux", {"metallicFactor": 0.0, "roughnessFactor": 1.0}, (0, 0, -1), 1.0)
        y = x = SIZE // 2
        # At the centre H = N = V = L: D = 1/PI, Vis = 1/4.
        self.assertAlmostEqual(float(image[y, x, 0]), (0.96 + 0.04 / 4) / math.pi, delta=0.002)

    def textured(self, name, texcoord):
        """Every texture of the material, constant over the sphere (texcoord 0), or read at
        (s1, t1) = (0.75, 0.5), in the right half of the "_halves" textures (texcoord 1)."""
        suffix = "_halves" if texcoord else ""
        header = "\n".join(f'MakeTexture "{t}{suffix}.tif" "{t}{suffix}.tex" "periodic" "periodic" "box" 1 1'
                           for t in TEXTURES)
        params = {"baseColorFactor": (0.9, 0.8, 0.7), "metallicFactor": 0.6, "roughnessFactor": 0.8,
                  "occlusionStrength": 0.8, "emissiveFactor": (0.1, 0.2, 0.4), "normalScale": 0.5}
        for t, p in (("base", "baseColor"), ("mr", "metallicRoughness"), ("occlusion", "occlusion"),
                     ("emissive", "emissive"), ("normal", "normal")):
            params[p + "Texture"] = f"{t}{suffix}.tex"
            params[p + "TexCoord"] = texcoord
        # A constant tangent frame, B opposite to N x T: the shader must take it as given.
        tangent, bitangent = (1.0, 0.0, 0.0), (0.0, 1.0, 0.0)
        primvars = (f'"varying vector gltfTangent" [{" ".join([vec(tangent)] * 4)}] '
                    f'"varying vector gltfBitangent" [{" ".join([vec(bitangent)] * 4)}]')
        if texcoord:
            primvars += ' "varying float s1" [0.75 0.75 0.75 0.75] "varying float t1" [0.5 0.5 0.5 0.5]'
        self.check_lit(name, params, (-1, 1, -1), 3.0, ambient=0.2, primvars=primvars, header=header,
                       base=np.array([0.9, 0.8, 0.7]) * TEXTURES["base"][0][:3],
                       metallic=0.6 * 1.0, roughness=0.8 * 0.5, occlusion=1 + 0.8 * (0.5 - 1),
                       emissive=np.array([0.1, 0.2, 0.4]) * TEXTURES["emissive"][0],
                       normal=NORMAL_TS * np.array([0.5, 0.5, 1.0]), tangent=(tangent, bitangent))

    def test_textures(self):
        self.textured("textures", 0)

    def test_textures_on_texcoord_1(self):
        self.textured("texcoord1", 1)

    def assert_flat(self, label, image, rgba, tol):
        """Every pixel well inside the sphere is rgba, and nothing is drawn outside it."""
        # Inside N.V > 0.2 only: at a few silhouette pixels a ray meets the tessellated sphere
        # twice even with Sides 1 (two layers of a transparent one: the same with "constant").
        inside = self.interior(0.2)
        rgba = np.asarray(rgba, dtype=np.float64)
        err = np.abs(image[inside] - rgba).max()
        print(f"    {label}: {int(inside.sum())} pixels, largest error {err:.2e}")
        self.assertLessEqual(err, tol, label)
        self.assertEqual(float(np.abs(image[~self.geometry[0]]).max()), 0.0, label)

    def test_emissive_only(self):
        # No lights: the sphere is its emissive colour exactly.
        print()
        image = self.render("emissive", {"baseColorFactor": (0, 0, 0), "emissiveFactor": (0.2, 0.4, 0.6)})
        self.assert_flat("emissive", image, (0.2, 0.4, 0.6, 1.0), FLAT_TOL)

    def test_alpha_modes(self):
        print()
        emissive = {"baseColorFactor": (0, 0, 0), "emissiveFactor": (0.2, 0.4, 0.6), "baseColorAlpha": 0.4}
        c = np.array([0.2, 0.4, 0.6, 1.0])
        image = self.render("mask_cut", dict(emissive, alphaMode=1, alphaCutoff=0.5))
        self.assertEqual(float(np.abs(image).max()), 0.0, "MASK below the cutoff draws nothing")
        self.assert_flat("MASK, cutoff 0.5 over alpha 0.4", image, 0 * c, 0.0)
        self.assert_flat("MASK, cutoff 0.3 under alpha 0.4",
                         self.render("mask_kept", dict(emissive, alphaMode=1, alphaCutoff=0.3)), c, FLAT_TOL)
        self.assert_flat("OPAQUE, alpha 0.4", self.render("opaque", dict(emissive, alphaMode=0)), c, FLAT_TOL)
        # BLEND: alpha 0.4, the colour premultiplied by it.
        self.assert_flat("BLEND alpha 0.4, Sides 1",
                         self.render("blend", dict(emissive, alphaMode=2), sides=1), 0.4 * c, FLAT_TOL)
        # Two-sided, the back half shows through the front: 1 - 0.6^2.
        self.assert_flat("BLEND alpha 0.4, Sides 2",
                         self.render("blend2", dict(emissive, alphaMode=2), sides=2), 0.64 * c, FLAT_TOL)
        # COLOR_0's alpha multiplies baseColorAlpha.
        self.assert_flat("BLEND alpha 0.4, vertexAlpha 0.5",
                         self.render("blend_vertex", dict(emissive, alphaMode=2), sides=1,
                                     primvars='"varying float vertexAlpha" [0.5 0.5 0.5 0.5]'), 0.2 * c, FLAT_TOL)
        self.assert_flat("MASK cutoff 0.3, alpha 0.4, vertexAlpha 0.5",
                         self.render("mask_vertex", dict(emissive, alphaMode=1, alphaCutoff=0.3),
                                     primvars='"varying float vertexAlpha" [0.5 0.5 0.5 0.5]'), 0 * c, 0.0)
        # The base colour texture's alpha (channel 3) multiplies too: 0.4 * 0.6.
        self.assert_flat("BLEND alpha 0.4, texture alpha 0.6",
                         self.render("blend_texture", dict(emissive, alphaMode=2, baseColorTexture="base.tex"),
                                     sides=1, header='MakeTexture "base.tif" "base.tex" "periodic" "periodic" '
                                                     '"box" 1 1'),
                         0.24 * c, FLAT_TOL)


if __name__ == "__main__":
    tool_tests.run(sys.modules[__name__], ['slrender'])
