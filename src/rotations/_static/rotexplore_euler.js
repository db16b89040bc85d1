/*
 * rotexplore_euler.js: the Euler sequence explorer. A select box picks any of the 24 sequences
 * (uppercase intrinsic, lowercase extrinsic, as in scipy) and three sliders set the angles,
 * ordered as the letters. The script poses a gimbal rig for that sequence in the book's viewer
 * and prints the rotation matrix, the quaternion and the smallest singular value of the
 * Euler-rate matrix E (body frame, omega = E (rates)), all computed here, in the page. The
 * warning near gimbal lock comes from that singular value; no lock angle is known to the script.
 *
 * No network; the arithmetic is rotbook-math.js (window.RotMath), the live region and number
 * formats rotbook-live.js (window.RotLive), both loaded first.
 * Conventions of the book: intrinsic "ABC" is
 * q = qA(a) qB(b) qC(c), extrinsic "abc" is q = qc(c) qb(b) qa(a); Hamilton product, scalar
 * first (w, x, y, z), w >= 0 shown; R acts on column vectors. The rig of "ABC": the outer ring
 * turns about the world A axis by a, the middle ring about the outer ring's B axis by b, the
 * inner ring (and the aircraft) about the middle ring's C axis by c. Extrinsic "abc" is the rig
 * of intrinsic "CBA" with the angles reversed.
 */
(function () {
  "use strict";

  const DEG = Math.PI / 180;
  const INDEX = { x: 0, y: 1, z: 2 };
  const RINGS = ["outer", "middle", "inner"];

  /** The rig's ring axes, outer to inner, and which angle each one takes. */
  const rig = (seq) => window.RotMath.eulerRig(seq);

  /** Quaternion, matrix and the pose of each ring's frame for angles (radians). */
  function orientation(seq, angles) {
    const M = window.RotMath;
    const poses = M.eulerFrames(seq, angles);
    const frames = {};
    RINGS.forEach((ring, k) => (frames[ring] = poses[k]));
    // As rotations.quaternion_from_euler returns it (rotations.conventions.CANONICAL_SIGN).
    const q = M.canonical(frames.inner);
    return { q, R: M.qmat3(q), frames };
  }

  // Elementary rotation about axis k (0, 1, 2), row-major 3x3, as rotations builds it.
  function elementary(k, angle) {
    const c = Math.cos(angle);
    const s = Math.sin(angle);
    const m = [0, 0, 0, 0, 0, 0, 0, 0, 0];
    const i = (k + 1) % 3;
    const j = (k + 2) % 3;
    m[4 * k] = 1;
    m[3 * i + i] = c;
    m[3 * j + j] = c;
    m[3 * i + j] = -s;
    m[3 * j + i] = s;
    return m;
  }
  function tmul(m, v) {
    // m^T v
    return [0, 1, 2].map((i) => m[i] * v[0] + m[3 + i] * v[1] + m[6 + i] * v[2]);
  }

  /**
   * Body-frame rate matrix E (row-major 3x3): column k is the body angular velocity of a unit
   * rate of angle k. For intrinsic "ABC" the columns are RC^T RB^T eA, RC^T eB, eC; an
   * extrinsic sequence is its reversed intrinsic one with the columns reversed.
   */
  function rateMatrix(seq, angles) {
    const r = rig(seq);
    let axes = seq.toLowerCase().split("").map((a) => INDEX[a]);
    let a = angles.slice();
    if (!r.intrinsic) {
      axes = axes.reverse();
      a = a.reverse();
    }
    const M1 = elementary(axes[1], a[1]);
    const M2 = elementary(axes[2], a[2]);
    const e = (k) => [0, 1, 2].map((i) => (i === k ? 1 : 0));
    let cols = [tmul(M2, tmul(M1, e(axes[0]))), tmul(M2, e(axes[1])), e(axes[2])];
    if (!r.intrinsic) cols = cols.reverse();
    const E = [];
    for (let i = 0; i < 3; i++) for (let k = 0; k < 3; k++) E.push(cols[k][i]);
    return E;
  }

  /**
   * Singular values of a 3x3 matrix (row-major), largest first, by one-sided Jacobi: plane
   * rotations make the columns orthogonal, and their lengths are then the singular values. It
   * keeps small singular values accurate, which is what the lock warning reads.
   */
  function singularValues(A) {
    const c = [0, 1, 2].map((k) => [A[k], A[3 + k], A[6 + k]]);
    const dot = (u, v) => u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
    for (let sweep = 0; sweep < 60; sweep++) {
      let rotated = false;
      for (const [p, q] of [[0, 1], [0, 2], [1, 2]]) {
        const alpha = dot(c[p], c[p]);
        const beta = dot(c[q], c[q]);
        const gamma = dot(c[p], c[q]);
        if (gamma === 0 || Math.abs(gamma) <= 2.2e-16 * Math.sqrt(alpha * beta)) continue;
        rotated = true;
        const zeta = (beta - alpha) / (2 * gamma);
        const t = (zeta >= 0 ? 1 : -1) / (Math.abs(zeta) + Math.sqrt(1 + zeta * zeta));
        const cs = 1 / Math.sqrt(1 + t * t);
        const sn = cs * t;
        for (let i = 0; i < 3; i++) {
          const x = c[p][i];
          const y = c[q][i];
          c[p][i] = cs * x - sn * y;
          c[q][i] = sn * x + cs * y;
        }
      }
      if (!rotated) break;
    }
    return c.map((v) => Math.hypot(v[0], v[1], v[2])).sort((x, y) => y - x);
  }

  function sigmaText(x) {
    return x < 1e-4 ? (x < 1e-13 ? "0 (to rounding)" : x.toExponential(2)) : x.toFixed(4);
  }
  function rgb(hex) {
    return [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16) / 255);
  }

  // The readouts need no WebGL: they are computed here and shown even when the scene cannot
  // draw (or has not been set up yet, since scenes mount when they scroll near).
  function mount(root) {
    const config = JSON.parse(root.dataset.config);
    const sceneEl = root.querySelector(".rot-scene");
    const select = root.querySelector("select[name=sequence]");
    const sliders = [0, 1, 2].map((k) => root.querySelector(`input[name=angle${k}]`));
    const names = [0, 1, 2].map((k) => sliders[k].parentElement.querySelector(".rot-ee-name"));
    const out = {
      angles: root.querySelector(".rot-ee-angles"),
      R: root.querySelector(".rot-ee-matrix"),
      q: root.querySelector(".rot-ee-quaternion"),
      sigma: root.querySelector(".rot-ee-sigma"),
      warning: root.querySelector(".rot-ee-warning"),
      description: root.querySelector(".rot-ee-description"),
    };
    root.querySelector(".rot-ee-controls").hidden = false;
    const nojs = root.querySelector(".rot-ee-nojs");
    if (nojs) nojs.hidden = true;

    // One polite announcement per change, after the controls come to rest (the visible
    // readouts stay silent).
    const L = window.RotLive;
    const announce = L.announcer(root, "rot-ee-live", false);

    function describe(seq, r, degrees) {
      const kind = r.intrinsic ? "Intrinsic" : "Extrinsic";
      const parts = r.axes.map((axis, k) => {
        const what = ["the outer ring", "the middle ring", "the inner ring, which carries the aircraft,"][k];
        const about = k === 0 ? `the world ${axis} axis` : `the ${RINGS[k - 1]} ring's ${axis} axis`;
        return `${what} turns about ${about} by angle ${r.order[k] + 1} (${degrees[r.order[k]]}°)`;
      });
      const reading = r.intrinsic
        ? "turns about the body's moving axes in the order of the letters"
        : `turns about the fixed axes in the order of the letters, which is the rig of intrinsic ${seq.split("").reverse().join("").toUpperCase()}`;
      return `${kind} ${seq} ${reading}: ${parts.join("; ")}.`;
    }

    function update(event) {
      const seq = select.value;
      const r = rig(seq);
      const degrees = sliders.map((s) => Number(s.value));
      const angles = degrees.map((d) => d * DEG);
      const o = orientation(seq, angles);
      const E = rateMatrix(seq, angles);
      const sv = singularValues(E);
      const sigma = sv[2];
      // Slider names follow the letters of the sequence.
      seq.toLowerCase().split("").forEach((axis, k) => {
        names[k].textContent = `angle ${k + 1} (about ${axis})`;
        sliders[k].setAttribute("aria-valuetext", `${degrees[k]} degrees`);
      });
      const viewer = sceneEl && sceneEl.rotViewer;
      if (viewer && viewer.gl) {
        const M = window.RotMath;
        const mounts = config.mounts[seq];
        RINGS.forEach((ring, k) => {
          const pose = M.qmul(o.frames[ring], mounts[ring]);
          viewer.setPose(ring, pose);
          viewer.setPose(`${ring}:axis`, pose);
          // Each ring in the colour of the axis it turns about (the viewer's mesh colour).
          const color = rgb(config.colors[r.axes[k]]).concat([1]);
          for (const n of [ring, `${ring}:axis`]) if (viewer.byName[n]) viewer.byName[n].color = color;
        });
        viewer.setPose("bracket", mounts.bracket);
        viewer.setPose("aircraft", o.frames.inner);
        viewer.draw();
      }
      out.angles.textContent = `${seq}: ` + degrees.map((d, k) => `angle ${k + 1} = ${d}°`).join(", ");
      out.q.textContent = L.list(o.q);
      out.q.dataset.value = JSON.stringify(o.q);
      const rows = L.matrixRows(o.R);
      out.R.textContent = rows.join("\n");
      out.R.dataset.value = JSON.stringify(o.R);
      out.sigma.textContent = sigmaText(sigma);
      out.sigma.dataset.value = JSON.stringify(sigma);
      out.sigma.dataset.singular = JSON.stringify(sv);
      out.sigma.dataset.rateMatrix = JSON.stringify(E);
      const locked = sigma < config.lock;
      const near = sigma < config.warn;
      out.warning.classList.toggle("rot-pg-locked", locked);
      out.warning.classList.toggle("rot-pg-near", near && !locked);
      out.warning.dataset.state = locked ? "locked" : near ? "near" : "clear";
      out.warning.textContent = locked
        ? `Gimbal lock: E has lost rank (smallest singular value ${sigmaText(sigma)}). The first ` +
          "and last rings turn about the same line, and one direction of turning is reached by no angle."
        : near
          ? `Near gimbal lock: the smallest singular value of E is below ${config.warn}, so some ` +
            `turn of the aircraft needs angle rates more than ${1 / config.warn} times its own rate.`
          : `Away from lock: the smallest singular value of E is at least ${config.warn}.`;
      out.description.textContent = describe(seq, r, degrees);
      L.counted(root);
      if (event)
        announce(`${out.angles.textContent}. Quaternion ${out.q.textContent}. Matrix rows: ` +
          `${L.spokenRows(rows)}. Smallest singular value of E ${out.sigma.textContent}. ${out.warning.textContent}`);
    }

    for (const s of sliders) s.addEventListener("input", update);
    select.addEventListener("change", update);
    const reset = root.querySelector(".rot-pg-reset");
    if (reset)
      reset.addEventListener("click", () => {
        for (const s of sliders) s.value = "0";
        update(true);
      });
    update();
    // When the scene is set up (lazily, as it scrolls near), pose it as the controls say.
    if (sceneEl) sceneEl.addEventListener("rot-scene-ready", () => update());
    root.dataset.ready = "1";
    return true;
  }

  const mountAll = window.RotLive.start(".rot-euler-explorer", mount);
  window.RotExploreEuler = { mountAll, orientation, rateMatrix, singularValues, rig };
})();
