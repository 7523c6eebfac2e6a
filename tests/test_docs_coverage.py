"""Every public name is documented on the book's API pages (issue 28's docs-coverage test)."""

from __future__ import annotations

import inspect
import re
from pathlib import Path

import pytest

import cltr

API = Path(__file__).resolve().parents[1] / "book" / "api"
DOCUMENTED = {module for page in API.glob("*.md")
              for module in re.findall(r"^\.\. automodule:: (\S+)$", page.read_text(), re.M)}


@pytest.mark.parametrize("name", sorted(cltr.__all__))
def test_every_public_name_has_a_docstring_on_an_api_page(name: str) -> None:
    obj = getattr(cltr, name)
    module = obj.__module__ if hasattr(obj, "__module__") else None
    assert module in DOCUMENTED, f"cltr.{name} lives in {module}, which no API page documents"
    assert inspect.getdoc(obj), f"cltr.{name} has no docstring"
    home = __import__(module, fromlist=["__all__"])
    assert name in getattr(home, "__all__", ()), (
        f"cltr.{name} is not in {module}.__all__, so its API page (automodule :members:) "
        "does not show it")


def test_every_library_module_has_an_api_page() -> None:
    library = {f"cltr.{p.stem}" for p in (Path(cltr.__file__).parent).glob("*.py")
               if p.stem not in ("__init__", "__main__")}
    assert library <= DOCUMENTED, sorted(library - DOCUMENTED)
