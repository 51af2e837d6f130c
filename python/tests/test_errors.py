"""Errors: the ProbelightError hierarchy, with the CLI's messages."""

from __future__ import annotations

import numpy as np
import pytest

import probelight


def test_missing_probe_has_the_cli_message(cli, tmp_path):
    missing = tmp_path / "nope.exr"
    with pytest.raises(probelight.ProbeError) as e:
        probelight.read_probe(missing)
    assert str(missing) in str(e.value)
    p = cli("project", str(missing), "-q", check=False)
    assert p.returncode != 0
    with pytest.raises(probelight.ProbeError) as e2:
        list(probelight.project_sequence(str(missing)))
    assert str(e2.value) in p.stderr, (str(e2.value), p.stderr)


def test_corrupt_prt_has_the_cli_message(cli, tmp_path):
    bad = tmp_path / "bad.prt"
    bad.write_bytes(b"not a prt file at all, just text")
    with pytest.raises(probelight.PrtError) as e:
        probelight.load_prt(bad)
    p = cli("prt", "info", str(bad), check=False)
    assert p.returncode != 0 and str(e.value) in p.stderr, (str(e.value), p.stderr)


def test_bad_mesh_file_has_the_cli_message(cli, tmp_path):
    bad = tmp_path / "bad.obj"
    bad.write_text("v 0 0 0\nv 1 0 0\nf 1 2 9\n")
    with pytest.raises(probelight.BakeError) as e:
        probelight.bake_files([bad], samples=4)
    p = cli("bake", str(bad), "-q", "-o", str(tmp_path / "x.prt"), check=False)
    assert p.returncode != 0 and str(e.value) in p.stderr, (str(e.value), p.stderr)
    assert not (tmp_path / "x.prt").exists()


def test_bad_options_are_config_errors_and_value_errors():
    img = np.ones((8, 16, 3), np.float32)
    for kw in ({"window": "blackman"}, {"order": 0}, {"mapping": "fisheye"}, {"convention": "blender"}, {"frame": "rotate-q:3"}):
        with pytest.raises(probelight.ConfigError):
            probelight.project(img, **kw)
    with pytest.raises(ValueError):
        probelight.project(np.ones((8, 16, 4), np.float32))
    with pytest.raises(probelight.ConfigError, match="ball"):
        probelight.project(img, mapping="equirect", ball=(1, 1, 1))
    with pytest.raises(probelight.ConfigError, match="whole sequence"):
        probelight.Projector(filter="gaussian:0.1")
    with pytest.raises(probelight.ProjectionError):
        probelight.project(np.ones((8, 8, 3), np.float32), mapping="equirect")
    assert issubclass(probelight.ConfigError, probelight.ProbelightError)
    for cls in (probelight.ProbeError, probelight.ProjectionError, probelight.BakeError, probelight.PrtError, probelight.RenderError):
        assert issubclass(cls, probelight.ProbelightError)
