title: "EME 121: Engineering Applications of Dynamics — the verified edition"
author: the eme121 team
copyright: "2026"
logo: ""
only_build_toc_files: true
# hidden folders (.venv, .pytest_cache) are read even with only_build_toc_files
exclude_patterns: [".*", "**/.*", "_build", "_extra", "src", "tests", "bench", "README.md"]

execute:
  # the cache (jupyter-cache) keys on a notebook's code only; tools/execute_book.py, which
  # `make book` and `make pdf` run first, ties it to the package's source too (a changed
  # package empties it) and executes the notebooks in parallel: each is executed once for
  # both builds, never with results of old package code
  execute_notebooks: cache
  timeout: 900
  allow_errors: false

parse:
  myst_enable_extensions: [dollarmath, amsmath, colon_fence, deflist, substitution]

latex:
  latex_engine: xelatex
  use_jupyterbook_latex: false
  latex_documents:
    targetname: eme121.tex

# course: the source repository, in one place. The theme's repository button and source links,
# the footer's source link and the install line on the root page (eme121.sphinxext.course) all
# read repository.url. PLACEHOLDER: the repository is not published yet; set the real URL here.
repository:
  url: https://github.com/eme121-book/eme121
  branch: main
  path_to_book: ""

html:
  # course: the repository button (reads repository.url); the footer (version, build date, PDF,
  # source, licence) is written by eme121.sphinxext.course on every page
  use_repository_button: true
  use_issues_button: false
  home_page_in_navbar: true

sphinx:
  # MathJax served from the site itself (the default loads it from a CDN: no math offline)
  # eme121.sphinxext.*: the book's own extensions, one module per concern (see its docstring)
  extra_extensions:
    - sphinx-mathjax-offline
    - sphinx_exercise
    - eme121.sphinxext.latex
    - eme121.sphinxext.site
    - eme121.sphinxext.live
    - eme121.sphinxext.course
    - eme121.sphinxext.errata
  config:
    # big assets (the rerun web viewer, the recordings) are copied as they are
    html_extra_path: ["_extra"]
    nb_execution_raise_on_error: true
    nb_execution_show_tb: true
    nb_merge_streams: true
    # Markdown outputs (the errata report) are parsed as MyST, so their $math$ renders
    nb_render_markdown_format: myst
    html_show_copyright: false
    # --- site (issue 11, helper "site"): the static site loads nothing from the internet; the
    # rest (thebe, theme, favicon, index) is in eme121.sphinxext.site. The ipywidgets explorer
    # needs a kernel: no widget manager from a CDN (nb_ipywidgets_js), and the html builders
    # show the explorer's text note instead of the widget view (null drops a mime type).
    nb_ipywidgets_js: {}
    nb_mime_priority_overrides:
      - [html, application/vnd.jupyter.widget-view+json, null]
      - [dirhtml, application/vnd.jupyter.widget-view+json, null]
      - [singlehtml, application/vnd.jupyter.widget-view+json, null]
    # --- end site
    # --- the PDF (helper pdf): eme121.sphinxext.latex adds its own preamble (tables and
    # formulas that fit the page) to latex_elements; code lines too long for the page and
    # without a break point are wrapped anyway (verbatimforcewraps)
    latex_elements:
      papersize: a4paper
      pointsize: 10pt
      sphinxsetup: "verbatimforcewraps=true, verbatimmaxunderfull=2"
      preamble: |
        \usepackage{amsmath}
