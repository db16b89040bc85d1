/*
 * rotbook-math.js: the rotation arithmetic every page script uses, once (window.RotMath).
 *
 * Conventions of the book (rotations.conventions): right-handed axes; active rotations of
 * column vectors (R p, R row-major here); radians; Hamilton quaternions (ij = k) stored scalar
 * first (w, x, y, z); q and -q are the same rotation. Euler sequences as in scipy: uppercase
 * intrinsic "ABC" is q = qA(a) qB(b) qC(c), lowercase extrinsic "abc" is q = qc(c) qb(b) qa(a),
 * angles ordered as the letters. Self-contained (no network).
 *
 * The book's Sphinx extension loads the scripts of this folder in file-name order, and
 * "rotbook-math.js" sorts before every script that uses it; rotations._web inlines it ahead of
 * any script that names window.RotMath (tests/test_install.py checks both).
 */
(function () {
  "use strict";

  if (window.RotMath) return;

  const UNIT = { x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, 1] };

  /** Hamilton product a b. */
  function qmul(a, b) {
    return [
      a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
      a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
      a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
      a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0],
    ];
  }
  const conj = (q) => [q[0], -q[1], -q[2], -q[3]];
  const dot4 = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  const scale4 = (q, s) => [q[0] * s, q[1] * s, q[2] * s, q[3] * s];
  const norm4 = (q) => Math.sqrt(dot4(q, q));
  const norm3 = (v) => Math.hypot(v[0], v[1], v[2]);
  /** q / |q| (the zero quaternion is returned as it is). */
  function qnormalize(q) {
    const n = Math.hypot(q[0], q[1], q[2], q[3]) || 1;
    return [q[0] / n, q[1] / n, q[2] / n, q[3] / n];
  }
  /** Turn by angle about axis (any length; the zero axis gives the identity). */
  function qaxis(axis, angle) {
    const n = Math.hypot(axis[0], axis[1], axis[2]);
    if (n === 0) return [1, 0, 0, 0];
    const s = Math.sin(angle / 2) / n;
    return [Math.cos(angle / 2), axis[0] * s, axis[1] * s, axis[2] * s];
  }

  /**
   * The canonical one of q and -q, as rotations.conventions.CANONICAL_SIGN states it: w > 0; or,
   * when w = 0 (a half turn), w is +0.0 (never -0.0) and the first non-zero of x, y, z is positive.
   */
  function canonical(q) {
    const first = q.find((c) => c !== 0) || 0;
    const out = first < 0 ? scale4(q, -1) : q.slice();
    if (out[0] === 0) out[0] = 0;
    return out;
  }

  /**
   * The rig of an Euler sequence: the axes turned about, outer (first applied to the frame) to
   * inner, and which angle each takes. Extrinsic "abc" is intrinsic "CBA" with the angles reversed.
   */
  function eulerRig(seq) {
    if (typeof seq !== "string" || !/^([XYZ]{3}|[xyz]{3})$/.test(seq) || seq[0] === seq[1] || seq[1] === seq[2])
      throw new Error(`RotMath: expected an Euler sequence such as "ZYX" or "xyz", got ${seq}`);
    const lower = seq.toLowerCase();
    if (seq === seq.toUpperCase()) return { axes: lower.split(""), order: [0, 1, 2], intrinsic: true };
    return { axes: lower.split("").reverse(), order: [2, 1, 0], intrinsic: false };
  }

  /** The three partial products of the rig, outer to inner; the last is the orientation. */
  function eulerFrames(seq, angles) {
    const r = eulerRig(seq);
    const frames = [];
    let pose = null;
    r.axes.forEach((axis, k) => {
      const turn = qaxis(UNIT[axis], angles[r.order[k]]);
      pose = pose ? qmul(pose, turn) : turn;
      frames.push(pose);
    });
    return frames;
  }
  /** Canonical quaternion of any of the 24 Euler sequences (angles in radians, as the letters). */
  const fromEuler = (seq, angles) => canonical(eulerFrames(seq, angles)[2]);
  /** q = qz(yaw) qy(pitch) qx(roll), canonical: rotations.quaternion_from_euler("ZYX", ...). */
  const fromZYX = (angles) => fromEuler("ZYX", angles);

  /** Rotation matrix (row-major 3x3) of a unit quaternion. */
  function qmat3(q) {
    const [w, x, y, z] = q;
    return [
      1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
      2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
      2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y),
    ];
  }
  /** R v for a row-major 3x3 R. */
  const mat3vec = (R, v) => [0, 1, 2].map((i) => R[3 * i] * v[0] + R[3 * i + 1] * v[1] + R[3 * i + 2] * v[2]);
  /** The vector v turned by the unit quaternion q: R(q) v. */
  const rotate = (q, v) => mat3vec(qmat3(q), v);

  /** Yaw, pitch, roll (intrinsic ZYX) of a unit quaternion, from its matrix. */
  function toZYX(q) {
    const R = qmat3(q);
    return [Math.atan2(R[3], R[0]), Math.asin(Math.max(-1, Math.min(1, -R[6]))), Math.atan2(R[7], R[8])];
  }

  /** Principal logarithm phi n (|phi| <= pi) of a unit quaternion, as rotations.quaternion_log. */
  function qlog(q) {
    const s = Math.hypot(q[1], q[2], q[3]);
    const phi = Math.atan2(s, q[0]);
    if (s === 0) return q[0] < 0 ? [Math.PI, 0, 0] : [0, 0, 0];
    return [q[1] * (phi / s), q[2] * (phi / s), q[3] * (phi / s)];
  }
  function qexp(v) {
    const phi = Math.hypot(v[0], v[1], v[2]);
    const k = phi === 0 ? 1 : Math.sin(phi) / phi;
    return [Math.cos(phi), v[0] * k, v[1] * k, v[2] * k];
  }

  /** sigma b with sigma = sign(a . b) (+1 at 0): the end of the shorter arc from a. */
  const nearer = (a, b) => (dot4(a, b) < 0 ? scale4(b, -1) : b);

  /**
   * The arc from a to b as given (no sign chosen): its angle omega on the 3-sphere (half the
   * rotation angle), 2 atan2(|a - b|, |a + b|), and sin omega from the same chord.
   */
  function arc(a, b) {
    const d = Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2], a[3] - b[3]);
    const e = Math.hypot(a[0] + b[0], a[1] + b[1], a[2] + b[2], a[3] + b[3]);
    return { b, omega: 2 * Math.atan2(d, e), sin: (d * e) / 2 };
  }
  /**
   * rotations.slerp's formula along the arc from a to b as given: sin((1-t) W)/sin W a +
   * sin(t W)/sin W b, weights 1 - t, t where sin W = 0. Pass pre = arc(a, b) to reuse it.
   */
  function slerp(a, b, t, pre) {
    const { omega, sin } = pre || arc(a, b);
    const wa = sin === 0 ? 1 - t : Math.sin((1 - t) * omega) / sin;
    const wb = sin === 0 ? t : Math.sin(t * omega) / sin;
    return [0, 1, 2, 3].map((k) => wa * a[k] + wb * b[k]);
  }
  /** Angle of the rotation between unit quaternions, as rotations.quaternion_angle_distance. */
  const angleDistance = (a, b) => 2 * arc(a, nearer(a, b)).omega;

  window.RotMath = {
    qmul, conj, dot4, scale4, norm4, norm3, qnormalize, qaxis, canonical,
    eulerRig, eulerFrames, fromEuler, fromZYX, qmat3, mat3vec, rotate, toZYX, qlog, qexp,
    nearer, arc, slerp, angleDistance,
  };
})();
