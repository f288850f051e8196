#!/usr/bin/env bash
# Runs every test of the project, installing what a fresh machine lacks: formatting and
# lint checks, the Rust unit and integration tests (model physics, FMI layer through the C
# ABI, optimiser), a valgrind memcheck of the FMU's life cycle, the packaging of the FMU,
# and the fmpy tests in a local virtualenv with pinned packages.
set -euo pipefail
cd "$(dirname "$0")/.."

# Each stage's wall time, printed as a table when the run ends (passed or not), so the
# suite's cost is visible.
STAGES=()
STAGE_NAME=""
STAGE_START=$SECONDS
SUITE_START=$SECONDS
stage() {
  if [ -n "$STAGE_NAME" ]; then
    STAGES+=("$STAGE_NAME|$((SECONDS - STAGE_START))")
  fi
  STAGE_NAME="$1"
  STAGE_START=$SECONDS
  echo "== $1"
}
stage_table() {
  local status=$1
  if [ -n "$STAGE_NAME" ]; then
    STAGES+=("$STAGE_NAME$([ "$status" -eq 0 ] || echo ' (failed)')|$((SECONDS - STAGE_START))")
    STAGE_NAME=""
  fi
  echo
  echo "== time per stage"
  printf '%-72s %6s\n' "stage" "s"
  local row
  for row in "${STAGES[@]}"; do
    printf '%-72s %6s\n' "${row%|*}" "${row##*|}"
  done
  printf '%-72s %6s\n' "total" "$((SECONDS - SUITE_START))"
}

stage "install what this machine lacks"

need_apt=()
command -v nm >/dev/null 2>&1 || need_apt+=(binutils)
command -v cc >/dev/null 2>&1 || need_apt+=(gcc)
command -v valgrind >/dev/null 2>&1 || need_apt+=(valgrind)
# The optional MPI feature is built against MPICH (bindgen needs libclang).
command -v mpiexec.mpich >/dev/null 2>&1 || need_apt+=(mpich)
dpkg -s libmpich-dev >/dev/null 2>&1 || need_apt+=(libmpich-dev)
dpkg -s libclang-dev >/dev/null 2>&1 || need_apt+=(libclang-dev)
python3 -c "import venv, ensurepip" >/dev/null 2>&1 || need_apt+=(python3-venv)
# The report pages are tested in Debian's headless Chromium (driven by Playwright).
command -v chromium >/dev/null 2>&1 || need_apt+=(chromium)
# ecospy, the second SSP importer of the Python tests, links Intel's TBB.
dpkg -s libtbb12 >/dev/null 2>&1 || need_apt+=(libtbb12)
if [ ${#need_apt[@]} -gt 0 ]; then
  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${need_apt[@]}"
fi
rustup component add rustfmt clippy >/dev/null 2>&1 || true

# The tests' scratch folders (and the FMU copies orca-opt unpacks) go in one folder for this
# run: removed when every test passed, kept (its path printed) when one failed. They came to
# about 650 MB per run in the system temporary folder before.
TEST_TMP=$(mktemp -d "${TMPDIR:-/tmp}/orca-tests.XXXXXX")
export TMPDIR="$TEST_TMP"
trap 'status=$?; stage_table "$status"; if [ "$status" -eq 0 ]; then rm -rf "$TEST_TMP"; else echo "the tests scratch folders are kept in $TEST_TMP" >&2; fi' EXIT

# One build for every stage: the optimiser with its optional MPI feature (against MPICH),
# so that the MPI tests (mpiexec.mpich -iface lo -n 3 and -n 1) run among the others
# instead of rebuilding the workspace in a target folder of their own.
export MPICC=mpicc.mpich
MPI=(--features orca-optimiser/mpi)
stage "cargo fmt --check"
cargo fmt --all -- --check
stage "cargo clippy (with and without the mpi feature)"
cargo clippy --workspace --all-targets --release "${MPI[@]}" -- -D warnings
cargo clippy --release -q -p orca-optimiser -p orca-opt -- -D warnings
stage "cargo test (MPI tests included)"
cargo test --workspace --release "${MPI[@]}"
stage "memcheck: 1000 FMU life cycles on 2 threads under valgrind"
CARGO_TARGET_X86_64_UNKNOWN_LINUX_GNU_RUNNER="valgrind -q --error-exitcode=9 --leak-check=full --show-leak-kinds=definite,indirect --errors-for-leak-kinds=definite,indirect" \
  cargo test --release -q -p orca-rally-car --test memory_cycles -- --test-threads 1 --nocapture
stage "memcheck: 60 FMI 3.0 life cycles (Co-Simulation and Model Exchange) under valgrind"
FMI3_CYCLES=60 CARGO_TARGET_X86_64_UNKNOWN_LINUX_GNU_RUNNER="valgrind -q --error-exitcode=9 --leak-check=full --show-leak-kinds=definite,indirect --errors-for-leak-kinds=definite,indirect" \
  cargo test --release -q --workspace "${MPI[@]}" --test fmi3_abi life_cycles -- --test-threads 1 --nocapture
stage "package the FMU"
# The orca-opt the tests ran (a `cargo run` of the optimiser alone would build it again, with
# its dependencies' features unified for one package instead of the workspace).
target/release/orca-opt export-fmu
stage "fmpy and browser tests"
if [ ! -x .venv/bin/python ]; then
  python3 -m venv .venv
fi
.venv/bin/python -m pip install -q --disable-pip-version-check -r tests/python/requirements.txt
.venv/bin/python -m pytest -q tests/python
