title: "EME 121: Engineering Applications of Dynamics — the verified edition"
author: the eme121 team
copyright: "2026"
logo: ""
only_build_toc_files: true
# hidden folders (.venv, .pytest_cache) are read even with only_build_toc_files
exclude_patterns: [".*", "**/.*", "_build", "_extra", "src", "tests", "bench", "README.md"]

execute:
  # always re-run: the cache would keep results of old package code (it keys on the notebook)
  execute_notebooks: force
  timeout: 900
  allow_errors: false

parse:
  myst_enable_extensions: [dollarmath, amsmath, colon_fence, deflist, substitution]

latex:
  latex_engine: xelatex
  use_jupyterbook_latex: false
  latex_documents:
    targetname: eme121.tex

html:
  use_repository_button: false
  use_issues_button: false
  home_page_in_navbar: true

sphinx:
  # MathJax served from the site itself (the default loads it from a CDN: no math offline)
  extra_extensions: ["sphinx-mathjax-offline"]
  config:
    # big assets (the rerun web viewer, the recordings) are copied as they are
    html_extra_path: ["_extra"]
    nb_execution_raise_on_error: true
    nb_execution_show_tb: true
    nb_merge_streams: true
    # Markdown outputs (the errata report) are parsed as MyST, so their $math$ renders
    nb_render_markdown_format: myst
    html_show_copyright: false
    latex_elements:
      papersize: a4paper
      pointsize: 10pt
      preamble: |
        \usepackage{amsmath}
