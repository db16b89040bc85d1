/*
 * rotplayground.js: yaw, pitch and roll sliders that turn the aircraft and a gimbal rig in the
 * book's viewer, beside the same orientation's quaternion and matrix, live in the page.
 *
 * No network; the arithmetic is rotbook-math.js (window.RotMath), the live region and number
 * formats rotbook-live.js (window.RotLive), both loaded first.
 * Conventions of the book: intrinsic ZYX, q = qz(yaw) qy(pitch)
 * qx(roll), Hamilton product, scalar first (w, x, y, z) with w >= 0 shown, R acting on columns.
 * The rig: the outer ring turns about the world z axis by the yaw, the middle ring about the
 * outer ring's y axis by the pitch, the inner ring (and the aircraft) about the middle ring's x
 * axis by the roll. At pitch = +-90 deg the inner ring's axis lies along the outer ring's axis.
 */
(function () {
  "use strict";

  const DEG = Math.PI / 180;

  function orientation(yaw, pitch, roll) {
    const M = window.RotMath;
    const [outer, middle, inner] = M.eulerFrames("ZYX", [yaw, pitch, roll]);
    // Canonical sign, as rotations.quaternion_from_euler returns it.
    const q = M.canonical(inner);
    return { outer, middle, q, R: M.qmat3(q) };
  }

  // The readouts need no WebGL: they are computed here and shown even when the scene cannot
  // draw (or has not been set up yet, since scenes mount when they scroll near).
  function mount(root) {
    const sceneEl = root.querySelector(".rot-scene");
    const names = JSON.parse(root.dataset.meshes);
    const sliders = {};
    for (const key of ["yaw", "pitch", "roll"]) sliders[key] = root.querySelector(`input[name=${key}]`);
    const out = {
      q: root.querySelector(".rot-pg-quaternion"),
      R: root.querySelector(".rot-pg-matrix"),
      lock: root.querySelector(".rot-pg-lock"),
      angles: root.querySelector(".rot-pg-angles"),
    };

    // One polite announcement per change, after the slider comes to rest: the angles, the
    // quaternion, the matrix and the lock state together (the visible readouts stay silent).
    const L = window.RotLive;
    const announce = L.announcer(root, "rot-pg-live", true);

    function update(event) {
      const yaw = Number(sliders.yaw.value) * DEG;
      const pitch = Number(sliders.pitch.value) * DEG;
      const roll = Number(sliders.roll.value) * DEG;
      const o = orientation(yaw, pitch, roll);
      const viewer = sceneEl && sceneEl.rotViewer;
      if (viewer && viewer.gl) {
        viewer.setPose(names.outer, o.outer);
        viewer.setPose(names.middle, o.middle);
        for (const n of names.inner) viewer.setPose(n, o.q);
        viewer.draw();
      }
      out.angles.textContent =
        `yaw ${sliders.yaw.value}°, pitch ${sliders.pitch.value}°, roll ${sliders.roll.value}°`;
      out.q.textContent = L.list(o.q);
      out.q.dataset.value = JSON.stringify(o.q);
      const rows = L.matrixRows(o.R);
      out.R.textContent = rows.join("\n");
      out.R.dataset.value = JSON.stringify(o.R);
      // Angle between the outer ring's axis (world z) and the inner ring's axis (body x).
      const between = Math.acos(Math.min(1, Math.abs(o.R[6]))) / DEG;
      out.lock.dataset.between = String(between);
      out.lock.classList.toggle("rot-pg-locked", between < 0.5);
      out.lock.classList.toggle("rot-pg-near", between >= 0.5 && between < 20);
      out.lock.textContent =
        between < 0.5
          ? "Gimbal lock: the inner ring's axis lies along the outer ring's axis; yaw and roll now turn the aircraft about the same line."
          : `Angle between the outer and inner ring axes: ${between.toFixed(1)}°` +
            (between < 20 ? " (approaching lock)" : "");
      L.counted(root);
      if (event)
        announce(`${out.angles.textContent}. Quaternion ${out.q.textContent}. ` +
          `Matrix rows: ${L.spokenRows(rows)}. ${out.lock.textContent}`);
    }

    for (const key in sliders) sliders[key].addEventListener("input", update);
    const reset = root.querySelector(".rot-pg-reset");
    if (reset)
      reset.addEventListener("click", () => {
        for (const key in sliders) sliders[key].value = "0";
        update(true);
      });
    update();
    // When the scene is set up (lazily, as it scrolls near), pose it as the sliders say.
    if (sceneEl) sceneEl.addEventListener("rot-scene-ready", () => update());
    root.dataset.ready = "1";
    return true;
  }

  const mountAll = window.RotLive.start(".rot-playground", mount);
  window.RotPlayground = { mountAll, orientation };
})();
