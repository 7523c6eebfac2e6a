"""Sphinx extension for this book: pages that load nothing from the network and log no errors.

- Thebe (live code cells) is off in ``_config.yml`` but jupyter-book still adds
  sphinx-thebe's scripts, twice: the duplicate ``const THEBE_JS_URL`` is a
  console SyntaxError and the URL points at unpkg.com. They are dropped.
- pydata-sphinx-theme logs "invalid theme mode" when ``default_mode`` is empty;
  it is set to ``light``.
"""

from __future__ import annotations


def _offline(app, pagename, templatename, context, doctree) -> None:
    scripts = context.get("script_files", [])
    context["script_files"] = [
        script for script in scripts
        if "thebe" not in str(getattr(script, "filename", script) or "")
        and "THEBE_JS_URL" not in str(getattr(script, "attributes", {}).get("body", ""))]
    if not context.get("default_mode"):
        context["default_mode"] = "light"


def setup(app):
    app.connect("html-page-context", _offline, priority=900)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
