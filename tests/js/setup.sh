#!/bin/sh
# Installs the pinned three.js (package-lock.json) for the three.js
# convention test (crates/cli/tests/convention_threejs.rs). Run from
# anywhere; needs node and npm. CI calls this before `cargo test`.
set -eu
cd "$(dirname "$0")"
npm ci --no-audit --no-fund --ignore-scripts
