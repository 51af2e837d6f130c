#!/bin/sh
# Installs the web client's pinned npm packages (package-lock.json): three.js,
# esbuild, TypeScript, playwright-core (the browser test drives Debian's
# /usr/bin/chromium through it; no browser is ever downloaded). Needed only to
# rebuild dist/ (`npm run build`) or to run the web tests
# (crates/cli/tests/serve_web.rs); `probelight serve` embeds the committed
# dist/. Run from anywhere; needs node and npm. CI calls this before `cargo test`.
set -eu
cd "$(dirname "$0")"
PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 npm ci --no-audit --no-fund --ignore-scripts
