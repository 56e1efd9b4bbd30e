"""The built site in a real browser: ``python tools/check_site.py _build/html``.

Serves the folder on 127.0.0.1 (a free port, a thread: :mod:`.serve`), drives Debian's chromium
headless through selenium and chromedriver (:mod:`.browser`), and for every page of the site
checks (:mod:`.pages`):

- no console error of our own (vendor messages tolerated are listed in
  :data:`.console.TOLERATED`, each with why);
- every math node rendered by MathJax (no ``.math`` node without its ``mjx-container``, no
  ``merror``, no raw ``$...$``, ``\\(``, ``\\[`` or ``\\begin{`` left in the text);
- no request leaving 127.0.0.1 (the DevTools network log), no answer >= 400 (:mod:`.network`);
- the first-visit transfer size (the browser cache emptied and disabled; the page loaded and
  left at its top, as a reader arriving sees it): the heaviest is reported, any above
  :data:`.pages.PAGE_LIMIT` fails;
- on a page with a rerun viewer: clicking its button loads the viewer, whose canvas draws
  (a screenshot of the canvas is not uniform) (:mod:`.viewer`);
- each live explorer (``.eme121-live[data-live=<id>]`` and ``window.eme121Live[<id>]``, the
  contract with ``eme121-live.js``): scrolled into view as a reader would (its dropdown opened),
  it must draw its first run within :data:`.explorer.EXPLORER_TIMEOUT`; 20 moves of its first
  slider are timed from the input event to the redrawn plots (median and 95th percentile,
  against the goals); and every model the page runs, at its defaults and at three random
  parameter sets, must give in the browser the Python compiled path's states, status and stop
  time (:mod:`eme121.web.agreement`, :mod:`.explorer`);

and, without a browser, that every internal link, image, script and download of every HTML file
resolves as a file (with its #anchor), as it would without JavaScript (:mod:`.links`).

Prints a summary table (:mod:`.summary`) and exits 1 with one line per fault (:mod:`.cli`,
run by ``tools/check_site.py``). The JavaScript run in the pages is in ``snippets.js``
(:mod:`.snippets`). The functions that need no browser (:func:`.links.check_links`,
:func:`.network.network_summary`, :func:`.console.console_faults`,
:func:`.summary.summary_table`) are tested on small fixture
pages in ``tests/test_site_check.py``.

The modules import each other in one direction only (no circle): ``network``, ``console``,
``serve``, ``snippets`` need none of the others; ``links`` needs ``network``; ``browser`` needs
``snippets``; ``explorer`` needs ``browser``, ``viewer`` needs ``browser`` and ``serve``;
``pages`` puts them together; ``summary`` reads ``pages``' results; ``cli`` runs them all.
"""
