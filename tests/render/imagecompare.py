"""Image comparison for the renderer's accuracy tests: FLIP and PSNR as the
reference table (../shared/refscenes/ref/aqsis_quality.tsv) measures them:
RGB clamped to [0, 1], sRGB-encoded, mean LDR-FLIP at 67 pixels per degree,
PSNR = 10 log10(1 / MSE)."""
import math
import os
import subprocess
import tempfile

import flip_evaluator as flip
import numpy as np


def load_rgba(path):
    """RGBA as float64 (FLIP's loader gives RGB; alpha comes through oiiotool)."""
    rgb = np.asarray(flip.load(path), dtype=np.float64)
    with tempfile.TemporaryDirectory() as tmp:
        alpha_path = os.path.join(tmp, "alpha.exr")
        subprocess.run(["oiiotool", path, "--ch", "A,A,A", "-o", alpha_path], check=True, capture_output=True)
        alpha = np.asarray(flip.load(alpha_path), dtype=np.float64)[:, :, :1]
    return np.concatenate([rgb, alpha], axis=2)


def srgb(x):
    x = np.clip(x, 0.0, 1.0)
    return np.where(x <= 0.0031308, 12.92 * x, 1.055 * np.power(x, 1 / 2.4) - 0.055)


def metrics(test_path, ref_path):
    """(mean FLIP, PSNR in dB) of the RGB of two images of the same size."""
    test = load_rgba(test_path)[:, :, :3]
    ref = load_rgba(ref_path)[:, :, :3]
    if test.shape != ref.shape:
        raise ValueError(f"{test_path} is {test.shape[1]}x{test.shape[0]}, {ref_path} is {ref.shape[1]}x{ref.shape[0]}")
    return rgb_metrics(test, ref)


def rgb_metrics(test, ref):
    """metrics() of two linear RGB arrays already loaded."""
    t, r = srgb(test), srgb(ref)
    _, mean_flip, _ = flip.evaluate(r.astype(np.float32), t.astype(np.float32), "LDR")
    mse = float(np.mean((t - r) ** 2))
    psnr = math.inf if mse == 0 else 10 * math.log10(1 / mse)
    return float(mean_flip), psnr


def grain(path, cx, cy, radius):
    """Mean pixel-scale noise in a disc: each sRGB luminance's distance from the
    median of its 3x3 neighbourhood. A median follows edges and gradients (a
    highlight's rim, a reflected horizon), so what remains is noise of a pixel
    or two: speckles."""
    lum = srgb(load_rgba(path)[:, :, :3]).mean(axis=2)
    h, w = lum.shape
    around = np.stack([lum[1 + dy:h - 1 + dy, 1 + dx:w - 1 + dx] for dy in (-1, 0, 1) for dx in (-1, 0, 1)])
    residual = np.abs(lum[1:-1, 1:-1] - np.median(around, axis=0))
    ys, xs = np.mgrid[1:h - 1, 1:w - 1]
    inside = (xs - cx) ** 2 + (ys - cy) ** 2 <= radius * radius
    return float(np.mean(residual[inside]))


def load_rgba_many(paths):
    """load_rgba() of each path, their alphas taken out by one oiiotool process: a process per
    image costs about 0.2 s, more than many small renders."""
    with tempfile.TemporaryDirectory() as tmp:
        command = ["oiiotool"]
        for i, path in enumerate(paths):
            command += [path, "--ch", "A,A,A", "-o", os.path.join(tmp, f"alpha{i}.exr")]
        subprocess.run(command, check=True, capture_output=True)
        images = []
        for i, path in enumerate(paths):
            rgb = np.asarray(flip.load(path), dtype=np.float64)
            alpha = np.asarray(flip.load(os.path.join(tmp, f"alpha{i}.exr")), dtype=np.float64)[:, :, :1]
            images.append(np.concatenate([rgb, alpha], axis=2))
    return images
