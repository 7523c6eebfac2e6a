# Jupyter Book (v1) configuration. book/_config.yml is a link to this file, so
# `jupyter-book build book/` finds it; paths below are relative to book/.
title: "H∞/CLTR — a reproducibility book"
author: "The cltr developers, after H. N. Al-Dawaish (1991)"
copyright: "2026"
logo: ""
only_build_toc_files: true

execute:
  execute_notebooks: force     # every build recomputes every number
  allow_errors: false          # a failing cell fails the build (with the option below)
  stderr_output: show          # warnings stay visible to the reader
  timeout: 600

parse:
  myst_enable_extensions:
    - amsmath
    - dollarmath
    - colon_fence
    - deflist

bibtex_bibfiles:
  - references.bib

html:
  use_repository_button: false
  use_issues_button: false
  use_edit_page_button: false
  home_page_in_navbar: true

launch_buttons:
  notebook_interface: classic
  binderhub_url: ""
  colab_url: ""
  thebe: false

sphinx:
  local_extensions:
    offline_book: _ext                # no thebe scripts, no theme-mode console error
  extra_extensions:
    - sphinx.ext.autodoc
    - sphinx.ext.napoleon
    - sphinx-mathjax-offline          # MathJax 3 copied into _static: equations render offline
  config:
    # allow_errors: false only warns; this makes a notebook that fails to execute end
    # the build with a non-zero status instead of "build succeeded" with a traceback page.
    nb_execution_raise_on_error: true
    nb_render_markdown_format: myst    # Markdown outputs (the scorecard) may hold tables
    autodoc_typehints: none
    autodoc_member_order: bysource
    napoleon_numpy_docstring: true
    napoleon_google_docstring: false
    napoleon_use_ivar: true
    # numpy, scipy, python-control and matplotlib objects cannot be linked
    # offline (no intersphinx); every reference to cltr itself must resolve.
    nitpick_ignore_regex:
      - ["py:(class|func|obj|meth|data)", "(numpy|np|scipy|control|ct|matplotlib)\\..*"]
    bibtex_reference_style: label
    bibtex_default_style: plain
    html_show_copyright: false
    suppress_warnings: ["mystnb.unknown_mime_type"]
