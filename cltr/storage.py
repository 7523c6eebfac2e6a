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
- ``a0``, ``a1``, …: the arrays the manifest refers to, bit for bit; the
  manifest records each one's shape and dtype (``{"__array__": "a12", "shape":
  [2, 3], "dtype": "<f8"}``);
- ``__digest__``: the SHA-256 of the manifest and of every array's key, dtype,
  shape and bytes, so that a damaged or edited file is refused;
- ``__format__``: ``"cltr-design 2"`` (version 1, without the digest and the
  recorded shapes, is still read).

Only the library's own dataclasses are rebuilt on loading, from a registry built
from the library's modules; nothing named in a file is imported or called, and any
other name in a manifest, or a class's fields that do not match it, is refused.
Every field is checked against its class's type annotation (a γ stored as text,
an array where a number belongs), every array against its recorded shape, and
every array must be finite. Each refusal is a
:class:`~cltr.errors.DesignFileError` that names the field and the condition.
"""

from __future__ import annotations

import dataclasses
import functools
import hashlib
import importlib
import json
import os
import pkgutil
import types
import typing
import zipfile
from typing import Any, Literal, TypeVar, Union

import control as ct
import numpy as np

from cltr.errors import ArgumentTypeError, DesignFileError, NonFiniteError
from cltr.renames import RENAMED

__all__ = ["FORMAT", "load_design", "save_design"]

#: The format tag written into every file.
FORMAT = "cltr-design 2"
#: The format tags :func:`load_design` reads (version 1 has no digest and no shapes).
READABLE = (FORMAT, "cltr-design 1")


def _encode(value: Any, arrays: dict[str, np.ndarray]) -> Any:
    """The manifest entry of ``value``; its arrays go into ``arrays``."""
    if value is None or isinstance(value, (bool, str)):
        return value
    if isinstance(value, (int, float, np.integer, np.floating)):
        return value.item() if isinstance(value, np.generic) else value
    if isinstance(value, (complex, np.complexfloating)):
        return {"__complex__": [float(np.real(value)), float(np.imag(value))]}
    if isinstance(value, np.ndarray):
        if value.dtype.kind not in "biufc":
            raise ArgumentTypeError(f"save_design stores numeric arrays, not {value.dtype}")
        if value.dtype.kind in "fc" and not np.all(np.isfinite(value)):
            raise NonFiniteError("save_design: a design array holds NaN or infinite entries")
        key = f"a{len(arrays)}"
        arrays[key] = value
        return {"__array__": key, "shape": list(value.shape), "dtype": value.dtype.str}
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
    # A file saved before a class was renamed names it by its old name (cltr.renames).
    for old, (module_name, new) in RENAMED.items():
        if f"{module_name}.{new}" in classes:
            classes[f"{module_name}.{old}"] = classes[f"{module_name}.{new}"]
    return classes


def _design_class(name: object, where: str) -> type:
    """The registered cltr dataclass called ``name``; anything else is refused."""
    cls = _registry().get(name) if isinstance(name, str) else None
    if cls is None:
        raise DesignFileError(f"{where}: the file names {name!r}, which is not a cltr design "
                              "class (only the library's own result classes are rebuilt)")
    return cls


def _digest(manifest: str, arrays: dict[str, np.ndarray]) -> str:
    """SHA-256 of the manifest text and of every array's key, dtype, shape and bytes."""
    digest = hashlib.sha256(manifest.encode())
    for key in sorted(arrays):
        array = np.ascontiguousarray(arrays[key])
        digest.update(f"\0{key}\0{array.dtype.str}\0{array.shape}\0".encode())
        digest.update(array.tobytes())
    return digest.hexdigest()


def _array(entry: dict, arrays: dict[str, np.ndarray], where: str) -> np.ndarray:
    """The array an ``{"__array__": key}`` entry refers to, checked against what it records."""
    key = entry["__array__"]
    if not isinstance(key, str) or key not in arrays:
        raise DesignFileError(f"{where}: the array {key!r} the manifest refers to is missing")
    array = arrays[key]
    if "shape" in entry and list(array.shape) != entry["shape"]:
        raise DesignFileError(f"{where}: the array has shape {list(array.shape)}, the manifest "
                              f"records {entry['shape']}")
    if "dtype" in entry and array.dtype.str != entry["dtype"]:
        raise DesignFileError(f"{where}: the array has dtype {array.dtype.str}, the manifest "
                              f"records {entry['dtype']}")
    if array.dtype.kind not in "biufc":
        raise DesignFileError(f"{where}: the array holds {array.dtype}, not numbers")
    if array.dtype.kind in "fc" and not np.all(np.isfinite(array)):
        raise DesignFileError(f"{where}: the array holds NaN or infinite entries")
    return array


def _conforms(value: Any, hint: Any) -> bool:
    """Whether a loaded value has the type a dataclass field is annotated with."""
    if hint is Any or isinstance(hint, TypeVar):
        return True
    origin, arguments = typing.get_origin(hint), typing.get_args(hint)
    if origin in (Union, types.UnionType):
        return any(_conforms(value, option) for option in arguments)
    if origin is Literal:
        return any(value == option and type(value) is type(option) for option in arguments)
    if hint is type(None):
        return value is None
    if hint is float:
        return isinstance(value, (float, int)) and not isinstance(value, bool)
    if hint is int:
        return isinstance(value, int) and not isinstance(value, bool)
    if origin is np.ndarray or hint is np.ndarray:
        return isinstance(value, np.ndarray)
    if origin is tuple:
        if not isinstance(value, tuple):
            return False
        if len(arguments) == 2 and arguments[1] is Ellipsis:
            return all(_conforms(item, arguments[0]) for item in value)
        return len(value) == len(arguments) and all(
            _conforms(item, option) for item, option in zip(value, arguments, strict=True))
    if origin is list:
        return isinstance(value, list) and all(_conforms(item, arguments[0]) for item in value)
    if isinstance(hint, type):
        return isinstance(value, hint)
    return False


@functools.cache
def _field_types(cls: type) -> dict[str, Any]:
    return typing.get_type_hints(cls)


def _decode(entry: Any, arrays: dict[str, np.ndarray], where: str = "design") -> Any:
    """The value a manifest entry describes (the inverse of :func:`_encode`), validated."""
    if isinstance(entry, list):
        return [_decode(item, arrays, f"{where}[{k}]") for k, item in enumerate(entry)]
    if not isinstance(entry, dict):
        return entry
    if "__array__" in entry:
        return _array(entry, arrays, where)
    if "__complex__" in entry:
        parts = entry["__complex__"]
        if not (isinstance(parts, list) and len(parts) == 2
                and all(isinstance(p, (int, float)) for p in parts)):
            raise DesignFileError(f"{where}: a complex number must be two reals, got {parts!r}")
        return complex(*parts)
    if "__tuple__" in entry:
        items = entry["__tuple__"]
        if not isinstance(items, list):
            raise DesignFileError(f"{where}: a tuple must be a list of entries")
        return tuple(_decode(item, arrays, f"{where}[{k}]") for k, item in enumerate(items))
    if "__statespace__" in entry or "__transferfunction__" in entry:
        return _system(entry, arrays, where)
    if "__dataclass__" not in entry:
        raise DesignFileError(f"{where}: the manifest entry {sorted(entry)} is none of the "
                              "format's kinds")
    cls = _design_class(entry["__dataclass__"], where)
    fields = entry.get("fields")
    expected = {field.name for field in dataclasses.fields(cls)}
    if not isinstance(fields, dict) or set(fields) != expected:
        stored = set(fields) if isinstance(fields, dict) else set()
        raise DesignFileError(
            f"{where}: the file's {cls.__qualname__} does not have that class's fields "
            f"(missing: {sorted(expected - stored)}, unknown: {sorted(stored - expected)})")
    hints = _field_types(cls)
    instance = object.__new__(cls)          # frozen dataclasses: set the stored fields as-is
    for name, item in fields.items():
        value = _decode(item, arrays, f"{where}.{name}")
        if not _conforms(value, hints[name]):
            raise DesignFileError(f"{where}.{name}: a {type(value).__name__} where "
                                  f"{cls.__qualname__} holds {hints[name]}")
        object.__setattr__(instance, name, value)
    return instance


def _system(entry: dict, arrays: dict[str, np.ndarray], where: str
            ) -> ct.StateSpace | ct.TransferFunction:
    """A state-space or transfer-function entry; python-control checks the dimensions."""
    kind = "__statespace__" if "__statespace__" in entry else "__transferfunction__"
    parts = entry[kind]
    names = ("A", "B", "C", "D") if kind == "__statespace__" else ("num", "den")
    required = {*names, "dt", "inputs", "outputs", "name"} | (
        {"states"} if kind == "__statespace__" else set())
    if not isinstance(parts, dict) or set(parts) != required:
        raise DesignFileError(f"{where}: a system entry must have exactly {sorted(required)}")
    dt = parts["dt"]
    if not (dt is None or dt is True or (isinstance(dt, (int, float)) and dt >= 0)):
        raise DesignFileError(f"{where}: a sampling time must be None, True or ≥ 0, got {dt!r}")
    labels = {key: parts[key] for key in ("inputs", "outputs", "states") if key in parts}
    if not all(isinstance(v, list) and all(isinstance(x, str) for x in v)
               for v in labels.values()) or not isinstance(parts["name"], str):
        raise DesignFileError(f"{where}: signal names must be lists of text")
    matrices = [_decode(parts[name], arrays, f"{where}.{name}") for name in names]
    try:
        if kind == "__statespace__":
            return ct.ss(*matrices, dt, **labels, name=parts["name"])
        return ct.tf(*matrices, dt, **labels, name=parts["name"])
    except (ValueError, TypeError, IndexError, ct.ControlDimension) as exc:
        raise DesignFileError(f"{where}: not a valid system ({exc})") from exc


def save_design(design: object, path: str | os.PathLike[str]) -> None:
    """Write a design (any :mod:`cltr` result dataclass) to ``path`` as ``.npz``.

    Raises
    ------
    ArgumentTypeError
        If the design holds something the format cannot store.
    NonFiniteError
        If one of its arrays holds NaN or infinite entries.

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
    np.savez(path, __manifest__=np.array(manifest), __format__=np.array(FORMAT),
             __digest__=np.array(_digest(manifest, arrays)), **arrays)


def _archive(path: str | os.PathLike[str]) -> dict[str, np.ndarray]:
    """Every array of the ``.npz`` file, or a :class:`DesignFileError` saying why not."""
    try:
        with np.load(path, allow_pickle=False) as archive:
            if not isinstance(archive, np.lib.npyio.NpzFile):
                raise DesignFileError(f"{os.fspath(path)} is one array, not a design archive")
            return {key: archive[key] for key in archive.files}
    except (zipfile.BadZipFile, EOFError, OSError, ValueError, KeyError) as exc:
        raise DesignFileError(f"{os.fspath(path)} cannot be read as a .npz archive (damaged or "
                              f"truncated?): {exc}") from exc


def load_design(path: str | os.PathLike[str]) -> Any:
    """Read a design written by :func:`save_design`, every field as it was saved.

    Raises
    ------
    DesignFileError
        If the file is not a cltr design file, is damaged or truncated, was
        edited since it was written (its digest), has an unknown format version,
        names a class outside :mod:`cltr`, or holds a field of the wrong type,
        an array of the wrong shape or a non-finite array.
    """
    arrays = _archive(path)
    tag = str(arrays.pop("__format__", ""))
    if not tag.startswith("cltr-design "):
        raise DesignFileError(f"{os.fspath(path)} is not a {FORMAT!r} file")
    if tag not in READABLE:
        raise DesignFileError(f"{os.fspath(path)} is a {tag!r} file; this cltr reads "
                              f"{', '.join(map(repr, READABLE))}")
    if "__manifest__" not in arrays:
        raise DesignFileError(f"{os.fspath(path)} has no manifest")
    text = arrays.pop("__manifest__")
    if text.dtype.kind != "U" or text.shape != ():
        raise DesignFileError(f"{os.fspath(path)}: the manifest is not a text")
    manifest = str(text)
    if tag == FORMAT:
        stored = arrays.pop("__digest__", None)
        if stored is None or str(stored) != _digest(manifest, arrays):
            raise DesignFileError(f"{os.fspath(path)} was changed or damaged since it was "
                                  "written (its digest does not match)")
    try:
        tree = json.loads(manifest)
    except json.JSONDecodeError as exc:
        raise DesignFileError(f"{os.fspath(path)}: the manifest is not JSON ({exc})") from exc
    if not (isinstance(tree, dict) and "__dataclass__" in tree):
        raise DesignFileError(f"{os.fspath(path)}: the manifest holds no design (a cltr "
                              "result class at its top)")
    return _decode(tree, arrays)
