"""A granet Packing from a running LAMMPS (docs/lammps.md): positions, radii and box from its
memory, and the contacts with their tangential forces from `compute pair/local` of
`pair_style granular` — no dump file. Works with LAMMPS on any number of MPI ranks: every
rank calls it (collectively) and gets the whole packing, as every granet rank needs it."""
import numpy as np

from ._granet import Packing

# pair granular's extra quantities (single()): p1-p3 the tangential force on the first atom
# of the pair, p10-p12 x_first - x_second.
_PAIR_QUANTITIES = "p1 p2 p3 p10 p11 p12"


def packing_from_lammps(lmp, *, E, nu, mu, density=None, name="<lammps>", compute_prefix="granet"):
    """The packing LAMMPS holds now. `E`, `nu`, `mu`: the material of its pair_coeff
    (hertz/material E damp nu, tangential mindlin NULL damp mu), which LAMMPS does not export.
    `density`: default, from the atoms' masses and radii (one value for all). Two computes,
    `<prefix>_pairs` and `<prefix>_ids`, are defined on the first call and reused.
    """
    boxlo, boxhi, xy, yz, xz, periodicity, _ = lmp.extract_box()
    if list(periodicity) != [1, 1, 1]:
        raise ValueError(f"box: granet needs a box periodic in x, y and z, LAMMPS has {list(periodicity)}")
    lengths = np.subtract(boxhi, boxlo)
    cell = np.array([[lengths[0], 0.0, 0.0], [xy, lengths[1], 0.0], [xz, yz, lengths[2]]])

    pairs, pair_ids = _contact_rows(lmp, compute_prefix)  # first: its `run 0` may re-wrap atoms
    n = lmp.get_natoms()
    ids = _gather(lmp, "id", 0, 1, n).astype(np.int64)
    positions = _gather(lmp, "x", 1, 3, n)
    radii = _gather(lmp, "radius", 1, 1, n)
    velocities = _gather(lmp, "v", 1, 3, n)
    omega = _gather(lmp, "omega", 1, 3, n)
    if density is None:
        rho = _gather(lmp, "rmass", 1, 1, n) / (4.0 / 3.0 * np.pi * radii**3)
        if not np.allclose(rho, rho[0], rtol=1e-9, atol=0):
            raise ValueError("density: the atoms have different densities; granet uses one material, give density=")
        density = float(rho[0])

    index = {grain: k for k, grain in enumerate(ids)}
    first = np.array([index[int(a)] for a in pair_ids[:, 0]], dtype=np.int64)
    second = np.array([index[int(b)] for b in pair_ids[:, 1]], dtype=np.int64)
    # Only touching pairs are contacts (the neighbour list also holds pairs within the cutoff).
    separation = np.linalg.norm(pairs[:, 3:6], axis=1)
    touching = separation < radii[first] + radii[second]
    first, second, pairs = first[touching], second[touching], pairs[touching]
    _check_pair_order(positions, cell, first, second, pairs[:, 3:6])
    # granet stores the force exerted by i on j; LAMMPS reports the force on i (from j).
    return Packing(positions, 2.0 * radii, cell, origin=np.asarray(boxlo, dtype=float), ids=ids, velocities=velocities,
                   angular_velocities=omega, contacts=np.column_stack([first, second]),
                   tangential_forces=-pairs[:, 0:3], E=E, nu=nu, mu=mu, density=density, name=name)


def _gather(lmp, name, kind, count, n):
    """Per-atom values of every rank, in one order (LAMMPS's ranks one after the other)."""
    values = np.array(lmp.gather_atoms_concat(name, kind, count))
    return values.reshape(n, count) if count > 1 else values


def _contact_rows(lmp, prefix):
    """The pair rows of `compute pair/local` and the atom ids of each, from every rank."""
    from lammps import LMP_STYLE_LOCAL, LMP_TYPE_ARRAY
    pairs_id, ids_id = f"{prefix}_pairs", f"{prefix}_ids"
    if not lmp.has_id("compute", pairs_id):
        lmp.command(f"compute {pairs_id} all pair/local {_PAIR_QUANTITIES}")
        lmp.command(f"compute {ids_id} all property/local patom1 patom2")
    lmp.command("run 0 post no")  # evaluates the computes on the current state, moving nothing
    rows = _local_array(lmp, pairs_id, 6, LMP_STYLE_LOCAL, LMP_TYPE_ARRAY)
    ids = _local_array(lmp, ids_id, 2, LMP_STYLE_LOCAL, LMP_TYPE_ARRAY)
    if len(rows) != len(ids):
        raise RuntimeError("LAMMPS: compute pair/local and property/local disagree on the pairs")
    if lmp.extract_setting("world_size") > 1:
        from mpi4py import MPI
        rows = np.concatenate(MPI.COMM_WORLD.allgather(rows))
        ids = np.concatenate(MPI.COMM_WORLD.allgather(ids))
    # With `newton off` a pair across two ranks is listed by both: keep it once.
    key = np.sort(ids, axis=1)
    _, once = np.unique(key, axis=0, return_index=True)
    return rows[np.sort(once)], ids[np.sort(once)]


def _local_array(lmp, compute, columns, style, kind):
    try:
        array = lmp.numpy.extract_compute(compute, style, kind)
    except ValueError:  # no rows on this rank: LAMMPS hands out a NULL pointer
        return np.empty((0, columns))
    return np.array(array, dtype=float).reshape(-1, columns)


def _check_pair_order(positions, cell, first, second, separation):
    """pair/local and property/local list the pairs in one order; check it on the geometry,
    x_first - x_second, to round-off (a mismatch would attach forces to the wrong contacts)."""
    inverse = np.linalg.inv(cell.T)
    difference = positions[first] - positions[second]
    difference -= np.round(difference @ inverse.T) @ cell  # the nearest image
    if len(first) and not np.allclose(difference, separation, rtol=0, atol=1e-9 * np.abs(cell).max()):
        raise RuntimeError("LAMMPS: the pairs of compute pair/local do not match property/local's atom ids")
