# Jupyter Book 1.x configuration (the book's root is the repository's top level).
title: "msds: a magnetically suspended dual rotor with uncertain interference fits"
author: msds developers
copyright: "2026"
logo: ""
only_build_toc_files: true
exclude_patterns: [".venv/*", "_build/*", "tests/*", "benchmarks/*", "msds/*", "README.md", ".ci/*", "scripts/*", ".pytest_cache/*", "**/.ipynb_checkpoints/*", "out/*"]

execute:
  execute_notebooks: force
  timeout: 900
  allow_errors: false
  stderr_output: show

parse:
  myst_enable_extensions: [dollarmath, amsmath, colon_fence, deflist, substitution]

html:
  use_repository_button: false
  use_issues_button: false
  home_page_in_navbar: true

# Launch buttons for an online Jupyter service (Binder).  They need the project's public repository:
# set `repository: {url: <its URL>, branch: main}` and `binderhub_url: "https://mybinder.org"` below.
# Until then the URL is left empty on purpose: with it set, Jupyter Book's default repository
# (its own) would make every button launch the wrong project.  Offline, use
# `bash scripts/dashboard.sh` (notebook 07) or open the notebooks in Jupyter.
launch_buttons:
  notebook_interface: jupyterlab
  binderhub_url: ""

sphinx:
  extra_extensions: [sphinx.ext.autodoc, sphinx.ext.napoleon, sphinx.ext.mathjax]
  local_extensions:
    offline_assets: book/_ext
    layout: book/_ext
    execution: book/_ext
  config:
    nb_execution_raise_on_error: true
    # The static book shows each explorer's PNG snapshot; the live widget needs a kernel (see notebook 07).
    nb_mime_priority_overrides: [["html", "application/vnd.jupyter.widget-view+json", null]]
    nb_ipywidgets_js: {}
    # Markdown outputs (the register and reproduction tables) need MyST, which has tables.
    nb_render_markdown_format: myst
    nb_execution_show_tb: true
    # One output block per stream of a cell, not one grey box per printed line.
    nb_merge_streams: true
    napoleon_numpy_docstring: true
    autodoc_member_order: bysource
    suppress_warnings: ["mystnb.unknown_mime_type"]
    nitpicky: false
