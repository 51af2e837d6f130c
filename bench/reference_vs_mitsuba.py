#!/usr/bin/env python3
"""`probelight reference` against Mitsuba 3's `direct` integrator on the same
scene, in one run: samples per second on one thread and on all threads, and
agreement of the two images within their noise.

Usage (Mitsuba in a venv of its own, e.g. `.venv-bench`):

    python3 -m venv .venv-bench && .venv-bench/bin/pip install "mitsuba==3.9.*" numpy
    cargo build --release -p probelight-cli
    .venv-bench/bin/python bench/reference_vs_mitsuba.py [--spp 64] [--size 320x240] [--rounds 3] [--baseline OLD_BINARY]
        [--variants scalar_rgb,llvm_ad_rgb] [--backends obvhs,embree] [--scalar]

The scene: two spheres (uv spheres, 64x128 and 48x96) standing on a 6x6
floor quad, written here as one PLY that both renderers load (probelight
through `probelight bake --transfer unshadowed`, whose transfer the
reference ignores; Mitsuba as a `ply` shape), albedo 0.6 everywhere; the
light is a 512x256 lat-long EXR written here (a sky gradient, a ground
colour, a small bright sun), the backdrop is the environment. The contenders
run in turn, `--rounds` times for each thread count, and each keeps its
best time (probelight once per ray-casting backend, `--backends`, and with
`--scalar` also traced one sample at a time, `--tracing scalar`, the
reference its wavefront is tested against): on a shared machine the ratio of two bests measured in the same
minutes is what the load disturbs least. Both use a box
pixel filter, independent samples, one light sample and one BSDF sample per
camera sample combined by MIS (Mitsuba: `direct` with its defaults;
probelight: `--bounces 0`), so both cast three rays per sample. Two times
of probelight: its own render time (the line `probelight reference` prints
per frame: the frame's samples alone, as `mi.render` is timed) and the
process's wall time (reading the scene, building the BVH and the
environment's distribution, writing two EXRs included). Mitsuba's
CPU variants are timed each (`--variants`: `scalar_rgb`, one sample at a
time, and `llvm_ad_rgb`, Dr.Jit's LLVM JIT over SIMD lanes, whose first
render compiles the kernels and is not timed). `llvm_ad_rgb` needs an LLVM
that Dr.Jit 1.5 can drive (Debian 12's LLVM 14 and 15 abort on
`fmaximum`): `apt-get install libllvm19` and
`DRJIT_LIBLLVM_PATH=/usr/lib/x86_64-linux-gnu/libLLVM.so.19.1`.

Mitsuba's `envmap` puts u = 0 at a different azimuth than probelight's
lat-long (rolled by half a width, STACK.md): the script rotates it by 180°
about +Y and checks the alignment with `emitter.eval` before rendering.
Agreement is measured on the pixels both see as the object (probelight's
alpha = 1): the mean of (probelight − Mitsuba) / Mitsuba, and the RMS of the
per-pixel difference in units of its standard deviation (probelight's
variance file plus Mitsuba's, estimated from two renders with different
seeds): 1 means the images differ by their noise alone.
"""

from __future__ import annotations

import argparse
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent


def uv_sphere(c, r, stacks, slices):
    """Vertices, normals and faces of the transfer crate's `uv_sphere` layout."""
    v, n = [], []
    for i in range(stacks + 1):
        th = math.pi * i / stacks
        for j in range(slices + 1):
            ph = 2 * math.pi * j / slices
            d = (math.sin(th) * math.cos(ph), math.cos(th), math.sin(th) * math.sin(ph))
            n.append(d)
            v.append(tuple(c[k] + r * d[k] for k in range(3)))
    f = []
    for i in range(stacks):
        for j in range(slices):
            a, b = i * (slices + 1) + j, (i + 1) * (slices + 1) + j
            if i > 0:
                f.append((a, a + 1, b))
            if i < stacks - 1:
                f.append((a + 1, b + 1, b))
    return np.array(v, np.float32), np.array(n, np.float32), np.array(f, np.int64)


def scene_mesh():
    parts = [uv_sphere((0.0, 1.0, 0.0), 1.0, 64, 128), uv_sphere((1.6, 0.6, 0.9), 0.6, 48, 96)]
    fv = np.array([[-3, 0, -3], [-3, 0, 3], [3, 0, 3], [3, 0, -3]], np.float32)
    parts.append((fv, np.tile(np.array([[0, 1, 0]], np.float32), (4, 1)), np.array([[0, 1, 2], [0, 2, 3]], np.int64)))
    vs, ns, fs, base = [], [], [], 0
    for v, n, f in parts:
        vs.append(v)
        ns.append(n)
        fs.append(f + base)
        base += len(v)
    return np.concatenate(vs), np.concatenate(ns), np.concatenate(fs)


def write_ply(path, v, n, f):
    with open(path, "wb") as fh:
        fh.write(
            (
                "ply\nformat binary_little_endian 1.0\n"
                f"element vertex {len(v)}\nproperty float x\nproperty float y\nproperty float z\n"
                "property float nx\nproperty float ny\nproperty float nz\n"
                f"element face {len(f)}\nproperty list uchar int vertex_indices\nend_header\n"
            ).encode()
        )
        fh.write(np.hstack([v, n]).astype("<f4").tobytes())
        rec = np.zeros(len(f), dtype=[("n", "u1"), ("i", "<i4", 3)])
        rec["n"], rec["i"] = 3, f
        fh.write(rec.tobytes())


def sky(w=512, h=256):
    """Lat-long in probelight's convention (top row +Y, centre column −Z)."""
    j, i = np.mgrid[0:h, 0:w].astype(np.float64)
    phi = math.pi * (j + 0.5) / h
    theta = math.pi * (2 * (i + 0.5) / w - 1)
    d = np.stack([np.sin(phi) * np.sin(theta), np.cos(phi), -np.sin(phi) * np.cos(theta)], -1)
    up = np.clip(d[..., 1], 0, 1)[..., None]
    img = np.where(d[..., 1:2] > 0, (0.35 + 0.65 * up) * np.array([0.5, 0.7, 1.0]), np.array([0.25, 0.2, 0.15]))
    sun = np.array([0.5, 0.6, -0.62])
    sun /= np.linalg.norm(sun)
    img = np.where((d @ sun > math.cos(math.radians(4.0)))[..., None], np.array([60.0, 55.0, 45.0]), img)
    return img.astype(np.float32), d


def run(cmd, **kw):
    """Wall time of `cmd` and its stderr."""
    t = time.perf_counter()
    p = subprocess.run(cmd, capture_output=True, text=True, **kw)
    if p.returncode != 0:
        sys.exit(f"{' '.join(map(str, cmd))} failed:\n{p.stderr}")
    return time.perf_counter() - t, p.stderr


def render_seconds(stderr):
    """The render time `probelight reference` prints for its frame (`... rendered in 1.234 s ...`);
    NaN for a binary that prints none (a `--baseline` from before the line existed)."""
    m = re.search(r"rendered in ([0-9.]+) s", stderr)
    return float(m.group(1)) if m else math.nan


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--spp", type=int, default=64)
    ap.add_argument("--size", default="320x240")
    ap.add_argument("--bin", default=str(ROOT / "target/release/probelight"))
    ap.add_argument("--threads", type=int, default=os.cpu_count())
    ap.add_argument("--rounds", type=int, default=3, help="timed runs of each contender, alternating; the best counts")
    ap.add_argument("--baseline", help="a second probelight binary timed in the same rounds (e.g. before a change)")
    ap.add_argument("--backends", default="obvhs", help="probelight's ray casters to time, comma-separated (the first writes the image compared)")
    ap.add_argument("--scalar", action="store_true", help="also time probelight's one-sample-at-a-time loop (--tracing scalar)")
    ap.add_argument("--variants", default="scalar_rgb,llvm_ad_rgb",
                    help="Mitsuba's CPU variants to time, comma-separated (the first also gives the agreement figures)")
    a = ap.parse_args()
    w, h = map(int, a.size.split("x"))
    import drjit as dr
    import mitsuba as mi

    variants = a.variants.split(",")
    mi.set_variant(variants[0])
    d = Path(tempfile.mkdtemp())
    v, n, f = scene_mesh()
    write_ply(d / "scene.ply", v, n, f)
    img, dirs = sky()
    mi.Bitmap(img).write(str(d / "sky.exr"))
    run([a.bin, "bake", d / "scene.ply", "--transfer", "unshadowed", "--order", "2", "--albedo", "0.6,0.6,0.6", "-q", "-o", d / "scene.prt"])
    eye, target, fov = (0.0, 2.2, 6.5), (0.3, 0.8, 0.0), 40.0
    camera = f"eye={eye[0]},{eye[1]},{eye[2]}:target={target[0]},{target[1]},{target[2]}:fov={fov}"

    def load_scene():
        return mi.load_dict(
        {
            "type": "scene",
            "integrator": {"type": "direct"},
            "sensor": {
                "type": "perspective",
                "fov": fov,
                "fov_axis": "y",
                "to_world": mi.ScalarTransform4f().look_at(origin=eye, target=target, up=(0, 1, 0)),
                "film": {"type": "hdrfilm", "width": w, "height": h, "rfilter": {"type": "box"}, "pixel_format": "rgba"},
                "sampler": {"type": "independent", "sample_count": a.spp},
            },
            "emitter": {
                "type": "envmap",
                "filename": str(d / "sky.exr"),
                "to_world": mi.ScalarTransform4f().rotate(axis=(0, 1, 0), angle=180),
            },
            "shape": {"type": "ply", "filename": str(d / "scene.ply"), "bsdf": {"type": "diffuse", "reflectance": {"type": "rgb", "value": [0.6, 0.6, 0.6]}}},
        }
        )

    scenes = {}
    for v in variants:
        mi.set_variant(v)
        scenes[v] = load_scene()
    mi.set_variant(variants[0])
    scene = scenes[variants[0]]
    # the envmap's alignment, by emitter.eval against the image's own pixels
    em = scene.emitters()[0]
    worst = 0.0
    for jj, ii in [(40, 100), (128, 256), (200, 400), (60, 470), (10, 5)]:
        si = dr.zeros(mi.SurfaceInteraction3f)
        si.wi = -mi.Vector3f(*dirs[jj, ii])
        val = em.eval(si)
        worst = max(worst, abs(float(val[1]) - float(img[jj, ii, 1])) / float(img[jj, ii, 1]))
    print(f"envmap alignment: worst relative difference of emitter.eval vs the pixel {worst:.2e} at 5 pixel centres")
    assert worst < 1e-2, f"the envmap is not aligned with the lat-long convention (rel. error {worst})"

    samples = w * h * a.spp
    out = {}

    backends = a.backends.split(",")

    def probelight(binary, threads, name, backend, tracing=None):
        """(render-only seconds, process wall seconds)."""
        wall, err = run(
            [binary, "reference", d / "scene.prt", "--probe", d / "sky.exr", "--size", a.size, "--spp", str(a.spp), "--camera", camera,
             "--threads", str(threads), "--bounces", "0", "--backend", backend, "-o", d / name]
            + (["--tracing", tracing] if tracing else [])
        )
        return render_seconds(err), wall

    def mitsuba(variant):
        mi.set_variant(variant)
        t = time.perf_counter()
        img = mi.render(scenes[variant], seed=0)
        dr.eval(img)
        img = np.array(img)
        dt = time.perf_counter() - t
        if variant == variants[0]:
            out["mitsuba"] = img
        return dt

    for v in variants[1:]:
        # the JIT variants compile their kernels on the first render (cached for the later ones): not timed
        dr.set_thread_count(1)
        mitsuba(v)
    for threads in [1, a.threads]:
        dr.set_thread_count(threads)
        # the contenders alternate, round after round; each keeps its best (the least disturbed by the machine's other load)
        contenders = {f"mitsuba {v}": (lambda v=v: (mitsuba(v), math.nan)) for v in variants}
        for i, b in enumerate(backends):
            contenders[f"probelight {b}"] = lambda b=b, i=i: probelight(a.bin, threads, "ref.exr" if i == 0 else f"ref_{b}.exr", b)
            if a.scalar:
                contenders[f"probelight {b} scalar"] = lambda b=b: probelight(a.bin, threads, f"ref_{b}_scalar.exr", b, "scalar")
        if a.baseline:
            contenders["baseline"] = lambda: probelight(a.baseline, threads, "baseline.exr", backends[0])
        # per contender: best render time, best process wall time
        best = {k: [math.inf, math.inf] for k in contenders}
        for _ in range(a.rounds):
            for k, f in contenders.items():
                t, wall = f()
                best[k] = [min(best[k][0], t), min(best[k][1], wall)]
        print(f"threads {threads}:", flush=True)
        for v in variants:
            tm = best[f"mitsuba {v}"][0]
            print(f"  mitsuba {v:12} {samples / tm / 1e6:6.3f} Msamples/s ({tm:.3f} s, mi.render)", flush=True)
        for k in [k for k in contenders if k.startswith("probelight")] + (["baseline"] if a.baseline else []):
            tp, wall = best[k]
            if math.isinf(tp):  # a baseline without the render-time line: its wall time only
                tm = best[f"mitsuba {variants[-1]}"][0]
                print(f"  {k:20} {wall:.3f} s process wall  ratio /{variants[-1]} (wall) {tm / wall:.2f}", flush=True)
                continue
            ratios = "  ".join(f"/{v} {best[f'mitsuba {v}'][0] / tp:.2f} (wall {best[f'mitsuba {v}'][0] / wall:.2f})" for v in variants)
            print(f"  {k:20} {samples / tp / 1e6:6.3f} Msamples/s ({tp:.3f} s render; {wall:.3f} s process wall)  ratio {ratios}", flush=True)
    mi.set_variant(variants[0])
    m0, m1 = out["mitsuba"], np.array(mi.render(scene, seed=1))
    ref = np.array(mi.Bitmap(str(d / "ref.exr")))
    var = np.array(mi.Bitmap(str(d / "ref.variance.exr")))
    # channel order of probelight's EXR as Mitsuba reads it: R, G, B, A
    obj = ref[..., 3] == 1.0
    mvar = np.mean((m0[..., :3] - m1[..., :3]) ** 2, axis=-1, keepdims=True) / 2  # per-pixel, pooled over channels
    diff = ref[..., :3] - m0[..., :3]
    z = diff[obj] / np.sqrt(var[obj][..., :3] + mvar[obj] + 1e-12)
    rel = np.mean(diff[obj]) / np.mean(m0[..., :3][obj])
    print(f"object pixels {obj.sum()}: mean (probelight − mitsuba)/mitsuba = {rel:+.4%}; RMS z = {np.sqrt(np.mean(z * z)):.3f} "
          f"(1 = noise alone); probelight noise (mean σ/value) {np.mean(np.sqrt(var[obj][..., :3])) / np.mean(ref[obj][..., :3]):.3%}")
    shutil.rmtree(d)


if __name__ == "__main__":
    main()
