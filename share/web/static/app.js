// The page's side of `ves web`: requests go up the WebSocket as small JSON
// objects (checked again by the server), status and pictures come down.
"use strict";

const $ = (id) => document.getElementById(id);
const token = new URLSearchParams(location.search).get("token");
const ws = new WebSocket(`${location.protocol === "https:" ? "wss" : "ws"}://${location.host}/ws` +
                         (token ? `?token=${encodeURIComponent(token)}` : ""));
ws.binaryType = "arraybuffer";

let parameters = [];
let history = [];
let status = {};
let shownUrl = null;
const drawn = [];  // times pictures reached the screen, for frames/s
window.vesLatencies = [];  // the last 200 frame-to-screen times (ms), for bench/web_view.py

function send(request) {
  if (ws.readyState === WebSocket.OPEN) ws.send(JSON.stringify(request));
}
function say(text, ok) {
  $("message").textContent = text;
  $("message").className = ok ? "ok" : "";
}

function showPicture(buffer) {
  const head = new DataView(buffer, 0, 16);
  const requested = head.getFloat64(0, true);
  const frame = head.getFloat64(8, true);
  const url = URL.createObjectURL(new Blob([buffer.slice(16)], { type: "image/png" }));
  const img = $("view");
  img.onload = () => {
    const now = Date.now();
    $("latency").textContent = Math.round(now - requested);
    window.vesLatencies.push(now - requested);
    if (window.vesLatencies.length > 200) window.vesLatencies.shift();
    drawn.push(now);
    window.vesShown = (window.vesShown || 0) + 1;
    while (drawn.length && now - drawn[0] > 2000) drawn.shift();
    $("fps").textContent = drawn.length > 1 ? (1000 * (drawn.length - 1) / (now - drawn[0])).toFixed(1) : "–";
    img.dataset.frame = frame;
    // Pictures come faster than status (10 a second): the newer frame number wins.
    if (frame > (status.frame || 0) && !status.error) $("frame").textContent = frame;
    if (shownUrl) URL.revokeObjectURL(shownUrl);
    shownUrl = url;
  };
  img.src = url;
}

let lastStatus = null;  // for the world's simulated frames a second
function showStatus(s) {
  if (lastStatus && s.time > lastStatus.time && s.frame >= lastStatus.frame && s.time - lastStatus.time > 0.05) {
    const rate = (s.frame - lastStatus.frame) / (s.time - lastStatus.time);
    $("world-rate").textContent = rate >= 100 ? Math.round(rate) : rate.toFixed(1);
  }
  if (!lastStatus || s.time - lastStatus.time > 0.4 || s.frame < lastStatus.frame) lastStatus = { frame: s.frame, time: s.time };
  status = s;
  $("scenario").textContent = s.scenario || "";
  $("frame").textContent = s.frame;
  $("progress").textContent = s.progress || "–";
  $("plot-title").textContent = s.metric ? s.metric.replaceAll("_", " ") : "";
  $("run-state").textContent = s.error ? "conductor not answering" : s.completed ? "completed" : s.running ? "running" : "paused";
  $("follow").max = Math.max(0, (s.agents || 1) - 1);
  if (s.error) say(s.error);
  if (s.restart) history = [];
  history.push(...s.history);
  drawPlot();
}

function drawPlot() {
  const c = $("plot"), g = c.getContext("2d"), pad = 28;
  g.clearRect(0, 0, c.width, c.height);
  const xMax = Math.max(status.frame || 1, 1), yMax = Math.max(status.metric_max || 1, 1);
  const x = (f) => pad + (c.width - pad - 6) * f / xMax, y = (b) => c.height - pad - (c.height - pad - 6) * b / yMax;
  g.strokeStyle = "#889"; g.fillStyle = "#556"; g.font = "11px system-ui";
  g.beginPath(); g.moveTo(pad, 6); g.lineTo(pad, c.height - pad); g.lineTo(c.width - 6, c.height - pad); g.stroke();
  g.fillText(`${+yMax.toPrecision(3)}`, 4, 14); g.fillText("0", 14, c.height - pad);
  g.fillText(`frame ${xMax}`, c.width - 80, c.height - 10);
  g.strokeStyle = "#2060c0"; g.lineWidth = 2; g.beginPath();
  let last = history.length ? history[0][1] : 0;
  g.moveTo(x(history.length ? history[0][0] : 0), y(last));
  for (const [f, b] of history) { g.lineTo(x(f), y(last)); g.lineTo(x(f), y(b)); last = b; }
  g.lineTo(x(status.frame || 0), y(last));
  g.stroke();
}

function fieldValue(input) {
  return input.type === "checkbox" ? String(input.checked) : String(input.value);
}

// A value the user is typing stays when the list comes again (after every
// set or reset): only a field still showing the old value is refreshed.
function showParameters(list) {
  const chosen = $("param-path").value;
  const before = parameters.find((q) => q.path === chosen);
  const field = $("param-value");
  const typing = before && field && fieldValue(field) !== String(before.value);
  parameters = list;
  $("param-path").replaceChildren(...list.map((p) => new Option(`${p.path} = ${p.value}`, p.path)));
  if (list.some((p) => p.path === chosen)) $("param-path").value = chosen;
  showParameter(typing && $("param-path").value === chosen);
}

function showParameter(keepField = false) {
  const p = parameters.find((q) => q.path === $("param-path").value);
  if (!p) return;
  const limits = [p.min !== undefined ? `≥ ${p.min}` : "", p.max !== undefined ? `≤ ${p.max}` : ""].filter(Boolean).join(", ");
  $("param-doc").textContent = `${p.doc} (${p.type}${p.unit ? ", " + p.unit : ""}${limits ? ", " + limits : ""}${p.default !== undefined ? "; default " + p.default : ""})`;
  if (keepField) return;
  let input;
  if (p.type === "boolean") {
    input = document.createElement("input"); input.type = "checkbox"; input.checked = p.value === "true";
  } else if (p.choices) {
    input = document.createElement("select"); input.append(...p.choices.map((c) => new Option(c, c))); input.value = p.value;
  } else if (p.type === "text") {
    input = document.createElement("input"); input.value = p.value;
  } else {
    input = document.createElement("input"); input.type = "number"; input.value = p.value;
    input.step = p.type === "integer" ? "1" : "any";
    if (p.min !== undefined) input.min = p.min;
    if (p.max !== undefined) input.max = p.max;
  }
  input.id = "param-value";
  $("param-input").replaceChildren(input);
}

// The free camera: a perspective orbited by dragging and zoomed by the wheel,
// starting from the preset perspective (az 30, el 38).
const orbit = { az: 30, el: 38, zoom: 1, free: false };
function cameraText() {
  if ($("camera").value === "follow") return `follow:${$("follow").value}`;
  if ($("camera").value === "perspective" && orbit.free)
    return `perspective:az=${orbit.az.toFixed(1)},el=${orbit.el.toFixed(1)},zoom=${orbit.zoom.toFixed(2)}`;
  return $("camera").value;
}
let dragging = null;
$("view").addEventListener("mousedown", (e) => { dragging = { x: e.clientX, y: e.clientY }; e.preventDefault(); });
window.addEventListener("mouseup", () => { dragging = null; });
window.addEventListener("mousemove", (e) => {
  if (!dragging) return;
  const dx = e.clientX - dragging.x, dy = e.clientY - dragging.y;
  dragging = { x: e.clientX, y: e.clientY };
  orbit.az = ((orbit.az - dx * 0.4) % 360 + 360) % 360;
  orbit.el = Math.min(90, Math.max(1, orbit.el + dy * 0.3));
  orbit.free = true;
  $("camera").value = "perspective";
  view();
});
$("view").addEventListener("wheel", (e) => {
  e.preventDefault();
  orbit.zoom = Math.min(50, Math.max(0.05, orbit.zoom * Math.pow(1.1, -e.deltaY / 100)));
  orbit.free = true;
  $("camera").value = "perspective";
  view();
}, { passive: false });

function view() {
  const [width, height] = $("size").value.split("x").map(Number);
  const camera = cameraText();
  $("view").width = width; $("view").height = height;
  send({ op: "view", camera, width, height });
}

ws.onopen = () => { say("connected", true); view(); };
ws.onclose = () => { $("run-state").textContent = "disconnected"; say("the web server closed the connection"); };
ws.onmessage = (e) => {
  if (e.data instanceof ArrayBuffer) return showPicture(e.data);
  const m = JSON.parse(e.data);
  if (m.type === "status") showStatus(m);
  else if (m.type === "parameters") showParameters(m.list);
  else if (m.type === "error") say(m.message);
  else if (m.type === "ack") say(`done: ${m.op}`, true);
  else if (m.type === "scenarios") $("scenario-name").replaceChildren(...m.list.map((n) => new Option(n, n)));
};

$("start").onclick = () => send({ op: "start", rate: Number($("rate").value) });
$("rate").onchange = () => send({ op: "rate", rate: Number($("rate").value) });
$("load").onclick = () => send({ op: "load", scenario: $("scenario-name").value });
$("pause").onclick = () => send({ op: "pause" });
$("reset").onclick = () => send({ op: "reset" });
$("step").onclick = () => send({ op: "step", frames: Number($("step-frames").value) });
$("camera").onchange = () => { orbit.free = false; view(); };
$("follow").onchange = view;
$("size").onchange = view;
$("param-path").onchange = () => showParameter();
$("param-set").onclick = () => {
  const p = parameters.find((q) => q.path === $("param-path").value);
  const input = $("param-value");
  if (!p || !input) return;
  const value = p.type === "boolean" ? input.checked : p.type === "text" ? input.value : Number(input.value);
  send({ op: "set", path: p.path, value });
};
