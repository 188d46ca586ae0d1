"""The module gives the command line's numbers: each command on the same packing, read from the
same file or given as arrays, returns the object `granet COMMAND --json` prints."""
import logging

import numpy as np
import pytest

import granet
from conftest import EXAMPLE, assert_same_report, granet_cli


def without_source(report):
    """The report less where the packing came from (a file for the CLI, arrays for the module)."""
    return {k: v for k, v in report.items() if k not in ("source", "file", "format", "notes")}


@pytest.mark.parametrize("command, options, flags", [
    ("info", {}, []),
    ("moduli", {}, []),
    ("moduli", {"law": "linear", "kn": 2.5e5, "E": 5e9, "nu": 0.25}, ["--law", "linear", "--kn", "2.5e5", "--E", "5e9", "--nu", "0.25"]),
    ("moduli", {"solver": "iterative"}, ["--solver", "iterative"]),
    ("floppy", {}, []),
    ("modes", {"nev": 12, "dos": 8}, ["--nev", "12", "--dos", "8"]),
    ("modes", {"stiffness": True, "frictionless": True, "method": "dense"}, ["--stiffness", "--frictionless", "--method", "dense"]),
])
def test_a_file_gives_the_command_lines_report(fcc108, command, options, flags):
    path = fcc108[3]
    with pytest.warns(granet.CheckWarning):  # the crystal is not in equilibrium; the CLI warns too
        module = getattr(granet, command)(path, **options)
    cli = granet_cli(command, path, "--json", *flags)
    assert_same_report(module, cli)


@pytest.mark.parametrize("command", ["info", "moduli", "floppy"])
def test_arrays_give_the_report_of_the_same_packing_read_from_a_file(fcc108, command):
    positions, diameters, cell, path = fcc108
    packing = granet.Packing(positions, diameters, cell, name="fcc108")
    module = getattr(granet, command)(packing)
    cli = granet_cli(command, path, "--json")
    assert_same_report(without_source(module), without_source(cli))
    assert module["source"]["file"] == "fcc108" and module["source"]["format"] == "memory"


def test_the_moduli_of_the_example_packing_and_its_keys():
    module = granet.moduli(EXAMPLE)
    cli = granet_cli("moduli", EXAMPLE, "--json")
    assert_same_report(module, cli)
    assert isinstance(module["C"], np.ndarray) and module["C"].shape == (6, 6)
    assert module["state"]["sigma"].shape == (3, 3)


def test_a_packing_read_by_the_module_keeps_the_material_options(fcc108):
    packing = granet.read(fcc108[3], E=5e9, mu=0.5)
    assert packing.material == {"E": 5e9, "nu": 0.3, "mu": 0.5, "density": 2500.0}
    assert packing.format == "text" and len(packing) == 108
    np.testing.assert_array_equal(packing.diameters, fcc108[1])
    cli = granet_cli("info", fcc108[3], "--json", "--E", "5e9", "--mu", "0.5")
    # The same numbers; the provenance differs: the material came with the packing, not as options.
    assert_same_report(without_source(granet.info(packing)), without_source(cli))
    assert_same_report(granet.info(fcc108[3], E=5e9, mu=0.5), cli)


def test_relax_runs_the_dem_as_the_command_line_does(fcc108, tmp_path):
    lines = []
    options = dict(pressure=1e5, max_steps=3000)
    module = granet.relax(fcc108[3], out=tmp_path / "module.h5", progress=lines.append, **options)
    cli = granet_cli("relax", fcc108[3], "--json", "--quiet", "--pressure", "1e5", "--max-steps", "3000",
                     "--out", tmp_path / "cli.h5", status=5)  # 3000 steps: not yet in equilibrium (exit 5)
    assert_same_report({k: v for k, v in module.items() if k != "out"}, {k: v for k, v in cli.items() if k != "out"})
    assert module["converged"] is False  # the module's form of exit status 5
    assert lines and all(line.startswith("step ") for line in lines)  # progress through the callback
    again = granet.read(tmp_path / "module.h5")
    assert len(again) == 108 and granet.info(again)["P"] == pytest.approx(module["P"], rel=1e-12)


def test_prepare_compress_and_a_series_give_the_command_lines_reports(tmp_path, caplog):
    with caplog.at_level(logging.INFO, logger="granet"):
        module = granet.prepare(state="LLi", n=20, seed=4, inertia=3e-2, out=tmp_path / "m.h5")
    assert any(r.name == "granet" and r.getMessage().startswith("LLi ") for r in caplog.records)  # progress: logging
    cli = granet_cli("prepare", "--json", "--quiet", "--state", "LLi", "--n", "20", "--seed", "4", "--inertia", "3e-2",
                     "--out", tmp_path / "c.h5")
    assert_same_report({k: v for k, v in module.items() if k != "out"}, {k: v for k, v in cli.items() if k != "out"})

    module = granet.compress(tmp_path / "m.h5", sigma1=[2e4, 4e4], out=tmp_path / "mp.h5", progress=False)
    cli = granet_cli("compress", tmp_path / "c.h5", "--json", "--quiet", "--sigma1", "2e4,4e4", "--out", tmp_path / "cp.h5")
    assert_same_report(module["states"], cli["states"])
    assert [s["branch"] for s in module["states"]] == ["start", "loading", "loading"]

    module = granet.moduli(tmp_path / "mp.h5", all_states=True)
    cli = granet_cli("moduli", tmp_path / "cp.h5", "--json", "--all-states")
    assert isinstance(module, list) and len(module) == 3
    assert_same_report([without_source(m) for m in module], [without_source(c) for c in cli])


def test_the_frictionless_stages_route_follows_the_command_lines_flags(tmp_path):
    # FIRE by default; damped_dynamics=True, or minimise=False (which asked for the damped dynamics
    # while FIRE was an option), gives `granet prepare --damped-dynamics`. (20 grains: a cell
    # barely wider than twice a diameter; FIRE had blown up on this gas before its cell's step
    # was FIRE's whatever the rate cap.)
    options = dict(state="DHi", n=20, seed=4, inertia=3e-2, progress=False)
    fire = granet.prepare(out=tmp_path / "fire.h5", **options)
    assert "minimised" in fire["stages"][0]["description"]
    cli = granet_cli("prepare", "--json", "--quiet", "--state", "DHi", "--n", "20", "--seed", "4", "--inertia", "3e-2",
                     "--damped-dynamics", "--out", tmp_path / "c.h5")
    assert "minimised" not in cli["stages"][0]["description"]
    for asked in ({"damped_dynamics": True}, {"minimise": False}):
        module = granet.prepare(out=tmp_path / "m.h5", **options, **asked)
        assert_same_report({k: v for k, v in module.items() if k != "out"}, {k: v for k, v in cli.items() if k != "out"})
