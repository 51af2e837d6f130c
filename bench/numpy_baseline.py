#!/usr/bin/env python3
"""numpy baselines for the SH projection L_lm = sum_p L_p Y_lm(w_p) Omega_p.

Same quadrature as crates/project (pixel-centre directions, exact solid
angles, probelight's real-SH convention), done the way a numpy user would:

* table     : precomputed basis x weight matrix B (P x n^2, float32), then
              coefficients = B.T @ img   (one BLAS sgemm per frame)
* separable : lat-long only: per-row Fourier sums img @ [cos|sin] tables
              (one sgemm), then per-row Legendre factors (einsum)

Prints Mpix/s (whole image pixels per second, best of --repeat runs) for
orders 3, 4, 5 on a 2400x1200 lat-long and a 1700x1700 mirror ball, and
checks that the two lat-long variants agree.

    python3 bench/numpy_baseline.py [--repeat 5] [--threads N]

Set --threads to pin BLAS threads (OMP/OPENBLAS/MKL_NUM_THREADS) before
numpy is imported.
"""
import argparse
import math
import os
import sys
import time

ap = argparse.ArgumentParser()
ap.add_argument("--repeat", type=int, default=5)
ap.add_argument("--threads", type=int, default=None)
args = ap.parse_args()
if args.threads:
    for v in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
        os.environ[v] = str(args.threads)
import numpy as np  # noqa: E402


def norm_k(l, m):
    return math.sqrt((2 * l + 1) / (4 * math.pi) * math.factorial(l - m) / math.factorial(l + m))


def basis(order, x, y, z):
    """Real SH without Condon-Shortley phase, zonal axis +Z, index l(l+1)+m
    (crates/sh conventions), by the Q_l^m recurrence. Returns (..., order^2)."""
    out = np.zeros(x.shape + (order * order,))
    c, s = np.ones_like(x), np.zeros_like(x)
    qmm = 1.0
    for m in range(order):
        if m > 0:
            c, s = c * x - s * y, c * y + s * x
            qmm *= 2 * m - 1
        q2, q1 = np.zeros_like(z), np.full_like(z, qmm)
        for l in range(m, order):
            if l == m + 1:
                q2, q1 = q1, (2 * m + 1) * z * q1
            elif l > m + 1:
                q2, q1 = q1, ((2 * l - 1) * z * q1 - (l + m - 1) * q2) / (l - m)
            b = l * (l + 1)
            if m == 0:
                out[..., b] = norm_k(l, 0) * q1
            else:
                f = math.sqrt(2) * norm_k(l, m) * q1
                out[..., b + m] = f * c
                out[..., b - m] = f * s
    return out


def equirect(w, h):
    """Directions (probe frame = world) and exact solid angles, as Equirect."""
    th = np.pi * (2 * (np.arange(w) + 0.5) / w - 1)
    ph = np.pi * (np.arange(h) + 0.5) / h
    sp, cp = np.sin(ph)[:, None], np.cos(ph)[:, None]
    x, y, z = sp * np.sin(th)[None], np.broadcast_to(cp, (h, w)), -sp * np.cos(th)[None]
    p0, p1 = np.pi * np.arange(h) / h, np.pi * (np.arange(h) + 1) / h
    om = (2 * np.pi / w) * (np.cos(p0) - np.cos(p1))
    return (x, y, z), np.broadcast_to(om[:, None], (h, w)), th, ph, om


def mirror_ball(n):
    """Directions and solid angles of an inscribed mirror ball (Debevec,
    view along -Z). Solid angles: |J| at the pixel centre (the Rust crate
    integrates exactly; for timing the difference is irrelevant)."""
    u = (np.arange(n) + 0.5) / n * 2 - 1
    X, Y = np.meshgrid(u, -u)
    r2 = X * X + Y * Y
    inside = r2 < 1
    zr = np.sqrt(np.clip(1 - r2, 0, 1))
    # reflect view (0,0,-1) about normal (X, Y, zr)
    d = np.stack([2 * X * zr, 2 * Y * zr, 2 * zr * zr - 1])
    jac = np.where(inside, 4.0 / np.maximum(zr, 1e-6) * (2.0 / n) ** 2, 0.0)
    return (d[0], d[1], d[2]), jac * inside


def best(f):
    t = []
    for _ in range(args.repeat):
        t0 = time.perf_counter()
        r = f()
        t.append(time.perf_counter() - t0)
    return min(t), r


def table_bench(name, dirs, om, order, img):
    h, w = om.shape
    B = (basis(order, *(a.ravel() for a in dirs)) * om.ravel()[:, None]).astype(np.float32)
    im = img.reshape(-1, 3)
    t, r = best(lambda: B.T @ im)
    print(f"numpy/table/{name}/o{order}/{w}x{h}: {w * h / t / 1e6:8.1f} Mpix/s  ({t * 1e3:.1f} ms)")
    return r.astype(np.float64)


def separable_bench(w, h, order, img):
    _, _, th, ph, om = equirect(w, h)
    lam = -th  # local frame (a, b, c) = (-z, -x, y): lambda = -theta
    ms = np.arange(order)
    T = np.concatenate([np.cos(np.outer(lam, ms)), np.sin(np.outer(lam, ms[1:]))], axis=1).astype(np.float32)
    Pbar = basis(order, np.sin(ph), np.zeros_like(ph), np.cos(ph)) * om[:, None]  # (h, n^2), m>=0 entries
    # per coefficient: which Fourier column and which Pbar column
    col = np.zeros(order * order, dtype=int)
    fac = np.zeros(order * order, dtype=int)
    for l in range(order):
        for m in range(-l, l + 1):
            i = l * (l + 1) + m
            col[i] = m if m >= 0 else order - 1 + (-m)
            fac[i] = l * (l + 1) + abs(m)
    F = Pbar[:, fac]  # (h, n^2)

    def run():
        S = np.matmul(img.transpose(0, 2, 1), T)  # (h, 3, 2n-1) float32, batched sgemm
        return np.einsum("hi,hci->ic", F, S[:, :, col].astype(np.float64))

    t, loc = best(run)
    print(f"numpy/separable/equirect/o{order}/{w}x{h}: {w * h / t / 1e6:8.1f} Mpix/s  ({t * 1e3:.1f} ms)")
    return loc


def to_world_from_local(order, loc):
    """Reorder local (a,b,c) = (-z,-x,y) coefficients to world by projecting
    through the basis on a fine quadrature (used only to cross-check)."""
    n = 64
    mu, wmu = np.polynomial.legendre.leggauss(n)
    phi = (np.arange(2 * n) + 0.5) * np.pi / n
    Z, P = np.meshgrid(mu, phi, indexing="ij")
    S = np.sqrt(1 - Z * Z)
    x, y, z = S * np.cos(P), S * np.sin(P), Z
    wq = (wmu[:, None] * np.full(2 * n, np.pi / n)[None]).ravel()
    Yw = basis(order, x.ravel(), y.ravel(), z.ravel())
    Yl = basis(order, -z.ravel(), -x.ravel(), y.ravel())
    return (Yw * wq[:, None]).T @ (Yl @ loc)


def main():
    print(f"numpy {np.__version__}, python {sys.version.split()[0]}, repeat {args.repeat}")
    rng = np.random.default_rng(1)
    w, h = 2400, 1200
    img = rng.random((h, w, 3), dtype=np.float32)
    dirs, om, *_ = equirect(w, h)
    for order in (3, 4, 5):
        ref = table_bench("equirect", dirs, om, order, img)
        loc = separable_bench(w, h, order, img)
        world = to_world_from_local(order, loc)
        err = np.abs(world - ref).max() / np.abs(ref[0]).max()
        assert err < 1e-5, f"separable vs table: {err}"
    n = 1700
    imgb = rng.random((n, n, 3), dtype=np.float32)
    bd, bo = mirror_ball(n)
    for order in (3, 4, 5):
        table_bench("mirror-ball", bd, bo, order, imgb)


if __name__ == "__main__":
    main()
