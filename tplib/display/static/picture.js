// The browser side of tplib.display.picture_widget.Picture (an anywidget view): an ES module
// that imports preview.js and the message table; tools/bundle_widget.py writes the three as the
// one module anywidget loads (static/widget.js: see there why one file).
//
// Shows the bytes of `value` (PNG or JPEG, `format`) in an <img class="tplib-view"> (a frame
// that comes while one is decoded waits for it; only the latest waits), tells the
// kernel when each frame is on screen ("shown": the kernel sends the next frame only then, so
// no frame waits in the browser behind a newer one), answers "ping" with "pong" (the kernel
// runs follow-up work in that message's handler, where an Output widget captures), and, when
// `orbit` is set, sends mouse drags and wheel turns over the picture ("orbit": dx, dy, wheel
// in CSS pixels, summed over at most one message per 15 ms).
//
// `controls` ({name: model id}) links the picture to controls (ipywidgets sliders): when the
// student moves one while its own last message still waits for the kernel's answer, the
// picture sends "values" at once (at most one message per VALUES_MS, the latest values),
// where the slider would wait. Changes the kernel made are not sent back.
//
// `scene` (tplib.display.preview) is what the browser may draw itself: while a control it follows
// moves (or the picture is dragged, for an orbit), a <canvas> over the <img> shows the scene
// drawn by WebGL2 (preview.js) at the display's rate; the kernel sends only the exact picture
// once the control rests ("rest"), and it replaces the canvas when its `scene_values` are the
// values drawn. Blobs (textures, vertex records) are asked for once ("need") and kept for the
// page. The preview tells the kernel whether it drew ("preview", ok): if not, nothing changes.
// A scene that differs from the one drawn only by its vertex records (the same `program`: a
// slider that changes the surface moved, the kernel extracted it) swaps the records alone; one
// with a `frame` number is drawn at once and acknowledged ("shown"), as a picture is.
//
// Every message is one of messages.json (tplib.display.messages reads the same table): sent
// through send(), received through receiver(). The model API used is anywidget's (get, on,
// off, send, "msg:custom", widget_manager.get_model), but for the two reads of ipywidgets'
// own state in kernelIsSetting() and controlWaits(), which say why.

import MESSAGES from "./messages.json" with { type: "json" };
import { createPreview } from "./preview.js";

const VALUES_MS = 8;
const PREVIEW_ORBIT_MS = 100;  // orbit messages while the preview draws: the kernel needs the last
const LOCAL_MS = 250;
// the hand rests on a release, or when no followed value changed for REST_MS (HELD_REST_MS
// while a button is held: a drag the page takes slowly is not a rest)
const REST_MS = 60;
const HELD_REST_MS = 400;  // a kernel frame older than the hand's last move does not hide the preview
const BLOBS = new Map();  // digest -> bytes, for every view of the page
const BLOB_WAITERS = new Set();

// Send the message `type` of the table's to_kernel with `fields` (a name the table lacks, or a
// field it requires left out, is this file's mistake: thrown, not sent).
function send(model, type, fields) {
  const spec = MESSAGES.to_kernel[type];
  if (!spec) throw new Error(`tplib: "${type}" is not a message of messages.json`);
  for (const [name, field] of Object.entries(spec.fields)) {
    if (!field.optional && !(name in fields)) throw new Error(`tplib: "${type}" needs ${name}`);
  }
  model.send({ ...fields, type });
}

// A "msg:custom" listener that hands each message of the table's to_browser to its handler
// (handlers: {type: (msg, buffers) => ...}); another message is ignored.
function receiver(handlers) {
  for (const type of Object.keys(handlers)) {
    if (!(type in MESSAGES.to_browser)) throw new Error(`tplib: "${type}" is not a kernel message`);
  }
  return (msg, buffers) => {
    const type = msg && msg.type;
    if (typeof type === "string" && Object.prototype.hasOwnProperty.call(handlers, type)) {
      handlers[type](msg, buffers || []);
    }
  };
}

// Whether the change of `control` (another widget's model, from widget_manager.get_model) being
// handled now is the kernel's own update, not the student's. anywidget's model API does not
// say who made a change; ipywidgets sets `_state_lock` to the state it applies while it
// applies the kernel's. Without it (another widget manager), every change counts as the
// student's: a value the kernel set may come back in a "values" or "rest" message, which the
// kernel does not draw again when it is the one it drew last (ImageView._draw_linked).
function kernelIsSetting(control) {
  const lock = control._state_lock;
  return Boolean(lock) && Object.prototype.hasOwnProperty.call(lock, "value");
}

// Whether a message of `control` still waits for the kernel's answer (ipywidgets' throttle:
// the control then holds its next value back). Only then does the picture carry the value
// itself: otherwise the control sends it now, and the picture's would be a second message for
// the same value. anywidget's model API has no such count; ipywidgets keeps it in
// `_pending_msgs`. Without it, the picture carries every change (the kernel skips the
// control's own message for a value the picture already carried: ImageView.link).
function controlWaits(control) {
  return typeof control._pending_msgs !== "number" || control._pending_msgs > 0;
}

function sameValues(a, b) {
  return Object.keys(a).every((k) => {
    const x = a[k], y = b[k];
    if (typeof x === "number" && typeof y === "number") return Math.abs(x - y) <= 1e-6 * Math.max(1, Math.abs(x));
    return JSON.stringify(x) === JSON.stringify(y);
  });
}

function linkControls(model, skip = () => false) {
  const links = [];
  let pending = null;
  let timer = null;
  let last = 0;
  function flush() {
    timer = null;
    if (pending) send(model, "values", { values: pending });
    pending = null;
    last = performance.now();
  }
  const ids = Object.entries(model.get("controls") || {});
  if (ids.length === 0) return () => {};
  Promise.all(ids.map(([name, id]) => model.widget_manager.get_model(id).then((control) => {
    const onChange = () => {
      if (kernelIsSetting(control)) return;
      if (skip(name)) return;  // the preview draws it; the slider's own message tells the kernel
      if (!controlWaits(control)) return;  // the control sends this value itself, now
      pending = { ...(pending || {}), [name]: control.get("value") };
      // the first change goes at once (a key press), the next ones at most every VALUES_MS
      if (timer === null) timer = setTimeout(flush, Math.max(0, last + VALUES_MS - performance.now()));
    };
    control.on("change:value", onChange);
    links.push(() => control.off("change:value", onChange));
  }))).catch(() => {});  // a control the page does not have: the sliders' own messages draw
  return () => {
    links.forEach((off) => off());
    if (timer !== null) clearTimeout(timer);
  };
}

// The preview of one view: a canvas over the picture, drawn from `scene` by preview.js.
function previewer(model, img, box) {
  const canvas = document.createElement("canvas");
  canvas.className = "tplib-preview";  // picture.css: over the <img>, hidden until drawn
  box.appendChild(canvas);
  let drawer = null, scene = null, values = {}, lastLocal = -Infinity, frame = null;
  let restTimer = null, moving = false, controlValues = {}, held = false;
  let unlisten = [];
  const state = { ready: false };

  function hide() {
    canvas.style.display = "none";
    delete img.dataset.preview;
  }
  function draw() {
    frame = null;
    if (!drawer) return;
    drawer.draw({ ...scene.base, ...values });
    canvas.style.display = "block";
    img.dataset.preview = "1";
    img.dispatchEvent(new CustomEvent("tplib-frame", { detail: { time: performance.now(), format: "preview" } }));
  }
  function drawFrame(number) {  // a surface the kernel sent while a control moves
    lastLocal = performance.now();
    draw();
    send(model, "shown", { frame: number });
  }
  function rest() {  // tell the kernel: the exact picture of these values, now
    if (restTimer !== null) clearTimeout(restTimer);
    restTimer = null;
    if (!moving) return;
    moving = false;
    img.dataset.restAt = String(performance.now());  // what the browser benchmark reads
    send(model, "rest", { values: controlValues });
    controlValues = {};
  }
  // the hand moved a followed value (drawn here), or (redraw false) a control that makes a new
  // surface, which the kernel extracts and sends: the rest is said for both
  function moved(name, value, fromControl, redraw = true) {
    if (redraw) values[name] = value;
    if (fromControl) controlValues[name] = value;
    lastLocal = performance.now();
    moving = true;
    if (restTimer !== null) clearTimeout(restTimer);
    restTimer = setTimeout(rest, held ? HELD_REST_MS : REST_MS);
    if (redraw && frame === null) frame = requestAnimationFrame(draw);
  }
  // after the picture's own release handler (it sends the orbit's last move first)
  const onRelease = () => { held = false; setTimeout(() => { if (moving) rest(); }, 0); };
  const onPress = () => { held = true; };
  document.addEventListener("pointerdown", onPress, true);
  document.addEventListener("pointerup", onRelease, true);
  document.addEventListener("keyup", onRelease, true);
  function teardown() {
    unlisten.forEach((off) => off());
    unlisten = [];
    if (drawer) drawer.dispose();
    drawer = null;
    state.ready = false;
    hide();
  }
  function setup() {
    const next = model.get("scene");
    if (!next || !next.pass) { teardown(); return; }
    const keys = [next.vertices.key, ...Object.values(next.textures).map((t) => t.key)];
    const missing = keys.filter((k) => !BLOBS.has(k));
    if (missing.length) {
      BLOB_WAITERS.add(setup);
      send(model, "need", { keys: missing });
      return;
    }
    BLOB_WAITERS.delete(setup);
    const old = scene && scene.vertices.key;
    if (old !== next.vertices.key) BLOBS.delete(old);  // a surface replaced is not drawn again
    if (drawer && next.program && next.program === scene.program) {
      // a new surface, nothing else new (a slider that changes the surface moves): its records
      // replace the old ones; drawn now when it comes while the control moves (a frame number)
      drawer.swap(next, BLOBS);
      scene = { ...next, base: scene.base };
      send(model, "preview", { ok: true, id: next.id });
      if (next.frame) drawFrame(next.frame);
      return;
    }
    teardown();
    scene = { ...next, base: model.get("scene_values") };
    values = {};
    try {
      drawer = createPreview(canvas, { ...scene, values: scene.base }, BLOBS);
    } catch (error) {  // no WebGL2, or the shaders do not compile here: the kernel draws
      drawer = null;
      send(model, "preview", { ok: false, id: next.id, error: String(error) });
      return;
    }
    state.ready = true;
    send(model, "preview", { ok: true, id: next.id });
    if (next.frame) drawFrame(next.frame);  // a view that had no surface yet
    const followed = next.controls || {};
    for (const [name, id] of Object.entries({ ...next.surfaces, ...followed })) {
      model.widget_manager.get_model(id).then((control) => {
        const onChange = () => {
          if (kernelIsSetting(control)) return;  // the kernel's own update: its picture follows
          moved(name, control.get("value"), true, name in followed);
        };
        control.on("change:value", onChange);
        unlisten.push(() => control.off("change:value", onChange));
      }).catch(() => {});
    }
  }
  function exact(format) {  // the kernel's picture is on screen
    if (!drawer) return;
    const shown = model.get("scene_values") || {};
    const current = { ...scene.base, ...values };
    if ((format === "png" && sameValues(current, shown)) || performance.now() - lastLocal > LOCAL_MS) {
      if (format === "png") { scene.base = shown; values = {}; }
      hide();
    }
  }
  function orbit(dx, dy, wheel) {  // tplib.display.orbit.OrbitView._move, in the browser
    const rules = scene && scene.orbit;
    if (!drawer || !rules) return;
    const v = { ...scene.base, ...values };
    moved("yaw", ((v.yaw - dx * rules.degrees_per_pixel + 180) % 360 + 360) % 360 - 180);
    moved("pitch", Math.min(rules.pitch_limit, Math.max(-rules.pitch_limit, v.pitch + dy * rules.degrees_per_pixel)));
    if (wheel) moved("zoom", Math.min(rules.zoom_range[1], Math.max(rules.zoom_range[0],
      v.zoom * Math.pow(2, -wheel / rules.wheel_per_doubling))));
  }
  model.on("change:scene", setup);
  setup();
  return {
    state, exact, orbit,
    follows: (name) => state.ready && scene && (scene.follows || []).includes(name),
    rest,
    dispose() {
      teardown();
      if (restTimer !== null) clearTimeout(restTimer);
      document.removeEventListener("pointerdown", onPress, true);
      document.removeEventListener("pointerup", onRelease, true);
      document.removeEventListener("keyup", onRelease, true);
      model.off("change:scene", setup);
      BLOB_WAITERS.delete(setup);
    },
  };
}

function render({ model, el }) {
  const box = document.createElement("div");
  box.className = "tplib-picture";  // picture.css: the box the preview's canvas covers
  el.appendChild(box);
  const img = document.createElement("img");
  img.className = "tplib-view";
  img.draggable = false;
  box.appendChild(img);
  const live = previewer(model, img, box);
  let url = null;
  let decoding = false;  // a frame is being decoded: a newer one waits, the latest only
  let waiting = false;

  function show() {
    const bytes = model.get("value");
    if (!bytes || bytes.byteLength === 0) return;
    if (decoding) { waiting = true; return; }  // never abort a decode half-way
    decoding = true;
    const frame = model.get("frame");
    const next = URL.createObjectURL(new Blob([bytes], { type: "image/" + model.get("format") }));
    const previous = url;
    url = next;
    img.dataset.format = model.get("format");  // what a browser test reads: "jpeg" or "png"
    img.dataset.frame = String(frame);
    img.src = next;
    img.decode().catch(() => {}).then(() => {
      if (previous) URL.revokeObjectURL(previous);
      send(model, "shown", { frame });
      live.exact(img.dataset.format);
      decoding = false;
      if (waiting) { waiting = false; show(); }
    });
  }
  model.on("change:value", show);
  show();

  const onMessage = receiver({
    ping: (msg) => send(model, "pong", { id: msg.id }),
    blob: (msg, buffers) => {
      if (!buffers.length) return;
      const b = buffers[0];
      BLOBS.set(msg.key, new Uint8Array(b.buffer, b.byteOffset, b.byteLength).slice());
      [...BLOB_WAITERS].forEach((again) => again());
    },
  });
  model.on("msg:custom", onMessage);

  let last = null;
  let pending = { dx: 0, dy: 0, wheel: 0 };
  let timer = null;
  function flush() {
    timer = null;
    if (pending.dx || pending.dy || pending.wheel) {
      send(model, "orbit", pending);
      pending = { dx: 0, dy: 0, wheel: 0 };
    }
  }
  function queue() {
    if (timer === null) timer = setTimeout(flush, live.state.ready ? PREVIEW_ORBIT_MS : 15);
  }
  img.addEventListener("pointerdown", (e) => {
    if (!model.get("orbit")) return;
    last = { x: e.clientX, y: e.clientY };
    img.setPointerCapture(e.pointerId);
    e.preventDefault();
  });
  img.addEventListener("pointermove", (e) => {
    if (last === null) return;
    pending.dx += e.clientX - last.x;
    pending.dy += e.clientY - last.y;
    live.orbit(e.clientX - last.x, e.clientY - last.y, 0);
    last = { x: e.clientX, y: e.clientY };
    queue();
  });
  const release = () => {
    last = null;
    if (timer !== null) { clearTimeout(timer); flush(); }  // the last move, then
    live.rest();  // the kernel's exact picture, now
  };
  img.addEventListener("pointerup", release);
  img.addEventListener("pointercancel", release);
  img.addEventListener("wheel", (e) => {
    if (!model.get("orbit")) return;
    e.preventDefault();
    pending.wheel += e.deltaY;
    live.orbit(0, 0, e.deltaY);
    queue();
  }, { passive: false });
  img.style.cursor = model.get("orbit") ? "grab" : "";
  const unlink = linkControls(model, (name) => live.follows(name));

  return () => {
    unlink();
    live.dispose();
    model.off("change:value", show);
    model.off("msg:custom", onMessage);
    if (url) URL.revokeObjectURL(url);
  };
}

export default { render };
