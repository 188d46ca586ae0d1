"""Bad input raises: arrays of the wrong shape, NaN or non-positive diameters are a ValueError
naming the field; granet's own errors keep granet's messages."""
import numpy as np
import pytest

import granet
from conftest import fcc_arrays


@pytest.fixture
def arrays():
    return fcc_arrays(2, seed=3)


@pytest.mark.parametrize("field, change, message", [
    ("positions", lambda a: a[:, :2], r"positions: expected shape \(N, 3\), got \(32, 2\)"),
    ("positions", lambda a: np.where(np.arange(a.size).reshape(a.shape) == 7, np.nan, a), r"positions: not finite \(row 2\)"),
    ("diameters", lambda a: a[:-1], r"diameters: expected shape \(N,\)"),
    ("diameters", lambda a: np.where(np.arange(a.size) == 5, -1e-3, a), r"diameters: must be positive \(entry 5"),
    ("diameters", lambda a: np.where(np.arange(a.size) == 4, 0.0, a), r"diameters: must be positive \(entry 4"),
    ("diameters", lambda a: np.where(np.arange(a.size) == 1, np.inf, a), r"diameters: not finite \(entry 1\)"),
    ("cell", lambda a: a[:2], r"cell: expected shape \(3, 3\)"),
    ("cell", lambda a: a * np.nan, r"cell: not finite"),
])
def test_bad_arrays_raise_value_error_naming_the_field(arrays, field, change, message):
    given = dict(zip(("positions", "diameters", "cell"), arrays))
    given[field] = change(given[field])
    with pytest.raises(ValueError, match=message):
        granet.Packing(**given)


def test_bad_contact_arrays_name_their_field(arrays):
    with pytest.raises(ValueError, match=r"contacts: expected shape \(M, 2\)"):
        granet.Packing(*arrays, contacts=np.zeros((3, 3), dtype=int))
    with pytest.raises(ValueError, match=r"contacts: row 1 \(0, 32\) is not a pair of distinct grain indices"):
        granet.Packing(*arrays, contacts=[[0, 1], [0, 32]])
    with pytest.raises(ValueError, match=r"tangential_forces: expected shape \(M, 3\)"):
        granet.Packing(*arrays, contacts=[[0, 1]], tangential_forces=np.zeros((2, 3)))
    with pytest.raises(ValueError, match=r"tangential_forces: not finite"):
        granet.Packing(*arrays, contacts=[[0, 1]], tangential_forces=[[0.0, np.nan, 0.0]])


def test_granet_errors_are_exceptions_with_granets_messages(arrays, tmp_path):
    with pytest.raises(granet.InputError, match="Poisson.s ratio nu must be in"):  # the material check
        granet.Packing(*arrays, nu=0.7)
    with pytest.raises(ValueError, match="duplicate id"):  # Packing::validate
        granet.Packing(*arrays, ids=np.zeros(32, dtype=int))
    bad = tmp_path / "bad.txt"
    bad.write_text("1e-3 1e-3 1e-3\n0 0 0 0 -1\n")
    with pytest.raises(granet.InputError, match=r"bad.txt:2: .*diameter"):
        granet.read(bad)
    with pytest.raises(granet.InputError, match=r"moduli: .*--solver"):
        granet.moduli(granet.Packing(*arrays), solver="magic")
    with pytest.raises(granet.InputError, match=r"moduli: .*--no-such-option"):
        granet.moduli(granet.Packing(*arrays), no_such_option=1)
    with pytest.raises(granet.InputError, match="--all-states needs a granet HDF5 series"):
        granet.info(granet.Packing(*arrays), all_states=True)
    with pytest.raises(granet.InputError, match="--dilation applies to the DL states .* not LLi"):
        granet.prepare(state="LLi", n=20, dilation=0.01, out=tmp_path / "refused.h5")
    with pytest.raises(TypeError, match="packing"):
        granet.info(42)
