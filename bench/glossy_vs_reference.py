"""How far the real-time glossy shading is from the truth: a sphere of one glTF
metallic-roughness material under a real probe, drawn by `probelight render`
(the split sum over the frame's 128² GGX chain + PRT diffuse, on the CPU
renderer) and path traced by `probelight reference` (the glTF reference BRDF,
GGX with visible-normal sampling, MIS with the environment's importance
sampling), same camera and pixel centres (`--supersample 1` /
`--pixel-filter point`), for roughness 0.1/0.3/0.6/1.0 and metallic 0 and 1.

Relative RMSE = sqrt(Σ|render − reference|² / Σ|reference|²) over the pixels
the object covers (RGB); the reference's own noise is sqrt(Σ variance /
Σ|ref|²) from its variance file (the floor under every figure); the ratio of
the means shows the sign of a bias.

    python/.venv/bin/python bench/glossy_vs_reference.py --bin target/debug/probelight \
        --probe ../shared/data/probes/probulator_latlong_256x128/grace.hdr --spp 1024
"""

import argparse
import os
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
import probelight


def icosphere(subdivisions: int):
    t = (1.0 + 5 ** 0.5) / 2.0
    v = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t), (0, -1, -t), (0, 1, -t),
         (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    f = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4), (11, 10, 2), (10, 7, 6),
         (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10),
         (8, 6, 7), (9, 8, 1)]
    v = [np.array(p, float) / np.linalg.norm(p) for p in v]
    for _ in range(subdivisions):
        cache, g = {}, []

        def mid(a, b):
            k = (min(a, b), max(a, b))
            if k not in cache:
                m = v[a] + v[b]
                v.append(m / np.linalg.norm(m))
                cache[k] = len(v) - 1
            return cache[k]

        for a, b, c in f:
            ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
            g += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        f = g
    return np.array(v), np.array(f)


def run(*args, env=None):
    p = subprocess.run(args, capture_output=True, text=True, env=env)
    if p.returncode != 0:
        sys.exit(f"{' '.join(map(str, args))}: {p.stderr.strip()}")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin", default="target/debug/probelight")
    ap.add_argument("--probe", required=True)
    ap.add_argument("--spp", type=int, default=1024)
    ap.add_argument("--size", default="96x96")
    a = ap.parse_args()
    env = {**os.environ, "WGPU_BACKEND": "dx12"}  # the CPU renderer: the specification
    with tempfile.TemporaryDirectory() as d:
        d = Path(d)
        v, f = icosphere(5)
        obj = d / "sphere.obj"
        with open(obj, "w") as fh:
            for p in v:
                fh.write(f"v {p[0]} {p[1]} {p[2]}\nvn {p[0]} {p[1]} {p[2]}\n")
            for t in f + 1:
                fh.write(f"f {t[0]}//{t[0]} {t[1]}//{t[1]} {t[2]}//{t[2]}\n")
        print(f"probe {a.probe}, {a.size}, reference {a.spp} spp, {len(v)} vertices (unshadowed transfer: exact on a convex sphere)")
        print("| metallic | roughness | relative RMSE | reference noise | mean render / mean reference |")
        print("|---|---|---|---|---|")
        for metallic in (1.0, 0.0):
            for roughness in (0.1, 0.3, 0.6, 1.0):
                prt = d / "s.prt"
                run(a.bin, "bake", str(obj), "--transfer", "unshadowed", "--order", "8", "--base-color", "0.9,0.7,0.5",
                    "--metallic", str(metallic), "--roughness", str(roughness), "-q", "-o", str(prt))
                common = ["--probe", a.probe, "--size", a.size, "--backdrop", "none", "--shading", "materials", "-q"]
                run(a.bin, "render", str(prt), *common, "--supersample", "1", "-o", str(d / "rt.exr"), env=env)
                run(a.bin, "reference", str(prt), *common, "--pixel-filter", "point", "--spp", str(a.spp),
                    "-o", str(d / "ref.exr"), env=env)
                rt = probelight.read_probe(d / "rt.exr", sanitize=False)
                ref = probelight.read_probe(d / "ref.exr", sanitize=False)
                var = probelight.read_probe(d / "ref.variance.exr", sanitize=False)
                # coverage: both images' alpha is dropped by read_probe; the object is where the reference is lit
                mask = ref.sum(axis=2) > 0
                num = ((rt - ref)[mask] ** 2).sum()
                den = (ref[mask] ** 2).sum()
                noise = var[mask].sum() / den
                ratio = rt[mask].sum() / ref[mask].sum()
                print(f"| {metallic:g} | {roughness:g} | {np.sqrt(num / den) * 100:.2f} % | {np.sqrt(noise) * 100:.2f} % | {ratio:.3f} |")


if __name__ == "__main__":
    main()
