"""Sphinx extensions of the book, one module per concern, listed in ``_config.yml``
(``sphinx.extra_extensions``): ``latex`` (the PDF: tables and long equations), ``site`` (the
self-contained static site), ``explorer`` (the offline explorers' JavaScript), ``course`` (the
course page, version, build date and links)."""
