#!/usr/bin/env bash
# Creates python/.venv (git-ignored) with what the Python tests need, then
# builds the probelight wheel from this checkout and installs it there
# (the documented user command is `pip install ./python`; here maturin comes
# from the venv, so the build needs no network).
#
# The wheel's Rust build goes to target/python (a fixed CARGO_TARGET_DIR,
# kept between runs, so rebuilds are incremental) with the `python` cargo
# profile of the workspace Cargo.toml; crates/python/tests/pytest.rs
# rebuilds the same way when the sources changed since the last install.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/.." && pwd)"
py="${PYTHON:-python3}"
venv="$here/.venv"
if [ ! -x "$venv/bin/python" ]; then
  "$py" -m venv "$venv"
fi
"$venv/bin/python" -m pip install -q --upgrade pip
"$venv/bin/python" -m pip install -q "maturin==1.16.0" numpy pytest matplotlib "ray==2.61.0"
export CARGO_TARGET_DIR="$root/target/python"
# the build backend runs the `maturin` executable of the venv
export PATH="$venv/bin:$PATH"
"$venv/bin/python" -m pip install -q --no-build-isolation --no-deps --force-reinstall "$here"
# the stamp of the sources this wheel was built from is written by the
# Rust test (it owns the fingerprint); a fresh install invalidates it
rm -f "$venv/probelight-sources.stamp"
echo "python/setup.sh: probelight installed in $venv"
