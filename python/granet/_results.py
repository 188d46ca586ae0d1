"""Between Python and the command line: keyword options become the command's arguments, and
its `--json` text becomes dicts with numpy arrays."""
import json
import numbers
import os
import warnings

import numpy as np


class CheckWarning(UserWarning):
    """A physical check of the packing failed (solid fraction, overlaps, equilibrium, ...)."""


def option_arguments(options):
    """{"force_tol": 1e-4, "unload": True, "sigma1": [1e4, 1e5]} -> the command line's tokens.

    Names are the long options with '_' for '-'; True is a flag, False and None are left out,
    sequences are comma-separated; numbers keep every digit (repr)."""
    tokens = []
    for name, value in options.items():
        if value is None or value is False:
            continue
        flag = "--" + name.replace("_", "-")
        if value is True:
            tokens.append(flag)
        elif isinstance(value, (str, os.PathLike)):
            tokens.append(f"{flag}={os.fspath(value)}")
        elif isinstance(value, (list, tuple, np.ndarray)):
            tokens.append(flag + "=" + ",".join(_number(v) for v in value))
        else:
            tokens.append(f"{flag}={_number(value)}")
    return tokens


def _number(value):
    if isinstance(value, bool) or not isinstance(value, numbers.Number):
        raise TypeError(f"expected a number, got {value!r}")
    return repr(int(value)) if isinstance(value, numbers.Integral) else repr(float(value))


def _numeric_leaves(value):
    """Whether a list nests only numbers or None (JSON's null for an undefined number)."""
    if isinstance(value, list):
        return all(_numeric_leaves(v) for v in value)
    return value is None or (isinstance(value, numbers.Number) and not isinstance(value, bool))


def _all_integers(value):
    if isinstance(value, list):
        return all(_all_integers(v) for v in value)
    return isinstance(value, numbers.Integral)


def to_python(value):
    """JSON values as Python: lists of numbers (rectangular) as numpy arrays, null in them as
    NaN; everything else as it is."""
    if isinstance(value, dict):
        return {k: to_python(v) for k, v in value.items()}
    if isinstance(value, list):
        if value and _numeric_leaves(value):
            try:
                return np.array(value, dtype=np.int64 if _all_integers(value) else float)
            except ValueError:  # ragged
                pass
        return [to_python(v) for v in value]
    return value


def parse(text, source):
    """The command's JSON text as Python; a failed check is a CheckWarning (the CLI's stderr)."""
    result = json.loads(text)
    for one in result if isinstance(result, list) else [result]:
        checks = one.get("checks") if isinstance(one, dict) else None
        if isinstance(checks, dict) and not checks.get("passed", True):
            for check in checks.get("list", []):
                if not check.get("passed", True):
                    warnings.warn(f"{source}: {check.get('name')}: {check.get('advice')}", CheckWarning, stacklevel=4)
    return to_python(result)
