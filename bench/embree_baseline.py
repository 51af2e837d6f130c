#!/usr/bin/env python3
"""PRT bake benchmark: `probelight bake` (obvhs and Embree backends) side by
side with a Python Embree baseline (`embreex`, single occlusion rays) doing
the same work, in one run.

Meshes: the full Stanford bunny (35,947 vertices, 69,451 triangles) and a
"dragon-sized" scene (54,178 vertices, 105,904 triangles, about the 55k/110k of
the thesis' dragon) made of the full bunny, two bun_zipper_res2 copies and one
bun_zipper_res3, placed so that they shadow each other. Both are written as
binary PLY into the work directory.

The work, for every vertex: cast one ray per sphere sample with N·ω > 0 from
the vertex lifted by 1e-4 × the scene diagonal along its normal; accumulate
T_j = 4π/N Σ_visible (N·ω) Y_j(ω) for order 4 (16 coefficients). The
baseline reads positions and normals from probelight's own .prt output, so
both cast the same rays from the same points (its sample jitter differs: the
mean |ΔT00| is printed as a check that the work is the same).

Usage:
    cargo build --release -p probelight-cli   # needs libembree3-3 installed at run time
    python3 bench/embree_baseline.py [--bin target/release/probelight] [--threads 2]

Needs numpy and embreex (pip), the shared data directory (../shared/data or
$PROBELIGHT_DATA).
"""

import argparse
import math
import os
import re
import struct
import subprocess
import sys
import tempfile
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))


def ply_header(path):
    """(bytes, body offset, vertex count, face count) of a PLY file whose vertices start with x y z."""
    with open(path, "rb") as f:
        data = f.read()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    header = data[:end].decode()
    nv = int(re.search(r"element vertex (\d+)", header).group(1))
    nf = int(re.search(r"element face (\d+)", header).group(1))
    return data, end, nv, nf


def read_ascii_ply(path):
    data, end, nv, nf = ply_header(path)
    lines = data[end:].split(b"\n")
    v = np.array([l.split()[:3] for l in lines[:nv]], dtype=np.float32)
    f = np.array([l.split()[1:4] for l in lines[nv:nv + nf]], dtype=np.uint32)
    return v, f


def write_binary_ply(path, v, f):
    with open(path, "wb") as out:
        out.write(("ply\nformat binary_little_endian 1.0\nelement vertex %d\nproperty float x\nproperty float y\n"
                   "property float z\nelement face %d\nproperty list uchar uint vertex_indices\nend_header\n"
                   % (len(v), len(f))).encode())
        out.write(np.ascontiguousarray(v, dtype="<f4").tobytes())
        rec = np.zeros(len(f), dtype=[("n", "u1"), ("i", "<u4", 3)])
        rec["n"] = 3
        rec["i"] = f
        out.write(rec.tobytes())


def make_meshes(data, work):
    d = os.path.join(data, "meshes", "stanford_bunny")
    full = read_ascii_ply(os.path.join(d, "bun_zipper.ply"))
    res2 = read_ascii_ply(os.path.join(d, "bun_zipper_res2.ply"))
    res3 = read_ascii_ply(os.path.join(d, "bun_zipper_res3.ply"))
    bunny = os.path.join(work, "bunny.ply")
    write_binary_ply(bunny, *full)
    parts = [(full, (0.0, 0.0, 0.0)), (res2, (0.2, 0.0, 0.0)), (res2, (-0.2, 0.0, 0.0)), (res3, (0.0, 0.0, -0.2))]
    vs, fs, base = [], [], 0
    for (v, f), t in parts:
        vs.append(v + np.array(t, dtype=np.float32))
        fs.append(f + base)
        base += len(v)
    dragon = os.path.join(work, "dragon_sized.ply")
    write_binary_ply(dragon, np.concatenate(vs), np.concatenate(fs))
    return [("bunny", bunny, len(full[0]), len(full[1])), ("dragon-sized", dragon, base, sum(len(f) for f in fs))]


def read_prt(path):
    """Positions, normals and transfer (V, C, n²) of a .prt file (format v1, see crates/transfer/src/prt.rs)."""
    with open(path, "rb") as f:
        b = f.read()
    assert b[:8] == b"\x89PRT\r\n\x1a\n"
    version, hsize, order, kind, ch, nv, nf = struct.unpack_from("<7I", b, 8)
    assert version == 1 and hsize == 64
    o = 64
    pos = np.frombuffer(b, "<f4", nv * 3, o).reshape(nv, 3); o += nv * 12
    nrm = np.frombuffer(b, "<f4", nv * 3, o).reshape(nv, 3); o += nv * 24  # skip albedo
    o += nf * 12
    t = np.frombuffer(b, "<f4", nv * ch * order * order, o).reshape(nv, ch, order * order)
    return pos, nrm, t


def sh_basis_order4(d):
    """Real SH, orders 0..3 (16), probelight's convention (no Condon-Shortley phase, index l(l+1)+m)."""
    x, y, z = d[:, 0], d[:, 1], d[:, 2]
    c = [0.282094791773878, 0.488602511902920, 1.092548430592079, 0.315391565252520, 0.546274215296040,
         0.590043589926644, 2.890611442640554, 0.457045799464466, 0.373176332590115, 1.445305721320277]
    return np.stack([
        np.full_like(x, c[0]), c[1] * y, c[1] * z, c[1] * x,
        c[2] * x * y, c[2] * y * z, c[3] * (3 * z * z - 1), c[2] * x * z, c[4] * (x * x - y * y),
        c[5] * y * (3 * x * x - y * y), c[6] * x * y * z, c[7] * y * (5 * z * z - 1), c[8] * z * (5 * z * z - 3),
        c[7] * x * (5 * z * z - 1), c[9] * z * (x * x - y * y), c[5] * x * (x * x - 3 * y * y),
    ], axis=1)


def embreex_bake(mesh_path, prt_path, samples):
    """The baseline: embreex single occlusion rays, numpy SH projection. Returns (seconds, rays, T)."""
    from embreex import rtcore_scene as rtcs
    from embreex.mesh_construction import TriangleMesh
    v, f = read_binary_ply(mesh_path)
    pos, nrm, t_ref = read_prt(prt_path)
    t0 = time.perf_counter()
    scene = rtcs.EmbreeScene()
    TriangleMesh(scene, v, f.astype(np.int32))
    k = int(round(math.sqrt(samples)))
    rng = np.random.default_rng(0)
    a, b = np.meshgrid(np.arange(k), np.arange(k), indexing="ij")
    xi_x = (a.ravel() + rng.random(k * k)) / k
    xi_y = (b.ravel() + rng.random(k * k)) / k
    theta = 2 * np.arccos(np.sqrt(1 - xi_x))  # the thesis' eq 1.17
    phi = 2 * np.pi * xi_y
    dirs = np.stack([np.sin(theta) * np.cos(phi), np.sin(theta) * np.sin(phi), np.cos(theta)], 1).astype(np.float32)
    ylm = sh_basis_order4(dirs.astype(np.float64))
    diag = float(np.linalg.norm(pos.max(0) - pos.min(0)))
    eps = 1e-4 * diag
    w = 4 * np.pi / len(dirs)
    out = np.zeros((len(pos), 16))
    rays = 0
    chunk = 256
    for s in range(0, len(pos), chunk):
        p, n = pos[s:s + chunk], nrm[s:s + chunk]
        cos = n @ dirs.T  # (chunk, N)
        vi, si = np.nonzero(cos > 0)
        org = (p + eps * n)[vi]
        hit = scene.run(org, dirs[si], query="OCCLUDED")
        rays += len(vi)
        vis = np.where(hit < 0, cos[vi, si], 0.0)
        acc = np.zeros((len(p), len(dirs)))
        acc[vi, si] = vis
        out[s:s + chunk] = w * acc @ ylm
    secs = time.perf_counter() - t0
    return secs, rays, out, t_ref


def read_binary_ply(path):
    """A PLY written by write_binary_ply."""
    b, end, nv, nf = ply_header(path)
    v = np.frombuffer(b, "<f4", nv * 3, end).reshape(nv, 3)
    rec = np.frombuffer(b, [("n", "u1"), ("i", "<u4", 3)], nf, end + nv * 12)
    return v, rec["i"].copy()


SUMMARY = re.compile(r"([\d.]+) Mrays in ([\d.]+) s \(([\d.]+) Mrays/s, (\d+) threads")


def probelight_bake(binary, mesh, out, threads, args):
    cmd = [binary, "bake", mesh, "--threads", str(threads), "-o", out] + args
    t0 = time.perf_counter()
    r = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.perf_counter() - t0
    if r.returncode != 0:
        sys.exit("probelight failed: %s\n%s" % (" ".join(cmd), r.stderr))
    line = r.stderr.strip().splitlines()[-1]
    m = SUMMARY.search(line)
    return {"mrays": float(m.group(1)), "secs": float(m.group(2)), "rate": float(m.group(3)), "wall": wall, "line": line}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--bin", default=os.path.join(HERE, "..", "target", "release", "probelight"))
    ap.add_argument("--data", default=os.environ.get("PROBELIGHT_DATA", os.path.join(HERE, "..", "..", "shared", "data")))
    ap.add_argument("--samples", type=int, default=2500)
    ap.add_argument("--threads", type=int, default=os.cpu_count())
    ap.add_argument("--skip-obvhs", action="store_true", help="skip the (slow) pure-Rust backend")
    a = ap.parse_args()
    work = tempfile.mkdtemp(prefix="prt-bench-")
    meshes = make_meshes(a.data, work)
    print("threads %d, %d samples, order 4, shadowed unless noted; work dir %s" % (a.threads, a.samples, work))
    print("| mesh | vertices | triangles | what | bake s | Mrays | Mrays/s |")
    print("|---|---:|---:|---|---:|---:|---:|")
    for name, path, nv, nf in meshes:
        row = lambda what, s, mr, rate: print("| %s | %d | %d | %s | %.2f | %.1f | %.2f |" % (name, nv, nf, what, s, mr, rate))
        prt = {}
        for be in (["embree"] if a.skip_obvhs else ["obvhs", "embree"]):
            out = os.path.join(work, "%s_%s.prt" % (name, be))
            r = probelight_bake(a.bin, path, out, a.threads, ["--samples", str(a.samples), "--order", "4", "--backend", be])
            row("probelight %s" % be, r["secs"], r["mrays"], r["rate"])
            prt[be] = out
        secs, rays, t, t_ref = embreex_bake(path, prt["embree"], a.samples)
        row("embreex baseline (1 thread, single rays)", secs, rays / 1e6, rays / secs / 1e6)
        print("|  |  |  | check: mean abs T00 (baseline - probelight) = %.4f |  |  |  |" % float(np.mean(np.abs(t[:, 0] - t_ref[:, 0, 0]))))
        r = probelight_bake(a.bin, path, os.path.join(work, "u.prt"), a.threads, ["--samples", str(a.samples), "--order", "4", "--transfer", "unshadowed"])
        row("probelight unshadowed (no rays)", r["secs"], 0, 0)
        bounces = 3
        r = probelight_bake(a.bin, path, os.path.join(work, "i.prt"), a.threads,
                            ["--samples", str(a.samples), "--order", "4", "--transfer", "interreflected", "--bounces", str(bounces), "--backend", "embree"])
        row("probelight embree interreflected, %d bounces" % bounces, r["secs"], r["mrays"], r["rate"])
        # the bake reports the direct pass and the bounces apart (closest-hit rays, then gathers)
        m = re.search(r"direct pass ([\d.]+) s, bounces ([\d.]+) s", r["line"])
        print("|  |  |  | direct pass %s s; time per extra bounce: %.3f s |  |  |  |" % (m.group(1), float(m.group(2)) / bounces))


if __name__ == "__main__":
    main()
