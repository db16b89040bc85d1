/*
 * rotbook-a11y.js: page-wide reading comfort that needs the rendered page.
 *
 * A formula wider than its column (common on a phone) scrolls inside its own box; this script
 * makes such a box reachable by keyboard (tabindex 0) and names it, after MathJax has typeset
 * and again whenever the window changes width.
 *
 * A figure squeezed into a phone's column would shrink its labels below legibility: matplotlib
 * draws them at 10 pt and the book saves figures at 100 dpi, so a label is 13.9 px at the
 * picture's own size. A figure is never shown narrower than 9/13.9 of its own width (labels of
 * at least 9 px); where the column is narrower, the figure scrolls sideways in its own
 * keyboard-reachable box. Self-contained; no network.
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

  const MIN_SCALE = 9 / ((10 * 100) / 72);
  const FIGURE_LABEL = "Figure; scroll sideways to see all of it";

  function fitFigure(img) {
    if (!img.naturalWidth) return;
    const least = Math.ceil(img.naturalWidth * MIN_SCALE);
    const box = img.parentElement.classList.contains("rot-figure-scroll") ? img.parentElement : null;
    // Shown width now (a free image is bounded by its column), or room in the scroll box.
    const room = box ? box.clientWidth : img.getBoundingClientRect().width;
    if (room < least - 0.5 && !box) {
      const wrap = document.createElement("div");
      wrap.className = "rot-figure-scroll";
      wrap.tabIndex = 0;
      wrap.setAttribute("role", "group");
      wrap.setAttribute("aria-label", FIGURE_LABEL);
      img.replaceWith(wrap);
      wrap.appendChild(img);
      img.style.width = `${least}px`;
      img.style.maxWidth = "none";
    } else if (room >= least && box) {
      img.style.width = "";
      img.style.maxWidth = "";
      box.replaceWith(img);
    }
  }

  function fitFigures() {
    document.querySelectorAll(".cell_output img, figure img").forEach((img) => {
      if (img.closest(".rot-scene, .rot-player")) return;
      if (img.complete) fitFigure(img);
      else img.addEventListener("load", () => fitFigure(img), { once: true });
    });
    document.documentElement.dataset.rotFiguresFitted = "1";
  }

  let timer = null;
  function refit() {
    clearTimeout(timer);
    timer = setTimeout(() => {
      fitFigures();
      if (document.querySelector(".math")) fitFormulas();
    }, 150);
  }

  function whenTypeset() {
    if (!document.querySelector(".math")) return;
    const mj = window.MathJax;
    if (mj && mj.startup && mj.startup.promise) mj.startup.promise.then(fitFormulas);
    else setTimeout(whenTypeset, 100);
  }

  function start() {
    fitFigures();
    whenTypeset();
    window.addEventListener("resize", refit);
  }

  window.RotBookA11y = { fitFormulas, fitFigures };
  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", start);
  else start();
})();
