"""quicksand from Python: run a scene, get result.json's content and the CSV tables as arrays.

    >>> import quicksand
    >>> r = quicksand.run("scenes/flow/channel.toml", {"lattice.tau": 0.8})
    >>> r["permeability"], r.profile["u"]

The runs are the command line's (``quicksand run``), through the same drivers (src/app); the
module is built by the project's CMake (python/CMakeLists.txt). See python/README.md.
"""

from __future__ import annotations

import math
import numbers
import os
import sys
import tempfile
from collections.abc import Iterable, Mapping
from pathlib import Path

from . import _quicksand
from ._quicksand import DivergenceError, InputError

__all__ = ["run", "Result", "schemes", "keys", "template", "version", "commit", "build_info", "InputError", "DivergenceError",
           "__version__"]

InputError.__module__ = __name__
DivergenceError.__module__ = __name__
InputError.__doc__ = "Bad scene input (the command line's exit status 2); the message names the key."
DivergenceError.__doc__ = "A run that went numerically wrong (exit status 3); names the step and the cell."

__version__: str = _quicksand.version()


def version() -> str:
    """quicksand's version, as `quicksand --version` prints it (without the program name)."""
    return __version__


def commit() -> str:
    """The commit the module was built from (git describe; result.json's "commit")."""
    return _quicksand.commit()


def build_info() -> str:
    """Version, commit, build type, native tuning, OpenMP threads: `quicksand --version`'s text."""
    return _quicksand.build_info()


def schemes() -> list[dict]:
    """The registered collision operators, solid and pressure boundaries (`quicksand schemes`):
    one dict per scheme with kind, name, order, summary, reference and caveats."""
    return _quicksand.schemes()


def keys(kind: str = "", markdown: bool = False) -> str:
    """Every scene key with its unit, default, range and meaning (`quicksand keys [KIND]`; markdown:
    docs/scene-reference.md's text). kind: flow, packing, quick_condition, or "" for all."""
    return _quicksand.keys(kind, bool(markdown))


def template(kind: str) -> str:
    """An annotated scene of that kind that runs as is (`quicksand template KIND`)."""
    return _quicksand.template(kind)


class Result(dict):
    """result.json's content (this dict) and the run's CSV files as arrays.

    ``arrays``: {table name: {column: 1-D float64 numpy array}}, one table per CSV file the run
    wrote (``forces`` is forces.csv); integer columns (id, slice, moving) hold whole numbers.
    ``out``: the output folder, or None when the run went to a temporary one (deleted).
    """

    def __init__(self, result: dict, arrays: dict, out: Path | None = None):
        super().__init__(result)
        self.arrays = arrays
        self.out = out

    @property
    def forces(self) -> dict | None:
        """forces.csv: per-grain hydrodynamic forces (quick condition: at the reference gradient)."""
        return self.arrays.get("forces")

    @property
    def spheres(self) -> dict | None:
        """spheres.csv: the grains' centres and diameters (x, y, z, d), metres."""
        return self.arrays.get("spheres")

    @property
    def stress(self) -> dict | None:
        """stress.csv: the slice stresses at every gradient of the ramp (quick condition)."""
        return self.arrays.get("stress")

    @property
    def profile(self) -> dict | None:
        """profile.csv: the velocity profile against the exact one (channel, duct)."""
        return self.arrays.get("profile")


def _toml_literal(value) -> str:
    """A Python value as the TOML text that --set takes."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, numbers.Integral):
        return str(int(value))
    if isinstance(value, numbers.Real):
        v = float(value)
        return ("nan" if math.isnan(v) else repr(v))  # repr: shortest round-trip; inf is TOML too
    if isinstance(value, (str, os.PathLike)):
        s = os.fspath(value)
        out = []
        for ch in s:
            if ch in '"\\':
                out.append("\\" + ch)
            elif ch < " " or ch == "\x7f":
                out.append(f"\\u{ord(ch):04x}")
            else:
                out.append(ch)
        return '"' + "".join(out) + '"'
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_toml_literal(v) for v in value) + "]"
    if hasattr(value, "tolist"):  # numpy
        return _toml_literal(value.tolist())
    raise TypeError(f"override value {value!r}: expected a bool, number, str or list")


def _override_lines(overrides) -> list[str]:
    """{"lattice.tau": 0.8, "grains": {"count": 40}} or ["lattice.tau=0.8"] -> --set lines."""
    if overrides is None:
        return []
    if isinstance(overrides, Mapping):
        lines = []

        def walk(prefix, m):
            for k, v in m.items():
                key = f"{prefix}.{k}" if prefix else str(k)
                if isinstance(v, Mapping):
                    walk(key, v)
                else:
                    lines.append(f"{key}={_toml_literal(v)}")

        walk("", overrides)
        return lines
    if isinstance(overrides, str) or not isinstance(overrides, Iterable):
        raise TypeError("overrides: a dict {key: value} or a list of 'key=value' strings")
    return [str(s) for s in overrides]


def run(scene, overrides=None, out=None, quiet: bool = True, overwrite: bool = False) -> Result:
    """Run a scene as `quicksand run` does.

    scene: a scene file (str or os.PathLike), or a whole scene as nested dicts (as tomllib
      reads one; relative paths in it resolve against the current directory).
    overrides: {"lattice.tau": 0.8, ...} applied like --set (nested dicts are flattened to dotted
      keys; str values are TOML strings), or a list of the command line's "key=value" strings.
    out: the output folder for result.json and the other files; None: a temporary folder,
      deleted afterwards (the content is still in the Result).
    quiet: no progress lines (warnings still print, to stderr).
    overwrite: replace an earlier run's files in out (without it such a folder is refused, as
      `quicksand run` without --overwrite refuses it).

    Raises InputError (a ValueError) for bad input, naming the key, and DivergenceError (a
    RuntimeError) when the run diverges.
    """
    if isinstance(scene, Mapping):
        scene_arg = dict(scene)
    elif isinstance(scene, (str, os.PathLike)):
        scene_arg = os.fspath(scene)
    else:
        raise TypeError(f"scene: a path or a dict, not {type(scene).__name__}")
    sets = _override_lines(overrides)
    # result.json's "command": the call, as the command line records its own.
    command = "python: quicksand.run({!r}, {!r}, out={!r})".format(
        "<dict>" if isinstance(scene_arg, dict) else scene_arg, sets, None if out is None else os.fspath(out))
    if not quiet:  # what Python printed before the C++ progress lines
        sys.stdout.flush()
    if out is not None:
        out = Path(out)
        result, arrays = _quicksand.run(scene_arg, sets, os.fspath(out), bool(quiet), bool(overwrite), command)
        return Result(result, arrays, out)
    with tempfile.TemporaryDirectory(prefix="quicksand-") as tmp:
        result, arrays = _quicksand.run(scene_arg, sets, tmp, bool(quiet), False, command)
    return Result(result, arrays, None)
