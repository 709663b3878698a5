// tplib's live preview (tplib/display/preview.py): a scene of the lab drawn by WebGL2 with the lab's own
// GLSL (sent as ES 3.00 by the kernel), the same camera maths as tplib.camera. No library: an
// ES module that picture.js imports (tools/bundle_widget.py writes both as static/widget.js),
// and that a browser test loads alone (tests/display/test_preview.py).
//
// createPreview(canvas, scene, blobs) -> {draw(values), swap(next, blobs), read(), dispose()};
// swap takes the vertex records and box of `next`, a scene of the same program (a new
// surface, everything else as it was); it throws when
// WebGL2 is missing or a shader does not compile (the view then keeps the kernel's pictures).
// Matrices are row-major arrays of 16 numbers (as numpy's), uploaded with transpose = true.

const RAD = Math.PI / 180;

function sub(a, b) { return [a[0] - b[0], a[1] - b[1], a[2] - b[2]]; }
function cross(a, b) { return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]; }
function norm(a) { return Math.hypot(a[0], a[1], a[2]); }
function unit(a) { const n = norm(a); return [a[0] / n, a[1] / n, a[2] / n]; }
function mul3(m, v) {  // m: 3 rows of 3
  return [0, 1, 2].map((i) => m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2]);
}
function transpose3(m) { return [0, 1, 2].map((i) => [m[0][i], m[1][i], m[2][i]]); }
function matmul(a, b) {
  const out = new Array(16).fill(0);
  for (let i = 0; i < 4; i++) for (let j = 0; j < 4; j++)
    for (let k = 0; k < 4; k++) out[4 * i + j] += a[4 * i + k] * b[4 * k + j];
  return out;
}

export function orbitEye(yaw, pitch, distance, target) {
  const y = yaw * RAD, p = pitch * RAD;
  const o = [distance * Math.cos(p) * Math.sin(y), distance * Math.sin(p), distance * Math.cos(p) * Math.cos(y)];
  return target ? [o[0] + target[0], o[1] + target[1], o[2] + target[2]] : o;
}

export function lookAt(eye, target = [0, 0, 0], up = [0, 1, 0]) {
  const f = unit(sub(target, eye));
  const s = unit(cross(f, up));
  const u = cross(s, f);
  const rows = [s, u, [-f[0], -f[1], -f[2]]];
  const m = [];
  for (const r of rows) m.push(r[0], r[1], r[2], -(r[0] * eye[0] + r[1] * eye[1] + r[2] * eye[2]));
  m.push(0, 0, 0, 1);
  return m;
}

export function perspective(fov, aspect, near, far) {
  const f = 1 / Math.tan(fov * RAD / 2);
  return [f / aspect, 0, 0, 0, 0, f, 0, 0,
    0, 0, (far + near) / (near - far), 2 * far * near / (near - far), 0, 0, -1, 0];
}

function rotationZ(degrees) {
  const a = degrees * RAD, c = Math.cos(a), s = Math.sin(a);
  return [c, -s, 0, 0, s, c, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
}

const TURN = { y: [[1, 0, 0], [0, 1, 0], [0, 0, 1]], z: [[0, 1, 0], [0, 0, 1], [1, 0, 0]] };

// tplib.camera.OrbitCamera.matrices and tplib.marching_cubes.passes.render.light_direction
export function orbitMatrices(box, values, camera, aspect) {
  const turn = TURN[camera.up];
  let lo = mul3(turn, box[0]), hi = mul3(turn, box[1]);
  [lo, hi] = [lo.map((v, i) => Math.min(v, hi[i])), lo.map((v, i) => Math.max(v, hi[i]))];
  const target = camera.target ? mul3(turn, camera.target) : lo.map((v, i) => (v + hi[i]) / 2);
  const radius = Math.max(norm(sub(hi, lo)) / 2, 1e-6);
  const distance = values.distance || radius / Math.sin(camera.fov * RAD / 2) * 0.9;
  const eye = orbitEye(values.yaw, values.pitch, distance, target);
  const forward = sub(target, eye);
  const up = Math.abs(forward[1] / norm(forward)) < 0.999 ? [0, 1, 0] : [0, 0, -1];
  const view = lookAt(eye, target, up);
  const near = Math.max(distance - 2 * radius, distance * 0.01), far = distance + 2 * radius;
  const toCamera = [...turn[0], 0, ...turn[1], 0, ...turn[2], 0, 0, 0, 0, 1];
  const mvp = matmul(matmul(perspective(camera.fov, aspect, near, far), view), toCamera);
  const back = transpose3(turn);
  const eyeWorld = mul3(back, eye);
  const lift = mul3(back, [0.3, 1.0, 0.2]), n = norm(eyeWorld);
  const light = unit([0, 1, 2].map((i) => eyeWorld[i] + lift[i] * n));
  return { mvp, eye: eyeWorld, light };
}

function compile(gl, type, text) {
  const shader = gl.createShader(type);
  gl.shaderSource(shader, text);
  gl.compileShader(shader);
  if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS)) {
    const log = gl.getShaderInfoLog(shader);
    gl.deleteShader(shader);
    throw new Error("preview shader: " + log);
  }
  return shader;
}

function program(gl, sources) {
  const prog = gl.createProgram();
  gl.attachShader(prog, compile(gl, gl.VERTEX_SHADER, sources.vertex));
  gl.attachShader(prog, compile(gl, gl.FRAGMENT_SHADER, sources.fragment));
  gl.linkProgram(prog);
  if (!gl.getProgramParameter(prog, gl.LINK_STATUS)) throw new Error("preview link: " + gl.getProgramInfoLog(prog));
  return prog;
}

const FORMATS = { 1: ["R8", "RED"], 3: ["RGB8", "RGB"], 4: ["RGBA8", "RGBA"] };

function texture(gl, spec, bytes) {
  const tex = gl.createTexture();
  gl.bindTexture(gl.TEXTURE_2D, tex);
  gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
  const [internal, format] = FORMATS[spec.components];
  gl.texImage2D(gl.TEXTURE_2D, 0, gl[internal], spec.width, spec.height, 0, gl[format],
    gl.UNSIGNED_BYTE, bytes);
  if (spec.mipmaps) gl.generateMipmap(gl.TEXTURE_2D);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, spec.mipmaps ? gl.LINEAR_MIPMAP_LINEAR : gl.LINEAR);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.LINEAR);
  return tex;
}

// The uniforms of each pass for the values shown (tplib.parallax.renderer._params and
// tplib.marching_cubes.passes.render.draw_gl).
const UNIFORMS = {
  quad(scene, v) {
    const [w, h] = scene.size;
    const eye = orbitEye(v.camera_yaw, v.camera_pitch, v.camera_distance);
    const c = scene.camera;
    return {
      model: ["m4", rotationZ(v.rotation)], view: ["m4", lookAt(eye)],
      projection: ["m4", perspective(c.fov, w / h, c.near, c.far)],
      light_pos: ["3f", v.light], view_pos: ["3f", eye],
      mode: ["1i", scene.modes.indexOf(v.mode)], height_scale: ["1f", v.height_scale],
      self_shadow: ["1i", v.self_shadow ? 1 : 0], max_layers: ["1i", v.layers],
      min_layers: ["1i", Math.max(Math.floor(v.layers / 4), 1)],
      show: ["1i", v.show == null ? 0 : scene.shows.indexOf(v.show) + 1],
      raw: ["1i", 0], shifted_uv: ["1i", 0],
    };
  },
  surface(scene, v) {
    const [w, h] = scene.size;
    // an orbit's zoom is the inverse of the distance (tplib.display.orbit.orbit_render)
    const camera = scene.orbit_base ? { ...v, distance: scene.orbit_base / v.zoom } : v;
    const m = orbitMatrices(scene.box, camera, scene.camera, w / h);
    return {
      mvp: ["m4", m.mvp], eye: ["3f", m.eye], light_dir: ["3f", m.light],
      base_colour: ["3f", v.colour], texture_scale: ["1f", v.texture_scale],
      sharpness: ["1f", v.sharpness], use_occlusion: ["1i", v.occlusion ? 1 : 0],
      wireframe: ["1i", v.wireframe ? 1 : 0],
    };
  },
};

export function createPreview(canvas, first, blobs) {
  let scene = first;
  const [width, height] = scene.size;
  canvas.width = width;
  canvas.height = height;
  const gl = canvas.getContext("webgl2", {
    antialias: false, alpha: true, premultipliedAlpha: false, preserveDrawingBuffer: false,
    depth: true,
  });
  if (!gl) throw new Error("no WebGL2 in this browser");
  const prog = program(gl, scene.sources);
  const vao = gl.createVertexArray();
  gl.bindVertexArray(vao);
  const vbo = gl.createBuffer();
  gl.bindBuffer(gl.ARRAY_BUFFER, vbo);
  gl.bufferData(gl.ARRAY_BUFFER, blobs.get(scene.vertices.key), gl.STATIC_DRAW);

  for (const [name, [size, offset]] of Object.entries(scene.vertices.attributes)) {
    const at = gl.getAttribLocation(prog, name);
    if (at < 0) continue;  // optimised away by this pass's variant
    gl.enableVertexAttribArray(at);
    gl.vertexAttribPointer(at, size, gl.FLOAT, false, scene.vertices.stride, offset);
  }
  const textures = Object.entries(scene.textures).map(([sampler, spec], unit) =>
    [sampler, unit, texture(gl, spec, blobs.get(spec.key))]);
  const locations = new Map();
  const where = (name) => {
    if (!locations.has(name)) locations.set(name, gl.getUniformLocation(prog, name));
    return locations.get(name);
  };
  const background = scene.pass === "surface";

  function draw(values) {
    gl.viewport(0, 0, width, height);
    gl.useProgram(prog);
    for (const [name, [kind, value]] of Object.entries(UNIFORMS[scene.pass](scene, values))) {
      const at = where(name);
      if (at === null) continue;
      if (kind === "m4") gl.uniformMatrix4fv(at, true, value);
      else if (kind === "3f") gl.uniform3fv(at, value);
      else if (kind === "1f") gl.uniform1f(at, value);
      else gl.uniform1i(at, value);
    }
    for (const [sampler, unit, tex] of textures) {
      gl.activeTexture(gl.TEXTURE0 + unit);
      gl.bindTexture(gl.TEXTURE_2D, tex);
      gl.uniform1i(where(sampler), unit);
    }
    const clear = background ? [...values.background, 1] : [0, 0, 0, 0];
    gl.clearColor(...clear);
    gl.clearDepth(1);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    if (background) gl.enable(gl.DEPTH_TEST); else gl.disable(gl.DEPTH_TEST);
    gl.bindVertexArray(vao);
    gl.drawArrays(gl.TRIANGLES, 0, scene.vertices.count);
  }

  function swap(next, from) {
    gl.bindBuffer(gl.ARRAY_BUFFER, vbo);
    gl.bufferData(gl.ARRAY_BUFFER, from.get(next.vertices.key), gl.STATIC_DRAW);
    scene = { ...scene, vertices: next.vertices, box: next.box };
  }

  function read() {  // the picture drawn, rows top to bottom (as tplib's); in the task that drew it
    const pixels = new Uint8Array(width * height * 4);
    gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
    const out = new Uint8Array(pixels.length), row = width * 4;
    for (let y = 0; y < height; y++) out.set(pixels.subarray((height - 1 - y) * row, (height - y) * row), y * row);
    return out;
  }

  function dispose() {
    for (const [, , tex] of textures) gl.deleteTexture(tex);
    gl.deleteBuffer(vbo);
    gl.deleteVertexArray(vao);
    gl.deleteProgram(prog);
  }

  draw(scene.values);
  const error = gl.getError();
  if (error !== gl.NO_ERROR) throw new Error("preview: WebGL error " + error);
  return { draw, swap, read, dispose };
}
