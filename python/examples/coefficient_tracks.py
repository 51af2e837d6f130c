"""Coefficient tracks of a probe sequence, and the reconstructed lighting
next to the probe — written to a PNG (matplotlib, no display needed).

    python python/examples/coefficient_tracks.py [FRAMES...] [-o tracks.png] [--filter ema:0.15] [--order 4]

FRAMES are probe images (EXR, .hdr, PFM), a printf pattern or a directory;
without them a synthetic sky (a sun circling the horizon, a lamp that
switches on half-way, a little sensor noise) is written to a temporary
directory first. The top row plots L00 and the three band-1 coefficients
(green channel) of every frame, raw and temporally filtered; the bottom row
shows the last frame of the probe and its order-N SH reconstruction
(Hann-windowed; the same exposure, clamped, sRGB).
"""

from __future__ import annotations

import argparse
import math
import tempfile
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import probelight  # noqa: E402


def synthetic(root: Path, frames: int = 48, size=(256, 128)) -> list[str]:
    """A lat-long sky: a sun circling at 20° elevation, a lamp that switches on at frame frames/2, noise."""
    w, h = size
    v = (np.arange(h) + 0.5) / h
    u = (np.arange(w) + 0.5) / w
    phi, theta = np.pi * v[:, None], np.pi * (2 * u[None, :] - 1)
    d = np.stack([np.sin(phi) * np.sin(theta), np.cos(phi) * np.ones_like(theta), -np.sin(phi) * np.cos(theta)], -1)
    rng = np.random.default_rng(0)
    paths = []
    for k in range(frames):
        a = 2 * math.pi * k / frames
        sun = np.array([math.sin(a) * math.cos(0.35), math.sin(0.35), -math.cos(a) * math.cos(0.35)])
        img = (0.3 + 0.4 * np.clip(d[..., 1:2], 0, None)) * np.array([0.5, 0.7, 1.0])
        img = img + 20 * np.exp(40 * (d @ sun - 1))[..., None] * np.array([1.0, 0.9, 0.75])
        if k >= frames // 2:
            img = img + 4 * np.exp(30 * (d @ np.array([0.0, -0.2, 0.98]) - 1))[..., None] * np.array([1.0, 0.3, 0.1])
        img = img * (1 + 0.05 * rng.standard_normal((h, w, 1)))
        p = root / f"sky_{k:03d}.exr"
        probelight.write_probe(p, img.astype(np.float32))
        paths.append(str(p))
    return paths


def srgb(img: np.ndarray, exposure: float) -> np.ndarray:
    x = np.clip(img * exposure, 0, 1)
    return np.where(x <= 0.0031308, 12.92 * x, 1.055 * np.power(x, 1 / 2.4) - 0.055)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("frames", nargs="*")
    ap.add_argument("-o", "--output", default="coefficient_tracks.png")
    ap.add_argument("--filter", default="ema:0.15", help="temporal filter (the CLI's --filter syntax)")
    ap.add_argument("--order", type=int, default=4)
    ap.add_argument("--fps", type=float, default=24.0)
    a = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        frames = a.frames or synthetic(Path(tmp))
        raw = list(probelight.project_sequence(frames, order=a.order, fps=a.fps))
        smooth = list(probelight.project_sequence(frames, order=a.order, fps=a.fps, filter=a.filter))
        last = probelight.read_probe(raw[-1].source)
    t = np.array([f.time for f in raw])
    R = np.stack([f.coefficients for f in raw])  # (frames, n², 3)
    S = np.stack([f.coefficients for f in smooth])
    h, w = last.shape[:2]
    # a Hann window against ringing around the sun (Sloan 2008): the reconstruction stays >= 0 nearly everywhere
    recon = probelight.sh.reconstruct(probelight.sh.window(S[-1], "hanning"), w, h)
    exposure = 0.5 / max(float(np.median(last)), 1e-6)

    fig = plt.figure(figsize=(11, 6.5), constrained_layout=True)
    grid = fig.add_gridspec(2, 4)
    for k, (i, name) in enumerate([(0, "L₀₀"), (1, "L₁,₋₁ (y)"), (2, "L₁,₀ (z)"), (3, "L₁,₁ (x)")]):
        ax = fig.add_subplot(grid[0, k])
        ax.plot(t, R[:, i, 1], color="0.6", lw=1, label="raw")
        ax.plot(t, S[:, i, 1], color="C0", lw=2, label=a.filter)
        ax.set_title(f"{name}, green")
        ax.set_xlabel("time (s)")
        if k == 0:
            ax.set_ylabel("radiance × sr")
            ax.legend(fontsize=8)
    for k, (img, title) in enumerate([(last, f"probe, frame {raw[-1].index}"), (recon, f"order-{a.order} SH reconstruction ({a.filter}, Hann window)")]):
        ax = fig.add_subplot(grid[1, 2 * k : 2 * k + 2])
        ax.imshow(srgb(img, exposure))
        ax.set_title(title)
        ax.axis("off")
    fig.suptitle(f"probelight: {len(raw)} frames, order {a.order} ({a.order ** 2} coefficients)")
    fig.savefig(a.output, dpi=100)
    print(f"wrote {a.output}")


if __name__ == "__main__":
    main()
