// The JavaScript that the site check runs in the page, through selenium's
// driver.execute_script (or execute_async_script, for mathReport).
//
// Each snippet is one function below: snippets.py hands its body, by the function's name, to
// selenium, which wraps it in a function of its own. So a body reads its arguments as
// arguments[0], arguments[1] (the callback is the last one, for an async snippet) and gives its
// value with "return". The functions are never called here.
//
// Layout, which snippets.py relies on: a snippet starts with a line "function <name>() {" at
// the start of a line and ends at the next line that is just "}"; its body is indented, so
// that none of its own lines is just "}". Between snippets, only comments and blank lines.

// The math of the page, once MathJax has typeset it: how many math nodes, whether MathJax is
// loaded, the nodes it did not render, its errors, and raw TeX left in the text (outside code).
function mathReport() {
  const done = arguments[arguments.length - 1];
  (async () => {
    if (window.MathJax && MathJax.startup && MathJax.startup.promise) {
      try { await MathJax.startup.promise; } catch (e) {}
    }
    const nodes = Array.from(document.querySelectorAll("span.math, div.math"));
    const unrendered = nodes.filter(n => !n.querySelector("mjx-container"))
                            .map(n => n.textContent.trim().slice(0, 60));
    const errors = Array.from(document.querySelectorAll("mjx-merror, [data-mjx-error]"))
                        .map(n => (n.getAttribute("data-mjx-error") || n.textContent).slice(0, 60));
    const raw = [];
    const skip = "SCRIPT,STYLE,PRE,CODE,TEXTAREA,MJX-CONTAINER,MJX-ASSISTIVE-MML,NOSCRIPT,KBD,SAMP";
    const walker = document.createTreeWalker(document.querySelector("main, article, body"),
                                             NodeFilter.SHOW_TEXT);
    const pattern = /\\\(|\\\[|\$\$|\\begin\{|\$[^\s$][^$\n]{0,200}?\$/;
    while (walker.nextNode()) {
      const t = walker.currentNode;
      let p = t.parentElement, skipped = false;
      while (p) {
        if (skip.split(",").includes(p.tagName) || p.classList.contains("highlight")) { skipped = true; break; }
        p = p.parentElement;
      }
      if (skipped) continue;
      const m = t.textContent.match(pattern);
      if (m) raw.push(t.textContent.slice(Math.max(0, m.index - 20), m.index + 40).replace(/\s+/g, " "));
    }
    done({nodes: nodes.length, mathjax: !!window.MathJax, unrendered, errors, raw});
  })();
}

// The document's load state ("complete" once the page and its resources are in).
function readyState() {
  return document.readyState
}

// Stops a page that did not finish loading in time.
function stopLoading() {
  window.stop()
}

// Scrolls arguments[0] to the middle of the window.
function scrollToCenter() {
  arguments[0].scrollIntoView({block: 'center'})
}

// Opens what hides arguments[0] as a reader would: a collapsed solution dropdown
// (sphinx-exercise's admonition, toggled by sphinx-togglebutton: a click on its title), a
// {toggle} container (its button sits just before it), a <details>. Returns how many it opened.
function reveal() {
  let el = arguments[0], opened = 0;
  for (let a = el; a; a = a.parentElement) {
    if (a.tagName === 'DETAILS' && !a.open) { a.open = true; opened++; }
    if (a.classList && a.classList.contains('toggle-hidden')) {
      const own = a.querySelector(':scope > .admonition-title');
      const before = a.previousElementSibling;
      const button = own || (before && before.matches('button.toggle-button') ? before : null);
      if (button) { button.click(); opened++; }
    }
  }
  return opened;
}

// The ids of the page's live explorers and the models each runs, in the page's order.
function liveIds() {
  const roots = Array.from(document.querySelectorAll(".eme121-live[data-live]"));
  return roots.map(r => ({id: r.getAttribute("data-live"),
                          models: (r.getAttribute("data-models") || "").split(/\s+/).filter(Boolean)}));
}

// Scrolls the live explorer arguments[0] into view, as a reader coming to it.
function liveShow() {
  const root = document.querySelector('.eme121-live[data-live="' + CSS.escape(arguments[0]) + '"]');
  root.scrollIntoView({block: "start"});
}

// Whether the live explorer has drawn its first run, and its status line.
function liveReady() {
  const api = (window.eme121Live || {})[arguments[0]];
  if (!api) return {error: "no window.eme121Live[" + JSON.stringify(arguments[0]) + "]"};
  return {ready: !!api.ready(), status: String(api.status() || ""), controls: api.controls()};
}

// One slider move as a user makes it: move(name, steps), resolved once the plots are redrawn;
// gives {ms, status} (ms: from the input event to the redraw's end), or {error}.
function liveMove() {
  const [id, name, steps, done] = arguments;
  const api = (window.eme121Live || {})[id];
  if (!api) { done({error: "no window.eme121Live[" + JSON.stringify(id) + "]"}); return; }
  Promise.resolve(api.move(name, steps)).then(r => done({ms: r.ms, status: r.status}),
                                               e => done({error: String(e)}));
}

// A run of the page API: eme121.simulate(model arguments[0], values arguments[1], tEnd
// arguments[2], {nSamples: arguments[3]}), its arrays as plain lists for selenium.
function liveRun() {
  const [id, values, tEnd, n] = arguments;
  const model = (window.eme121Models || {})[id];
  if (!model || !window.eme121 || !eme121.simulate) return {error: "no model module or no eme121.simulate for " + id};
  const r = eme121.simulate(model, values, tEnd, {nSamples: n});
  const list = (a) => a ? Array.from(a) : null;
  const states = {};
  for (const k of Object.keys(r.states || {})) states[k] = list(r.states[k]);
  return {t: list(r.t), states, status: r.status, message: r.message, tStop: r.tStop, nfev: r.nfev};
}
