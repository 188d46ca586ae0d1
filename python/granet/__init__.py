"""granet from Python: the elastic moduli of granular contact networks (docs/python.md).

A packing comes from numpy arrays (`Packing`) or from any file granet reads (`read`, or a path
given to a command). Each command takes the command line's options as keywords, with its
defaults (`moduli(p, solver="iterative")` is `granet moduli P --solver iterative --json`) and
returns what `--json` prints, as dicts with numpy arrays. Under `mpiexec` every rank calls the
command (collectively, on MPI_COMM_WORLD) and gets the same result.
"""
import atexit
import logging
import os

from ._granet import InputError, NumericalError, Packing, __version__, mpi_rank, mpi_size, read
from ._granet import _finalize, _run
from ._results import CheckWarning, option_arguments, parse

__all__ = ["Packing", "read", "info", "moduli", "modes", "floppy", "relax", "prepare", "compress",
           "InputError", "NumericalError", "CheckWarning", "mpi_rank", "mpi_size", "__version__"]

atexit.register(_finalize)
logger = logging.getLogger("granet")


def _check_comm(comm):
    """granet's parallel commands run on MPI_COMM_WORLD; an mpi4py communicator may be passed
    as long as it is that one."""
    if comm is None:
        return
    from mpi4py import MPI
    if MPI.Comm.Compare(comm, MPI.COMM_WORLD) not in (MPI.IDENT, MPI.CONGRUENT):
        raise ValueError("comm: granet computes on MPI_COMM_WORLD (all ranks); pass it or None")


def _dem_options(options, progress, **required):
    """The DEM commands' options and their progress callback. `progress`: None sends each line
    to the `granet` logger (INFO), a callable receives it, False asks for none (--quiet)."""
    if progress is not None and progress is not False and not callable(progress):
        raise TypeError("progress: expected None, False or a callable taking one str")
    callback = logger.info if progress is None else progress or None
    return dict(options, quiet=progress is False, **required), callback


def _command(name, packing, options, progress=None, comm=None):
    _check_comm(comm)
    if isinstance(packing, Packing):
        args, source, memory = [packing.name], packing.name, packing
    elif isinstance(packing, (str, os.PathLike)):
        args, source, memory = [os.fspath(packing)], os.fspath(packing), None
    elif packing is None:
        args, source, memory = [], name, None
    else:
        raise TypeError(f"packing: expected a granet.Packing or a file path, got {type(packing).__name__}")
    text = _run(name, args + option_arguments(options), memory, progress)
    result = parse(text, source)
    if memory is not None and isinstance(result, dict) and isinstance(result.get("source"), dict):
        result["source"]["format"] = memory.format
    return result


def info(packing, *, comm=None, **options):
    """`granet info PACKING --json`: density, coordination, stress, fabric, equilibrium."""
    return _command("info", packing, options, comm=comm)


def moduli(packing, *, comm=None, **options):
    """`granet moduli PACKING --json`: the 6x6 moduli C (Voigt, Pa), TI moduli, estimates.
    Options as on the command line: law, kn, solver, solver_params, strict, E, nu, mu, ..."""
    return _command("moduli", packing, options, comm=comm)


def modes(packing, *, comm=None, **options):
    """`granet modes PACKING --json`: eigenfrequencies, participation, density of states."""
    return _command("modes", packing, options, comm=comm)


def floppy(packing, *, comm=None, **options):
    """`granet floppy PACKING --json`: zero modes by kind, mechanisms, hyperstaticity."""
    return _command("floppy", packing, options, comm=comm)


def relax(packing, *, out, progress=None, comm=None, **options):
    """`granet relax PACKING --out OUT --json` (DEM on rank 0): the state is written to `out`
    (read it back with `read(out)`). `progress`: None logs to the `granet` logger, a callable
    receives each line, False is quiet."""
    return _command("relax", packing, *_dem_options(options, progress, out=out), comm)


def compress(packing, *, out, progress=None, comm=None, **options):
    """`granet compress PACKING --out OUT --json`: the oedometric path, one state per level."""
    return _command("compress", packing, *_dem_options(options, progress, out=out), comm)


def prepare(*, state, out, progress=None, comm=None, **options):
    """`granet prepare --state STATE --out OUT --json`: one of the seed's initial states.
    The frictionless stages are minimised by FIRE unless `damped_dynamics=True`; `minimise=False`,
    which asked for the damped dynamics while FIRE was an option, still does."""
    if options.get("minimise") is False:
        del options["minimise"]
        options["damped_dynamics"] = True
    return _command("prepare", None, *_dem_options(options, progress, state=state, out=out), comm)
