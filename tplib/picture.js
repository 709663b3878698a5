// The browser side of tplib.widgets.Picture (an anywidget view, no build step).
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
// student moves one, the picture sends {type: "values", values} at once (at most one message
// per VALUES_MS, the latest values), where the slider itself would wait for the kernel's
// answer to its last value. Changes the kernel made (its own updates) are not sent back.

const VALUES_MS = 8;

function linkControls(model) {
  const links = [];
  let pending = null;
  let timer = null;
  let last = 0;
  function flush() {
    timer = null;
    if (pending) model.send({ type: "values", values: pending });
    pending = null;
    last = performance.now();
  }
  const ids = Object.entries(model.get("controls") || {});
  if (ids.length === 0) return () => {};
  Promise.all(ids.map(([name, id]) => model.widget_manager.get_model(id).then((control) => {
    const onChange = (_m, value) => {
      const lock = control._state_lock;  // set while the kernel's own update is applied
      if (lock && Object.prototype.hasOwnProperty.call(lock, "value")) return;
      pending = { ...(pending || {}), [name]: value };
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

function render({ model, el }) {
  const img = document.createElement("img");
  img.className = "tplib-view";
  img.draggable = false;
  img.style.display = "block";
  img.style.width = "100%";
  el.appendChild(img);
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
      model.send({ type: "shown", frame });
      decoding = false;
      if (waiting) { waiting = false; show(); }
    });
  }
  model.on("change:value", show);
  show();

  function onMessage(msg) {
    if (msg && msg.type === "ping") model.send({ type: "pong", id: msg.id });
  }
  model.on("msg:custom", onMessage);

  let last = null;
  let pending = { dx: 0, dy: 0, wheel: 0 };
  let timer = null;
  function flush() {
    timer = null;
    if (pending.dx || pending.dy || pending.wheel) {
      model.send({ type: "orbit", ...pending });
      pending = { dx: 0, dy: 0, wheel: 0 };
    }
  }
  function queue() {
    if (timer === null) timer = setTimeout(flush, 15);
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
    last = { x: e.clientX, y: e.clientY };
    queue();
  });
  const release = () => { last = null; };
  img.addEventListener("pointerup", release);
  img.addEventListener("pointercancel", release);
  img.addEventListener("wheel", (e) => {
    if (!model.get("orbit")) return;
    e.preventDefault();
    pending.wheel += e.deltaY;
    queue();
  }, { passive: false });
  img.style.cursor = model.get("orbit") ? "grab" : "";
  const unlink = linkControls(model);

  return () => {
    unlink();
    model.off("change:value", show);
    model.off("msg:custom", onMessage);
    if (url) URL.revokeObjectURL(url);
  };
}

export default { render };
