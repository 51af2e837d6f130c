"""The example script runs and writes its PNG (an example is documentation and a test)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "coefficient_tracks.py"


def test_coefficient_tracks_example_writes_a_png(tmp_path):
    out = tmp_path / "tracks.png"
    p = subprocess.run([sys.executable, str(EXAMPLE), "-o", str(out), "--order", "3"], capture_output=True, text=True, cwd=tmp_path)
    assert p.returncode == 0, p.stderr
    data = out.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 20_000
