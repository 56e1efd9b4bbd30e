// eme121.sphinxext.site: the "Show all solutions" / "Hide all solutions" button at the top of a
// page with solution dropdowns (sphinx-exercise admonitions that sphinx-togglebutton folds), for
// a reader of the whole chapter. It clicks each dropdown's own toggle button, so togglebutton
// keeps the state (and its hints and aria-expanded) as if the reader had clicked each one.
(() => {
  const SOLUTIONS = ".admonition.solution.dropdown";
  const solutions = () => [...document.querySelectorAll(SOLUTIONS)];
  const folded = () => solutions().filter((el) => el.classList.contains("toggle-hidden"));

  const init = () => {
    const button = document.querySelector(".eme-solutions-control button");
    if (!button || !solutions().length) return;
    const update = () => {
      const show = folded().length > 0;
      button.textContent = show ? button.dataset.show : button.dataset.hide;
      button.setAttribute("aria-expanded", String(!show));
    };
    button.addEventListener("click", () => {
      const show = folded().length > 0;
      for (const el of solutions()) {
        if (el.classList.contains("toggle-hidden") !== show) continue;
        const toggle = el.querySelector(":scope > .admonition-title .toggle-button");
        if (toggle) toggle.click();
      }
      update();
    });
    // a dropdown opened or closed by hand changes what the button does
    const observer = new MutationObserver(update);
    for (const el of solutions()) observer.observe(el, { attributes: true, attributeFilter: ["class"] });
    update();
    button.closest(".eme-solutions-control").hidden = false;
  };

  // after togglebutton's own DOMContentLoaded handler has folded the dropdowns
  const later = () => setTimeout(init, 0);
  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", later);
  else later();
})();
