#!/usr/bin/env python3
"""End to end on raw frames from a file: `probelight project - --raw WxH < FILE`
against numpy reading the same file, in one run.

Writes two raw rgbf32le files (N frames of random positive radiance each):
a 2400x1200 lat-long and a 1700x1700 mirror ball (inscribed disc), then for
each file times

* probelight: the whole process (start-up, table set-up, reading stdin,
  sanitising, projection, JSON output), `--threads 1` and all threads;
* numpy: the frame loop only (np.fromfile of one frame, then the projection;
  table set-up excluded), BLAS pinned to one thread:
    - lat-long: separable projection (per-row Fourier sums by one batched
      sgemm against cos/sin tables, then the per-row Legendre factors), local
      frame rotated to the world by a fixed n^2 x n^2 matrix;
    - mirror ball: precomputed basis x solid-angle table B (P x n^2, float32),
      coefficients = B.T @ img (one sgemm).

Both compute order-4 radiance SH with probelight's conventions (real SH, no
Condon-Shortley phase, index l(l+1)+m, +Y up, -Z forward; pixel-centre
directions; exact solid angles). The numpy coefficients are checked against
probelight's output on every frame (max |diff| / max |L00|).

    python3 bench/raw_vs_numpy.py BIN [--frames 30] [--repeat 3] [--dir DIR]
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

for v in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[v] = "1"
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
ap = argparse.ArgumentParser()
ap.add_argument("bin")
ap.add_argument("--frames", type=int, default=30)
ap.add_argument("--dir", default=None)
ap.add_argument("--order", type=int, default=4)
ap.add_argument("--repeat", type=int, default=3, help="rounds; each contender's best time is reported")
args = ap.parse_args()
sys.argv = sys.argv[:1]  # numpy_baseline parses its own arguments on import
import numpy_baseline as nb  # noqa: E402  (basis, equirect, to_world_from_local)

ORDER = args.order
N2 = ORDER * ORDER


def write_frames(path, h, w, n):
    rng = np.random.default_rng(7)
    with open(path, "wb") as f:
        for _ in range(n):
            rng.random((h, w, 3), dtype=np.float32).tofile(f)


def run_probelight(path, w, h, mapping, threads):
    out = path + f".t{threads}.json"
    cmd = [args.bin, "project", "-", "--raw", f"{w}x{h}", "--mapping", mapping, "--order", str(ORDER), "-q", "-o", out]
    if threads:
        cmd += ["--threads", str(threads)]
    with open(path, "rb") as stdin:
        t0 = time.perf_counter()
        subprocess.run(cmd, stdin=stdin, check=True)
        t = time.perf_counter() - t0
    with open(out) as f:
        frames = json.load(f)["frames"]
    return t, np.array([fr["coefficients"] for fr in frames])


def numpy_latlong(path, w, h, n):
    _, _, th, ph, om = nb.equirect(w, h)
    lam = -th
    ms = np.arange(ORDER)
    T = np.concatenate([np.cos(np.outer(lam, ms)), np.sin(np.outer(lam, ms[1:]))], axis=1).astype(np.float32)
    Pbar = nb.basis(ORDER, np.sin(ph), np.zeros_like(ph), np.cos(ph)) * om[:, None]
    col = np.zeros(N2, dtype=int)
    fac = np.zeros(N2, dtype=int)
    for l in range(ORDER):
        for m in range(-l, l + 1):
            i = l * (l + 1) + m
            col[i] = m if m >= 0 else ORDER - 1 + (-m)
            fac[i] = l * (l + 1) + abs(m)
    F = Pbar[:, fac]
    M = nb.to_world_from_local(ORDER, np.eye(N2))  # world = M @ local
    out = []
    t0 = time.perf_counter()
    with open(path, "rb") as f:
        for _ in range(n):
            img = np.fromfile(f, dtype="<f4", count=h * w * 3).reshape(h, w, 3)
            S = np.matmul(img.transpose(0, 2, 1), T)
            loc = np.einsum("hi,hci->ic", F, S[:, :, col].astype(np.float64))
            out.append(M @ loc)
    return time.perf_counter() - t0, np.array(out)


def disc_area(x0, x1, y0, y1):
    """Area of [x0,x1]x[y0,y1] inside the unit disc, closed form."""
    def A(x, y):  # signed area of [0,x]x[0,y] inside the disc
        sx, sy = np.sign(x), np.sign(y)
        x, y = np.minimum(np.abs(x), 1.0), np.minimum(np.abs(y), 1.0)
        xc = np.sqrt(np.clip(1 - y * y, 0, 1))
        a = np.minimum(x, xc)
        Fi = lambda s: 0.5 * (s * np.sqrt(np.clip(1 - s * s, 0, 1)) + np.arcsin(s))  # noqa: E731
        return sx * sy * (y * a + np.where(x > a, Fi(x) - Fi(a), 0.0))
    return A(x1, y1) - A(x0, y1) - A(x1, y0) + A(x0, y0)


def mirror_ball_table(n):
    """Directions and exact solid angles of the inscribed mirror ball
    (crates/probe/src/mapping/mirror_ball.rs): Omega = 4 area(pixel ∩ disc);
    rim pixels (cut by the disc) get their solid-angle-weighted mean
    direction, here by 32x32 supersampling."""
    e = np.arange(n + 1) / n * 2 - 1  # pixel edges, x right
    x0, x1 = e[:-1][None, :], e[1:][None, :]
    y1, y0 = -e[:-1][:, None], -e[1:][:, None]  # row 0 on top, y up
    om = 4.0 * disc_area(x0, x1, y0, y1)
    xc, yc = (x0 + x1) / 2 + 0 * y0, (y0 + y1) / 2 + 0 * x0
    r2 = xc * xc + yc * yc
    s = np.sqrt(np.clip(1 - r2, 0, 1))
    d = np.stack([2 * xc * s, 2 * yc * s, 1 - 2 * r2], axis=-1)
    corners_in = [(a * a + b * b) <= 1 for a in (x0, x1) for b in (y0, y1)]
    rim = (om > 0) & ~np.logical_and.reduce(corners_in)
    jj, ii = np.nonzero(rim)
    k = 32
    sub = (np.arange(k) + 0.5) / k * (2.0 / n)
    X = (e[ii][:, None, None] + sub[None, None, :]) + 0 * sub[None, :, None]
    Y = (-e[jj][:, None, None] - sub[None, :, None]) + 0 * sub[None, None, :]
    R2 = X * X + Y * Y
    inside = R2 <= 1
    S = np.sqrt(np.clip(1 - R2, 0, 1))
    D = np.stack([2 * X * S, 2 * Y * S, 1 - 2 * R2], axis=-1) * inside[..., None]
    m = D.sum(axis=(1, 2))
    norm = np.linalg.norm(m, axis=1, keepdims=True)
    # a sliver no subsample hits lies at the rim, which sees -Z
    m = np.where(norm > 0, m / np.maximum(norm, 1e-300), np.array([0.0, 0.0, -1.0]))
    d[jj, ii] = m
    d[om == 0] = 0
    return d, om


def numpy_ball(path, n, frames):
    d, om = mirror_ball_table(n)
    B = (nb.basis(ORDER, d[..., 0].ravel(), d[..., 1].ravel(), d[..., 2].ravel()) * om.ravel()[:, None]).astype(np.float32)
    out = []
    t0 = time.perf_counter()
    with open(path, "rb") as f:
        for _ in range(frames):
            img = np.fromfile(f, dtype="<f4", count=n * n * 3).reshape(-1, 3)
            out.append((B.T @ img).astype(np.float64))
    return time.perf_counter() - t0, np.array(out), om.sum()


def main():
    n = args.frames
    d = args.dir or tempfile.mkdtemp(prefix="raw_vs_numpy.")
    cases = [("lat-long", "equirect", 2400, 1200), ("mirror ball", "mirror-ball", 1700, 1700)]
    print(f"numpy {np.__version__}, python {sys.version.split()[0]}, {n} frames per file, order {ORDER}, best of {args.repeat} interleaved rounds")
    rows = []
    for name, mapping, w, h in cases:
        path = os.path.join(d, f"{mapping}_{w}x{h}.rgbf32le")
        write_frames(path, h, w, n)
        subprocess.run(["cat", path], stdout=subprocess.DEVNULL, check=True)  # page cache warm
        # best of --repeat rounds, the three contenders interleaved in each
        # round, so that a burst of load on this shared machine hits one
        # round rather than one contender
        t1 = ta = tn = float("inf")
        for _ in range(args.repeat):
            t, c1 = run_probelight(path, w, h, mapping, 1)
            t1 = min(t1, t)
            t, ca = run_probelight(path, w, h, mapping, None)
            ta = min(ta, t)
            if mapping == "equirect":
                t, cn = numpy_latlong(path, w, h, n)
                what = "numpy separable"
            else:
                t, cn, total = numpy_ball(path, w, n)
                what = "numpy table"
                assert abs(total - 4 * np.pi) < 1e-9, total
            tn = min(tn, t)
        l00 = np.abs(c1[:, 0]).max()
        err = max(np.abs(c1 - cn).max(), np.abs(ca - cn).max()) / l00
        mpix = w * h * n / 1e6
        rows.append((name, w, h, what, n / tn, mpix / tn, n / t1, mpix / t1, n / ta, mpix / ta, err))
        os.remove(path)
    print()
    print("| frames | numpy frames/s | numpy Mpix/s | probelight 1 thread frames/s | Mpix/s | ratio | probelight all threads frames/s | Mpix/s | ratio | max diff / L00 |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for name, w, h, what, nf, nm, f1, m1, fa, ma, err in rows:
        print(f"| {name} {w}x{h} vs {what} | {nf:.1f} | {nm:.0f} | {f1:.1f} | {m1:.0f} | **{m1 / nm:.1f}x** | {fa:.1f} | {ma:.0f} | **{ma / nm:.1f}x** | {err:.1e} |")
    bad = [r for r in rows if r[-1] > 1e-4]
    if bad:
        sys.exit(f"numpy and probelight disagree: {[(r[0], r[-1]) for r in bad]}")


main()
