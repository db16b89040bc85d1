/*
 * rotexplore_sphere.js: the 3-sphere explorer. Yaw, pitch and roll sliders set an orientation q;
 * the book's viewer shows q and its antipode -q in stereographic projection from -1, the great
 * circle on which slerp runs from q to a second, pinned orientation, and an aircraft turned by q.
 *
 * No network; the arithmetic is rotbook-math.js (window.RotMath), the live region and number
 * formats rotbook-live.js (window.RotLive), both loaded first.
 * Conventions of the book: intrinsic ZYX, q = qz(yaw) qy(pitch)
 * qx(roll), Hamilton product, scalar first (w, x, y, z), canonical sign w >= 0 (as
 * rotations.quaternion_from_euler returns it). The projection (w, x, y, z) -> (x, y, z) / (1 + w)
 * is rotations.figures.algebra.stereographic; slerp follows rotations.slerp (the shorter arc,
 * the angle from the chord). The numbers the page shows are written to the root's
 * data-state as JSON, which the browser test compares with rotations.
 */
(function () {
  "use strict";

  const DEG = Math.PI / 180;

  const M = () => window.RotMath;
  const norm3 = (v) => Math.hypot(v[0], v[1], v[2]);

  // q = qz(yaw) qy(pitch) qx(roll), canonical (rotations.conventions.CANONICAL_SIGN).
  const orientation = (yaw, pitch, roll) => M().fromZYX([yaw, pitch, roll]);

  // Stereographic projection from -1, as rotations.figures.algebra.stereographic: for w < 0 in
  // the form v (1 - w) / |v|^2, which keeps its relative accuracy near -1; null for -1 itself
  // (the point at infinity).
  function project(q) {
    if (q[0] >= 0) {
      const d = 1 + q[0];
      return [q[1] / d, q[2] / d, q[3] / d];
    }
    const v2 = q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
    if (v2 === 0) return null;
    const f = (1 - q[0]) / v2;
    return [q[1] * f, q[2] * f, q[3] * f];
  }

  // The arc from q0 to sigma q1 on the 3-sphere (sigma = sign q0.q1): its angle (half the
  // rotation angle) and sine, from the chord.
  const ends = (q0, q1) => M().arc(q0, M().nearer(q0, q1));

  // rotations.slerp: sin((1-t) W)/sin W q0 + sin(t W)/sin W sigma q1; weights 1-t, t at W = 0.
  function slerp(q0, q1, t, pre) {
    const p = pre || ends(q0, q1);
    return M().slerp(q0, p.b, t, p);
  }

  function sub(a, b) { return [a[0] - b[0], a[1] - b[1], a[2] - b[2]]; }
  function cross(a, b) {
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  }
  function dot3(a, b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

  function circumcircle(a, b, c) {
    const ab = sub(b, a);
    const ac = sub(c, a);
    const n = cross(ab, ac);
    const n2 = dot3(n, n);
    const p = cross(n, ab);
    const r = cross(ac, n);
    const k1 = dot3(ac, ac) / (2 * n2);
    const k2 = dot3(ab, ab) / (2 * n2);
    const centre = [0, 1, 2].map((i) => a[i] + k1 * p[i] + k2 * r[i]);
    const nn = Math.sqrt(n2);
    return { centre, radius: norm3(sub(centre, a)), normal: n.map((x) => x / nn) };
  }

  // How slerp's great circle appears: as in rotations.figures.explore_sphere.great_circle.
  function greatCircle(q, q2, cfg) {
    const pre = ends(q, q2);
    const half = pre.omega;
    if (half < cfg.sameTol) return { kind: "none", half_angle: half };
    const u = slerp(q, q2, Math.PI / 2 / half, pre);
    const amplitude = Math.hypot(q[0], u[0]);
    if (1 - amplitude * amplitude < cfg.lineTol) {
      const v = norm3(q.slice(1)) >= norm3(u.slice(1)) ? q.slice(1) : u.slice(1);
      const n = norm3(v);
      return { kind: "line", half_angle: half, direction: v.map((x) => x / n) };
    }
    const top = Math.atan2(u[0], q[0]);
    const [a, b, c] = [0, 1, 2].map((j) => project(slerp(q, q2, (top + (2 * Math.PI * j) / 3) / half, pre)));
    return { kind: "circle", half_angle: half, ...circumcircle(a, b, c) };
  }

  function compute(degrees, second, cfg) {
    const q = orientation(...degrees.map((d) => d * DEG));
    const q2 = orientation(...second.map((d) => d * DEG));
    return {
      degrees,
      second_degrees: second,
      quaternion: q,
      second: q2,
      point: project(q),
      antipode: project(q.map((c) => -c)),
      second_point: project(q2),
      second_antipode: project(q2.map((c) => -c)),
      dot: M().dot4(q, q2),
      arc: cfg.arcT.map((t) => project(slerp(q, q2, t))),
      circle: greatCircle(q, q2, cfg),
    };
  }

  // Segments of a projected curve, cut to the ball of radius R: two vertices per segment.
  function clipped(points, R) {
    const out = new Float32Array((points.length - 1) * 6);
    for (let k = 0; k + 1 < points.length; k++) {
      const p = points[k];
      const r = points[k + 1];
      const ip = p !== null && norm3(p) <= R;
      const ir = r !== null && norm3(r) <= R;
      let seg = [[0, 0, 0], [0, 0, 0]];
      if (ip && ir) seg = [p, r];
      else if ((ip || ir) && p !== null && r !== null) {
        // One end outside: the segment ends where it leaves the ball. (A segment to the point
        // at infinity, -1 itself, is left out.)
        const near = ip ? p : r;
        const d = sub(ip ? r : p, near);
        const A = dot3(d, d);
        const B = 2 * dot3(near, d);
        const C = dot3(near, near) - R * R;
        const s = (-B + Math.sqrt(Math.max(0, B * B - 4 * A * C))) / (2 * A);
        seg = [near, near.map((x, i) => x + s * d[i])];
      }
      out.set(seg[0], 6 * k);
      out.set(seg[1], 6 * k + 3);
    }
    return out;
  }

  function curve(q, q2, n, whole, R) {
    const pre = ends(q, q2);
    const span = whole ? (pre.omega < 1e-9 ? 0 : (2 * Math.PI) / pre.omega) : 1;
    const pts = [];
    for (let k = 0; k <= n; k++) pts.push(project(slerp(q, q2, (k * span) / n, pre)));
    return clipped(pts, R);
  }

  // Where a marker is drawn: its point, or on the ball's surface in its direction.
  function marker(p, R) {
    if (p === null) return null;
    const n = norm3(p);
    return n <= R ? p : p.map((x) => (x * R) / n);
  }

  const f4 = (x) => window.RotLive.fixed(x, 4);
  // x with the given decimals, and no minus sign on a zero (as explore_sphere._fixed).
  const fixed = (x, d) => window.RotLive.fixed(x, d);
  const f3 = (x) => fixed(x, 3);
  const list = (v, f) => window.RotLive.list(v, f);

  // The same words as rotations.figures.explore_sphere.describe.
  function describe(s, R) {
    const [yaw, pitch, roll] = s.degrees;
    const q = s.quaternion;
    const theta = (2 * Math.atan2(norm3(q.slice(1)), q[0])) / DEG;
    const text = [
      `yaw ${yaw}°, pitch ${pitch}°, roll ${roll}°: q = (${q.map((c) => fixed(c, 4)).join(", ")}), ` +
        `a turn of ${theta.toFixed(1)}°. Its point is ${list(s.point, f3)}, ` +
        `${norm3(s.point).toFixed(3)} from the origin.`,
    ];
    if (s.antipode === null) text.push("−q is −1, which the projection sends to infinity.");
    else {
      const d = norm3(s.antipode);
      text.push(`−q, the same rotation, is at ${list(s.antipode, f3)}, ${d.toFixed(3)} from the origin` +
        `${d > R ? " (beyond the edge of the picture)" : ""}.`);
    }
    const c = s.circle;
    const turn = ((2 * c.half_angle) / DEG).toFixed(1);
    if (c.kind === "none") text.push("The second orientation is the same rotation: slerp stays put.");
    else if (c.kind === "line")
      text.push(`Slerp to the second orientation turns the aircraft ${turn}° along a great circle ` +
        "through −1, which appears as a line through the origin.");
    else
      text.push(`Slerp to the second orientation turns the aircraft ${turn}° along a great circle ` +
        `that appears as a circle of radius ${c.radius.toFixed(3)}.`);
    return text.join(" ");
  }

  function mount(root) {
    const cfg = JSON.parse(root.dataset.config);
    const R = cfg.viewRadius;
    const sceneEl = root.querySelector(".rot-scene");
    const sliders = {};
    for (const key of ["yaw", "pitch", "roll"]) sliders[key] = root.querySelector(`input[name=${key}]`);
    const out = {
      q: root.querySelector(".rot-sx-quaternion"),
      points: root.querySelector(".rot-sx-points"),
      second: root.querySelector(".rot-sx-second"),
      text: root.querySelector(".rot-sx-description"),
    };
    let second = cfg.second.slice();
    const baked = cfg.baked;
    const q0 = cfg.initial;

    // One polite announcement per change, once the control comes to rest.
    const L = window.RotLive;
    const announce = L.announcer(root, "rot-sx-live", false);

    function draw(s) {
      const viewer = sceneEl && sceneEl.rotViewer;
      if (!viewer || !viewer.gl) return;
      const place = (name, p) => {
        const m = viewer.byName[name];
        const at = marker(p, R);
        m.visible = at !== null;
        if (at) viewer.setPose(name, [1, 0, 0, 0], sub(at, baked[name]));
      };
      place("q", s.point);
      place("antipode", s.antipode);
      place("second", s.second_point);
      place("second-antipode", s.second_antipode);
      // The aircraft was built turned by the initial q about its centre c: turn it on by q q0*.
      const dq = M().qmul(s.quaternion, M().conj(q0));
      const c = cfg.aircraftCentre;
      const turned = M().rotate(M().qnormalize(dq), c);
      const t = [0, 1, 2].map((i) => c[i] - turned[i]);
      viewer.setPose("aircraft", dq, t);
      const gl = viewer.gl;
      for (const [name, data] of [
        ["circle", curve(s.quaternion, s.second, cfg.circleSegments, true, R)],
        ["arc", curve(s.quaternion, s.second, cfg.arcSegments, false, R)],
      ]) {
        gl.bindBuffer(gl.ARRAY_BUFFER, viewer.byName[name].vbo);
        gl.bufferSubData(gl.ARRAY_BUFFER, 0, data);
      }
      viewer.draw();
    }

    function update(event) {
      const degrees = ["yaw", "pitch", "roll"].map((k) => Number(sliders[k].value));
      const s = compute(degrees, second, cfg);
      draw(s);
      out.q.textContent = list(s.quaternion, f4);
      const far = s.antipode === null ? "at infinity" : list(s.antipode, f4);
      out.points.textContent = `${list(s.point, f4)}\n${far}`;
      out.second.textContent = `${list(s.second, f4)}\nq·q₂ = ${f4(s.dot)}`;
      const text = describe(s, R);
      out.text.textContent = text;
      root.dataset.state = JSON.stringify(s);
      L.counted(root);
      if (event) announce(text);
    }

    for (const key in sliders) sliders[key].addEventListener("input", update);
    root.querySelector(".rot-sx-pin").addEventListener("click", () => {
      second = ["yaw", "pitch", "roll"].map((k) => Number(sliders[k].value));
      update(true);
    });

    // Arrow keys on the scene turn the orientation (before the viewer turns the camera with
    // them); with Shift they are left to the viewer.
    const keys = {
      ArrowLeft: ["yaw", -1], ArrowRight: ["yaw", 1], ArrowUp: ["pitch", 1], ArrowDown: ["pitch", -1],
      PageUp: ["roll", 1], PageDown: ["roll", -1],
    };
    if (sceneEl)
      sceneEl.addEventListener(
        "keydown",
        (e) => {
          if (e.target.tagName !== "CANVAS" || e.shiftKey || e.ctrlKey || e.metaKey || e.altKey) return;
          if (!(e.key in keys)) return;
          e.preventDefault();
          e.stopPropagation();
          const [name, sign] = keys[e.key];
          const s = sliders[name];
          const lo = Number(s.min);
          const hi = Number(s.max);
          let v = Number(s.value) + sign * cfg.keyStep;
          if (name === "pitch") v = Math.min(hi, Math.max(lo, v));
          else if (v > hi) v -= 360;
          else if (v < lo) v += 360;
          s.value = String(v);
          update(true);
        },
        true
      );

    update();
    if (sceneEl) sceneEl.addEventListener("rot-scene-ready", () => update());
    root.dataset.ready = "1";
    return true;
  }

  const mountAll = window.RotLive.start(".rot-sphere-explorer", mount);
  window.RotExploreSphere = { mountAll, orientation, project, slerp, compute };
})();
