"""The two wings: the library (``cltr``) never imports the reproduction (``cltr.thesis``).

Every import of every module is read from its syntax tree, including imports
inside functions, so a lazy import cannot slip through. The benchmark package
``cltr.bench`` (a folder of its own) and ``python -m cltr`` (``cltr.__main__``)
are the two documented exceptions: they drive both wings.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "cltr"
BOTH_WINGS = {"__main__.py"}
LIBRARY = sorted(p for p in PACKAGE.glob("*.py") if p.name not in BOTH_WINGS)
REPRODUCTION = sorted((PACKAGE / "thesis").glob("*.py"))


def imports_of(path: Path) -> list[tuple[str, tuple[str, ...]]]:
    """Every (module, names) a file imports; ``import a.b`` gives ``("a.b", ())``."""
    found: list[tuple[str, tuple[str, ...]]] = []
    for node in ast.walk(ast.parse(path.read_text(), filename=str(path))):
        if isinstance(node, ast.Import):
            found.extend((alias.name, ()) for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                raise AssertionError(f"{path.name}: relative import; the layout test needs "
                                     "absolute ones")
            found.append((node.module or "", tuple(alias.name for alias in node.names)))
    return found


def reaches_reproduction(module: str, names: tuple[str, ...]) -> bool:
    """Whether an import statement brings in anything of ``cltr.thesis``."""
    return (module == "cltr.thesis" or module.startswith("cltr.thesis.")
            or (module == "cltr" and "thesis" in names))


def test_the_wings_are_where_the_layout_says() -> None:
    assert LIBRARY and REPRODUCTION and (PACKAGE / "bench" / "__init__.py").exists()
    assert {p.name for p in REPRODUCTION} >= {"plants.py", "printed.py", "scorecard.py",
                                             "reference.py", "reproduce.py", "diagrams.py"}


@pytest.mark.parametrize("path", LIBRARY, ids=lambda p: p.name)
def test_library_module_never_imports_the_reproduction(path: Path) -> None:
    offending = [module for module, names in imports_of(path)
                 if reaches_reproduction(module, names)]
    assert not offending, f"cltr/{path.name} imports {offending} from the reproduction"


@pytest.mark.parametrize("path", REPRODUCTION, ids=lambda p: p.name)
def test_reproduction_uses_only_public_library_names(path: Path) -> None:
    private = [f"{module}.{name}" for module, names in imports_of(path)
               if module.startswith("cltr") and not reaches_reproduction(module, names)
               for name in names if name.startswith("_")]
    assert not private, f"cltr/thesis/{path.name} imports private library names {private}"


def test_the_layout_test_catches_an_offending_import(tmp_path: Path) -> None:
    """The walker sees a lazy import inside a function, in both spellings."""
    module = tmp_path / "offending.py"
    module.write_text("def f():\n    from cltr.thesis.plants import hydraulic_actuator\n"
                      "    from cltr import thesis\n")
    assert [reaches_reproduction(m, n) for m, n in imports_of(module)] == [True, True]


@pytest.mark.parametrize("path", REPRODUCTION, ids=lambda p: p.name)
def test_reproduction_uses_only_names_cltr_exports(path: Path) -> None:
    """Issue 28: one public line. What the reproduction imports from the library is in
    ``cltr.__all__``, the surface a user is promised (it had imported 17 names beyond it)."""
    import cltr

    beyond = [f"{module}.{name}" for module, names in imports_of(path)
              if module.startswith("cltr") and not reaches_reproduction(module, names)
              for name in names if name not in cltr.__all__ and name != "thesis"]
    assert not beyond, (f"cltr/thesis/{path.name} imports {beyond}, which cltr.__all__ does "
                        "not export")
