/*
 * rotbook-live.js: the live-readout plumbing every explorer uses, once (window.RotLive): one
 * polite announcement after the controls come to rest, the numbers as the readouts print them,
 * and mounting each explorer once its page is parsed. Self-contained (no network).
 *
 * Loaded before the scripts that use it: the book's Sphinx extension loads this folder in
 * file-name order, and rotations._web inlines it ahead of any script that names window.RotLive.
 */
(function () {
  "use strict";

  if (window.RotLive) return;

  /** How long the controls must rest before the live region speaks, in milliseconds. */
  const REST_MS = 700;

  /**
   * A visually hidden polite live region appended to root (class "rot-visually-hidden " + cls),
   * and the function that sets its text once the controls have rested, only if the text is new.
   * Each spoken change counts up root.dataset.announcements. With quiet, the aria-live of the
   * root's own readouts is removed first, so that this region is the only one that speaks.
   */
  function announcer(root, cls, quiet) {
    if (quiet) for (const el of root.querySelectorAll("[aria-live]")) el.removeAttribute("aria-live");
    const live = document.createElement("p");
    live.className = `rot-visually-hidden ${cls}`;
    live.setAttribute("aria-live", "polite");
    root.appendChild(live);
    let timer = null;
    return function announce(text) {
      clearTimeout(timer);
      timer = setTimeout(() => {
        if (live.textContent !== text) {
          live.textContent = text;
          root.dataset.announcements = String((Number(root.dataset.announcements) || 0) + 1);
        }
      }, REST_MS);
    };
  }

  /**
   * x with the given decimals (4 if omitted), rounding noise below 5e-13 shown as 0 and no minus
   * sign on a zero; "undefined" for null, undefined or a non-finite x.
   */
  function fixed(x, digits) {
    if (x === null || x === undefined || !isFinite(x)) return "undefined";
    const s = (Math.abs(x) < 5e-13 ? 0 : x).toFixed(digits === undefined ? 4 : digits);
    return /^-[0.]*$/.test(s) ? s.slice(1) : s;
  }
  /** "(a, b, c)" with each entry printed by f (fixed to 4 decimals if omitted). */
  const list = (v, f) => `(${v.map((c) => (f ? f(c) : fixed(c))).join(", ")})`;
  /** A row-major 3x3 as three lines of entries, two spaces apart. */
  const matrixRows = (R) => [0, 1, 2].map((i) => R.slice(3 * i, 3 * i + 3).map((c) => fixed(c)).join("  "));
  /** The same rows read aloud: "a, b, c; d, e, f; g, h, i". */
  const spokenRows = (rows) => rows.map((r) => r.replace(/ +/g, ", ")).join("; ");

  /** One more update on root.dataset.updates (what the browser tests wait on). */
  function counted(root) {
    root.dataset.updates = String((Number(root.dataset.updates) || 0) + 1);
  }

  /**
   * Mount every element matching selector that is not mounted yet (no data-ready), now if the
   * page is parsed, else when it is; the returned function mounts any added later.
   */
  function start(selector, mount) {
    const mountAll = () => document.querySelectorAll(`${selector}:not([data-ready])`).forEach(mount);
    if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", mountAll);
    else mountAll();
    return mountAll;
  }

  window.RotLive = { REST_MS, announcer, fixed, list, matrixRows, spokenRows, counted, start };
})();
