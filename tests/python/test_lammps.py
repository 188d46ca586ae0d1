"""granet on the packing a running LAMMPS holds (examples/lammps/granular_moduli.py): from
LAMMPS's memory, without a file, the same moduli as from a dump of the same state to
round-off, and the stress of the contact forces with their tangential part equal to LAMMPS's
own virial stress. On 1 and 2 ranks (ctest runs this file on both)."""
import os
import sys

import numpy as np
import pytest
from mpi4py import MPI

import granet
from granet.lammps import packing_from_lammps

lammps = pytest.importorskip("lammps")
sys.path.insert(0, os.path.join(os.environ.get("GRANET_EXAMPLES_DIR", "examples"), "lammps"))
import granular_moduli as example  # noqa: E402


@pytest.fixture(scope="module")
def settled(tmp_path_factory):
    """The example's packing as LAMMPS holds it, a dump of it, and LAMMPS's virial stress."""
    directory = MPI.COMM_WORLD.bcast(str(tmp_path_factory.mktemp("lammps")) if MPI.COMM_WORLD.Get_rank() == 0 else None)
    dump = os.path.join(directory, "state.dump")
    lmp = lammps.lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"], comm=MPI.COMM_WORLD)
    try:
        example.settle(lmp)
        packing = packing_from_lammps(lmp, E=example.E, nu=example.NU, mu=example.MU)
        lmp.command(f"write_dump all custom {dump} id type x y z radius vx vy vz omegax omegay omegaz "
                    "modify format float %.17g")
        # The virial only (the grains' velocities are not stress), compression positive: xx yy zz
        # xy xz yz, each sum(r_a F_b) with a <= b, i.e. granet's sum(F_b r_a)/V, lower triangle.
        p = lmp.numpy.extract_compute("stress", lammps.LMP_STYLE_GLOBAL, lammps.LMP_TYPE_VECTOR)
        stress = np.array([[p[0], 0.0, 0.0], [p[3], p[1], 0.0], [p[4], p[5], p[2]]])
        ranks = lmp.extract_setting("world_size")
    finally:
        lmp.close()
    return packing, dump, stress, ranks


def test_lammps_runs_on_every_rank(settled):
    assert settled[3] == MPI.COMM_WORLD.Get_size()


def test_the_packing_from_memory_is_the_packing_of_the_dump(settled):
    packing, dump, _, _ = settled
    read = granet.read(dump, E=example.E, nu=example.NU, mu=example.MU, density=example.DENSITY)
    order, again = np.argsort(packing.ids), np.argsort(read.ids)
    np.testing.assert_array_equal(packing.ids[order], read.ids[again])
    np.testing.assert_array_equal(packing.diameters[order], read.diameters[again])
    np.testing.assert_allclose(packing.positions[order], read.positions[again], rtol=0, atol=1e-15)
    np.testing.assert_array_equal(packing.cell, read.cell)
    assert packing.material["density"] == pytest.approx(example.DENSITY, rel=1e-12)


def test_the_moduli_from_memory_are_those_from_the_dump(settled):
    packing, dump, _, _ = settled
    with pytest.warns(granet.CheckWarning):  # near, not at, equilibrium
        memory = granet.moduli(packing)
        from_file = granet.moduli(dump, E=example.E, nu=example.NU, mu=example.MU)
    assert memory["state"]["Nc"] == from_file["state"]["Nc"] > 0
    scale = np.abs(from_file["C"]).max()
    np.testing.assert_allclose(memory["C"], from_file["C"], rtol=0, atol=1e-12 * scale)


def test_the_contact_stress_with_the_tangential_forces_is_lammpss(settled):
    packing, dump, lammps_stress, _ = settled
    assert len(packing.contacts) > 0 and np.abs(packing.tangential_forces).max() > 0.0
    with pytest.warns(granet.CheckWarning):
        memory = granet.info(packing)
        normal_only = granet.info(dump, E=example.E, nu=example.NU, mu=example.MU)
    scale = np.abs(lammps_stress).max()
    # Out of torque equilibrium the stress is not symmetric: LAMMPS keeps one triangle of it.
    np.testing.assert_allclose(np.tril(memory["sigma"]), lammps_stress, rtol=0, atol=1e-10 * scale)
    # Without the tangential forces (the dump has none) the stress is measurably different:
    # the agreement above is the tangential forces' doing.
    assert np.abs(np.tril(normal_only["sigma"]) - lammps_stress).max() > 1e-6 * scale
