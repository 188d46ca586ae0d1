"""Shared fixtures of the Python module's tests: the granet executable (the reference the
module must agree with), a scratch directory and small FCC packings as arrays and as files."""
import json
import os
import re
import subprocess

import numpy as np
import pytest

GRANET = os.environ.get("GRANET_EXECUTABLE", "granet")
EXAMPLE = os.environ.get("GRANET_EXAMPLE_PACKING")


def granet_cli(*args, status=0):
    """`granet ARGS` as a user runs it, in a process of its own; its JSON output."""
    done = subprocess.run([GRANET, *map(str, args)], capture_output=True, text=True, env=_clean_mpi_environment())
    assert done.returncode == status, done.stderr
    return json.loads(done.stdout)


def _clean_mpi_environment():
    # This process runs MPI (a singleton, or a rank of mpiexec); the child starts its own, as
    # a user's shell would, without the variables of this one's launch.
    keep = ("OMPI_ALLOW_RUN_AS_ROOT", "OMPI_MCA_rmaps_base_oversubscribe")
    return {k: v for k, v in os.environ.items() if not k.startswith(("OMPI_", "PMIX_", "PRTE_", "OPAL_")) or k.startswith(keep)}


def fcc_arrays(cells, seed, diameter=1e-3, closeness=0.999, spread=1e-3, jitter=5e-4):
    """An FCC crystal of cells^3 cubic cells: nearest neighbours at `closeness` x D (so they
    overlap), diameters D (1 +- spread), centres displaced by up to +- jitter D (seeded)."""
    rng = np.random.default_rng(seed)
    a = np.sqrt(2.0) * diameter * closeness
    basis = np.array([[0, 0, 0], [0.5, 0.5, 0], [0.5, 0, 0.5], [0, 0.5, 0.5]])
    sites = np.array([(i, j, k) for i in range(cells) for j in range(cells) for k in range(cells)], dtype=float)
    positions = ((sites[:, None, :] + basis[None, :, :]).reshape(-1, 3) + 0.25) * a
    n = len(positions)
    positions += rng.uniform(-jitter, jitter, (n, 3)) * diameter
    diameters = diameter * (1.0 + rng.uniform(-spread, spread, n))
    return positions, diameters, np.eye(3) * cells * a


def write_text(path, positions, diameters, cell):
    """granet's plain text format, every digit kept."""
    with open(path, "w") as out:
        out.write(" ".join(repr(float(cell[d, d])) for d in range(3)) + "\n")
        for k, (x, d) in enumerate(zip(positions, diameters)):
            out.write(f"{k} {x[0]!r} {x[1]!r} {x[2]!r} {d!r}\n")
    return path


@pytest.fixture
def fcc108(tmp_path):
    """108 grains: arrays and the same packing as a text file."""
    positions, diameters, cell = fcc_arrays(3, seed=7)
    return positions, diameters, cell, write_text(tmp_path / "fcc108.txt", positions, diameters, cell)


def without_live_readings(text):
    """A report's text less the machine's state at the moment it ran: the memory available,
    which the solver's choice quotes ("needs about 0.012 GB of 24 GB available") and which the
    other processes of the machine move between two runs (25 GB once, in CI)."""
    return re.sub(r"of [0-9.e+-]+ GB available", "of ... GB available", text)


def assert_same_report(module, cli, path=""):
    """Every number of the CLI's JSON in the module's result, to 1e-12 relative (the same code
    on the same input: round-off at most); timings and the memory available, which differ from
    run to run, excepted. The peak resident memory is a reading of two processes, not a result:
    it agreed to the byte in most runs, once differed by 128 kB (24 December 2026), and is
    compared to 25 %."""
    if isinstance(cli, dict):
        assert isinstance(module, dict), path
        assert set(module) == set(cli), f"{path}: keys differ: {set(module) ^ set(cli)}"
        for key, value in cli.items():
            if "seconds" in key:
                continue
            if "peak_bytes" in key:
                assert module[key] == pytest.approx(value, rel=0.25), f"{path}.{key}"
                continue
            assert_same_report(module[key], value, f"{path}.{key}")
    elif isinstance(cli, list) and cli and all(isinstance(v, (int, float)) or v is None for v in np.ravel(np.array(cli, dtype=object))):
        np.testing.assert_allclose(np.asarray(module, dtype=float), np.array(cli, dtype=float), rtol=1e-12, atol=0,
                                   err_msg=path)
    elif isinstance(cli, list):
        assert len(module) == len(cli), path
        for k, (m, c) in enumerate(zip(module, cli)):
            assert_same_report(m, c, f"{path}[{k}]")
    elif isinstance(cli, float):
        assert module == pytest.approx(cli, rel=1e-12, abs=0), path
    elif isinstance(cli, str) and isinstance(module, str):
        assert without_live_readings(module) == without_live_readings(cli), path
    else:
        assert module == cli, path
