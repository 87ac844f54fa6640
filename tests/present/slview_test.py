"""slview in a virtual X server (Xvfb) on lavapipe, with the validation
layer on (SHADETREE_VALIDATE=1 from CTest): the first still frame is what
slrender writes for the same scene, the camera moves as its controls say,
frames while it moves are previews, and bad input gets a clear message."""
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "render"))
import imagecompare  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
import tool_tests  # noqa: E402

ARGS = None
DISPLAY = None  # the module's X server (setUpModule)


def setUpModule():
    global DISPLAY
    DISPLAY = tool_tests.VirtualDisplay()


def tearDownModule():
    DISPLAY.close()

# A green square at the pivot (the middle of the view, 5 ahead) and a red ball
# nearer the eye, to the right: when the camera moves around the pivot, the ball
# shifts on screen against it the way the camera went.
PARALLAX_RIB = """Format 160 120 1
PixelSamples 2 2
Display "parallax.exr" "exr" "rgba"
Projection "perspective" "fov" [40]
Translate 0 0 5
WorldBegin
  Surface "constant"
  AttributeBegin
    Color [0 0.8 0]
    Polygon "P" [-3 -3 0  3 -3 0  3 3 0  -3 3 0]
  AttributeEnd
  AttributeBegin
    Color [1 0 0]
    Translate 0.8 0 -2
    Sphere 0.3 -0.3 0.3 360
  AttributeEnd
WorldEnd
"""


def srgb8(linear):
    c = np.clip(linear, 0.0, 1.0)
    e = np.where(c <= 0.0031308, 12.92 * c, 1.055 * np.power(c, 1 / 2.4) - 0.055)
    return np.round(e * 255.0)


class Slview(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="slview_")
        self.addCleanup(shutil.rmtree, self.dir, True)

    def view(self, rib, *args, cwd=None, env=None):
        cmd = [ARGS.slview, rib, *args]
        return subprocess.run(cmd, cwd=cwd or self.dir, env=env or DISPLAY.env, capture_output=True, text=True, timeout=300)

    def screenshot(self, rib, *args, cwd=None):
        out = os.path.join(self.dir, f"shot{len(os.listdir(self.dir))}.png")
        r = self.view(rib, "--screenshot", out, *args, cwd=cwd)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertNotIn("validation", r.stderr)
        return np.round(imagecompare.load_rgba(out)[:, :, :3] * 255.0)

    def parallax(self, *args):
        with open(os.path.join(self.dir, "parallax.rib"), "w") as f:
            f.write(PARALLAX_RIB)
        return self.screenshot("parallax.rib", *args)

    def red_centroid(self, image):
        red = (image[:, :, 0] > 128) & (image[:, :, 1] < 64)
        self.assertGreater(red.sum(), 20, "the red ball is in view")
        ys, xs = np.nonzero(red)
        return xs.mean(), ys.mean()

    def test_the_first_frame_is_what_slrender_writes(self):
        # quadrics (one frame) and spot_shadow (a shadow map's frame and MakeShadow first).
        for scene in ("quadrics", "spot_shadow"):
            work = os.path.join(self.dir, scene)
            shutil.copytree(os.path.join(ARGS.shared, "refscenes"), work)
            rib = os.path.join("scenes", scene + ".rib")
            shot = self.screenshot(rib, "--frames", "1", cwd=work)
            r = subprocess.run([ARGS.slrender, rib, "-o", "ours.exr"], cwd=work, capture_output=True, text=True, timeout=300)
            self.assertEqual(r.returncode, 0, r.stderr)
            expected = srgb8(imagecompare.load_rgba(os.path.join(work, "ours.exr"))[:, :, :3])
            self.assertEqual(shot.shape, expected.shape)
            # The same renderer and camera: only the 8-bit rounding of the same floats may differ.
            worst = float(np.abs(shot - expected).max())
            print(f"\n  {scene}: largest difference from slrender's image {worst:.0f} of 255")
            self.assertLessEqual(worst, 1.0)

    def test_a_quality_preset_renders_as_slrender_does(self):
        # --quality final (8x8 samples at 0.25) for the still frames, as slrender --quality final.
        work = os.path.join(self.dir, "quadrics")
        shutil.copytree(os.path.join(ARGS.shared, "refscenes"), work)
        rib = os.path.join("scenes", "quadrics.rib")
        shot = self.screenshot(rib, "--frames", "1", "--quality", "final", cwd=work)
        r = subprocess.run([ARGS.slrender, rib, "--quality", "final", "-o", "final.exr"], cwd=work, capture_output=True, text=True,
                           timeout=300)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertLessEqual(float(np.abs(shot - srgb8(imagecompare.load_rgba(os.path.join(work, "final.exr"))[:, :, :3])).max()), 1.0)
        self.assertGreater(float(np.abs(shot - self.screenshot(rib, "--frames", "1", cwd=work)).max()), 8.0)  # not the RIB's 2x2

    def test_orbit_moves_the_camera_around_the_pivot(self):
        still = self.red_centroid(self.parallax("--frames", "3"))
        # The camera goes right (yaw) or up (pitch) around the square: the nearer ball shifts left or down.
        right = self.red_centroid(self.parallax("--frames", "3", "--orbit", "20", "0"))
        up = self.red_centroid(self.parallax("--frames", "3", "--orbit", "0", "20"))
        print(f"\n  red ball at {still}, after yaw {right}, after pitch {up}")
        self.assertLess(right[0], still[0] - 5)
        self.assertGreater(up[1], still[1] + 5)
        # A full turn comes back to the RIB's view.
        turned = self.parallax("--frames", "3", "--orbit", "360", "0")
        self.assertLessEqual(float(np.abs(turned - self.parallax("--frames", "1")).max()), 1.0)

    def test_a_resized_window_shows_the_frame_at_its_new_size(self):
        # --resize after the first frame: the swapchain is made again, and the frame after is
        # rendered at the window's new size, as slrender renders --width/--height.
        work = os.path.join(self.dir, "quadrics")
        shutil.copytree(os.path.join(ARGS.shared, "refscenes"), work)
        rib = os.path.join("scenes", "quadrics.rib")
        shot = self.screenshot(rib, "--frames", "3", "--resize", "400", "300", cwd=work)
        self.assertEqual(shot.shape, (300, 400, 3))
        r = subprocess.run([ARGS.slrender, rib, "--width", "400", "--height", "300", "-o", "resized.exr"], cwd=work,
                           capture_output=True, text=True, timeout=300)
        self.assertEqual(r.returncode, 0, r.stderr)
        expected = srgb8(imagecompare.load_rgba(os.path.join(work, "resized.exr"))[:, :, :3])
        self.assertLessEqual(float(np.abs(shot - expected).max()), 1.0)

    def test_frames_while_the_camera_moves_are_previews(self):
        # The frame the camera moved in: the draft preset (one sample per pixel) at half size, each pixel shown 2x2;
        # the next is at the RIB's quality, whose pixels differ within such blocks at edges.
        moving = self.parallax("--frames", "2", "--orbit", "20", "0")
        refined = self.parallax("--frames", "3", "--orbit", "20", "0")
        blocks = lambda im: bool((im[0::2, 0::2] == im[1::2, 1::2]).all() and (im[0::2, 0::2] == im[0::2, 1::2]).all())
        self.assertTrue(blocks(moving))
        self.assertFalse(blocks(refined))
        # The moving frame carries the first frame's meshes into its camera; the still one dices anew.
        r = self.view("parallax.rib", "--frames", "3", "--orbit", "20", "0")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertRegex(r.stdout, r"frame 2: moving: draft at half size, .*meshes 0 diced, 0 kept, 2 moved")
        self.assertRegex(r.stdout, r"frame 3: drawn, .*meshes 2 diced, 0 kept, 0 moved")

    def test_a_moving_frame_is_the_draft_preset_at_half_size(self):
        # quadrics (lit, checked): the frame the camera moved in, shown 2x2, against the still frame
        # of the same camera rendered by --quality draft in a window of half the size; and against
        # the RIB's own quality there (2x2 samples at rate 1), which the moving frame is not.
        work = os.path.join(self.dir, "moving")
        shutil.copytree(os.path.join(ARGS.shared, "refscenes"), work)
        rib = os.path.join("scenes", "quadrics.rib")
        moving = self.screenshot(rib, "--frames", "2", "--orbit", "5", "0", cwd=work)[0::2, 0::2]
        half = ("--frames", "3", "--orbit", "5", "0", "--width", "160", "--height", "120")
        draft = self.screenshot(rib, *half, "--quality", "draft", cwd=work)
        own = self.screenshot(rib, *half, cwd=work)
        self.assertEqual(moving.shape, draft.shape)
        to_draft, to_own = np.abs(moving - draft).max(axis=2), np.abs(moving - own).max(axis=2)
        print(f"\n  moving frame against draft: mean {to_draft.mean():.2f}, {(to_draft > 8).mean():.1%} of pixels beyond 8;"
              f" against the RIB's quality: mean {to_own.mean():.2f}, {(to_own > 8).mean():.1%} of pixels beyond 8")
        # The moving frame carries the first frame's meshes (diced at rate 1 for the full-size
        # camera), the still draft frame dices its own: their triangles differ, so samples near
        # outlines and the shading points chosen among them do (measured: 0.5 % of pixels beyond
        # 8); the RIB's quality differs wherever shading varies (11 %).
        self.assertLess(to_draft.mean(), 0.6)
        self.assertLess((to_draft > 8).mean(), 0.015)
        self.assertGreater((to_own > 8).mean(), 0.05)

    def test_a_parameter_change_relights_the_kept_g_buffer(self):
        # --set after the first frame: a light's intensity and plastic's Kd, which only the lighting
        # reads; the frame after is relit, and is what slrender renders with those values in the RIB.
        work = os.path.join(self.dir, "displacement")
        shutil.copytree(os.path.join(ARGS.shared, "refscenes"), work)
        rib = os.path.join("scenes", "displacement.rib")
        out = os.path.join(self.dir, "set.png")
        r = self.view(rib, "--frames", "2", "--set", "light 2 intensity=0.4", "--set", "surface plastic Kd=0.3",
                      "--screenshot", out, cwd=work)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertNotIn("validation", r.stderr)
        self.assertRegex(r.stdout, r"frame 1: drawn")
        self.assertRegex(r.stdout, r"frame 2: relit")
        expected = self.slrender_edited(work, rib, (('"intensity" [0.85]', '"intensity" [0.4]'), ('"Kd" [0.75]', '"Kd" [0.3]'),
                                                    ('"Kd" [0.7]', '"Kd" [0.3]')))
        shot = np.round(imagecompare.load_rgba(out)[:, :, :3] * 255.0)
        self.assertLessEqual(float(np.abs(shot - expected).max()), 1.0)
        # A --set that names nothing, or cannot be read, says so.
        r = self.view(rib, "--frames", "2", "--set", "light 9 intensity=0.4", cwd=work)
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertIn("no light '9' (LightSource handles)", r.stderr)
        r = self.view(rib, "--frames", "2", "--set", "light 2 intensity", cwd=work)
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("NAME=VALUE", r.stderr)

    def slrender_edited(self, work, rib, edits):
        """slrender's image, as 8-bit sRGB, of `rib` (in `work`) with each (old, new) of `edits` made
        in its text (every old there)."""
        with open(os.path.join(work, rib)) as f:
            text = f.read()
        for old, new in edits:
            self.assertIn(old, text)
            text = text.replace(old, new)
        with open(os.path.join(work, "edited.rib"), "w") as f:
            f.write(text)
        r = subprocess.run([ARGS.slrender, "edited.rib", "-o", "edited.exr"], cwd=work, capture_output=True, text=True, timeout=300)
        self.assertEqual(r.returncode, 0, r.stderr)
        return srgb8(imagecompare.load_rgba(os.path.join(work, "edited.exr"))[:, :, :3])

    def spot_shadow_edited(self, edits, *args):
        """spot_shadow viewed with `args` (--set ...), and slrender's image of the RIB with each
        (old, new) of `edits` made in its text: both as 8-bit sRGB, and slview's output."""
        work = os.path.join(self.dir, "spot_shadow")
        shutil.copytree(os.path.join(ARGS.shared, "refscenes"), work)
        rib = os.path.join("scenes", "spot_shadow.rib")
        out = os.path.join(self.dir, "edited.png")
        r = self.view(rib, "--frames", "2", *args, "--screenshot", out, cwd=work)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertNotIn("validation", r.stderr)
        expected = self.slrender_edited(work, rib, edits)
        unedited = self.screenshot(rib, "--frames", "1", cwd=work)
        return np.round(imagecompare.load_rgba(out)[:, :, :3] * 255.0), expected, unedited, r.stdout

    def test_a_moved_shadowed_light_makes_its_shadow_map_again(self):
        # The shadowed spot moved by (1, 0, 1.5), from and to: its shadow map's frame is rendered
        # again with its camera moved alike (a RIB does so with a Translate before the camera's
        # transform), then MakeShadow, then the kept G-buffer is lit again.
        shot, expected, unmoved, stdout = self.spot_shadow_edited(
            [('"from" [-6 6 1.5] "to" [0.3 0.3 0.3]', '"from" [-5 6 3] "to" [1.3 0.3 1.8]'),
             ("8.60119 1]\n", "8.60119 1]\n  Translate -1 0 -1.5\n")],
            "--set", "light 2 from=-5 6 3", "--set", "light 2 to=1.3 0.3 1.8")
        self.assertRegex(stdout, r"frame 2: relit after shadow map spot.shad was made again")
        # Moved shadows: many pixels change; all as slrender renders the edited RIB.
        self.assertGreater(int((np.abs(shot - unmoved) > 8).any(axis=2).sum()), 2000)
        self.assertLessEqual(float(np.abs(shot - expected).max()), 1.0)

    def test_a_light_switched_off_is_relit(self):
        # "light 3 off" (the panel's checkbox calls the same switch): the blue spot's light is gone,
        # as Illuminate 3 0 in the RIB makes it, and the G-buffer is kept.
        shot, expected, unswitched, stdout = self.spot_shadow_edited(
            [('"beamdistribution" [1]\n', '"beamdistribution" [1]\n    Illuminate 3 0\n')], "--set", "light 3 off")
        self.assertRegex(stdout, r"frame 2: relit,")
        self.assertGreater(int((np.abs(shot - unswitched) > 8).any(axis=2).sum()), 1000)
        self.assertLessEqual(float(np.abs(shot - expected).max()), 1.0)

    def test_the_panel_is_drawn_over_the_frame(self):
        # --panel with --frames: the panel (ImGui, at the top left, 340 pixels wide) over the same
        # frame; beyond it the image is the frame's.
        work = os.path.join(self.dir, "displacement")
        shutil.copytree(os.path.join(ARGS.shared, "refscenes"), work)
        rib = os.path.join("scenes", "displacement.rib")
        plain = self.screenshot(rib, "--frames", "1", "--width", "640", cwd=work)
        panel = self.screenshot(rib, "--frames", "1", "--width", "640", "--panel", cwd=work)
        self.assertEqual(plain.shape, panel.shape)
        inside = np.abs(panel[8:400, 8:340] - plain[8:400, 8:340]).max(axis=2) > 8
        print(f"\n  the panel changed {inside.mean():.0%} of its area")
        self.assertGreater(inside.mean(), 0.3)
        self.assertEqual(float(np.abs(panel[:, 360:] - plain[:, 360:]).max()), 0.0)

    def edit_while_viewing(self, work, rib, shader, texts, *args, frames=60):
        """Starts slview; after its first frame writes texts[0] over `shader`, and each next text
        once a frame says the edit before it was taken (reloaded, or reported as not compiling);
        then lets it run to the end of its counted frames (a frame with nothing new waits 50 ms)."""
        out = os.path.join(self.dir, f"live{len(os.listdir(self.dir))}.png")
        cmd = [ARGS.slview, rib, "--frames", str(frames), "--screenshot", out, *args]
        p = subprocess.Popen(cmd, cwd=work, env=DISPLAY.env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        lines, pending = [], list(texts)
        for line in p.stdout:
            lines.append(line)
            taken = "with the shaders reloaded" in line or "a shader edit did not compile" in line
            if pending and (line.startswith("slview: frame 1:") or (taken and len(pending) < len(texts))):
                with open(os.path.join(work, shader), "w") as f:
                    f.write(pending.pop(0))
            if not pending and taken and sum("reloaded" in l or "did not compile" in l for l in lines) == len(texts):
                break
        rest, stderr = p.communicate(timeout=300)
        self.assertEqual(p.returncode, 0, stderr)
        self.assertNotIn("validation", stderr)
        return "".join(lines) + rest, stderr, np.round(imagecompare.load_rgba(out)[:, :, :3] * 255.0)

    def test_an_edited_shader_is_compiled_again_and_shown(self):
        work = os.path.join(self.dir, "quadrics")
        shutil.copytree(os.path.join(ARGS.shared, "refscenes"), work)
        rib = os.path.join("scenes", "quadrics.rib")
        shader = os.path.join("shaders", "showst.sl")
        with open(os.path.join(work, shader)) as f:
            original = f.read()
        # A value set by the user (--set, the panel's path): checks half as dark as the RIB's.
        user = ("--set", "surface showst checkdark=0.8")
        # showst without its facing-ratio term, then a typo in it, then the typo fixed.
        flat = original.replace("(0.25 + 0.75 * facing)", "1")
        self.assertNotEqual(flat, original)
        broken = flat.replace("float facing", "flot facing")
        stdout, stderr, shot = self.edit_while_viewing(work, rib, shader, [flat, broken, flat], *user)
        self.assertEqual(stderr.count("reloaded shader 'showst'"), 2, stderr)
        # The typo: its place (file:line:col), frames still coming, the last good shader shown.
        self.assertIn("shader 'showst' no longer compiles; the last good one stays", stderr)
        self.assertRegex(stderr, r"showst\.sl:\d+:\d+:")
        self.assertRegex(stdout, r"did not compile\n(.*\n)*slview: frame \d+:")
        # The end: the fixed shader with the user's value, as slrender renders them.
        with open(os.path.join(work, rib)) as f:
            text = f.read()
        # Every instance of showst takes it: the one without a value and the one with checkdark 1.
        for old in ('Surface "showst"\n', '"float checkdark" [1]'):
            self.assertIn(old, text)
        text = text.replace('Surface "showst"\n', 'Surface "showst" "float checkdark" [0.8]\n')
        with open(os.path.join(work, "expected.rib"), "w") as f:
            f.write(text.replace('"float checkdark" [1]', '"float checkdark" [0.8]'))
        r = subprocess.run([ARGS.slrender, "expected.rib", "-o", "expected.exr"], cwd=work, capture_output=True, text=True,
                           timeout=300)
        self.assertEqual(r.returncode, 0, r.stderr)
        expected = srgb8(imagecompare.load_rgba(os.path.join(work, "expected.exr"))[:, :, :3])
        self.assertLessEqual(float(np.abs(shot - expected).max()), 1.0)

    def test_a_g_buffer_channel_is_shown_as_slrender_writes_it(self):
        # --channel N: the frame's normals (through the renderer's output variables), a normal's
        # [-1, 1] shown as [0, 1], against slrender's "N" display of the same frame.
        work = os.path.join(self.dir, "quadrics")
        shutil.copytree(os.path.join(ARGS.shared, "refscenes"), work)
        rib = os.path.join("scenes", "quadrics.rib")
        shot = self.screenshot(rib, "--frames", "1", "--channel", "N", cwd=work)
        with open(os.path.join(work, rib)) as f:
            text = f.read()
        text = text.replace('Display "quadrics.exr" "exr" "rgba"', 'Display "normals.exr" "exr" "N"')
        with open(os.path.join(work, "normals.rib"), "w") as f:
            f.write(text)
        r = subprocess.run([ARGS.slrender, "normals.rib"], cwd=work, capture_output=True, text=True, timeout=300)
        self.assertEqual(r.returncode, 0, r.stderr)
        normals = imagecompare.load_rgba(os.path.join(work, "normals.exr"))[:, :, :3]
        expected = np.round(np.clip(normals * 0.5 + 0.5, 0.0, 1.0) * 255.0)
        self.assertGreater(float(np.abs(normals).max()), 0.5)  # there are normals to see
        self.assertLessEqual(float(np.abs(shot - expected).max()), 1.0)

    def test_bad_input_gets_a_clear_message(self):
        with open(os.path.join(self.dir, "parallax.rib"), "w") as f:
            f.write(PARALLAX_RIB)
        env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
        r = subprocess.run([ARGS.slview, "parallax.rib", "--frames", "1"], cwd=self.dir, env=env, capture_output=True,
                           text=True, timeout=120)
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertIn("xvfb-run", r.stderr)
        r = self.view("parallax.rib", "--screenshot", "x.png")
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("--screenshot needs --frames", r.stderr)
        with open(os.path.join(self.dir, "broken.rib"), "w") as f:
            f.write("WorldBegin\n  Sphere 1 -1\nWorldEnd\n")
        r = self.view("broken.rib", "--frames", "1")
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertIn("broken.rib:2", r.stderr)
        # A channel the frame does not have: said, and the frame still shows (as 0).
        r = self.view("parallax.rib", "--frames", "1", "--channel", "nosuch")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("'nosuch' is no global and no output parameter", r.stderr)
        self.assertFalse(os.path.exists(os.path.join(self.dir, "x.png")))


if __name__ == "__main__":
    tool_tests.run(sys.modules[__name__], ['slview', 'slrender'])
