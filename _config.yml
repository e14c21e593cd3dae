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

# Launch buttons (Binder and Colab on every notebook page) need ONE setting: the project's public
# GitHub repository, `url` below.  While it is empty (as now) book/_ext/launch.py removes every
# launch service, so no button can open the wrong project (Jupyter Book's default repository is its
# own).  Offline, `bash scripts/lab.sh` opens the notebooks in JupyterLab and `bash scripts/dashboard.sh`
# serves the explorers.  A JupyterHub of your own: also set `jupyterhub_url`.
repository:
  url: ""                                  # e.g. https://github.com/<owner>/msds
  branch: main
launch_buttons:
  notebook_interface: jupyterlab
  binderhub_url: "https://mybinder.org"
  colab_url: "https://colab.research.google.com"
  jupyterhub_url: ""

sphinx:
  extra_extensions: [sphinx.ext.autodoc, sphinx.ext.napoleon, sphinx.ext.mathjax, sphinx_exercise]
  local_extensions:
    offline_assets: book/_ext
    layout: book/_ext
    execution: book/_ext
    launch: book/_ext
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
    # Exercises (sphinx-exercise): every solution is a dropdown, closed until the reader opens it,
    # whether or not its author wrote `:class: dropdown`.
    togglebutton_selector: ".toggle, .admonition.dropdown, .solution"
    # The book's own figures and tables are "Book figure N" and "Book table N": the paper's are "Fig. N" or
    # "Figure N" and "Table N" (its own words), so a book number never reads as the paper's.
    numfig_format: {figure: "Book figure %s", table: "Book table %s", code-block: "Listing %s", section: "Section %s"}
