/*
 * rotbook-a11y.js: page-wide reading comfort that needs the rendered page.
 *
 * A formula wider than its column (common on a phone) scrolls inside its own box; this script
 * makes such a box reachable by keyboard (tabindex 0) and names it, after MathJax has typeset
 * and again whenever the window changes width. Self-contained; no network.
 */
(function () {
  "use strict";

  const LABEL = "Wide formula; scroll sideways to read all of it";

  function blockWidth(el) {
    let p = el.parentElement;
    while (p && getComputedStyle(p).display.startsWith("inline")) p = p.parentElement;
    return p ? p.clientWidth : document.documentElement.clientWidth;
  }

  function fitFormulas() {
    // Inline formulas: wrap the wide ones in a scroll box that the keyboard can reach.
    document.querySelectorAll('mjx-container:not([display="true"])').forEach((mjx) => {
      const box = mjx.parentElement.classList.contains("rot-math-scroll") ? mjx.parentElement : null;
      const wide = mjx.getBoundingClientRect().width > blockWidth(box || mjx) + 1;
      if (wide && !box) {
        const wrap = document.createElement("span");
        wrap.className = "rot-math-scroll";
        wrap.tabIndex = 0;
        wrap.setAttribute("role", "group");
        wrap.setAttribute("aria-label", LABEL);
        mjx.replaceWith(wrap);
        wrap.appendChild(mjx);
      } else if (!wide && box && box.scrollWidth <= box.clientWidth + 1) {
        box.replaceWith(mjx);
      }
    });
    // Display formulas scroll in their own container already (rotbook.css); make the wide
    // ones focusable so that the arrow keys can scroll them.
    document.querySelectorAll('mjx-container[display="true"]').forEach((mjx) => {
      if (mjx.scrollWidth > mjx.clientWidth + 1) {
        mjx.tabIndex = 0;
        mjx.setAttribute("role", "group");
        mjx.setAttribute("aria-label", LABEL);
      } else if (mjx.hasAttribute("tabindex")) {
        mjx.removeAttribute("tabindex");
        mjx.removeAttribute("role");
        mjx.removeAttribute("aria-label");
      }
    });
    document.documentElement.dataset.rotFormulasFitted = "1";
  }

  let timer = null;
  function refit() {
    clearTimeout(timer);
    timer = setTimeout(fitFormulas, 150);
  }

  function whenTypeset() {
    if (!document.querySelector(".math")) return;
    const mj = window.MathJax;
    if (mj && mj.startup && mj.startup.promise) {
      mj.startup.promise.then(fitFormulas);
      window.addEventListener("resize", refit);
    } else {
      setTimeout(whenTypeset, 100);
    }
  }

  window.RotBookA11y = { fitFormulas };
  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", whenTypeset);
  else whenTypeset();
})();
