"""Where methods stop holding (docs/stability.md): sweeps toward each failure
that assert no NaN or infinity in any pixel, the error bounded where the
method should hold, and how it fails past the point where it stops: camera
distance, roughness, normalize(0), screen-space derivatives toward grazing and
at a silhouette, displacement frequency against the shading rate, dicing near
the eye, sphere poles and a degenerate patch, shared shading at edges,
shadow-map bias and resolution, noise at large arguments, refract past total
internal reflection, pow, exp, log and sqrt at their edges, and tile borders.

Each sweep is a function of a Renderer that returns its figures (the swept
values and what was measured), so bench/stability_charts draws the same
sweeps the tests assert on. Scenes are small (at most 128x128 pixels) and each
sweep's frames go in one RIB, one slrender process. Past the math functions'
edges, pixels hold float's largest for an infinite colour and 0 for a NaN.

    stability_test.py --slrender build/bin/slrender --shared ../shared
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

SAME = 1e-5  # float32 rounding of the same image's shading, at any scale where it holds


class Renderer:
    """slrender on RIB text, in a folder of its own (shaders are written there and found on
    the search path), under the Vulkan validation layer."""

    def __init__(self, slrender, folder):
        self.slrender = slrender
        self.folder = folder
        self.scenes = 0

    def shader(self, name, source):
        with open(os.path.join(self.folder, name + ".sl"), "w") as f:
            f.write(source)

    def render(self, rib, outputs):
        """Runs the RIB text and returns the RGBA images of `outputs` (file names it writes)."""
        self.scenes += 1
        name = f"scene{self.scenes}.rib"
        with open(os.path.join(self.folder, name), "w") as f:
            f.write('Option "searchpath" "string shader" [".:&"]\n' + rib)
        r = subprocess.run([self.slrender, name], cwd=self.folder, capture_output=True, text=True, timeout=300,
                           env=dict(os.environ, SHADETREE_VALIDATE="1"))
        if r.returncode != 0:
            raise RuntimeError(f"slrender {name} failed:\n{r.stderr}")
        return imagecompare.load_rgba_many([os.path.join(self.folder, o) for o in outputs])

    def frames(self, bodies, prefix):
        """One frame per body (its options and world), each written to PREFIX_i.exr."""
        outputs = [f"{prefix}_{i}.exr" for i in range(len(bodies))]
        return self.render("".join(frame(b, o) for b, o in zip(bodies, outputs)), outputs)


def frame(body, output):
    return f'FrameBegin 1\n  Display "{output}" "exr" "rgba"\n  Quantize "rgba" 0 0 0 0\n{body}FrameEnd\n'


def exact_pixels(width, height):
    """One sample at each pixel's centre and a box filter one pixel wide: each pixel is the
    value of the one point shaded there, which an analytic value can be compared with."""
    return f'  Format {width} {height} 1\n  PixelSamples 1 1\n  PixelFilter "box" 1 1\n'


def finite(images):
    return all(bool(np.isfinite(image).all()) for image in images)


def pixel_rays(width, height, fov):
    """Camera-space directions (z = 1) through each pixel's centre, and their steps per pixel
    across and down: RenderMan's fov spans the shorter side of the screen."""
    tan = math.tan(math.radians(fov) / 2)
    scale = 2 * tan / min(width, height)
    j, i = np.mgrid[0:height, 0:width] + 0.5
    rays = np.stack([(i - width / 2) * scale, (height / 2 - j) * scale, np.ones_like(i)], axis=-1)
    return rays, np.array([scale, 0, 0]), np.array([0, -scale, 0])


def plane_footprint(rays, step_x, step_y, normal, point):
    """Where each ray meets the plane through `point` with `normal`, and that point's
    derivatives along the pixel steps: the exact perspective map of the plane."""
    c = normal @ point
    along = rays @ normal
    t = c / along
    hit = rays * t[..., None]
    dx = step_x * t[..., None] - rays * (c * (normal @ step_x) / along ** 2)[..., None]
    dy = step_y * t[..., None] - rays * (c * (normal @ step_y) / along ** 2)[..., None]
    return hit, dx, dy


# ---- Camera distance and roughness -------------------------------------------------------

SPHERE = """  PixelSamples 2 2
  Format 96 72 1
  Projection "perspective" "fov" [40]
  Translate 0 0 {distance!r}
  WorldBegin
    LightSource "distantlight" 1 "intensity" [1] "from" [0 0 0] "to" [1 -1 1]
    Surface {surface}
    Sphere {radius!r} -{radius!r} {radius!r} 360
  WorldEnd
"""
DISTANCES = [1e-10, 3e-10, 1e-8, 1e-6, 1e-4, 1e-2, 1e2, 1e4, 1e6, 1e7, 1e8]
DISTANCE_HOLDS = (3e-10, 1e7)
ROUGHNESSES = [0.1, 0.01, 1e-3, 1e-4, 1e-6, 0.0]


def lit_spheres(renderer, cases, prefix):
    """A plastic sphere a quarter of its distance in radius, per (distance, surface)."""
    bodies = [SPHERE.format(distance=d, radius=d * 0.25, surface=s) for d, s in cases]
    return renderer.frames(bodies, prefix)


def camera_distance_sweep(renderer):
    """The same sphere from 1e-10 to 1e8 units away against the one at 1: the largest
    difference in any pixel."""
    surface = '"plastic" "roughness" [0.2]'
    images = lit_spheres(renderer, [(1.0, surface)] + [(d, surface) for d in DISTANCES], "distance")
    worst = [float(np.abs(image - images[0]).max()) for image in images[1:]]
    return {"distance": DISTANCES, "worst": worst, "holds": DISTANCE_HOLDS, "finite": finite(images)}


def roughness_sweep(renderer):
    """plastic's roughness toward 0: the brightest pixel and the largest difference from the
    same sphere with no specular."""
    cases = [(1.0, '"plastic" "Ks" [0]')] + [(1.0, f'"plastic" "roughness" [{r!r}]') for r in ROUGHNESSES]
    images = lit_spheres(renderer, cases, "roughness")
    peaks = [float(image[..., :3].max()) for image in images[1:]]
    gaps = [float(np.abs(image - images[0]).max()) for image in images[1:]]
    return {"roughness": ROUGHNESSES, "peak": peaks, "gap": gaps, "finite": finite(images)}


# ---- Screen-space derivatives ------------------------------------------------------------

# What the shaders read of the derivatives: area(P), and filterwidth(s) as the
# RenderMan Companion's macro writes it.
DERIVATIVES_SHADER = """surface {name}() {{
    Oi = 1;
    Ci = color(area(P), abs(Du(s) * du) + abs(Dv(s) * dv), 0);
}}
"""
TILTS = [0, 30, 60, 75, 85, 88, 89, 89.9]
INCIDENCE_BINS = [0, 30, 45, 60, 70, 75, 80, 85, 88, 89, 90]
DERIVATIVE_WIDTH, DERIVATIVE_HEIGHT, DERIVATIVE_FOV = 96, 72, 40
# The plane's half width, and its top and bottom edges: at grazing its bottom part runs to the
# eye, where it still covers pixel centres.
PLANE_DISTANCE, PLANE_HALF, PLANE_TOP, PLANE_BOTTOM = 5.0, 2.0, 2.0, -5.0
DERIVATIVE_HOLDS = (70, 0.05)  # up to 70 degrees between eye ray and normal, within 5 %


def tilted_plane(tilt):
    """A 4 by 7 rectangle turned `tilt` degrees about x, its left and right halves two
    patches with different surface shaders: a material edge down the middle."""
    def half(left, right, shader):
        corners = f"{left} {PLANE_TOP} 0  {right} {PLANE_TOP} 0  {left} {PLANE_BOTTOM} 0  {right} {PLANE_BOTTOM} 0"
        return f'    Surface "{shader}"\n    Patch "bilinear" "P" [{corners}]\n'
    return (exact_pixels(DERIVATIVE_WIDTH, DERIVATIVE_HEIGHT)
            + f'  Projection "perspective" "fov" [{DERIVATIVE_FOV}]\n  WorldBegin\n'
            f'    Translate 0 0 {PLANE_DISTANCE}\n    Rotate {tilt} 1 0 0\n'
            + half(-PLANE_HALF, 0, "widths_left") + half(0, PLANE_HALF, "widths_right") + '  WorldEnd\n')


def plane_widths(tilt):
    """The analytic area(P) and filterwidth(s) at each pixel's centre of the tilted plane,
    and the angle there between the eye ray and the plane's normal. du and dv are the
    renderer's: |du/dx| + |du/dy| over one pixel (one sample, ShadingRate 1)."""
    a = math.radians(tilt)
    across = np.array([1.0, 0, 0]) * PLANE_HALF             # dP/du of each half
    down = (PLANE_BOTTOM - PLANE_TOP) * np.array([0, math.cos(a), math.sin(a)])  # dP/dv: Rotate turns +y toward +z
    normal = np.array([0, -math.sin(a), math.cos(a)])
    rays, sx, sy = pixel_rays(DERIVATIVE_WIDTH, DERIVATIVE_HEIGHT, DERIVATIVE_FOV)
    hit, dx, dy = plane_footprint(rays, sx, sy, normal, np.array([0, 0, PLANE_DISTANCE]))
    du = (np.abs(dx @ across) + np.abs(dy @ across)) / (across @ across)
    dv = (np.abs(dx @ down) + np.abs(dy @ down)) / (down @ down)
    area = np.linalg.norm(np.cross(across, down)) * du * dv
    cosine = np.abs(rays @ normal) / np.linalg.norm(rays, axis=-1)
    incidence = np.degrees(np.arccos(np.clip(cosine, 0, 1)))
    seam = np.abs(hit[..., 0]) < np.abs(dx[..., 0]) * 1.5  # pixels whose quad may reach over the edge
    return area, du, incidence, seam


def derivatives_sweep(renderer):
    """area(P) and filterwidth(s) of a plane tilted from facing the eye to 89.9 degrees,
    against their analytic values: the largest relative error in each band of the angle
    between eye ray and normal, over all tilts; the same at the material edge."""
    for side in ("left", "right"):
        renderer.shader("widths_" + side, DERIVATIVES_SHADER.format(name="widths_" + side))
    images = renderer.frames([tilted_plane(t) for t in TILTS], "tilt")
    bands = len(INCIDENCE_BINS) - 1
    area_error, width_error, seam_error, seam_pixels = [0.0] * bands, [0.0] * bands, 0.0, 0
    pixels = [0] * bands
    for tilt, image in zip(TILTS, images):
        area, du, incidence, seam = plane_widths(tilt)
        covered = image[..., 3] == 1
        rel_area = np.abs(image[..., 0] / area - 1)
        rel_width = np.abs(image[..., 1] / du - 1)
        band = np.clip(np.digitize(incidence, INCIDENCE_BINS) - 1, 0, bands - 1)
        for b in range(bands):
            inside = covered & (band == b)
            if inside.any():
                pixels[b] += int(inside.sum())
                area_error[b] = max(area_error[b], float(rel_area[inside].max()))
                width_error[b] = max(width_error[b], float(rel_width[inside].max()))
        near_edge = covered & seam & (incidence < DERIVATIVE_HOLDS[0])
        if near_edge.any():
            seam_pixels += int(near_edge.sum())
            seam_error = max(seam_error, float(rel_area[near_edge].max()))
    return {"bins": INCIDENCE_BINS, "pixels": pixels, "area_error": area_error, "width_error": width_error,
            "seam_error": seam_error, "seam_pixels": seam_pixels, "holds": DERIVATIVE_HOLDS, "finite": finite(images)}


SILHOUETTE_DISTANCE = 5.0
SILHOUETTE_LATITUDE = 45  # degrees: toward the poles u's own derivatives grow without bound


def sphere_area():
    """The analytic area(P) at each pixel's centre of a unit sphere SILHOUETTE_DISTANCE in
    front of the eye, its poles up and down (the middle row runs along the equator, u across
    it), the angle there between eye ray and normal, and the latitude; NaN where the centre
    misses it. (u, v) derivatives are taken on the sphere's tangent plane: the sphere's own
    to first order."""
    rays, sx, sy = pixel_rays(DERIVATIVE_WIDTH, DERIVATIVE_HEIGHT, DERIVATIVE_FOV)
    centre = np.array([0, 0, SILHOUETTE_DISTANCE])
    unit = rays / np.linalg.norm(rays, axis=-1)[..., None]
    b = unit @ centre
    disc = b * b - (centre @ centre - 1)
    with np.errstate(invalid="ignore"):
        hit = unit * (b - np.sqrt(disc))[..., None]
    normal = hit - centre
    area = np.full(disc.shape, np.nan)
    for j, i in zip(*np.nonzero(disc > 0)):
        _, dx, dy = plane_footprint(rays[j, i], sx, sy, normal[j, i], hit[j, i])
        x, z, y = normal[j, i] * [1, -1, 1]  # object space: Rotate 90 about x takes object z to camera -y
        dx, dy = dx[[0, 2, 1]] * [1, 1, -1], dy[[0, 2, 1]] * [1, 1, -1]
        rho2 = x * x + y * y
        grad_u = np.array([-y, x, 0]) / (2 * math.pi * rho2)
        grad_v = np.array([0, 0, 1]) / (math.pi * math.sqrt(rho2))
        du = abs(dx @ grad_u) + abs(dy @ grad_u)
        dv = abs(dx @ grad_v) + abs(dy @ grad_v)
        area[j, i] = 2 * math.pi ** 2 * math.sqrt(rho2) * du * dv
    with np.errstate(invalid="ignore"):
        incidence = np.degrees(np.arccos(np.clip(-(unit * normal).sum(axis=-1), 0, 1)))
        latitude = np.degrees(np.arcsin(np.clip(np.abs(normal[..., 1]), 0, 1)))
    return area, incidence, latitude


def silhouette_sweep(renderer):
    """area(P) of a sphere against its analytic value at each pixel's centre, out to the
    silhouette: the range of their ratio in each band of the angle between eye ray and
    normal (away from the poles), and area(P)'s least and largest anywhere."""
    renderer.shader("widths_left", DERIVATIVES_SHADER.format(name="widths_left"))
    body = (exact_pixels(DERIVATIVE_WIDTH, DERIVATIVE_HEIGHT)
            + f'  Projection "perspective" "fov" [{DERIVATIVE_FOV}]\n  WorldBegin\n'
            f'    Translate 0 0 {SILHOUETTE_DISTANCE}\n    Rotate 90 1 0 0\n'
            '    Surface "widths_left"\n    Sphere 1 -1 1 360\n  WorldEnd\n')
    image, = renderer.frames([body], "silhouette")
    area, incidence, latitude = sphere_area()
    covered = image[..., 3] == 1
    away_from_poles = covered & (latitude < SILHOUETTE_LATITUDE)
    ratio = image[..., 0] / area
    bands = len(INCIDENCE_BINS) - 1
    band = np.clip(np.digitize(incidence, INCIDENCE_BINS) - 1, 0, bands - 1)
    lowest, highest = [math.nan] * bands, [math.nan] * bands
    for b in range(bands):
        inside = away_from_poles & (band == b)
        if inside.any():
            lowest[b], highest[b] = float(ratio[inside].min()), float(ratio[inside].max())
    return {"bins": INCIDENCE_BINS, "lowest": lowest, "highest": highest, "largest": float(image[..., 0].max()),
            "least": float(image[..., 0][covered].min()), "finite": finite([image])}


# ---- Displacement frequency and tessellation ---------------------------------------------

RIPPLE_SHADER = """displacement ripple(float amp = 0.05, freq = 4) {
    P += normalize(N) * amp * sin(freq * s * 2 * PI);
    N = calculatenormal(P);
}
"""
RIPPLE_SIZE, RIPPLE_FOV, RIPPLE_DISTANCE, RIPPLE_AMPLITUDE = 128, 25, 6.0, 0.05
SHADING_RATES = [0.25, 1, 4, 16]
RIPPLE_FREQUENCIES = [4, 16, 32, 64]
WHOLLY_COVERED = 1 - 0.5 / 16  # less is a sample of the 4x4 missing (float sums give 1 - 6e-8)


def outline_radius(coverage, centre, angles):
    """The distance in pixels from `centre` (raster x, y) at which the coverage falls through
    one half, outward along each angle (counter-clockwise from +x, screen y up), read with
    bilinear interpolation in steps of a tenth of a pixel."""
    h, w = coverage.shape
    steps = np.arange(0, min(w, h) / 2, 0.1)
    x = centre[0] + np.cos(angles)[:, None] * steps - 0.5
    y = centre[1] - np.sin(angles)[:, None] * steps - 0.5
    x0, y0 = np.clip(np.floor(x).astype(int), 0, w - 2), np.clip(np.floor(y).astype(int), 0, h - 2)
    fx, fy = np.clip(x - x0, 0, 1), np.clip(y - y0, 0, 1)
    c = (coverage[y0, x0] * (1 - fx) * (1 - fy) + coverage[y0, x0 + 1] * fx * (1 - fy)
         + coverage[y0 + 1, x0] * (1 - fx) * fy + coverage[y0 + 1, x0 + 1] * fx * fy)
    inside = c >= 0.5
    last = inside.shape[1] - 1 - np.argmax(inside[:, ::-1], axis=1)  # the outermost step still inside
    last = np.minimum(last, len(steps) - 2)
    rows = np.arange(len(angles))
    a, b = c[rows, last], c[rows, last + 1]
    return steps[last] + 0.1 * np.clip((a - 0.5) / np.where(a > b, a - b, 1), 0, 1)


def sphere_outline(radius, distance, size, fov):
    """The outline's radius in pixels of a sphere `distance` ahead: the tangent cone."""
    focal = size / 2 / math.tan(math.radians(fov) / 2)
    return focal * np.tan(np.arcsin(np.minimum(radius / distance, 1)))


def ripple_frame(rate, frequency):
    return (f'  Format {RIPPLE_SIZE} {RIPPLE_SIZE} 1\n  PixelSamples 4 4\n  PixelFilter "box" 1 1\n'
            f'  ShadingRate {rate}\n  Projection "perspective" "fov" [{RIPPLE_FOV}]\n  WorldBegin\n'
            f'    Translate 0 0 {RIPPLE_DISTANCE}\n    Color [1 1 1]\n    Surface "constant"\n'
            f'    Attribute "displacementbound" "sphere" [{RIPPLE_AMPLITUDE}]\n'
            f'    Displacement "ripple" "float amp" [{RIPPLE_AMPLITUDE}] "float freq" [{frequency}]\n'
            '    Sphere 1 -1 1 360\n  WorldEnd\n')


def displacement_sweep(renderer):
    """A sphere rippled along N by amp * sin(freq * 2 pi s), seen along its pole so that s
    runs round the outline, at shading rates 0.25 to 16: the outline's largest distance in
    pixels from the analytic one, the ripple's amplitude in the outline against the analytic
    amplitude and against the finest rate's, and the pixels well inside the outline that are
    not wholly covered (cracks). `steps_per_wave` is the ripple's wavelength in shading steps,
    sqrt(ShadingRate) pixels."""
    renderer.shader("ripple", RIPPLE_SHADER)
    cases = [(rate, f) for f in RIPPLE_FREQUENCIES for rate in SHADING_RATES]
    images = renderer.frames([ripple_frame(rate, f) for rate, f in cases], "ripple")
    angles = np.linspace(0, 2 * math.pi, 1024, endpoint=False)
    centre = (RIPPLE_SIZE / 2, RIPPLE_SIZE / 2)

    def outline(radius):
        return sphere_outline(radius, RIPPLE_DISTANCE, RIPPLE_SIZE, RIPPLE_FOV)

    j, i = np.mgrid[0:RIPPLE_SIZE, 0:RIPPLE_SIZE] + 0.5
    well_inside = np.hypot(i - centre[0], j - centre[1]) < outline(1 - RIPPLE_AMPLITUDE) - 1.5
    results = {f: {"outline_error": [], "amplitude": [], "against_finest": [], "cracks": []}
               for f in RIPPLE_FREQUENCIES}
    for (rate, f), image in zip(cases, images):
        measured = outline_radius(image[..., 0], centre, angles)
        expected = outline(1 + RIPPLE_AMPLITUDE * np.sin(f * angles))
        wave = 2 * abs(np.mean(measured * np.exp(-1j * f * angles)))
        results[f]["outline_error"].append(float(np.abs(measured - expected).max()))
        results[f]["amplitude"].append(float(wave / (2 * abs(np.mean(expected * np.exp(-1j * f * angles))))))
        # The finest rate comes first: against it, what the measurement itself blurs cancels.
        results[f]["against_finest"].append(results[f]["amplitude"][-1] / results[f]["amplitude"][0])
        results[f]["cracks"].append(int((image[..., 3][well_inside] < WHOLLY_COVERED).sum()))
    steps = {f: [2 * math.pi * outline(1.0) / f / math.sqrt(rate) for rate in SHADING_RATES]
             for f in RIPPLE_FREQUENCIES}
    return {"rates": SHADING_RATES, "frequencies": RIPPLE_FREQUENCIES, "by_frequency": results, "steps_per_wave": steps,
            "outline_pixels": float(outline(1.0)),
            "amplitude_pixels": float(outline(1 + RIPPLE_AMPLITUDE) - outline(1.0)),
            "finite": finite(images)}


# ---- Geometric-error tessellation near the eye ---------------------------------------------

NEAR_DISTANCES = [100, 10, 3, 1.5, 1.1, 1.01, 1.001, 1.0003, 1.0002, 1.0001, 1.00005]
FRONT_SHADER = """surface front() {
    Oi = 1;
    Ci = I . Ng < 0 ? 1 : 0;  /* the inside, were the front cut off, is black */
}
"""
NEAR_WIDTH, NEAR_HEIGHT, NEAR_OUTLINE = 96, 96, 40.0  # the outline's radius in pixels at every distance
# Holds to a unit sphere this near (its front 2e-4 from the eye), within the dicing's 0.2 pixels
# and 0.1 for reading the outline.
NEAR_HOLDS = (1.0002, 0.3)


def near_eye_frame(distance):
    """A unit sphere `distance` ahead, the fov set so that its outline is NEAR_OUTLINE pixels
    in radius: as it nears the eye its outline is taken ever nearer the eye and at ever
    grazing angles, and its front comes within 5e-5 of the eye."""
    tan_half = math.tan(math.asin(1 / distance)) * (NEAR_HEIGHT / 2) / NEAR_OUTLINE
    fov = math.degrees(2 * math.atan(tan_half))
    return (f'  Format {NEAR_WIDTH} {NEAR_HEIGHT} 1\n  PixelSamples 4 4\n  PixelFilter "box" 1 1\n'
            f'  Projection "perspective" "fov" [{fov!r}]\n  WorldBegin\n    Translate 0 0 {distance!r}\n'
            '    Surface "front"\n    Sphere 1 -1 1 360\n  WorldEnd\n'), fov


def near_eye_sweep(renderer):
    """The outline of a sphere coming to the eye against the analytic circle: its largest
    distance from it in pixels, and the pixels well inside it that see some of the sphere's
    inside rather than its front."""
    renderer.shader("front", FRONT_SHADER)
    bodies, fovs = zip(*[near_eye_frame(d) for d in NEAR_DISTANCES])
    images = renderer.frames(list(bodies), "near")
    angles = np.linspace(0, 2 * math.pi, 1024, endpoint=False)
    centre = (NEAR_WIDTH / 2, NEAR_HEIGHT / 2)
    j, i = np.mgrid[0:NEAR_HEIGHT, 0:NEAR_WIDTH] + 0.5
    well_inside = np.hypot(i - centre[0], j - centre[1]) < NEAR_OUTLINE - 1.5
    error, holes = [], []
    for image in images:
        error.append(float(np.abs(outline_radius(image[..., 3], centre, angles) - NEAR_OUTLINE).max()))
        holes.append(int((image[..., 0][well_inside] < WHOLLY_COVERED).sum()))
    return {"distance": NEAR_DISTANCES, "fov": list(fovs), "outline_error": error, "holes": holes,
            "holds": NEAR_HOLDS, "finite": finite(images)}


# ---- Shadow maps: bias and resolution ------------------------------------------------------

SHADOW_LIGHT_SHADER = """light shadowpoint(float intensity = 1; point from = point "shader" (0, 0, 0);
                   string shadowname = ""; float bias = 0; float samples = 16) {
    illuminate(from) {
        Cl = intensity / (L . L);
        if (shadowname != "")
            Cl *= 1 - shadow(shadowname, Ps, "samples", samples, "bias", bias);
    }
}
"""
LIGHT = np.array([-4.0, 3.0, 0.0])
LIGHT_AIM = np.array([0.5, 0.0, 0.0])
OCCLUDER_HEIGHT, OCCLUDER_HALF = 0.6, 0.4  # a square card held flat over the floor
SHADOW_VIEW = (-1.5, 2.5, -1.5, 1.5)  # the floor seen from straight above: x from, to, z from, to
SHADOW_WIDTH, SHADOW_HEIGHT = 128, 96
SHADOW_BIASES = [0, 1e-3, 0.01, 0.03, 0.1, 0.3, 1, 1.2, 1.5, 3]
SHADOW_RESOLUTIONS = [64, 128, 256, 512, 1024]
SHADOW_BIAS_RESOLUTION, SHADOW_RESOLUTION_BIAS = 256, 0.03
ACNE_MARGIN = 0.2  # floor units between the shadow's edge and the lit floor measured (the penumbra at 64 texels)
LEAK_MARGIN = 0.05  # floor units inside the shadow's edge, where half the light or less must reach
DARKER = 0.99  # a lit floor pixel below this fraction of the unshadowed one has acne
SHADOW_ACNE_FREE = 0.3  # the least bias of the sweep with no acne on a map of 256 texels


def look_at(eye, target, up):
    """RIB ConcatTransform of a camera at `eye` looking at `target` (left-handed, y up)."""
    z = (target - eye) / np.linalg.norm(target - eye)
    x = np.cross(up, z)
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    rows = [[x[i], y[i], z[i], 0] for i in range(3)] + [[-(x @ eye), -(y @ eye), -(z @ eye), 1]]
    return "ConcatTransform [" + "  ".join(" ".join(f"{v:.9g}" for v in row) for row in rows) + "]"


def shadow_world(light=""):
    h, c = OCCLUDER_HEIGHT, OCCLUDER_HALF
    return (f'  WorldBegin\n{light}    Surface "matte"\n'
            '    Polygon "P" [-6 0 -6  -6 0 6  6 0 6  6 0 -6]\n'
            f'    Polygon "P" [-{c} {h} -{c}  -{c} {h} {c}  {c} {h} {c}  {c} {h} -{c}]\n  WorldEnd\n')


def shadow_map_frame(resolution):
    """The depth from the light, as refscenes' spot_shadow makes it, and its shadow map."""
    return (f'FrameBegin 1\n  Display "map{resolution}.z" "zfile" "z"\n  Format {resolution} {resolution} 1\n'
            '  PixelSamples 1 1\n  PixelFilter "box" 1 1\n  ShadingRate 2\n  Projection "perspective" "fov" [90]\n'
            f'  {look_at(LIGHT, LIGHT_AIM, np.array([0, 1.0, 0]))}\n{shadow_world()}FrameEnd\n'
            f'MakeShadow "map{resolution}.z" "map{resolution}.shad"\n')


def shadowed_floor(resolution, bias):
    """The floor from straight above, lit by the point light through the map (none: unshadowed)."""
    x0, x1, z0, z1 = SHADOW_VIEW
    eye = np.array([(x0 + x1) / 2, 10.0, (z0 + z1) / 2])
    shadow = f' "string shadowname" ["map{resolution}.shad"] "float bias" [{bias!r}]' if resolution else ""
    light = (f'    LightSource "shadowpoint" 1 "float intensity" [25] "point from" [{" ".join(map(str, LIGHT))}]'
             f'{shadow}\n')
    return (exact_pixels(SHADOW_WIDTH, SHADOW_HEIGHT)
            + f'  Projection "orthographic"\n  ScreenWindow {x0 - eye[0]} {x1 - eye[0]} {z0 - eye[2]} {z1 - eye[2]}\n'
            f'  {look_at(eye, eye - [0, 1, 0], np.array([0, 0, 1.0]))}\n' + shadow_world(light))


def shadow_regions():
    """Per pixel of the view from above: the floor inside the card's shadow by LEAK_MARGIN
    (analytic: the card seen from the light, a square), the floor lit by ACNE_MARGIN beyond
    it, less the pixels that see the card itself; and the least and largest difference in the
    light's depth between floor and card over that umbra."""
    x0, x1, z0, z1 = SHADOW_VIEW
    j, i = np.mgrid[0:SHADOW_HEIGHT, 0:SHADOW_WIDTH] + 0.5
    x = x0 + (x1 - x0) * i / SHADOW_WIDTH
    z = z1 - (z1 - z0) * j / SHADOW_HEIGHT
    grow = LIGHT[1] / (LIGHT[1] - OCCLUDER_HEIGHT)  # the shadow is the card scaled about the light's foot
    on_card = np.maximum(np.abs(LIGHT[0] + (x - LIGHT[0]) / grow), np.abs(LIGHT[2] + (z - LIGHT[2]) / grow))
    card = np.maximum(np.abs(x), np.abs(z)) < OCCLUDER_HALF + ACNE_MARGIN
    umbra = on_card < OCCLUDER_HALF - LEAK_MARGIN / grow
    lit = on_card > OCCLUDER_HALF + ACNE_MARGIN / grow
    floor = np.stack([x, np.zeros_like(x), z], axis=-1)
    axis = (LIGHT_AIM - LIGHT) / np.linalg.norm(LIGHT_AIM - LIGHT)
    depth = (floor - LIGHT) @ axis
    gap = depth[umbra & ~card] * OCCLUDER_HEIGHT / LIGHT[1]  # the card's depth is the floor's times 1 - 1/grow
    return umbra & ~card, lit & ~card, (float(gap.min()), float(gap.max()))


def acne_and_leak(image, unshadowed, umbra, lit):
    """The fraction of the lit floor darker than unshadowed (acne) and the fraction of the
    umbra lit above half the unshadowed light (leak)."""
    acne = float(np.mean(image[..., 0][lit] < DARKER * unshadowed[..., 0][lit]))
    leak = float(np.mean(image[..., 0][umbra] > 0.5 * unshadowed[..., 0][umbra]))
    return acne, leak


def shadow_sweep(renderer):
    """A card over a floor lit by a point light through a shadow map: acne and leak against
    the lookup's bias (map of SHADOW_BIAS_RESOLUTION texels) and against the map's
    resolution (bias SHADOW_RESOLUTION_BIAS)."""
    renderer.shader("shadowpoint", SHADOW_LIGHT_SHADER)
    cases = ([(SHADOW_BIAS_RESOLUTION, b) for b in SHADOW_BIASES]
             + [(r, SHADOW_RESOLUTION_BIAS) for r in SHADOW_RESOLUTIONS])
    rib = "".join(shadow_map_frame(r) for r in SHADOW_RESOLUTIONS)
    outputs = ["unshadowed.exr"] + [f"floor{r}_{b!r}.exr" for r, b in cases]
    rib += frame(shadowed_floor(None, 0), outputs[0])
    rib += "".join(frame(shadowed_floor(r, b), o) for (r, b), o in zip(cases, outputs[1:]))
    images = renderer.render(rib, outputs)
    umbra, lit, gap = shadow_regions()
    measured = [acne_and_leak(image, images[0], umbra, lit) for image in images[1:]]
    by_bias, by_resolution = measured[:len(SHADOW_BIASES)], measured[len(SHADOW_BIASES):]
    return {"biases": SHADOW_BIASES, "bias_acne": [a for a, _ in by_bias], "bias_leak": [lk for _, lk in by_bias],
            "resolutions": SHADOW_RESOLUTIONS, "resolution_acne": [a for a, _ in by_resolution],
            "resolution_leak": [lk for _, lk in by_resolution], "umbra_pixels": int(umbra.sum()),
            "lit_pixels": int(lit.sum()), "gap": gap, "finite": finite(images)}


# ---- Noise at large arguments --------------------------------------------------------------

FAR_NOISE_SHADER = """surface farnoise(float offset = 0, cells = 8) {
    float value = noise(point(s * cells + offset, t * cells + offset, 0.5 + offset));
    Oi = 1;
    Ci = value;
}
"""
NOISE_OFFSETS = [0, 1e4, 1e5, 1e6, 2e6, 4e6, 8e6, 1.6e7, 1e8]
NOISE_WIDTH, NOISE_HEIGHT = 96, 72
NOISE_HOLDS = 1e6  # up to here the pattern keeps nearly a distinct value per pixel


def noise_frame(offset):
    """noise() over 8 by 6 lattice cells, `offset` from the origin on every axis."""
    return (exact_pixels(NOISE_WIDTH, NOISE_HEIGHT) + '  Projection "orthographic"\n  ScreenWindow -1 1 -0.75 0.75\n'
            f'  WorldBegin\n    Translate 0 0 1\n    Surface "farnoise" "float offset" [{offset!r}]\n'
            '    Patch "bilinear" "P" [-1 0.75 0  1 0.75 0  -1 -0.75 0  1 -0.75 0]\n  WorldEnd\n')


def noise_sweep(renderer):
    """noise() at ever larger arguments: its range, its standard deviation over the image and
    the fraction of pixels with a value of their own (float32 arguments run out of fraction
    bits: the pattern turns blocky, then constant)."""
    renderer.shader("farnoise", FAR_NOISE_SHADER)
    images = renderer.frames([noise_frame(o) for o in NOISE_OFFSETS], "noise")
    values = [image[..., 0] for image in images]
    return {"offsets": NOISE_OFFSETS, "lowest": [float(v.min()) for v in values],
            "highest": [float(v.max()) for v in values], "deviation": [float(v.std()) for v in values],
            "distinct": [len(np.unique(v)) / v.size for v in values], "holds": NOISE_HOLDS, "finite": finite(images)}


# ---- refract past total internal reflection ------------------------------------------------

REFRACT_SHADER = """surface refraction(float eta = 1.5, from = 0, to = 90, show = 0) {
    float angle = radians(from + (to - from) * s);
    vector In = vector(sin(angle), 0, -cos(angle));
    vector T = refract(In, vector(0, 0, 1), eta);
    Oi = 1;
    if (show == 0)
        Ci = color(xcomp(T), ycomp(T), zcomp(T));
    else
        Ci = color(xcomp(In), ycomp(In), zcomp(In));
}
"""
REFRACT_WIDTH = 128
REFRACT_ETAS = [1.5, 1.0, 1 / 1.5]


def refract_frames(eta, start, end):
    """Two frames across which the incidence runs from `start` to `end` degrees: T, and the
    I it was computed from (float32, as the shader has it)."""
    def body(show):
        return (exact_pixels(REFRACT_WIDTH, 2) + '  Projection "orthographic"\n  ScreenWindow -1 1 -1 1\n  WorldBegin\n'
                f'    Translate 0 0 1\n    Surface "refraction" "float eta" [{eta!r}] "float from" [{start!r}]'
                f' "float to" [{end!r}] "float show" [{show}]\n'
                '    Patch "bilinear" "P" [-1 1 0  1 1 0  -1 -1 0  1 -1 0]\n  WorldEnd\n')
    return [body(0), body(1)]


def exact_refract(incident, eta):
    """RISpec's refract in double precision (N = +z); 0 past the critical angle."""
    cos_i = incident[..., 2]  # I . N
    k = 1 - eta * eta * (1 - cos_i * cos_i)
    normal = np.array([0, 0, 1.0])
    t = eta * incident - (eta * cos_i + np.sqrt(np.maximum(k, 0)))[..., None] * normal
    return np.where((k < 0)[..., None], 0.0, t)


def refract_sweep(renderer):
    """refract(I, N, eta) as the incidence runs from 0 to 90 degrees, for eta 1.5 (from the
    denser side: total internal reflection past asin(1/eta)), 1 and 1/1.5; and for 1.5 across
    the critical angle, within 1e-3 degrees of it: the error from RISpec's formula in double
    precision, per column."""
    renderer.shader("refraction", REFRACT_SHADER)
    critical = math.degrees(math.asin(1 / 1.5))
    cases = [(eta, 0.0, 90.0) for eta in REFRACT_ETAS] + [(1.5, critical - 1e-3, critical + 1e-3)]
    images = renderer.frames([f for case in cases for f in refract_frames(*case)], "refract")
    sweeps = []
    for (eta, start, end), t_image, i_image in zip(cases, images[::2], images[1::2]):
        incident, refracted = i_image[0, :, :3], t_image[0, :, :3]
        angle = np.degrees(np.arccos(np.clip(-incident[:, 2], -1, 1)))
        exact = exact_refract(incident, eta)
        sweeps.append({"eta": eta, "angle": angle.tolist(), "error": np.abs(refracted - exact).max(axis=1).tolist(),
                       "length": np.linalg.norm(refracted, axis=1).tolist(),
                       "exact_length": np.linalg.norm(exact, axis=1).tolist()})
    return {"sweeps": sweeps, "critical": critical, "finite": finite(images)}


# ---- pow, exp, log and sqrt at their edges -------------------------------------------------

# (what, RSL expression of x, the x values, pixels): each value a frame of its own (x a shader
# parameter, so nothing is folded at compile time).
EDGES = [
    ("exp", "exp(x)", [0, 10, 50, 80, 88, 88.7, 88.75, 89, 100], "exact"),
    ("exp_filtered", "exp(x)", [80, 86, 87, 88, 88.7, 89], "filtered"),
    ("log", "log(x)", [1, 1e-10, 1e-30, 1e-37, 1e-38, 1e-40, 1e-45, 0, -1], "exact"),
    ("pow_inverse", "pow(x, -1)", [1, 1e-10, 1e-30, 1e-38, 1e-39, 0], "exact"),
    ("pow_cube_root", "pow(x, 1 / 3)", [1, 1e-6, 0, -1e-6, -8], "exact"),
    ("pow_cube", "pow(x, 3)", [2, 0, -2], "exact"),
    ("pow_zero", "pow(x, 0)", [1, 0, -1], "exact"),
    ("sqrt", "sqrt(x)", [1, 1e-10, 0, -1e-10, -1], "exact"),
]
EDGE_PIXELS = {"exact": exact_pixels(4, 4),
               "filtered": '  Format 8 8 1\n  PixelSamples 2 2\n  PixelFilter "gaussian" 2 2\n'}
FLOAT_MIN = 2.0 ** -126  # the least normal float: below it GLSL lets an implementation flush to zero
LARGEST = float(np.finfo(np.float32).max)  # what a pixel holds for an infinite colour


def c_value(expression, x):
    """What C's double-precision library gives, rounded to float32 (inf and NaN as C has them)."""
    x = float(np.float32(x))
    with np.errstate(all="ignore"):
        value = {"exp(x)": np.exp, "log(x)": np.log, "sqrt(x)": np.sqrt, "pow(x, -1)": lambda v: np.power(v, -1.0),
                 "pow(x, 1 / 3)": lambda v: np.power(v, 1 / 3), "pow(x, 3)": lambda v: np.power(v, 3.0),
                 "pow(x, 0)": lambda v: np.power(v, 0.0)}[expression](np.float64(x))
        return float(np.float32(value))


def edge_frame(name, x, pixels):
    return (EDGE_PIXELS[pixels] + '  Projection "orthographic"\n  WorldBegin\n    Translate 0 0 1\n'
            f'    Surface "edge_{name}" "float x" [{x!r}]\n    Patch "bilinear" "P" [-2 2 0  2 2 0  -2 -2 0  2 -2 0]\n'
            '  WorldEnd\n')


def math_edges_sweep(renderer):
    """Each function of EDGES toward and past its edge: the pixel (every pixel of the frame
    is the same) against C's value."""
    bodies = []
    for name, expression, xs, pixels in EDGES:
        renderer.shader("edge_" + name, f"surface edge_{name}(float x = 0) {{\n    float v = {expression};\n"
                                        "    Oi = 1;\n    Ci = v;\n}\n")
        bodies += [edge_frame(name, x, pixels) for x in xs]
    images = iter(renderer.frames(bodies, "edge"))
    results = {}
    for name, expression, xs, pixels in EDGES:
        values = [float(next(images)[2, 2, 0]) for _ in xs]
        results[name] = {"expression": expression, "pixels": pixels, "x": xs, "value": values,
                         "c": [c_value(expression, x) for x in xs]}
    return results


# ---- Sphere poles and degenerate patches ----------------------------------------------------

NORMAL_SHADER = """surface shownormal() {
    Oi = 1;
    normal n = normalize(N);
    Ci = color(xcomp(n), ycomp(n), zcomp(n));
}
"""
POLE_SIZE, POLE_DISTANCE = 64, 5.0
POLE_FOVS = [20, 2, 0.2, 0.02, 0.002, 2e-4, 2e-5, 2e-6]  # ever nearer the pole, which faces the eye
POLE_HOLDS = 1.0  # degrees: N within this of the sphere's own at every pixel measured, at every zoom
POLE_INCIDENCE = 75  # degrees between eye ray and normal: the pixels measured


def angle_degrees(a, b):
    """The angle between unit vectors a and b (arrays of them), in degrees."""
    return np.degrees(np.arccos(np.clip((a * b).sum(axis=-1), -1, 1)))


def pole_frame(fov):
    return (exact_pixels(POLE_SIZE, POLE_SIZE) + f'  Projection "perspective" "fov" [{fov!r}]\n  WorldBegin\n'
            f'    Translate 0 0 {POLE_DISTANCE}\n    Surface "shownormal"\n    Sphere 1 -1 1 360\n  WorldEnd\n')


DEGENERATE_FRAME = (exact_pixels(POLE_SIZE, POLE_SIZE) + '  Projection "perspective" "fov" [40]\n  WorldBegin\n'
                    '    Translate 0 0 5\n    Rotate 30 1 0 0\n    Surface "shownormal"\n'
                    # Its top edge collapsed to a point: dPdu = 0 along it.
                    '    Patch "bilinear" "P" [0 1.5 0  0 1.5 0  -1.5 -1.5 0  1.5 -1.5 0]\n  WorldEnd\n')


def pole_sweep(renderer):
    """A unit sphere whose pole faces the eye, zoomed from a 20-degree view of it to one of
    0.002 degrees at the pole: the largest angle between the rendered N and the sphere's own at
    a pixel's centre (below POLE_INCIDENCE; the pole's pixels are the centre's), and the same for a bilinear patch with
    an edge collapsed to a point (dPdu = 0 along it) against its plane's normal."""
    renderer.shader("shownormal", NORMAL_SHADER)
    images = renderer.frames([pole_frame(f) for f in POLE_FOVS] + [DEGENERATE_FRAME], "pole")
    centre = np.array([0, 0, POLE_DISTANCE])
    worst, at_pole, lengths = [], [], []
    for fov, image in zip(POLE_FOVS, images):
        rays, _, _ = pixel_rays(POLE_SIZE, POLE_SIZE, fov)
        unit = rays / np.linalg.norm(rays, axis=-1)[..., None]
        b = unit @ centre
        disc = b * b - (centre @ centre - 1)
        hits = disc > 0
        t = b - np.sqrt(np.where(hits, disc, 0))
        normal = unit * t[..., None] - centre
        # Away from the outline, where a pixel's centre meets the mesh's chords rather than the sphere.
        covered = hits & (image[..., 3] == 1) & (angle_degrees(-unit, normal) < POLE_INCIDENCE)
        n = image[..., :3]
        error = angle_degrees(n, normal)
        worst.append(float(error[covered].max()))
        at_pole.append(float(error[POLE_SIZE // 2 - 1:POLE_SIZE // 2 + 1, POLE_SIZE // 2 - 1:POLE_SIZE // 2 + 1].max()))
        lengths.append(float(np.abs(np.linalg.norm(n[covered], axis=-1) - 1).max()))
    patch = images[-1]
    a = math.radians(30)
    plane = np.array([0, -math.sin(a), math.cos(a)])  # the patch's z axis turned 30 degrees about x
    covered = patch[..., 3] == 1
    flat = angle_degrees(patch[..., :3][covered], plane)
    flipped = angle_degrees(patch[..., :3][covered], -plane)
    degenerate = float(np.minimum(flat, flipped).max())  # either side: which way N faces is the patch's own
    return {"fov": POLE_FOVS, "worst": worst, "at_pole": at_pole, "length_error": lengths, "degenerate_error": degenerate,
            "degenerate_pixels": int(covered.sum()), "holds": POLE_HOLDS, "finite": finite(images)}


# ---- Shared shading at edges -------------------------------------------------------------------

SHARING_SIZE = (96, 72)
SHARING_RATES = [1 / 16, 0.25, 1, 4, 16]  # 1/16: every one of the 4x4 samples shaded on its own
SHARING_EDGE_BOUND = 0.06  # the edges' largest difference from every sample shaded, at every rate swept
SHARING_FINE_RATE, SHARING_FINE_BOUND = 1, 0.05  # and at rates up to 1, the tighter bound they have held since the sweep began
SHARING_WORLD = """  WorldBegin
    LightSource "distantlight" 1 "intensity" [1] "from" [0 0 0] "to" [1 -1 1]
    LightSource "ambientlight" 2 "intensity" [0.1]
    Surface {floor}
    Color [0.5 0.5 0.5]
    Polygon "P" [-6 -1 -2  -6 -1 8  6 -1 8  6 -1 -2]
    Color [0.9 0.3 0.2]
    Surface {left}
    AttributeBegin
      Translate -0.5 0 1
      Sphere 1 -1 1 360
    AttributeEnd
    Color [0.2 0.4 0.9]
    Surface {right}
    AttributeBegin
      Translate 0.7 0.2 2
      Sphere 1 -1 1 360
    AttributeEnd
  WorldEnd
"""


def sharing_frame(rate, surfaces):
    w, h = SHARING_SIZE
    return (f'  Format {w} {h} 1\n  PixelSamples 4 4\n  PixelFilter "box" 1 1\n  ShadingRate {rate!r}\n'
            '  Projection "perspective" "fov" [45]\n  Translate 0 0 4\n' + SHARING_WORLD.format(**surfaces))


def sharing_sweep(renderer):
    """Two plastic spheres, one before the other, on a matte floor, 4x4 samples: each shading
    rate's image against every sample shaded on its own (rate 1/16), the largest difference
    over the pixels where two surfaces (or a surface and the background) meet, and over the
    rest. Which pixels hold an edge comes from the same scene with a constant colour per
    surface: a pixel of a mixed colour holds one."""
    lit = {"floor": '"matte"', "left": '"plastic"', "right": '"plastic" "roughness" [0.05]'}
    ids = {"floor": '"constant"', "left": '"constant"', "right": '"constant"'}
    bodies = [sharing_frame(rate, lit) for rate in SHARING_RATES] + [sharing_frame(1 / 16, ids)]
    images = renderer.frames(bodies, "sharing")
    flat = images[-1]
    colours = np.array([[0.5, 0.5, 0.5], [0.9, 0.3, 0.2], [0.2, 0.4, 0.9]])
    pure = np.zeros(flat.shape[:2], bool)
    for c in colours:
        pure |= (np.abs(flat[..., :3] - c).max(axis=-1) < 1e-5) & (flat[..., 3] > 1 - 1e-5)
    pure |= flat[..., 3] < 1e-6  # the background alone
    edges = ~pure
    reference = images[0]
    edge_error, interior_error = [], []
    for image in images[:-1]:
        difference = np.abs(image - reference)[..., :3].max(axis=-1)
        edge_error.append(float(difference[edges].max()))
        interior_error.append(float(difference[~edges].max()))
    return {"rates": SHARING_RATES, "edge_error": edge_error, "interior_error": interior_error,
            "edge_pixels": int(edges.sum()), "finite": finite(images)}


# ---- Tile borders ------------------------------------------------------------------------------

TILE_SIZE = (128, 96)
TILE_BUCKETS = [128, 64, 32, 16, 8, 4]  # pixels a side; 128 x 96 is the whole image, one bucket
TILE_ROUNDING = 1e-4  # float rounding of the same shading, as tests/render/buckets_sharing_test.py


def tile_frame(bucket):
    """Plastic and matte spheres centred on the corners of a 32-pixel grid (at 5 units, where the
    view is 4 by 3 units: 32 pixels a unit), so every border of buckets of 64 pixels and less
    crosses some, under a gaussian filter that reaches across them."""
    w, h = TILE_SIZE
    fov = math.degrees(2 * math.atan(1.5 / 5))
    spheres = "".join(f'    AttributeBegin\n      Translate {x} {y} 5\n'
                      f'      Surface "{"plastic" if (x + y) % 2 else "matte"}"\n      Sphere 0.35 -0.35 0.35 360\n'
                      '    AttributeEnd\n' for x in (-1, 0, 1) for y in (-0.5, 0.5))
    return (f'  Format {w} {h} 1\n  PixelSamples 2 2\n  PixelFilter "gaussian" 3 3\n'
            f'  Option "limits" "bucketsize" [{bucket} {bucket}]\n  Projection "perspective" "fov" [{fov!r}]\n'
            '  WorldBegin\n    LightSource "distantlight" 1 "intensity" [1] "from" [0 0 0] "to" [1 -1 1]\n'
            '    LightSource "ambientlight" 2 "intensity" [0.1]\n' + spheres + '  WorldEnd\n')


def tile_sweep(renderer):
    """The same frame in buckets of 64 down to 4 pixels against one bucket: the fraction of
    pixels that differ by more than float rounding, and the largest difference."""
    images = renderer.frames([tile_frame(b) for b in TILE_BUCKETS], "tiles")
    whole = images[0]
    differing, worst = [], []
    for image in images[1:]:
        difference = np.abs(image - whole).max(axis=-1)
        differing.append(float((difference > TILE_ROUNDING).mean()))
        worst.append(float(difference.max()))
    return {"buckets": TILE_BUCKETS[1:], "differing": differing, "worst": worst, "finite": finite(images)}


# ---- The tests ---------------------------------------------------------------------------------


class Stability(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.mkdtemp(prefix="stability_")
        cls.renderer = Renderer(ARGS.slrender, cls.dir)
        cls.sweeps = {}

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir, ignore_errors=True)

    def sweep(self, function):
        """The sweep's figures, run once for all the tests that read them."""
        if function not in self.sweeps:
            self.sweeps[function] = function(self.renderer)
        return self.sweeps[function]

    def test_camera_distance(self):
        d = self.sweep(camera_distance_sweep)
        self.assertTrue(d["finite"])
        for distance, worst in zip(d["distance"], d["worst"]):
            holds = DISTANCE_HOLDS[0] <= distance <= DISTANCE_HOLDS[1]
            past = "" if holds else " (past the limit)"
            print(f"\n  distance {distance:g}: largest difference from distance 1 {worst:.2e}{past}")
            if holds:
                self.assertLessEqual(worst, SAME, distance)
            else:
                self.assertGreater(worst, 0.1, distance)

    def test_roughness_toward_zero(self):
        d = self.sweep(roughness_sweep)
        self.assertTrue(d["finite"])
        for roughness, peak, gap in zip(d["roughness"], d["peak"], d["gap"]):
            print(f"\n  roughness {roughness:g}: brightest pixel {peak:.4f}, largest difference from Ks 0 {gap:.2e}")
        peaks = d["peak"]
        self.assertTrue(all(a >= b for a, b in zip(peaks, peaks[1:])), peaks)  # the highlight narrows away
        self.assertLessEqual(d["gap"][-1], 1e-3)  # at roughness 0: what the samples see is the diffuse alone

    def test_normalize_of_zero_is_zero(self):
        self.renderer.shader("zero", "surface zero() { vector z = normalize(vector(0, 0, 0)); Oi = 1; "
                             "Ci = color(xcomp(z) + 0.5, ycomp(z) + 0.5, zcomp(z) + 0.5); }\n")
        image, = lit_spheres(self.renderer, [(1.0, '"zero"')], "zero")
        self.assertTrue(finite([image]))
        np.testing.assert_allclose(image[36, 48, :3], [0.5, 0.5, 0.5], atol=1e-6)  # the filter's rounding

    def test_derivatives_toward_grazing(self):
        d = self.sweep(derivatives_sweep)
        self.assertTrue(d["finite"])
        limit, bound = d["holds"]
        bins = d["bins"]
        for i, pixels in enumerate(d["pixels"]):
            if not pixels:
                continue
            print(f"\n  {bins[i]}-{bins[i + 1]} degrees ({pixels} pixels): area(P) within {d['area_error'][i]:.4f}, "
                  f"filterwidth(s) within {d['width_error'][i]:.4f}")
            if bins[i + 1] <= limit:
                self.assertLessEqual(d["area_error"][i], bound, bins[i])
                self.assertLessEqual(d["width_error"][i], bound, bins[i])
        measured = [e for e, n in zip(d["area_error"], d["pixels"]) if n]
        self.assertEqual(measured, sorted(measured))  # the error grows toward grazing...
        self.assertGreater(measured[-1], 4 * bound)  # ...and is no longer small there
        print(f"\n  material edge ({d['seam_pixels']} pixels below {limit} degrees): "
              f"area(P) within {d['seam_error']:.4f}")
        self.assertGreater(d["seam_pixels"], 0)
        self.assertLessEqual(d["seam_error"], bound)

    def test_derivatives_at_a_silhouette(self):
        d = self.sweep(silhouette_sweep)
        self.assertTrue(d["finite"])
        bins = d["bins"]
        for i, (low, high) in enumerate(zip(d["lowest"], d["highest"])):
            if not math.isnan(low):
                print(f"\n  {bins[i]}-{bins[i + 1]} degrees: area(P) {low:.3f} to {high:.3f} times the sphere's")
                if bins[i + 1] <= 85:  # the facets' own derivatives, near the sphere's
                    self.assertGreaterEqual(low, 0.5, bins[i])
                    self.assertLessEqual(high, 4, bins[i])
                else:  # at the outline: a facet seen nearly edge-on, bounded all the same
                    self.assertLessEqual(high, 25, bins[i])
        self.assertGreaterEqual(d["least"], 0)

    def test_displacement_frequency_against_shading_rate(self):
        d = self.sweep(displacement_sweep)
        self.assertTrue(d["finite"])
        for f in d["frequencies"]:
            row = d["by_frequency"][f]
            for rate, steps, error, amplitude, finest in zip(d["rates"], d["steps_per_wave"][f], row["outline_error"],
                                                             row["amplitude"], row["against_finest"]):
                print(f"\n  freq {f} rate {rate}: {steps:.1f} steps a wave, outline within {error:.2f} px, "
                      f"ripple {amplitude:.3f} of the analytic, {finest:.3f} of the finest rate's")
                # The tessellation follows the displacement, not the shading rate: the ripple stays
                # at the coarsest rate too (it aliased below 2 shading steps a wave when the pieces
                # were shading steps).
                self.assertGreaterEqual(finest, 0.95, (f, rate))
                if rate <= 1 and f <= 16:
                    self.assertLessEqual(error, 0.25, (f, rate))
            # Where it fails: a wave of 4.8 pixels (freq 64) is shorter than the control stage's
            # points along a diced edge see, and the outline is off by more than twice the bound.
            if f == max(d["frequencies"]):
                self.assertGreater(min(row["outline_error"]), 0.5, f)

    def test_displaced_sphere_has_no_cracks(self):
        d = self.sweep(displacement_sweep)
        for f in d["frequencies"]:
            self.assertEqual(d["by_frequency"][f]["cracks"], [0] * len(d["rates"]), f)

    def test_tessellation_near_the_eye(self):
        d = self.sweep(near_eye_sweep)
        self.assertTrue(d["finite"])
        nearest, bound = d["holds"]
        for distance, fov, error, holes in zip(d["distance"], d["fov"], d["outline_error"], d["holes"]):
            print(f"\n  distance {distance:g} (fov {fov:.2f}): outline within {error:.3f} px, "
                  f"{holes} pixels see the inside")
            if distance >= nearest:
                self.assertLessEqual(error, bound, distance)
                self.assertEqual(holes, 0, distance)
        self.assertGreater(d["outline_error"][-1], bound)  # the outline shrinks past the limit

    def test_sphere_pole_and_degenerate_patch(self):
        d = self.sweep(pole_sweep)
        self.assertTrue(d["finite"])
        for fov, worst, pole, length in zip(d["fov"], d["worst"], d["at_pole"], d["length_error"]):
            print(f"\n  fov {fov:g}: N within {worst:.4f} degrees of the sphere's, {pole:.4f} at the pole, "
                  f"|N| - 1 within {length:.1e}")
            self.assertLessEqual(worst, POLE_HOLDS, fov)
            self.assertLessEqual(pole, 0.01, fov)  # the pole's limit normal, not a zero or a wrong one
            self.assertLessEqual(length, 1e-6, fov)
        print(f"\n  patch with an edge collapsed ({d['degenerate_pixels']} pixels): N within "
              f"{d['degenerate_error']:.4f} degrees of its plane's")
        self.assertGreater(d["degenerate_pixels"], 1000)
        self.assertLessEqual(d["degenerate_error"], 0.1)

    def test_shared_shading_at_edges(self):
        d = self.sweep(sharing_sweep)
        self.assertTrue(d["finite"])
        self.assertGreater(d["edge_pixels"], 100)
        for rate, edge, inside in zip(d["rates"], d["edge_error"], d["interior_error"]):
            print(f"\n  rate {rate:g}: edges within {edge:.4f} of every sample shaded, the rest within {inside:.4f}")
            bound = SHARING_FINE_BOUND if rate <= SHARING_FINE_RATE else SHARING_EDGE_BOUND
            self.assertLessEqual(edge, bound, rate)  # the edges' samples get points of their own
        # How sharing fails as the rate coarsens: inside the surfaces, one point for many pixels.
        self.assertGreater(d["interior_error"][-1], max(0.1, d["edge_error"][-1]))

    def test_tile_borders(self):
        d = self.sweep(tile_sweep)
        self.assertTrue(d["finite"])
        for bucket, differing, worst in zip(d["buckets"], d["differing"], d["worst"]):
            print(f"\n  buckets of {bucket} pixels: {differing:.4f} of the pixels differ by more than "
                  f"{TILE_ROUNDING:g}, the largest difference {worst:.1e}")
            # Spheres on every border, a filter across them: the one-bucket image to float rounding.
            self.assertEqual(differing, 0.0, bucket)
            self.assertLessEqual(worst, 1e-5, bucket)

    def test_shadow_bias(self):
        d = self.sweep(shadow_sweep)
        self.assertTrue(d["finite"])
        gap_low, gap_high = d["gap"]
        print(f"\n  depth between card and floor over the umbra: {gap_low:.3f} to {gap_high:.3f}")
        for bias, acne, leak in zip(d["biases"], d["bias_acne"], d["bias_leak"]):
            print(f"\n  bias {bias:g}: acne {acne:.4f} of the lit floor, leak {leak:.4f} of the umbra")
            if SHADOW_ACNE_FREE <= bias < gap_low:
                self.assertEqual((acne, leak), (0, 0), bias)
            if bias <= 0.03:
                self.assertGreater(acne, 0.5, bias)
            if bias > gap_high * 1.1:
                self.assertGreaterEqual(leak, 0.99, bias)

    def test_shadow_resolution(self):
        d = self.sweep(shadow_sweep)
        self.assertTrue(d["finite"])
        for resolution, acne, leak in zip(d["resolutions"], d["resolution_acne"], d["resolution_leak"]):
            print(f"\n  map {resolution}: acne {acne:.4f} of the lit floor, leak {leak:.4f} of the umbra")
        acne = d["resolution_acne"]
        self.assertTrue(all(a > b for a, b in zip(acne, acne[1:])), acne)  # finer texels, less acne at one bias
        self.assertGreaterEqual(acne[0], 0.99)
        self.assertLessEqual(acne[-1], 0.02)
        self.assertEqual(d["resolution_leak"], [0] * len(acne))

    def test_noise_at_large_arguments(self):
        d = self.sweep(noise_sweep)
        self.assertTrue(d["finite"])
        for offset, low, high, deviation, distinct in zip(d["offsets"], d["lowest"], d["highest"], d["deviation"],
                                                           d["distinct"]):
            print(f"\n  offset {offset:g}: {low:.3f} to {high:.3f}, deviation {deviation:.4f}, "
                  f"{distinct:.4f} of the pixels distinct")
            self.assertTrue(0 <= low <= high <= 1, offset)
            if offset <= d["holds"]:
                self.assertGreaterEqual(distinct, 0.95, offset)
                self.assertGreaterEqual(deviation, 0.1, offset)
            elif offset < 2 ** 23:
                self.assertLess(distinct, 0.5, offset)  # blocky: the argument's float steps show
            else:
                self.assertEqual((low, high), (0.5, 0.5), offset)  # every float a lattice point

    def test_refract_past_total_internal_reflection(self):
        d = self.sweep(refract_sweep)
        self.assertTrue(d["finite"])
        for sweep in d["sweeps"]:
            angle, error = np.array(sweep["angle"]), np.array(sweep["error"])
            length, exact = np.array(sweep["length"]), np.array(sweep["exact_length"])
            total = exact == 0
            away = np.abs(angle - d["critical"]) >= 0.01 if sweep["eta"] > 1 else np.ones_like(total)
            print(f"\n  eta {sweep['eta']:.4f}, {angle[0]:.5f} to {angle[-1]:.5f} degrees: {int(total.sum())} columns "
                  f"past the critical angle, error at most {error.max():.2e}")
            if away.any():  # the sweep across the critical angle stays within 1e-3 degrees of it
                self.assertLessEqual(float(error[away].max()), 2e-6)
            np.testing.assert_array_equal(length == 0, total)  # 0 exactly where, and only where, RISpec says
            self.assertLessEqual(float(error.max()), 1e-4)  # sqrt(k) of a k that float32 rounds near 0
            np.testing.assert_allclose(length[~total], 1, atol=1e-6)  # unit before: continuous up to the jump to 0

    def edge(self, name):
        return self.sweep(math_edges_sweep)[name]

    def test_math_edges_where_defined(self):
        for name, *_ in EDGES:
            e = self.edge(name)
            for x, value, c in zip(e["x"], e["value"], e["c"]):
                print(f"\n  {e['expression']} at x = {x:g} ({e['pixels']} pixels): {value:.7g} (C: {c:.7g})")
                if math.isfinite(c) and (x == 0 or abs(x) >= FLOAT_MIN):
                    tolerance = 1e-5 + (3 + 2 * abs(x)) * 2 ** -23 if name.startswith("exp") else 1e-5
                    self.assertLessEqual(abs(value - c), tolerance * abs(c) + 1e-6, (name, x))
                elif math.isnan(c) and name in ("sqrt", "pow_cube_root"):
                    self.assertEqual(value, 0, (name, x))  # the prelude's choice where C has NaN
                elif 0 < abs(x) < FLOAT_MIN:
                    self.assertTrue(math.isfinite(value), (name, x))  # GLSL may flush it; the value is not C's

    # Past the edges: a colour that is infinite or NaN reaches the pixel as float's largest
    # (with its sign) or 0, so that the passes after have finite colours to composite and filter
    # (runtime/render/render_stages.cpp, rsl_finiteColor); the filter normalises its weights
    # first, so a large finite colour stays finite (runtime/render/sample_passes.cpp).

    def test_exp_past_overflow_is_the_largest_float(self):
        e = self.edge("exp")  # exp(88.75) and beyond: +inf in C and GLSL
        for x, v, c in zip(e["x"], e["value"], e["c"]):
            if math.isinf(c):
                self.assertEqual(v, LARGEST, x)

    def test_log_of_zero_and_negative_is_finite(self):
        e = self.edge("log")  # log(0) is -inf in C, log(-1) NaN; GLSL leaves both undefined
        values = dict(zip(e["x"], e["value"]))
        self.assertEqual(values[0], -LARGEST)
        self.assertEqual(values[-1], 0.0)

    def test_pow_of_zero_to_a_negative_power_is_the_largest_float(self):
        e = self.edge("pow_inverse")  # the prelude returns 1/0 = +inf there, as C
        self.assertEqual(dict(zip(e["x"], e["value"]))[0], LARGEST)

    def test_filtered_large_value_is_finite(self):
        # exp(87) = 6.1e37 under a 2x2-sample gaussian: every tap's weighted sum would pass float's
        # largest before the division by the weights; normalised first, the pixel is exp(87).
        e = self.edge("exp_filtered")
        self.assertTrue(all(math.isfinite(v) for v in e["value"]), e["value"])
        # exp(89): infinite, then the largest float, weighed by weights that sum to 1 within rounding.
        self.assertLessEqual(abs(e["value"][-1] - LARGEST), 1e-6 * LARGEST)

if __name__ == "__main__":
    tool_tests.run(sys.modules[__name__], ["slrender"])
