"""probelight.distributed speed-up on this machine: N probe sequences
projected (and M scenes baked) in one process vs as Ray tasks.

    python/.venv/bin/python bench/python_distributed.py [--sequences 8] [--frames 12] [--size 1024x512] [--scenes 4]

Prints one line per configuration: wall seconds (best of --repeat) and the
speed-up over the single-process run with one library thread (the work one
Ray task does). The single-process run with all library threads (rayon) is
shown too: on a machine with few cores it is the real competitor.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "python" / "tests"))
from conftest import icosphere, sky, write_obj  # noqa: E402  (the tests' synthetic data)


def data(root: Path, sequences: int, frames: int, size: tuple[int, int], scenes: int):
    import probelight

    seqs = []
    for s in range(sequences):
        paths = []
        for k in range(frames):
            p = root / f"seq{s:02d}_{k:03d}.exr"
            probelight.write_probe(p, sky(size[0], size[1], t=0.2 * s + 0.05 * k))
            paths.append(str(p))
        seqs.append(paths)
    meshes = []
    for m in range(scenes):
        v, f = icosphere(4, centre=(0.0, 1.0 + 0.1 * m, 0.0))
        p = root / f"mesh{m}.obj"
        write_obj(p, v, f)
        meshes.append(str(p))
    return seqs, meshes


SINGLE = """
import sys, time, json, probelight
seqs, meshes, repeat = json.loads(sys.argv[1])
def best(f):
    t = []
    for _ in range(repeat):
        s = time.perf_counter(); f(); t.append(time.perf_counter() - s)
    return min(t)
p = best(lambda: [list(probelight.project_sequence(s, order=4, filter="ema:0.1")) for s in seqs])
b = best(lambda: [probelight.bake_files([m], samples=1024, order=4, ground_plane=True, ground_cells=32) for m in meshes])
print(json.dumps([p, b]))
"""


def single(seqs, meshes, repeat: int, threads: int | None) -> list[float]:
    import json

    env = dict(os.environ)
    if threads:
        env["RAYON_NUM_THREADS"] = str(threads)
    out = subprocess.run([sys.executable, "-c", SINGLE, json.dumps([seqs, meshes, repeat])], env=env, capture_output=True, text=True, check=True)
    return json.loads(out.stdout)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--sequences", type=int, default=8)
    ap.add_argument("--frames", type=int, default=12)
    ap.add_argument("--size", default="1024x512")
    ap.add_argument("--scenes", type=int, default=4)
    ap.add_argument("--cpus", type=int, default=2)
    ap.add_argument("--repeat", type=int, default=3)
    a = ap.parse_args()
    w, h = map(int, a.size.split("x"))
    import ray

    import probelight.distributed as pd

    with tempfile.TemporaryDirectory() as d:
        seqs, meshes = data(Path(d), a.sequences, a.frames, (w, h), a.scenes)
        one = single(seqs, meshes, a.repeat, 1)
        allt = single(seqs, meshes, a.repeat, None)
        ray.init(num_cpus=a.cpus, include_dashboard=False, log_to_driver=False)
        # warm the workers (process start, imports, the Projector's tables) once, untimed
        pd.project_archive(seqs[: a.cpus], order=4, filter="ema:0.1")

        def best(f):
            t = []
            for _ in range(a.repeat):
                s = time.perf_counter()
                f()
                t.append(time.perf_counter() - s)
            return min(t)

        rp = best(lambda: pd.project_archive(seqs, order=4, filter="ema:0.1"))
        rb = best(lambda: pd.bake_many(meshes, samples=1024, order=4, ground_plane=True, ground_cells=32))
        ray.shutdown()
    print(f"{a.sequences} sequences × {a.frames} frames {w}x{h} EXR (order 4, ema), {a.scenes} bakes (icosphere 2562 vertices + 33² ground, 1024 samples)")
    print(f"{'configuration':<44} {'project s':>10} {'speed-up':>9} {'bake s':>8} {'speed-up':>9}")
    for name, (p, b) in [
        ("one process, 1 library thread", one),
        ("one process, all library threads (rayon)", allt),
        (f"Ray, {a.cpus} tasks at a time × 1 thread", (rp, rb)),
    ]:
        print(f"{name:<44} {p:>10.2f} {one[0] / p:>8.2f}x {b:>8.2f} {one[1] / b:>8.2f}x")


if __name__ == "__main__":
    main()
