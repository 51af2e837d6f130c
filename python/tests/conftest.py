"""Shared fixtures: the CLI binary (``PROBELIGHT_BIN``, set by
crates/python/tests/pytest.rs), synthetic probes and meshes."""

from __future__ import annotations

import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

import probelight


def run_cli(*args: str, check: bool = True) -> subprocess.CompletedProcess:
    """Runs the probelight CLI; returns the completed process."""
    binary = os.environ.get("PROBELIGHT_BIN")
    if not binary:
        pytest.skip("PROBELIGHT_BIN is not set (run through `cargo test -p probelight-python`)")
    p = subprocess.run([binary, *args], capture_output=True, text=True, env={**os.environ, "WGPU_BACKEND": os.environ.get("WGPU_BACKEND", "")})
    if check and p.returncode != 0:
        raise AssertionError(f"probelight {' '.join(args)} failed ({p.returncode}):\n{p.stderr}")
    return p


@pytest.fixture
def cli():
    return run_cli


def sky(width: int = 128, height: int = 64, t: float = 0.0) -> np.ndarray:
    """A smooth lat-long sky with a soft sun whose azimuth moves with t."""
    v = (np.arange(height) + 0.5) / height
    u = (np.arange(width) + 0.5) / width
    phi = np.pi * v[:, None]
    theta = np.pi * (2 * u[None, :] - 1)
    d = np.stack([np.sin(phi) * np.sin(theta), np.cos(phi) * np.ones_like(theta), -np.sin(phi) * np.cos(theta)], -1)
    sun = np.array([np.sin(t), 0.6, -np.cos(t)])
    sun /= np.linalg.norm(sun)
    glow = np.exp(8 * (d @ sun - 1))[..., None]
    base = 0.2 + 0.3 * np.clip(d[..., 1:2], 0, None)
    img = base * np.array([0.6, 0.8, 1.0]) + 5 * glow * np.array([1.0, 0.9, 0.7])
    return img.astype(np.float32)


@pytest.fixture
def sequence(tmp_path: Path) -> list[Path]:
    """Eight EXR frames of the moving sky, written through write_probe."""
    paths = []
    for k in range(8):
        p = tmp_path / f"sky_{k:03d}.exr"
        probelight.write_probe(p, sky(t=0.3 * k))
        paths.append(p)
    return paths


def icosphere(subdivisions: int = 3, radius: float = 1.0, centre=(0.0, 0.0, 0.0)):
    """A unit icosphere (vertices float32 (V, 3), faces int64 (F, 3), counter-clockwise outside)."""
    t = (1 + 5**0.5) / 2
    v = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t), (0, -1, -t), (0, 1, -t), (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    f = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4), (11, 10, 2), (10, 7, 6), (7, 1, 8),
         (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    verts = [np.array(p, float) / np.linalg.norm(p) for p in v]
    for _ in range(subdivisions):
        cache: dict = {}

        def mid(a: int, b: int) -> int:
            key = (min(a, b), max(a, b))
            if key not in cache:
                m = verts[a] + verts[b]
                verts.append(m / np.linalg.norm(m))
                cache[key] = len(verts) - 1
            return cache[key]

        nf = []
        for a, b, c in f:
            ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
            nf += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        f = nf
    vs = np.array(verts) * radius + np.array(centre)
    return vs.astype(np.float32), np.array(f, dtype=np.int64)


def write_obj(path: Path, vertices: np.ndarray, faces: np.ndarray) -> None:
    """An OBJ whose positions read back as exactly these float32 values."""
    with open(path, "w") as fh:
        for x, y, z in vertices:
            fh.write(f"v {float(x)!r} {float(y)!r} {float(z)!r}\n")
        for a, b, c in faces:
            fh.write(f"f {a + 1} {b + 1} {c + 1}\n")
