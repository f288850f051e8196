#!/usr/bin/env bash
# Quality benchmark: orca-opt's NSGA-II against pymoo 0.6.2's NSGA-II, side by side, in a
# virtualenv of its own. Writes benches/quality/results.md.
set -euo pipefail
cd "$(dirname "$0")/../.."
cargo build --release -q -p orca-optimiser
VENV=target/bench-venv
[ -x "$VENV/bin/python" ] || python3 -m venv "$VENV"
"$VENV/bin/python" -m pip install -q --disable-pip-version-check -r benches/quality/requirements.txt
"$VENV/bin/python" benches/quality/compare_pymoo.py
