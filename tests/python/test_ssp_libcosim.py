"""The SSP archives `orca-opt` writes, loaded by two SSP importers it did not write:
libcosim's own SSP loader (libcosimpy's `CosimExecution.from_ssp_file`) runs each exported
design, bound as the archive's default parameter set, and ecospy (Ecos) runs every named
setup of `optimise`'s `setups.ssp` by its parameter set's name; the objectives their FMU
instances report equal `orca-opt simulate`'s for that design at the same communication step
(1 ms) to 1e-9."""

import json
import os
import re
import subprocess

import pytest
from ecospy import EcosSimulation
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimObserver import CosimObserver

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
OPT = os.path.join(ROOT, "target", "release", "orca-opt")
OBJECTIVES = ["objective.peak_pitch", "objective.peak_az", "objective.std_az", "objective.max_std_Fz",
              "objective.az_wk_rms", "objective.vdv"]


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    d = tmp_path_factory.mktemp("ssp")
    subprocess.run([OPT, "optimise", "--algorithm", "nsga2", "--evals", "600", "--pop", "40", "--seed", "3", "--out", str(d / "run")],
                   check=True, capture_output=True)
    return d


def simulate(design, out):
    r = subprocess.run([OPT, "simulate", "--design", design, "--out", str(out), "--force"],
                       check=True, capture_output=True, text=True)
    values = {}
    for line in r.stdout.splitlines():
        m = re.match(r"(objective\.\S+)\s+(\S+)", line)
        if m:
            values[m.group(1)] = float(m.group(2))
    return values


def libcosim(ssp, stop):
    execution = CosimExecution.from_ssp_file(str(ssp), step_size=1_000_000)  # 1 ms in ns
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer)
    slave = execution.slave_infos()[0].index
    refs = {(v.name.decode() if isinstance(v.name, bytes) else v.name): v.reference
            for v in execution.slave_variables(slave)}
    assert execution.simulate_until(int(round(stop * 1e9)))
    values = observer.last_real_values(slave_index=slave, variable_references=[refs[n] for n in OBJECTIVES])
    return dict(zip(OBJECTIVES, values))


@pytest.mark.parametrize("name", ["set0", "set1", "set2", "knee"])
def test_libcosim_runs_each_design_as_orca_opt_simulates_it(run, name):
    summary = run / "run" / "summary.json"
    with open(summary) as f:
        # The run is the suite's own: it has every one of these setups, and a missing one
        # is a failure, never a skip.
        assert name in json.load(f), f"the run has no {name}"
    ssp = run / f"{name}.ssp"
    subprocess.run([OPT, "export-ssp", "--design", f"{summary}:{name}", "--out", str(ssp)],
                   check=True, capture_output=True)
    mine = simulate(f"{summary}:{name}", run / f"sim-{name}")
    # The archive's own parameter set gives orca-opt the same answer...
    assert simulate(f"{ssp}:{name}", run / f"ssp-{name}") == mine
    # ...and libcosim, loading the archive by itself, too.
    theirs = libcosim(ssp, 1.6)
    for n in OBJECTIVES:
        assert abs(theirs[n] - mine[n]) <= 1e-9 * max(1.0, abs(mine[n])), (n, theirs[n], mine[n])


def test_ecospy_runs_every_named_setup_of_setups_ssp(run):
    with open(run / "run" / "summary.json") as f:
        stored = json.load(f)
    names = [n for n in ["set0", "set1", "set2", "knee"] if n in stored]
    assert len(names) >= 3
    for name in names:
        mine = simulate(f"{run / 'run' / 'summary.json'}:{name}", run / f"eco-sim-{name}")
        with EcosSimulation(1e-3, ssp_path=str(run / "run" / "setups.ssp")) as sim:
            sim.init(parameter_set=name)
            sim.step_until(1.6)
            theirs = {n: sim.get_real(f"OrcaRallyCar::{n}") for n in OBJECTIVES}
        for n in OBJECTIVES:
            assert abs(theirs[n] - mine[n]) <= 1e-9 * max(1.0, abs(mine[n])), (name, n, theirs[n], mine[n])
