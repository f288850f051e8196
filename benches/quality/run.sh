#!/usr/bin/env bash
# Quality benchmark: orca-opt's NSGA-II against pymoo 0.6.2's NSGA-II, side by side, in a
# virtualenv of its own. Writes benches/quality/results.md. With the argument `ego`: orca-opt
# ego after 1,000 evaluations against NSGA-II after 6,000 (pymoo driving the FMU through
# fmpy), and the time to quality; writes benches/quality/ego-results.md. With `auto`: the time
# to quality of --algorithm auto beside nsga2, ego and pymoo (benches/quality/auto-results.md).
set -euo pipefail
cd "$(dirname "$0")/../.."
cargo build --release -q -p orca-opt
VENV=target/bench-venv
[ -x "$VENV/bin/python" ] || python3 -m venv "$VENV"
"$VENV/bin/python" -m pip install -q --disable-pip-version-check -r benches/quality/requirements.txt
if [ "${1:-}" = ego ]; then
  cargo run --release -q -- export-fmu >/dev/null
  "$VENV/bin/python" benches/quality/compare_ego.py
elif [ "${1:-}" = auto ]; then
  cargo run --release -q -- export-fmu >/dev/null
  "$VENV/bin/python" benches/quality/compare_auto.py
else
  "$VENV/bin/python" benches/quality/compare_pymoo.py
fi
