/*
 * rotexplore_interp.js: the interpolation explorer of the slerp chapter. Two end orientations
 * from yaw/pitch/roll sliders (intrinsic ZYX, R = Rz(yaw) Ry(pitch) Rx(roll)), a t scrubber and
 * a "long way round" toggle drive four aircraft in the book's viewer (rotviewer.js): slerp,
 * nlerp, the ZYX Euler-angle lerp and the matrix lerp projected back to a rotation. Each nose
 * tip leaves a trace on a sphere; the angular speeds along t are plotted; the numbers beside
 * them are computed here and checked in the browser test against `rotations`
 * (src/rotations/figures/explore_interp.py computes the same at build time).
 *
 * No network; the arithmetic is rotbook-math.js (window.RotMath), the live region and number
 * formats rotbook-live.js (window.RotLive), both loaded first.
 * Conventions of the book: Hamilton product, scalar first
 * (w, x, y, z), active rotations R p, radians inside (degrees only on the sliders).
 * Shift + drag on the scene (or Shift + arrow keys) turns the end orientation, as an arcball
 * about the screen axis perpendicular to the drag; a plain drag turns the camera.
 */
(function () {
  "use strict";

  const DEG = Math.PI / 180;
  const METHODS = ["slerp", "nlerp", "euler", "matrix"];
  const LABELS = { slerp: "slerp", nlerp: "nlerp", euler: "Euler ZYX lerp", matrix: "matrix lerp" };

  // ---- quaternion helpers (scalar first, Hamilton): rotbook-math.js ----
  const { qmul, conj, dot4, scale4, norm4, qaxis, fromZYX, toZYX, qlog, qexp, angleDistance } = window.RotMath;
  // Body x (the nose) of q: the first column of R(q).
  function nose(q) {
    const R = window.RotMath.qmat3(q);
    return [R[0], R[3], R[6]];
  }

  // ---- the four interpolations ----
  // The ends: q0, q1 (canonical), the angle between them, q0·q1, and the representative of the
  // end that slerp and nlerp move to: σ q1 the short way, −σ q1 the long way (σ = sign q0·q1).
  function setup(a0, a1, longWay) {
    const q0 = fromZYX(a0);
    const q1 = fromZYX(a1);
    const d = dot4(q0, q1);
    const sigma = d < 0 ? -1 : 1;
    const target = scale4(q1, longWay ? -sigma : sigma);
    const theta = angleDistance(q0, q1);
    // The rotation from q0 to q1 the short way, q0* σq1 = (cos θ/2, n sin θ/2).
    const rel = qmul(conj(q0), scale4(q1, sigma));
    return { a0, a1, q0, q1, dot: d, theta, target, longWay, logTarget: qlog(qmul(conj(q0), target)), rel };
  }

  function slerpAt(S, t) {
    if (S.longWay) return qmul(S.q0, qexp(scale3(S.logTarget, t))); // q0 (q0* q1')^t
    return window.RotMath.slerp(S.q0, S.target, t);
  }
  const scale3 = (v, s) => [v[0] * s, v[1] * s, v[2] * s];

  function nlerpAt(S, t) {
    const v = [0, 1, 2, 3].map((i) => (1 - t) * S.q0[i] + t * S.target[i]);
    const n = norm4(v);
    return n < 1e-12 ? null : scale4(v, 1 / n);
  }
  function eulerAngles(S, t) {
    return [0, 1, 2].map((i) => S.a0[i] + t * (S.a1[i] - S.a0[i]));
  }
  function eulerAt(S, t) {
    return fromZYX(eulerAngles(S, t));
  }
  // The nearest rotation to (1 - t) R0 + t R1 = R0 ((1 - t) I + t R01): R01 turns by θ about n,
  // so the blend keeps n and scales and turns the plane across it by (1 - t) + t e^{iθ}; its
  // polar factor (the nearest rotation, rotations.nearest_rotation_matrix) turns by
  // ψ = atan2(t sin θ, 1 - t + t cos θ) about n. Undefined where the blend has rank 1.
  function matrixPsi(S, t) {
    const c = Math.cos(S.theta);
    const s = Math.sin(S.theta);
    const re = 1 - t + t * c;
    const im = t * s;
    return { psi: Math.atan2(im, re), z2: re * re + im * im };
  }
  function matrixAt(S, t) {
    const { psi, z2 } = matrixPsi(S, t);
    if (z2 < 1e-12) return null;
    const v = [S.rel[1], S.rel[2], S.rel[3]];
    const sv = Math.hypot(v[0], v[1], v[2]);
    if (sv === 0) return S.q0.slice();
    const k = Math.sin(psi / 2) / sv;
    return qmul(S.q0, [Math.cos(psi / 2), v[0] * k, v[1] * k, v[2] * k]);
  }
  function quaternionAt(S, m, t) {
    if (m === "slerp") return slerpAt(S, t);
    if (m === "nlerp") return nlerpAt(S, t);
    if (m === "euler") return eulerAt(S, t);
    return matrixAt(S, t);
  }

  // Angular speed |ω| at t, radians per unit of t (the same closed forms as explore_interp.py).
  function speedAt(S, m, t) {
    if (m === "slerp") return 2 * Math.hypot(S.logTarget[0], S.logTarget[1], S.logTarget[2]);
    if (m === "nlerp") {
      // q = v/|v|, q' = (v' − q (q·v'))/|v|, |ω| = 2|q'| for a unit q.
      const v = [0, 1, 2, 3].map((i) => (1 - t) * S.q0[i] + t * S.target[i]);
      const nv = norm4(v);
      if (nv < 1e-12) return null;
      const q = scale4(v, 1 / nv);
      const dv = [0, 1, 2, 3].map((i) => S.target[i] - S.q0[i]);
      const k = dot4(q, dv);
      const qd = [0, 1, 2, 3].map((i) => (dv[i] - q[i] * k) / nv);
      return 2 * norm4(qd);
    }
    if (m === "euler") {
      // ZYX body rate from (yaw', pitch', roll'): |ω|² = ψ'² + θ'² + φ'² − 2 ψ' φ' sin(pitch).
      const r = [0, 1, 2].map((i) => S.a1[i] - S.a0[i]);
      const pitch = eulerAngles(S, t)[1];
      return Math.sqrt(Math.max(0, r[0] * r[0] + r[1] * r[1] + r[2] * r[2] - 2 * r[0] * r[2] * Math.sin(pitch)));
    }
    const { z2 } = matrixPsi(S, t);
    return z2 < 1e-12 ? null : Math.sin(S.theta) / z2;
  }

  function linspace(n) {
    const out = [];
    for (let k = 0; k <= n; k++) out.push(k / n);
    return out;
  }

  // Angle travelled along n steps: the sum of the geodesic steps (the chapter's path_length).
  function pathLength(S, m, n) {
    let total = 0;
    let prev = null;
    for (const t of linspace(n)) {
      const q = quaternionAt(S, m, t);
      if (q === null) return null;
      if (prev) total += angleDistance(prev, q);
      prev = q;
    }
    return total;
  }

  const fmt = (x, digits) => window.RotLive.fixed(x, digits);
  const quatText = (q) => (q === null ? "undefined" : `(${q.map((c) => fmt(c, 4)).join(", ")})`);

  // ---- the page ----
  function mount(root) {
    const meta = JSON.parse(root.dataset.meta);
    const sceneEl = root.querySelector(".rot-scene");
    const input = (name) => root.querySelector(`input[name="${name}"]`);
    const sliders = {};
    for (const end of ["start", "end"]) for (const key of ["yaw", "pitch", "roll"]) sliders[`${end}-${key}`] = input(`${end}-${key}`);
    const tSlider = input("t");
    const longBox = input("long");
    const cell = (cls, m) => root.querySelector(`.${cls}[data-method="${m}"]`);
    const plot = root.querySelector(".rot-xi-plot");
    const box = plot.viewBox.baseVal;
    const geom = { W: box.width, H: box.height, L: 44, B: 30, T: 10, R: 8 };

    // One polite announcement per change, after the controls come to rest.
    const Live = window.RotLive;
    const announce = Live.announcer(root, "rot-xi-live", true);

    const angles = (end) => ["yaw", "pitch", "roll"].map((k) => Number(sliders[`${end}-${k}`].value) * DEG);
    let lastKey = null;
    let ends = null;

    function drawPlot(S) {
      const ts = linspace(meta.nPlot);
      const curves = {};
      let top = 0;
      for (const m of METHODS) {
        const v = ts.map((t) => speedAt(S, m, t));
        curves[m] = v.some((x) => x === null) ? null : v;
        if (curves[m]) top = Math.max(top, ...v);
      }
      top = Math.max(top, 1e-9) * 1.08;
      const { W, H, L, B, T, R } = geom;
      for (const m of METHODS) {
        const line = plot.querySelector(`.rot-xi-curve[data-method="${m}"]`);
        const v = curves[m];
        line.setAttribute(
          "points",
          v ? v.map((s, k) => `${(L + (W - L - R) * ts[k]).toFixed(1)},${(H - B - (H - B - T) * Math.min(s / top, 1.05)).toFixed(1)}`).join(" ") : ""
        );
      }
      plot.querySelector(".rot-xi-top").textContent = top.toFixed(2);
    }

    function drawTraces(S, viewer) {
      const gl = viewer.gl;
      const ts = linspace(meta.nTrace);
      for (const m of METHODS) {
        const off = meta.offsets[m];
        const pts = new Float32Array((meta.nTrace + 1) * 3);
        const qs = ts.map((t) => quaternionAt(S, m, t));
        const defined = qs.every((q) => q !== null);
        qs.forEach((q, k) => {
          const p = defined ? nose(q) : [0, 0, 0];
          for (let i = 0; i < 3; i++) pts[3 * k + i] = off[i] + meta.radius * p[i];
        });
        gl.bindBuffer(gl.ARRAY_BUFFER, viewer.byName[`${m}:trace`].vbo);
        gl.bufferSubData(gl.ARRAY_BUFFER, 0, pts);
        const marks = new Float32Array(36);
        let j = 0;
        for (const q of [S.q0, S.q1]) {
          const p = nose(q);
          for (let a = 0; a < 3; a++)
            for (const sgn of [-1, 1])
              for (let i = 0; i < 3; i++) marks[j++] = off[i] + meta.radius * p[i] + (i === a ? sgn * 0.09 : 0);
        }
        gl.bindBuffer(gl.ARRAY_BUFFER, viewer.byName[`${m}:ends`].vbo);
        gl.bufferSubData(gl.ARRAY_BUFFER, 0, marks);
      }
    }

    function update(event) {
      const a0 = angles("start");
      const a1 = angles("end");
      const t = Number(tSlider.value);
      const longWay = longBox.checked;
      for (const name in sliders) sliders[name].parentElement.querySelector("output").textContent = `${sliders[name].value}°`;
      root.querySelector(".rot-xi-tval").textContent = t.toFixed(2);
      const key = JSON.stringify([a0, a1, longWay]);
      if (key !== lastKey) ends = null;
      const S = setup(a0, a1, longWay);
      const qs = {};
      const speeds = {};
      for (const m of METHODS) {
        qs[m] = quaternionAt(S, m, t);
        speeds[m] = speedAt(S, m, t);
      }
      if (!ends) {
        // What depends on the ends only: path lengths, traces and the speed curves.
        const lengths = {};
        const ratios = {};
        for (const m of METHODS) {
          lengths[m] = pathLength(S, m, meta.nPath);
          ratios[m] = lengths[m] === null || S.theta < 1e-12 ? null : lengths[m] / S.theta;
        }
        ends = { lengths, ratios };
        drawPlot(S);
        lastKey = key;
      }
      const viewer = sceneEl && sceneEl.rotViewer;
      if (viewer && viewer.gl) {
        if (ends.traced !== key) {
          drawTraces(S, viewer);
          ends.traced = key;
        }
        for (const m of METHODS) viewer.setPose(m, qs[m] || S.q0, meta.offsets[m]);
        viewer.draw();
      }
      const { W, L, R } = geom;
      const now = plot.querySelector(".rot-xi-now");
      const x = (L + (W - L - R) * t).toFixed(1);
      now.setAttribute("x1", x);
      now.setAttribute("x2", x);

      const theta = root.querySelector(".rot-xi-theta");
      theta.textContent = `${(S.theta / DEG).toFixed(2)}°`;
      theta.dataset.value = JSON.stringify(S.theta);
      const dotEl = root.querySelector(".rot-xi-dot");
      dotEl.textContent = fmt(S.dot, 4);
      dotEl.dataset.value = JSON.stringify(S.dot);
      for (const m of METHODS) {
        const qc = cell("rot-xi-q", m);
        qc.textContent = quatText(qs[m]);
        qc.dataset.value = JSON.stringify(qs[m]);
        const sc = cell("rot-xi-speed", m);
        sc.textContent = fmt(speeds[m], 3);
        sc.dataset.value = JSON.stringify(speeds[m]);
        const rc = cell("rot-xi-ratio", m);
        rc.textContent = fmt(ends.ratios[m], 3);
        rc.dataset.value = JSON.stringify(ends.ratios[m]);
        rc.dataset.length = JSON.stringify(ends.lengths[m]);
      }
      Live.counted(root);
      if (event) {
        const deg = (a) => a.map((v) => `${Math.round(v / DEG)}°`).join(", ");
        announce(
          `Start yaw, pitch, roll ${deg(a0)}; end ${deg(a1)}; t ${t.toFixed(2)}` +
            (longWay ? ", the long way round" : "") +
            `. The ends are ${(S.theta / DEG).toFixed(1)}° apart, q0·q1 = ${fmt(S.dot, 3)}. ` +
            "Angular speed, rad per unit t: " +
            METHODS.map((m) => `${LABELS[m]} ${fmt(speeds[m], 2)}`).join(", ") +
            ". Path divided by the angle between the ends: " +
            METHODS.map((m) => `${LABELS[m]} ${fmt(ends.ratios[m], 2)}`).join(", ") +
            "."
        );
      }
    }

    for (const name in sliders) sliders[name].addEventListener("input", update);
    tSlider.addEventListener("input", update);
    longBox.addEventListener("change", update);

    // Arcball on the aircraft: Shift + drag (or Shift + arrow keys) turns the end orientation
    // about the screen axis perpendicular to the motion; the end sliders follow (whole degrees).
    let endQ = null;
    function turnEnd(dx, dy, height) {
      const viewer = sceneEl.rotViewer;
      if (!viewer || !viewer.gl) return;
      const angle = (Math.hypot(dx, dy) / Math.max(120, height)) * Math.PI;
      if (angle === 0) return;
      // The viewer's camera orientation maps world to camera axes; the screen axis (dy, dx, 0)
      // in camera axes is this world axis.
      const o = viewer.orient;
      const c = qmul(qmul(conj(o), [0, dy, dx, 0]), o);
      if (!endQ) endQ = fromZYX(angles("end"));
      endQ = qmul(qaxis([c[1], c[2], c[3]], angle), endQ);
      const a = toZYX(endQ);
      ["yaw", "pitch", "roll"].forEach((k, i) => (sliders[`end-${k}`].value = String(Math.round(a[i] / DEG))));
      update(true);
    }
    if (sceneEl) {
      let last = null;
      sceneEl.addEventListener(
        "pointerdown",
        (e) => {
          if (!e.shiftKey || e.target.tagName !== "CANVAS") return;
          e.stopPropagation();
          e.preventDefault();
          e.target.setPointerCapture(e.pointerId);
          last = [e.clientX, e.clientY];
          endQ = null;
        },
        true
      );
      sceneEl.addEventListener(
        "pointermove",
        (e) => {
          if (!last) return;
          e.stopPropagation();
          turnEnd(e.clientX - last[0], e.clientY - last[1], e.target.clientHeight || 400);
          last = [e.clientX, e.clientY];
        },
        true
      );
      const stop = (e) => {
        if (last) e.stopPropagation();
        last = null;
      };
      sceneEl.addEventListener("pointerup", stop, true);
      sceneEl.addEventListener("pointercancel", stop, true);
      sceneEl.addEventListener(
        "keydown",
        (e) => {
          const keys = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, -1], ArrowDown: [0, 1] };
          if (!e.shiftKey || !(e.key in keys) || e.target.tagName !== "CANVAS") return;
          e.stopPropagation();
          e.preventDefault();
          endQ = null;
          const [dx, dy] = keys[e.key];
          turnEnd(dx * 20, dy * 20, 400);
        },
        true
      );
      // The viewer announces itself from inside its constructor, before sceneEl.rotViewer is
      // set: pose the aircraft and draw the traces once that has returned.
      sceneEl.addEventListener("rot-scene-ready", () =>
        setTimeout(() => {
          if (ends) ends.traced = null;
          update();
        }, 0)
      );
    }
    update();
    root.dataset.ready = "1";
    return true;
  }

  const mountAll = window.RotLive.start(".rot-explore-interp", mount);
  window.RotExploreInterp = { mountAll, setup, quaternionAt, speedAt, pathLength };
})();
