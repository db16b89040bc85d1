/*
 * rotplayer.js: the book's animation player for frame sequences made by rotations.animation.
 * Each player is a <div class="rot-player"> with an <img>, Play/Pause, a frame slider, and its
 * frames (data URIs) in a <script type="application/json"> child. Served once; no network.
 */
(function () {
  "use strict";

  function mount(root) {
    const data = JSON.parse(root.querySelector("script[type='application/json']").textContent);
    const img = root.querySelector("img");
    const play = root.querySelector(".rot-play");
    const slider = root.querySelector(".rot-frame");
    const label = root.querySelector(".rot-frame-label");
    let frame = 0;
    let timer = null;
    slider.max = String(data.frames.length - 1);
    // One state, in the button's name ("Play" or "Pause"), not a toggle state on top of it.
    play.removeAttribute("aria-pressed");
    const n = data.frames.length;
    const fps = data.fps || 10;
    function show(i) {
      frame = ((i % data.frames.length) + data.frames.length) % data.frames.length;
      img.src = data.frames[frame];
      slider.value = String(frame);
      // The slider announces what the frame means: its label, or its place and time.
      const where = `frame ${frame + 1} of ${n}, time ${(frame / fps).toFixed(2)} s`;
      slider.setAttribute("aria-valuetext", data.labels ? `${data.labels[frame]} (${where})` : where);
      if (label) label.textContent = data.labels ? data.labels[frame] : `${frame + 1} / ${data.frames.length}`;
      root.dataset.frame = String(frame);
    }
    function stop() {
      clearInterval(timer);
      timer = null;
      play.textContent = "Play";
    }
    play.addEventListener("click", () => {
      if (timer) return stop();
      play.textContent = "Pause";
      timer = setInterval(() => show(frame + 1), 1000 / (data.fps || 10));
    });
    slider.addEventListener("input", () => {
      stop();
      show(Number(slider.value));
    });
    show(0);
    root.dataset.ready = "1";
  }

  function mountAll() {
    document.querySelectorAll(".rot-player:not([data-mounted])").forEach((root) => {
      root.dataset.mounted = "1";
      mount(root);
    });
  }
  window.RotPlayer = { mountAll };
  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", mountAll);
  else mountAll();
})();
