"""Sphinx extensions of the book, one module per concern, listed in ``_config.yml``
(``sphinx.extra_extensions``): ``latex`` (the PDF: tables and long equations), ``site`` (the
self-contained static site, and the rerun viewers' script on the pages with a viewer),
``live`` (the live explorers: the model modules, the integrator, uPlot and the UI on the pages
with one), ``errata`` (the errata chapters written at build time),
``course`` (the course page, version, build date and links).

The pages' JavaScript and CSS are files in ``static/`` (``eme121-*.js``, ``eme121-*.css``),
served from the site's ``_static`` and added to the pages that need them; the Python that
writes a page's HTML writes data only (``data-*`` attributes, ``<script type="application/json">``
blocks), no script of its own (matplotlib's in-page animations bring theirs)."""
