"""Projection: analytic checks and equality with the CLI."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

import probelight
from conftest import sky

SQRT_PI = math.sqrt(math.pi)


def test_white_furnace_radiance_and_irradiance():
    # constant radiance 1: L00 = ∫ Y00 dω = 4π / (2√π) = 2√π, every other L_lm = 0;
    # its irradiance is π. The exact solid angles sum to 4π to rounding: 1e-9 on L00.
    # The other L_lm are the midpoint rule in latitude of a zonal Y_l0 (Y evaluated at
    # pixel centres), O((π/H)²): measured 2e-4·L00 at H = 64, so 1e-4·L00 at H = 128.
    img = np.ones((128, 256, 3), np.float32)
    L = probelight.project(img, order=4)
    assert L.shape == (16, 3) and L.dtype == np.float64
    np.testing.assert_allclose(L[0], 2 * SQRT_PI, rtol=1e-9)
    assert np.abs(L[1:]).max() < 1e-4 * L[0, 0]
    E = probelight.project(img, order=3, kind="irradiance")
    np.testing.assert_allclose(E[0] / (2 * SQRT_PI), math.pi, rtol=1e-9)  # E00·Y00 = π
    # the same through the sh module
    np.testing.assert_allclose(probelight.sh.irradiance(L)[0], math.pi * 2 * SQRT_PI, rtol=1e-9)


def test_white_furnace_mirror_ball():
    img = np.ones((96, 96, 3), np.float32)
    L = probelight.project(img, mapping="mirror-ball", order=3)
    np.testing.assert_allclose(L[0], 2 * SQRT_PI, rtol=1e-6)


def test_projector_reuses_tables_and_equals_project():
    p = probelight.Projector(order=3)
    for k in range(3):
        img = sky(t=0.2 * k)
        np.testing.assert_array_equal(p(img), probelight.project(img, order=3))
    assert p.mapping == "equirect"


def test_float64_and_strided_input_give_the_same_numbers():
    img = sky()
    a = probelight.project(img)
    b = probelight.project(img.astype(np.float64))
    wide = np.zeros((64, 128, 4), np.float32)
    wide[..., :3] = img
    c = probelight.project(wide[..., :3])  # not contiguous
    np.testing.assert_array_equal(a, b)
    np.testing.assert_array_equal(a, c)


@pytest.mark.parametrize(
    "options",
    [
        [],
        ["--filter", "ema:0.1", "--window", "hanning"],
        ["--filter", "gaussian:0.05", "--order", "3"],
        ["--filter", "one-euro", "--convention", "threejs", "--order", "3"],
        ["--downsample", "2", "--kind", "irradiance", "--convention", "unity", "--order", "3"],
    ],
)
def test_sequence_equals_cli_bit_for_bit(cli, sequence, tmp_path, options):
    out = tmp_path / "cli.json"
    cli("project", *map(str, sequence), *options, "--fps", "24", "-q", "-o", str(out))
    got = json.loads(out.read_text())
    kw = {"fps": 24.0}
    it = iter(options)
    for flag in it:
        value = next(it)
        key = flag.lstrip("-")
        kw[key] = int(value) if key in ("order", "downsample") else value
    frames = list(probelight.project_sequence([str(p) for p in sequence], **kw))
    assert len(frames) == len(got["frames"]) == len(sequence)
    for f, g in zip(frames, got["frames"]):
        assert (f.index, f.source, f.time) == (g["index"], g["source"], g["time"])
        # JSON holds the shortest round-trip repr of each f64: equal means bit-equal
        np.testing.assert_array_equal(f.coefficients, np.array(g["coefficients"]))
    # the projector's sequence() is the same loop
    if "gaussian" not in " ".join(options):
        p = probelight.Projector(**{k: v for k, v in kw.items()})
        again = p.sequence([str(s) for s in sequence])
        for a, b in zip(again, frames):
            np.testing.assert_array_equal(a.coefficients, b.coefficients)


def test_pattern_input_and_read_probe_report(sequence, tmp_path):
    pattern = str(sequence[0].parent / "sky_%03d.exr")
    it = probelight.project_sequence(pattern, order=2)
    assert len(it) == len(sequence)
    assert [f.index for f in it] == list(range(len(sequence)))
    bad = sky()
    bad[0, 0, 0] = np.nan
    bad[1, 1, 1] = -2.0
    bad[2, 2, 2] = np.inf
    p = tmp_path / "bad.pfm"
    probelight.write_probe(p, bad)
    img, report = probelight.read_probe(p, report=True)
    assert report == {"nan": 1, "inf": 1, "negative": 1}
    assert img.shape == (64, 128, 3) and img.dtype == np.float32 and np.isfinite(img).all() and img.min() >= 0
    raw = probelight.read_probe(p, sanitize=False)
    assert np.isnan(raw[0, 0, 0])
    # a frame with bad pixels projects like its repaired copy, and the sequence reports the repairs
    (f,) = list(probelight.project_sequence(str(p), order=2))
    assert f.repaired == report
    np.testing.assert_array_equal(f.coefficients, probelight.project(img, order=2))


def test_a_gap_in_a_pattern_warns_like_the_cli(sequence):
    sequence[3].unlink()
    pattern = str(sequence[0].parent / "sky_%03d.exr")
    with pytest.warns(UserWarning, match="after the first gap"):
        frames = list(probelight.project_sequence(pattern, order=2))
    assert len(frames) == 3
