#!/usr/bin/env bash
# End to end on raw frames from a file, probelight against numpy in one run:
# `probelight project - --raw WxH < FILE` (release build; --threads 1 and all
# threads) vs numpy's separable lat-long projection and precomputed-table
# mirror-ball projection reading the same file (BLAS pinned to one thread).
# See bench/raw_vs_numpy.py. Usage: bench/raw_vs_numpy.sh [FRAMES]   (default 30)
# Python: $PYTHON, else .venv/bin/python, else python3 (needs numpy).
# PROFILE=test builds with the test profile (opt-level 3, as release; reuses a
# tree's test build instead of a cold release build).
set -euo pipefail
cd "$(dirname "$0")/.."
frames=${1:-30}
py=${PYTHON:-$( [ -x .venv/bin/python ] && echo .venv/bin/python || echo python3 )}
profile=${PROFILE:-release}
cargo build --profile "$profile" -q -p probelight-cli --bin probelight
dir=$([ "$profile" = test ] && echo debug || echo "$profile")
echo "# $(date -u '+%Y-%m-%d %H:%M UTC'), $(nproc) CPUs, load:$(uptime | sed 's/.*load average://')"
"$py" bench/raw_vs_numpy.py "target/$dir/probelight" --frames "$frames"
echo "# load after:$(uptime | sed 's/.*load average://')"
