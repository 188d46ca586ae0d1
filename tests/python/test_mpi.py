"""Under mpiexec (ctest runs this file on 2 ranks): mpi4py initialises MPI and granet uses it;
every rank calls the command and gets the same result, equal to the command line's on one
rank to round-off."""
import numpy as np
import pytest
from mpi4py import MPI  # before granet: granet then leaves MPI's start and end to mpi4py

import granet
from conftest import granet_cli


@pytest.mark.parametrize("solver", ["direct", "iterative"])
def test_the_moduli_on_every_rank_are_those_of_one_rank(fcc108, solver):
    comm = MPI.COMM_WORLD
    assert granet.mpi_size() == comm.Get_size() and granet.mpi_rank() == comm.Get_rank()
    positions, diameters, cell, path = fcc108 if comm.Get_rank() == 0 else (None,) * 4
    positions, diameters, cell, path = comm.bcast((positions, diameters, cell, str(path)))
    packing = granet.Packing(positions, diameters, cell)
    with pytest.warns(granet.CheckWarning):
        result = granet.moduli(packing, comm=comm, solver=solver)
    assert result["solver"]["ranks"] == comm.Get_size()
    every = comm.allgather(result["C"])
    for c in every:
        np.testing.assert_array_equal(c, every[0])  # rank 0's result on every rank
    serial = comm.bcast(granet_cli("moduli", path, "--json", "--solver", solver)["C"] if comm.Get_rank() == 0 else None)
    scale = np.abs(serial).max()
    np.testing.assert_allclose(result["C"], serial, rtol=0, atol=1e-10 * scale)


def test_an_error_on_rank_0_is_raised_on_every_rank():
    with pytest.raises(granet.InputError, match="no such file"):
        granet.info("/nonexistent/packing.h5")


@pytest.mark.skipif(MPI.COMM_WORLD.Get_size() == 1, reason="on one rank COMM_SELF is MPI_COMM_WORLD's group")
def test_another_communicator_is_refused():
    with pytest.raises(ValueError, match="MPI_COMM_WORLD"):
        granet.info("unused.h5", comm=MPI.COMM_SELF)
