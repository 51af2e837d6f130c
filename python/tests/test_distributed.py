"""probelight.distributed on a local Ray cluster (2 CPUs): the same numbers
as a single process, retries after a worker crash, progress."""

from __future__ import annotations

import numpy as np
import pytest

import probelight
from conftest import icosphere, sky, write_obj

ray = pytest.importorskip("ray", reason="the [ray] extra (python/setup.sh installs it)")


@pytest.fixture(scope="module")
def cluster(tmp_path_factory):
    crash_dir = tmp_path_factory.mktemp("crash")
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False, runtime_env={"env_vars": {"PROBELIGHT_TEST_CRASH_ONCE": str(crash_dir)}})
    yield crash_dir
    ray.shutdown()


def sequences(root, n=3, frames=4):
    out = []
    for s in range(n):
        paths = []
        for k in range(frames):
            p = root / f"seq{s}_{k:02d}.exr"
            probelight.write_probe(p, sky(t=0.4 * s + 0.1 * k))
            paths.append(str(p))
        out.append(paths)
    return out


def test_project_archive_equals_single_process_after_worker_crashes(cluster, tmp_path):
    seqs = sequences(tmp_path)
    seen = []
    got = probelight_distributed().project_archive(seqs, order=3, filter="ema:0.1", progress=lambda d, n: seen.append((d, n)))
    for s, g in zip(seqs, got):
        ref = np.stack([f.coefficients for f in probelight.project_sequence(s, order=3, filter="ema:0.1")])
        np.testing.assert_array_equal(g, ref)
    assert seen[-1] == (3, 3) and len(seen) == 3
    # every task's first attempt killed its worker: all were retried
    assert len(list(cluster.glob("project-*.crashed"))) == 3
    # the offline filter takes the iterator path, same numbers
    got = probelight_distributed().project_archive(seqs[:1], order=2, filter="gaussian:0.05")
    ref = np.stack([f.coefficients for f in probelight.project_sequence(seqs[0], order=2, filter="gaussian:0.05")])
    np.testing.assert_array_equal(got[0], ref)


def test_bake_many_equals_bake_files(cluster, tmp_path):
    scenes = []
    for k in range(2):
        v, f = icosphere(1, radius=1 + k, centre=(0.0, 1.0 + k, 0.0))
        p = tmp_path / f"s{k}.obj"
        write_obj(p, v, f)
        scenes.append(p)
    got = probelight_distributed().bake_many(scenes, samples=32, order=2, ground_plane=True, ground_cells=4)
    for p, t in zip(scenes, got):
        ref = probelight.bake_files([p], samples=32, order=2, ground_plane=True, ground_cells=4)
        np.testing.assert_array_equal(t.coefficients, ref.coefficients)


def test_probelight_errors_are_raised_not_retried(cluster, tmp_path):
    # (its first attempt crashes like every task here; the retry then meets the missing file)
    with pytest.raises(probelight.ProbeError) as e:
        probelight_distributed().project_archive([str(tmp_path / "missing.exr")])
    assert "missing.exr" in str(e.value)


def probelight_distributed():
    import probelight.distributed

    return probelight.distributed
