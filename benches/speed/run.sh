#!/usr/bin/env bash
# Speed benchmark: orca-opt against fmpy.simulate_fmu on the same FMU. Writes
# benches/speed/results.md.
set -euo pipefail
cd "$(dirname "$0")/../.."
cargo build --release -q -p orca-opt
cargo run --release -q -- export-fmu >/dev/null
VENV=.venv
[ -x "$VENV/bin/python" ] || python3 -m venv "$VENV"
"$VENV/bin/python" -m pip install -q --disable-pip-version-check -r tests/python/requirements.txt
"$VENV/bin/python" benches/speed/compare_fmpy.py
