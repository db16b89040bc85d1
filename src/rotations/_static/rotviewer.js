/*
 * rotviewer.js: the book's one WebGL viewer for 3D scenes exported by rotations.scenes.
 *
 * Served once by the site; every scene on every page is a <div class="rot-scene"> holding its
 * own data in a <script type="application/json"> child. No network; its quaternion arithmetic
 * is rotbook-math.js (window.RotMath), loaded before it.
 * Conventions follow the book: right-handed axes, quaternions (w, x, y, z), Hamilton product.
 * The camera is turned with an arcball built on quaternions, which is the book's subject too.
 */
(function () {
  "use strict";

  // ---- small quaternion and matrix helpers (scalar-first, Hamilton) ----
  // The quaternion ones, and the row-major 3x3 of a unit quaternion, are rotbook-math.js's.
  const { qmul, qnormalize, qaxis, qmat3 } = window.RotMath;
  // Column-major 4x4 (WebGL order) from a row-major 3x3 rotation and a translation.
  function mat4(r, t) {
    return new Float32Array([
      r[0], r[3], r[6], 0,
      r[1], r[4], r[7], 0,
      r[2], r[5], r[8], 0,
      t[0], t[1], t[2], 1,
    ]);
  }
  function mat4mul(a, b) {
    const out = new Float32Array(16);
    for (let c = 0; c < 4; c++) {
      for (let r = 0; r < 4; r++) {
        let s = 0;
        for (let k = 0; k < 4; k++) s += a[k * 4 + r] * b[c * 4 + k];
        out[c * 4 + r] = s;
      }
    }
    return out;
  }
  function perspective(fovy, aspect, near, far) {
    const f = 1 / Math.tan(fovy / 2);
    const nf = 1 / (near - far);
    return new Float32Array([
      f / aspect, 0, 0, 0, 0, f, 0, 0, 0, 0, (far + near) * nf, -1, 0, 0, 2 * far * near * nf, 0,
    ]);
  }
  function decode(b64, Type) {
    const bin = atob(b64);
    const bytes = new Uint8Array(bin.length);
    for (let i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
    return new Type(bytes.buffer);
  }

  // What a frame slider announces: the frame's own label if it has one, else its time.
  function frameText(i, n, fps, labels) {
    const time = `${(i / fps).toFixed(2)} s`;
    const base = `frame ${i + 1} of ${n}, time ${time}`;
    return labels && labels[i] ? `${labels[i]} (${base})` : base;
  }

  const VERT = `#version 300 es
    in vec3 position;
    uniform mat4 model, view, proj;
    out vec3 vpos;
    void main() {
      vec4 eye = view * model * vec4(position, 1.0);
      vpos = eye.xyz;
      gl_Position = proj * eye;
    }`;
  // Flat shading from screen-space derivatives: the meshes need no normals on the wire.
  const FRAG = `#version 300 es
    precision highp float;
    in vec3 vpos;
    uniform vec4 color;
    uniform int lit;
    out vec4 frag;
    void main() {
      if (lit == 0) { frag = color; return; }
      vec3 n = normalize(cross(dFdx(vpos), dFdy(vpos)));
      vec3 l = normalize(vec3(0.35, 0.55, 1.0));
      float diffuse = abs(dot(n, l));
      frag = vec4(color.rgb * (0.32 + 0.68 * diffuse), color.a);
    }`;

  function compile(gl, type, src) {
    const s = gl.createShader(type);
    gl.shaderSource(s, src);
    gl.compileShader(s);
    if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) throw new Error(gl.getShaderInfoLog(s));
    return s;
  }

  const darkTheme = () => document.documentElement.dataset.theme === "dark";
  // Scene background in dark mode, and the colour that near-black lines and meshes take there.
  const DARK_BG = [0.09, 0.1, 0.12];
  const DARK_LINE = [0.86, 0.87, 0.9];

  class Viewer {
    constructor(root, data) {
      this.root = root;
      // Set before any rot-scene-ready event, so listeners can reach the viewer.
      root.rotViewer = this;
      this.data = data;
      this.canvas = root.querySelector("canvas");
      const gl = this.canvas.getContext("webgl2", { antialias: true, preserveDrawingBuffer: true });
      if (!gl) {
        // No WebGL 2: the still picture rendered at build time stays, with a note saying so.
        root.classList.add("rot-scene-nogl");
        const note = root.querySelector(".rot-scene-note");
        if (note) note.textContent = "This browser has no WebGL 2, so the scene is shown as a still picture.";
        root.dataset.ready = "nogl";
        root.dispatchEvent(new CustomEvent("rot-scene-ready", { bubbles: true }));
        return;
      }
      this.gl = gl;
      const prog = gl.createProgram();
      gl.attachShader(prog, compile(gl, gl.VERTEX_SHADER, VERT));
      gl.attachShader(prog, compile(gl, gl.FRAGMENT_SHADER, FRAG));
      gl.linkProgram(prog);
      this.prog = prog;
      this.loc = {
        position: gl.getAttribLocation(prog, "position"),
        model: gl.getUniformLocation(prog, "model"),
        view: gl.getUniformLocation(prog, "view"),
        proj: gl.getUniformLocation(prog, "proj"),
        color: gl.getUniformLocation(prog, "color"),
        lit: gl.getUniformLocation(prog, "lit"),
      };
      this.meshes = data.meshes.map((m) => this.upload(m));
      this.byName = {};
      this.meshes.forEach((m) => (this.byName[m.name] = m));
      const cam = data.camera || {};
      this.center = cam.center || [0, 0, 0];
      this.distance = cam.distance || 4;
      this.home = qnormalize(cam.orientation || [1, 0, 0, 0]);
      this.orient = this.home.slice();
      this.frame = 0;
      this.playing = false;
      this.bindMouse();
      this.bindControls();
      root.classList.add("rot-live");
      // The still picture and its note give way to the live scene (also where the site's
      // stylesheet is absent, as in JupyterLab).
      root.querySelectorAll(".rot-scene-still, .rot-scene-note").forEach((e) => (e.hidden = true));
      this.resize();
      new ResizeObserver(() => this.resize()).observe(this.canvas);
      if (data.frames) this.setFrame(0);
      this.draw();
      root.dataset.ready = "1";
      root.dispatchEvent(new CustomEvent("rot-scene-ready", { bubbles: true }));
    }

    upload(m) {
      const gl = this.gl;
      const positions = decode(m.positions, Float32Array);
      const indices = decode(m.indices, Uint32Array);
      const vao = gl.createVertexArray();
      gl.bindVertexArray(vao);
      const vbo = gl.createBuffer();
      gl.bindBuffer(gl.ARRAY_BUFFER, vbo);
      gl.bufferData(gl.ARRAY_BUFFER, positions, gl.STATIC_DRAW);
      gl.enableVertexAttribArray(this.loc.position);
      gl.vertexAttribPointer(this.loc.position, 3, gl.FLOAT, false, 0, 0);
      const ibo = gl.createBuffer();
      gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, ibo);
      gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, indices, gl.STATIC_DRAW);
      gl.bindVertexArray(null);
      return {
        name: m.name,
        vao,
        vbo,
        count: indices.length,
        mode: m.kind === "lines" ? gl.LINES : gl.TRIANGLES,
        color: m.color.concat([m.opacity === undefined ? 1 : m.opacity]),
        lit: m.kind === "lines" ? 0 : 1,
        model: mat4([1, 0, 0, 0, 1, 0, 0, 0, 1], [0, 0, 0]),
        visible: true,
      };
    }

    /** Set a mesh's pose: unit quaternion (w, x, y, z) about the origin, then translation. */
    setPose(name, q, t) {
      const m = this.byName[name];
      if (!m) throw new Error(`rotviewer: no mesh named ${name}`);
      m.model = mat4(qmat3(qnormalize(q)), t || [0, 0, 0]);
    }

    setFrame(i) {
      const f = this.data.frames;
      const n = f.count;
      this.frame = ((i % n) + n) % n;
      for (const name in f.vertices || {}) {
        const all = (f._verts = f._verts || {})[name] || (f._verts[name] = decode(f.vertices[name], Float32Array));
        const mesh = this.byName[name];
        const size = all.length / n;
        this.gl.bindBuffer(this.gl.ARRAY_BUFFER, mesh.vbo);
        this.gl.bufferSubData(this.gl.ARRAY_BUFFER, 0, all.subarray(this.frame * size, (this.frame + 1) * size));
      }
      for (const name in f.poses) {
        const arr = (f._decoded = f._decoded || {})[name] || (f._decoded[name] = decode(f.poses[name], Float32Array));
        const o = this.frame * 7;
        this.setPose(name, [arr[o], arr[o + 1], arr[o + 2], arr[o + 3]], [arr[o + 4], arr[o + 5], arr[o + 6]]);
      }
      const slider = this.root.querySelector(".rot-frame");
      const text = frameText(this.frame, n, f.fps || 20, f.labels);
      if (slider) {
        slider.value = String(this.frame);
        slider.setAttribute("aria-valuetext", text);
      }
      const label = this.root.querySelector(".rot-frame-label");
      if (label && f.labels) label.textContent = f.labels[this.frame];
      this.root.dataset.frame = String(this.frame);
    }

    resize() {
      const dpr = Math.min(window.devicePixelRatio || 1, 2);
      const w = Math.max(1, Math.round(this.canvas.clientWidth * dpr));
      const h = Math.max(1, Math.round(this.canvas.clientHeight * dpr));
      if (this.canvas.width !== w || this.canvas.height !== h) {
        this.canvas.width = w;
        this.canvas.height = h;
        this.draw();
      }
    }

    draw() {
      const gl = this.gl;
      if (!gl) return;
      gl.viewport(0, 0, this.canvas.width, this.canvas.height);
      const dark = darkTheme();
      const bg = dark ? DARK_BG : this.data.background || [1, 1, 1];
      gl.clearColor(bg[0], bg[1], bg[2], 1);
      gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
      gl.enable(gl.DEPTH_TEST);
      gl.enable(gl.BLEND);
      gl.blendFunc(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA);
      gl.useProgram(this.prog);
      const aspect = this.canvas.width / this.canvas.height;
      const radius = this.data.radius || 1;
      gl.uniformMatrix4fv(this.loc.proj, false, perspective(0.6, aspect, radius * 0.05, this.distance + radius * 4));
      const c = this.center;
      const view = mat4mul(
        mat4(qmat3(this.orient), [0, 0, -this.distance]),
        mat4([1, 0, 0, 0, 1, 0, 0, 0, 1], [-c[0], -c[1], -c[2]])
      );
      gl.uniformMatrix4fv(this.loc.view, false, view);
      // Opaque first, then translucent without depth writes so rings behind stay visible.
      const ordered = this.meshes.filter((m) => m.visible);
      ordered.sort((a, b) => (a.color[3] < 1) - (b.color[3] < 1));
      for (const m of ordered) {
        gl.depthMask(m.color[3] >= 1);
        gl.uniformMatrix4fv(this.loc.model, false, m.model);
        // Near-black lines and meshes (edges, axes drawn in black) turn light on a dark page.
        const c = m.color;
        const faint = 0.3 * c[0] + 0.59 * c[1] + 0.11 * c[2] < 0.25;
        gl.uniform4fv(this.loc.color, dark && faint ? DARK_LINE.concat([c[3]]) : c);
        gl.uniform1i(this.loc.lit, m.lit);
        gl.bindVertexArray(m.vao);
        gl.drawElements(m.mode, m.count, gl.UNSIGNED_INT, 0);
      }
      gl.depthMask(true);
      gl.bindVertexArray(null);
    }

    // Arcball: a drag turns the camera about the screen axis perpendicular to the drag.
    // A mouse or pen drags with one button; on a touch screen one finger scrolls the page (the
    // canvas allows panning) and two fingers turn the scene, about their midpoint's motion.
    // The wheel scrolls the page; Ctrl (or Cmd) + wheel zooms, as do the +/- keys and buttons.
    bindMouse() {
      const cv = this.canvas;
      const touches = new Map();
      let last = null;
      const point = () => {
        let x = 0;
        let y = 0;
        touches.forEach((p) => {
          x += p[0] / touches.size;
          y += p[1] / touches.size;
        });
        return [x, y];
      };
      const turnBy = (dx, dy) => {
        const angle = (Math.hypot(dx, dy) / Math.max(120, cv.clientHeight)) * Math.PI;
        if (angle === 0) return;
        this.orient = qnormalize(qmul(qaxis([dy, dx, 0], angle), this.orient));
        this.root.dataset.turned = String((Number(this.root.dataset.turned) || 0) + 1);
        this.draw();
      };
      cv.addEventListener("pointerdown", (e) => {
        if (e.pointerType === "touch") {
          touches.set(e.pointerId, [e.clientX, e.clientY]);
          last = touches.size >= 2 ? point() : null;
          return;
        }
        if (e.button !== 0) return;
        cv.setPointerCapture(e.pointerId);
        last = [e.clientX, e.clientY];
      });
      cv.addEventListener("pointermove", (e) => {
        if (e.pointerType === "touch") {
          if (!touches.has(e.pointerId)) return;
          touches.set(e.pointerId, [e.clientX, e.clientY]);
          if (touches.size < 2 || !last) return;
          const p = point();
          turnBy(p[0] - last[0], p[1] - last[1]);
          last = p;
          return;
        }
        if (!last) return;
        turnBy(e.clientX - last[0], e.clientY - last[1]);
        last = [e.clientX, e.clientY];
      });
      const end = (e) => {
        touches.delete(e.pointerId);
        last = touches.size >= 2 ? point() : null;
      };
      cv.addEventListener("pointerup", end);
      cv.addEventListener("pointercancel", end);
      // Two fingers on the canvas turn the scene instead of zooming the page.
      cv.addEventListener("touchmove", (e) => {
        if (e.touches.length >= 2) e.preventDefault();
      }, { passive: false });
      cv.addEventListener(
        "wheel",
        (e) => {
          if (!(e.ctrlKey || e.metaKey)) {
            this.hintZoom();
            return; // the page scrolls
          }
          e.preventDefault();
          this.zoom(Math.sign(e.deltaY));
        },
        { passive: false }
      );
      cv.addEventListener("dblclick", () => this.reset());
      cv.addEventListener("keydown", (e) => {
        if (e.ctrlKey || e.metaKey || e.altKey) return;
        const step = 0.08;
        const keys = { ArrowLeft: [0, -1], ArrowRight: [0, 1], ArrowUp: [-1, 0], ArrowDown: [1, 0] };
        if (e.key in keys) {
          e.preventDefault();
          const [ax, ay] = keys[e.key];
          this.orient = qnormalize(qmul(qaxis([ax, ay, 0], step), this.orient));
          this.draw();
        } else if (e.key === "+" || e.key === "=") {
          e.preventDefault();
          this.zoom(-1);
        } else if (e.key === "-" || e.key === "_") {
          e.preventDefault();
          this.zoom(1);
        } else if (e.key === "0" || e.key === "Home") {
          e.preventDefault();
          this.reset();
        }
      });
    }

    /** Zoom one step: in for a negative direction, out for a positive one. */
    zoom(direction) {
      const home = (this.data.camera || {}).distance || 4;
      const radius = this.data.radius || 1;
      this.distance = Math.min(home * 4, Math.max(radius * 0.3, this.distance * Math.exp(direction * 0.1)));
      this.root.dataset.zoom = String(this.distance / home);
      this.draw();
    }

    // A wheel over the scene scrolls the page; say once, briefly, how to zoom instead.
    hintZoom() {
      const hint = this.root.querySelector(".rot-zoom-hint");
      if (!hint || hint.dataset.shown) return;
      hint.dataset.shown = "1";
      hint.hidden = false;
      setTimeout(() => (hint.hidden = true), 2500);
    }

    reset() {
      this.orient = this.home.slice();
      this.distance = (this.data.camera || {}).distance || 4;
      this.root.dataset.zoom = "1";
      this.draw();
    }

    bindControls() {
      const reset = this.root.querySelector(".rot-reset");
      if (reset) reset.addEventListener("click", () => this.reset());
      const zin = this.root.querySelector(".rot-zoom-in");
      if (zin) zin.addEventListener("click", () => this.zoom(-1));
      const zout = this.root.querySelector(".rot-zoom-out");
      if (zout) zout.addEventListener("click", () => this.zoom(1));
      if (!this.data.frames) return;
      const play = this.root.querySelector(".rot-play");
      const slider = this.root.querySelector(".rot-frame");
      slider.max = String(this.data.frames.count - 1);
      slider.addEventListener("input", () => {
        this.setFrame(Number(slider.value));
        this.draw();
      });
      // One state, in the button's name: "Play" or "Pause" (no aria-pressed on top of it).
      play.removeAttribute("aria-pressed");
      play.addEventListener("click", () => {
        this.playing = !this.playing;
        play.textContent = this.playing ? "Pause" : "Play";
        if (this.playing) this.tick();
      });
    }

    tick() {
      if (!this.playing) return;
      const fps = this.data.frames.fps || 20;
      this.setFrame(this.frame + 1);
      this.draw();
      setTimeout(() => requestAnimationFrame(() => this.tick()), 1000 / fps);
    }
  }

  function mount(root) {
    if (root.dataset.mounted) return;
    root.dataset.mounted = "1";
    const script = root.querySelector("script[type='application/json']");
    try {
      root.rotViewer = new Viewer(root, JSON.parse(script.textContent));
    } catch (err) {
      root.dataset.error = String(err);
      throw err;
    }
  }

  // Scenes are set up when they come near the viewport, not all at page load.
  let observer = null;
  function mountAll() {
    const roots = document.querySelectorAll(".rot-scene:not([data-mounted])");
    if (!("IntersectionObserver" in window)) return roots.forEach(mount);
    observer =
      observer ||
      new IntersectionObserver(
        (entries) =>
          entries.forEach((entry) => {
            if (!entry.isIntersecting) return;
            observer.unobserve(entry.target);
            mount(entry.target);
          }),
        { rootMargin: "300px 0px" }
      );
    roots.forEach((root) => observer.observe(root));
  }

  // Redraw every scene when the reader switches between light and dark.
  new MutationObserver(() =>
    document.querySelectorAll(".rot-scene").forEach((root) => root.rotViewer && root.rotViewer.draw())
  ).observe(document.documentElement, { attributes: true, attributeFilter: ["data-theme"] });

  window.RotViewer = { mountAll, mount, Viewer, qmul, qaxis, qnormalize, qmat3, frameText };
  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", mountAll);
  else mountAll();
})();
