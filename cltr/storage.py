"""Saving and loading designs: one ``.npz`` file that round-trips exactly.

python-control 0.10's ``StateSpace`` cannot be pickled, and a pickle is no
format to keep a design in anyway. A design is written as a NumPy ``.npz``
archive (read with ``allow_pickle=False``), which holds

- ``__manifest__``: a JSON text, the design as a tree. A dataclass is
  ``{"__dataclass__": "cltr.module.Class", "fields": {...}}``; a system is
  ``{"__statespace__": {"A": ref, "B": ref, "C": ref, "D": ref, "dt": T, "inputs": [...],
  "outputs": [...], "states": [...], "name": "..."}}`` (a transfer function
  ``{"__transferfunction__": ...}`` with numerator and denominator arrays per
  entry); an array is ``{"__array__": "a12"}``; a tuple ``{"__tuple__": [...]}``;
  floats, including ``inf`` and ``nan``, are written by Python's ``json`` as
  their shortest exact representation;
- ``a0``, ``a1``, …: the arrays the manifest refers to, bit for bit;
- ``__format__``: ``"cltr-design 1"``.

Only the library's own dataclasses are rebuilt on loading, from a registry built
from the library's modules; nothing named in a file is imported or called, and any
other name in a manifest, or a class's fields that do not match it, is refused.
"""

from __future__ import annotations

import dataclasses
import functools
import importlib
import json
import os
import pkgutil
from typing import Any

import control as ct
import numpy as np

from cltr.errors import ArgumentTypeError, ParameterError

__all__ = ["FORMAT", "load_design", "save_design"]

#: The format tag written into every file.
FORMAT = "cltr-design 1"


def _encode(value: Any, arrays: dict[str, np.ndarray]) -> Any:
    """The manifest entry of ``value``; its arrays go into ``arrays``."""
    if value is None or isinstance(value, (bool, str)):
        return value
    if isinstance(value, (int, float, np.integer, np.floating)):
        return value.item() if isinstance(value, np.generic) else value
    if isinstance(value, (complex, np.complexfloating)):
        return {"__complex__": [float(np.real(value)), float(np.imag(value))]}
    if isinstance(value, np.ndarray):
        key = f"a{len(arrays)}"
        arrays[key] = value
        return {"__array__": key}
    if isinstance(value, ct.StateSpace):
        return {"__statespace__": {
            **{part: _encode(np.asarray(getattr(value, part)), arrays) for part in "ABCD"},
            "dt": _encode(value.dt, arrays), "inputs": list(value.input_labels),
            "outputs": list(value.output_labels), "states": list(value.state_labels),
            "name": value.name}}
    if isinstance(value, ct.TransferFunction):
        return {"__transferfunction__": {
            "num": [[_encode(np.asarray(n), arrays) for n in row] for row in value.num],
            "den": [[_encode(np.asarray(d), arrays) for d in row] for row in value.den],
            "dt": _encode(value.dt, arrays), "inputs": list(value.input_labels),
            "outputs": list(value.output_labels), "name": value.name}}
    if isinstance(value, (tuple, list)):
        items = [_encode(item, arrays) for item in value]
        return {"__tuple__": items} if isinstance(value, tuple) else items
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        cls = type(value)
        name = f"{cls.__module__}.{cls.__qualname__}"
        if _registry().get(name) is not cls:
            raise ArgumentTypeError(f"save_design stores cltr designs; {cls.__qualname__} "
                                    f"from {cls.__module__} is not one of the library's classes")
        return {"__dataclass__": name,
                "fields": {field.name: _encode(getattr(value, field.name), arrays)
                           for field in dataclasses.fields(value)}}
    raise ArgumentTypeError(f"save_design cannot store a {type(value).__name__}")


#: Packages of cltr whose classes are never rebuilt from a file: the reproduction, the
#: benchmarks (whose __main__ runs them) and the command line.
_NOT_STORED = ("thesis", "bench", "__main__")


@functools.cache
def _registry() -> dict[str, type]:
    """Every dataclass the library defines, by ``module.Class``: the only classes a file may name.

    The registry is built from the library's own modules (the package's files, never a
    name read from a design file), so loading a file imports nothing and calls nothing
    it names; a name outside the registry is refused.
    """
    import cltr

    classes: dict[str, type] = {}
    for info in pkgutil.iter_modules(cltr.__path__):
        if info.name in _NOT_STORED:
            continue
        module = importlib.import_module(f"cltr.{info.name}")
        for value in vars(module).values():
            if (isinstance(value, type) and dataclasses.is_dataclass(value)
                    and value.__module__ == module.__name__):
                classes[f"{value.__module__}.{value.__qualname__}"] = value
    return classes


def _design_class(path: object) -> type:
    """The registered cltr dataclass named ``path``; anything else is refused."""
    cls = _registry().get(path) if isinstance(path, str) else None
    if cls is None:
        raise ParameterError(f"the file names {path!r}, which is not a cltr design class "
                             "(only the library's own result classes are rebuilt)")
    return cls


def _decode(entry: Any, arrays: Any) -> Any:
    """The value a manifest entry describes (the inverse of :func:`_encode`)."""
    if isinstance(entry, list):
        return [_decode(item, arrays) for item in entry]
    if not isinstance(entry, dict):
        return entry
    if "__array__" in entry:
        return arrays[entry["__array__"]]
    if "__complex__" in entry:
        return complex(*entry["__complex__"])
    if "__tuple__" in entry:
        return tuple(_decode(item, arrays) for item in entry["__tuple__"])
    if "__statespace__" in entry:
        s = entry["__statespace__"]
        return ct.ss(*(_decode(s[part], arrays) for part in "ABCD"), s["dt"],
                     inputs=s["inputs"], outputs=s["outputs"], states=s["states"],
                     name=s["name"])
    if "__transferfunction__" in entry:
        t = entry["__transferfunction__"]
        return ct.tf(_decode(t["num"], arrays), _decode(t["den"], arrays), t["dt"],
                     inputs=t["inputs"], outputs=t["outputs"], name=t["name"])
    cls = _design_class(entry.get("__dataclass__"))
    fields = entry.get("fields")
    expected = {field.name for field in dataclasses.fields(cls)}
    if not isinstance(fields, dict) or set(fields) != expected:
        stored = set(fields) if isinstance(fields, dict) else set()
        raise ParameterError(
            f"the file's {cls.__qualname__} does not have that class's fields (missing: "
            f"{sorted(expected - stored)}, unknown: {sorted(stored - expected)})")
    values = {name: _decode(item, arrays) for name, item in fields.items()}
    instance = object.__new__(cls)          # frozen dataclasses: set the stored fields as-is
    for name, value in values.items():
        object.__setattr__(instance, name, value)
    return instance


def save_design(design: object, path: str | os.PathLike[str]) -> None:
    """Write a design (any :mod:`cltr` result dataclass) to ``path`` as ``.npz``.

    Raises
    ------
    ArgumentTypeError
        If the design holds something the format cannot store.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> from cltr.ltr import lqg_ltr
    >>> design = lqg_ltr(([[0.0, 1.0], [-1.0, -1.0]], [[0.0], [1.0]], [[1.0, 1.0]], [[0.0]]),
    ...                  [[1.0, 1.0]], 1.0, q=100.0)
    >>> path = pathlib.Path(tempfile.mkdtemp()) / "design.npz"
    >>> save_design(design, path)
    >>> bool((load_design(path).Kf == design.Kf).all())
    True
    """
    arrays: dict[str, np.ndarray] = {}
    manifest = json.dumps(_encode(design, arrays), ensure_ascii=False)
    np.savez(path, __manifest__=np.array(manifest), __format__=np.array(FORMAT), **arrays)


def load_design(path: str | os.PathLike[str]) -> Any:
    """Read a design written by :func:`save_design`, every field as it was saved.

    Raises
    ------
    ParameterError
        If the file is not a cltr design file or names a class outside :mod:`cltr`.
    """
    with np.load(path, allow_pickle=False) as archive:
        if "__format__" not in archive or str(archive["__format__"]) != FORMAT:
            raise ParameterError(f"{os.fspath(path)} is not a {FORMAT!r} file")
        arrays = {key: archive[key] for key in archive.files}
        manifest = json.loads(str(arrays.pop("__manifest__")))
    return _decode(manifest, arrays)
