// lost-monitor's web console, and the same page as a self-contained report.
// Live: a snapshot, then the server's events (GET api/stream). Report: the
// run is in LOST_REPORT, and a slider picks the robot time shown.
"use strict";

const S = { team: null, trips: [], crumbs: {}, poses: {}, drift: {}, windowS: 720, now: 0 };
const PLACE_COLOURS = ["#333333", "#d81b60", "#1e88e5", "#43a047", "#fb8c00", "#8e24aa"];
const $ = (id) => document.getElementById(id);
const SVGNS = "http://www.w3.org/2000/svg";

function fmt(v, digits) { return v === null || v === undefined ? "-" : Number(v).toFixed(digits); }
function minutes(s) { return fmt(s / 60, 1) + " min"; }
function colourOf(name) {
  const r = S.team && S.team.robots.find((x) => x.name === name);
  return r ? r.colour : "#888888";
}
function svgEl(tag, attrs, text) {
  const e = document.createElementNS(SVGNS, tag);
  for (const k in attrs) e.setAttribute(k, attrs[k]);
  if (text !== undefined) e.textContent = text;
  return e;
}
function clear(node) { while (node.firstChild) node.removeChild(node.firstChild); }

// --- the data ---
// A snapshot and the events after it may overlap: a point is taken once, in time order.
function appendPoints(store, robot, points) {
  const list = store[robot] || (store[robot] = []);
  for (const p of points) if (!list.length || p[0] > list[list.length - 1][0]) list.push(p);
}
function appendTrips(d) {
  // d.since is the index of d.trips[0] in the monitor's trip list.
  for (let i = Math.max(S.trips.length - d.since, 0); i < d.trips.length; i++) S.trips.push(d.trips[i]);
}
function applyMap(m) {
  S.windowS = m.window_s;
  for (const robot in m.robots) {
    appendPoints(S.crumbs, robot, m.robots[robot].crumbs);
    appendPoints(S.poses, robot, m.robots[robot].poses);
  }
  for (const robot in m.drift) {
    const list = S.drift[robot] || (S.drift[robot] = []);
    const sample = m.drift[robot];
    if (!list.length || list[list.length - 1][0] < sample[0]) list.push(sample);
  }
  // Only the crumbs within the window of each robot's latest: the map stays light.
  for (const robot in S.crumbs) {
    const list = S.crumbs[robot];
    if (!list.length) continue;
    const oldest = list[list.length - 1][0] - S.windowS;
    let cut = 0;
    while (cut < list.length && list[cut][0] < oldest) cut++;
    if (cut) list.splice(0, cut);
  }
}
function takeSnapshot(d) {
  S.team = d.team;
  S.trips = d.trips.trips;
  S.crumbs = {};
  S.poses = {};
  S.drift = d.drift;
  applyMap(d.map);
}

// --- the header and the table ---
function renderHeader() {
  const t = S.team;
  $("title").textContent = "LOST team " + (t.team || "");
  $("robot-time").textContent = minutes(t.robot_time_s);
  $("online").textContent = t.online + "/" + t.robots.length;
  $("trip-count").textContent = String(S.trips.length);
  $("mean-trip").textContent = t.mean_trip_s === null ? "-" : fmt(t.mean_trip_s, 1) + " s";
  $("efficiency").textContent = t.efficiency === null ? "-" : fmt(100 * t.efficiency, 1) + "%";
  $("reference").textContent = t.reference || "none yet";
}
function cell(row, text, cls) {
  const td = document.createElement("td");
  td.textContent = text;
  if (cls) td.className = cls;
  row.appendChild(td);
  return td;
}
function renderTable() {
  const body = $("team").tBodies[0];
  clear(body);
  const notes = [];
  for (const r of S.team.robots) {
    const tr = document.createElement("tr");
    tr.dataset.robot = r.name;
    if (!r.online) tr.className = "offline";
    const name = cell(tr, r.name);
    const sw = document.createElement("span");
    sw.className = "swatch";
    sw.style.background = r.colour;
    name.prepend(sw);
    const state = r.online ? r.state || "-" : "OFFLINE";
    cell(tr, state, "state-" + (r.online ? r.state : "offline"));
    cell(tr, r.goal || "-");
    cell(tr, String(r.trips), "num");
    cell(tr, fmt(r.distance_m, 1), "num");
    cell(tr, fmt(r.life_s / 60, 1), "num");
    const f = r.frame;
    cell(tr, f ? (f.reference ? "ref" : fmt(f.rotation_deg, 1)) : "-", "num");
    cell(tr, f ? (f.reference ? "ref" : fmt(f.scale, 3)) : "-", "num");
    cell(tr, r.since_event_s === undefined ? "-" : fmt(r.since_event_s, 0), "num");
    const reasons = Object.entries(r.rejected_by_reason).map(([k, n]) => k + " " + n).join(", ");
    cell(tr, String(r.rejected_by_agent || 0), "num").title = reasons;
    cell(tr, String(r.rejected_by_monitor), "num");
    const give = cell(tr, "");
    if (S.team.events_allowed && LOST_REPORT === null && r.online && r.goal) {
      const button = document.createElement("button");
      button.textContent = "give " + r.goal;
      button.title = "tell " + r.name + " it has reached " + r.goal + ", where it stands (as lost-ctl event)";
      button.addEventListener("click", () => sendEvent(r.name, r.goal));
      give.appendChild(button);
    }
    body.appendChild(tr);
    if (r.outside_move) notes.push(r.name + ": " + r.outside_move);
  }
  const rejected = Object.entries(S.team.rejected).map(([k, n]) => k + " " + n).join(", ");
  if (rejected) notes.push("rejected by the monitor: " + rejected);
  $("team-note").textContent = notes.join("; ");
}

// POST api/event with the bearer token the monitor was started with (asked once per tab).
function sendEvent(robot, event) {
  let token = sessionStorage.getItem("lost-token");
  if (!token) token = window.prompt("the monitor's --http-token");
  if (!token) return;
  fetch("api/event", { method: "POST", headers: { "Authorization": "Bearer " + token, "Content-Type": "application/json" },
                       body: JSON.stringify({ robot: robot, event: event }) })
    .then((r) => r.json().then((body) => {
      if (r.status === 401) sessionStorage.removeItem("lost-token"); else sessionStorage.setItem("lost-token", token);
      $("event-note").textContent = r.ok ? "sent " + event + " to " + robot : "not sent: " + body.error;
    }))
    .catch((e) => { $("event-note").textContent = "not sent: " + e; });
}

// --- the map: crumbs, pose traces, believed poses and hints ---
// The map fits its data at every redraw until the user pans or zooms; a double-click fits again.
const view = { cx: 0, cy: 0, scale: 0, moved: false };
// A report's points never change: their bounds are taken once.
let reportBounds = null;
function mapBounds() {
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  const take = (x, y) => { x0 = Math.min(x0, x); y0 = Math.min(y0, y); x1 = Math.max(x1, x); y1 = Math.max(y1, y); };
  if (LOST_REPORT !== null && reportBounds) {
    take(reportBounds[0], reportBounds[1]);
    take(reportBounds[2], reportBounds[3]);
  } else {
    for (const robot in S.crumbs) for (const p of S.crumbs[robot]) take(p[1], p[2]);
    for (const robot in S.poses) for (const p of S.poses[robot]) take(p[1], p[2]);
    if (LOST_REPORT !== null && x0 !== Infinity) reportBounds = [x0, y0, x1, y1];
  }
  for (const p of S.team.places) take(p.at[0], p.at[1]);
  return x0 === Infinity ? null : [x0, y0, x1, y1];
}
function fitMap() {
  const canvas = $("map"), b = mapBounds();
  if (!b) return;
  view.cx = (b[0] + b[2]) / 2;
  view.cy = (b[1] + b[3]) / 2;
  view.scale = Math.min(canvas.width / Math.max(b[2] - b[0] + 4, 4), canvas.height / Math.max(b[3] - b[1] + 4, 4));
}
function toScreen(x, y) {
  const c = $("map");
  return [c.width / 2 + (x - view.cx) * view.scale, c.height / 2 - (y - view.cy) * view.scale];
}
// The points of a time-sorted list ([t, ...] each) from `from` to `to`: two binary searches, no scan.
function between(list, from, to) {
  const search = (t, after) => {
    let lo = 0, hi = list.length;
    while (lo < hi) {
      const mid = (lo + hi) >> 1;
      if (list[mid][0] < t || (after && list[mid][0] === t)) lo = mid + 1; else hi = mid;
    }
    return lo;
  };
  return list.slice(search(from, false), search(to, true));
}
// Live, the monitor keeps only the window; a report holds the whole run.
function visibleCrumbs(robot) {
  const list = S.crumbs[robot] || [];
  if (LOST_REPORT === null) return list;
  return between(list, S.now - S.windowS, S.now);
}
// A report traces the believed poses of the crumbs' window (lost-sim's);
// a monitor's log has no poses, and its crumbs of the window trace the way.
function visiblePoses(robot) {
  if (LOST_REPORT === null) return S.poses[robot] || [];
  if (!(S.poses[robot] && S.poses[robot].length)) return visibleCrumbs(robot);
  return between(S.poses[robot], S.now - S.windowS, S.now);
}
function renderMap() {
  const canvas = $("map");
  const width = canvas.clientWidth || 800;
  if (canvas.width !== width) canvas.width = width;
  if (!view.moved) fitMap();
  const g = canvas.getContext("2d");
  g.clearRect(0, 0, canvas.width, canvas.height);
  let crumbCount = 0;
  const placed = [];
  for (const r of S.team.robots) {
    g.fillStyle = r.colour;
    g.globalAlpha = 0.55;
    const crumbs = visibleCrumbs(r.name);
    for (const p of crumbs) {
      const [x, y] = toScreen(p[1], p[2]);
      g.fillRect(x - 1.5, y - 1.5, 3, 3);
    }
    crumbCount += crumbs.length;
    if (crumbs.length) placed.push(r.name);
    g.globalAlpha = 0.35;
    g.strokeStyle = r.colour;
    g.beginPath();
    const trace = visiblePoses(r.name);
    trace.forEach((p, i) => {
      const [x, y] = toScreen(p[1], p[2]);
      if (i === 0) g.moveTo(x, y); else g.lineTo(x, y);
    });
    g.stroke();
    g.globalAlpha = 1;
    const pose = r.pose || (LOST_REPORT !== null && trace.length ? trace[trace.length - 1].slice(1) : null);
    if (pose) {
      const [x, y] = toScreen(pose[0], pose[1]);
      if (r.hint) {
        const [hx, hy] = toScreen(r.hint.at[0], r.hint.at[1]);
        g.setLineDash([4, 3]);
        g.beginPath(); g.moveTo(x, y); g.lineTo(hx, hy); g.stroke();
        g.setLineDash([]);
        g.strokeRect(hx - 3, hy - 3, 6, 6);
      }
      g.beginPath(); g.arc(x, y, 6, 0, 2 * Math.PI); g.fill();
      g.fillStyle = "#1d2430";
      g.fillText(r.name, x + 8, y - 8);
    }
  }
  S.team.places.forEach((p, i) => {
    const [x, y] = toScreen(p.at[0], p.at[1]);
    g.fillStyle = PLACE_COLOURS[(i + 1) % PLACE_COLOURS.length];
    g.fillRect(x - 6, y - 6, 12, 12);
    g.fillStyle = "#1d2430";
    g.font = "bold 12px system-ui, sans-serif";
    g.fillText(p.event, x + 9, y + 4);
    g.font = "10px system-ui, sans-serif";
  });
  // A scale bar of 1, 2 or 5 times a power of ten metres, at most 150 px long.
  const span = 150 / Math.max(view.scale, 1e-6), power = Math.pow(10, Math.floor(Math.log10(span)));
  const metres = [5, 2, 1].map((k) => k * power).find((m) => m <= span);
  g.fillStyle = "#1d2430";
  g.fillRect(12, canvas.height - 14, metres * view.scale, 3);
  g.fillText(metres + " m", 12, canvas.height - 20);
  canvas.dataset.crumbs = String(crumbCount);
  placed.sort();
  canvas.dataset.robots = placed.join(",");
  $("map-note").textContent = crumbCount + " crumbs within " + fmt(S.windowS / 60, 0) + " min, of " +
      placed.length + " robots" + (S.team.unplaced_crumbs ? "; " + S.team.unplaced_crumbs +
      " crumbs of robots whose frame is not known yet are not drawn" : "");
}
function installMapControls() {
  const canvas = $("map");
  let drag = null;
  canvas.addEventListener("mousedown", (e) => { drag = [e.clientX, e.clientY]; });
  window.addEventListener("mouseup", () => { drag = null; });
  window.addEventListener("mousemove", (e) => {
    if (!drag || !view.scale) return;
    view.cx -= (e.clientX - drag[0]) / view.scale;
    view.cy += (e.clientY - drag[1]) / view.scale;
    view.moved = true;
    drag = [e.clientX, e.clientY];
    if (S.team) renderMap();
  });
  canvas.addEventListener("wheel", (e) => {
    e.preventDefault();
    view.scale *= e.deltaY < 0 ? 1.2 : 1 / 1.2;
    view.moved = true;
    if (S.team) renderMap();
  }, { passive: false });
  canvas.addEventListener("dblclick", () => { view.moved = false; if (S.team) renderMap(); });
}

// --- the charts ---
function placeOrder() {
  const names = [];
  for (const t of S.trips) for (const p of [t.from, t.to]) if (!names.includes(p)) names.push(p);
  return names;
}
function renderEvents() {
  const svg = $("events");
  clear(svg);
  const robots = S.team.robots.map((r) => r.name);
  // A band of at least 6 px per robot: a large team's chart grows taller.
  const top = 10, bottom = 24, left = 70, width = svg.clientWidth || 600;
  const height = Math.max(240, top + bottom + 6 * robots.length);
  svg.setAttribute("height", String(height));
  const end = Math.max(S.now, 60);
  const band = (height - top - bottom) / Math.max(robots.length, 1);
  const labelEvery = Math.ceil(12 / band);   // names 12 px apart at least
  const places = placeOrder();
  svg.appendChild(svgEl("line", { x1: left, y1: height - bottom, x2: width - 10, y2: height - bottom, class: "axis" }));
  for (let k = 0; k <= 4; k++) {
    const x = left + (width - left - 10) * k / 4;
    svg.appendChild(svgEl("text", { x: x, y: height - 8, "text-anchor": "middle" }, fmt(end * k / 4 / 60, 0) + " min"));
  }
  robots.forEach((name, i) => {
    const y0 = top + i * band;
    if (i % labelEvery === 0) svg.appendChild(svgEl("text", { x: 4, y: y0 + band / 2 + 4, fill: colourOf(name) }, name));
    svg.appendChild(svgEl("line", { x1: left, y1: y0 + band, x2: width - 10, y2: y0 + band, class: "grid" }));
  });
  // One path of dots (zero-length round-capped segments) per Place: a few elements however many trips.
  const row = new Map(robots.map((name, i) => [name, i]));
  const dots = places.map(() => []);
  let marks = 0;
  for (const t of S.trips) {
    const i = row.get(t.robot);
    if (i === undefined || t.end_s > end) continue;
    const p = places.indexOf(t.to);
    const x = left + (width - left - 10) * t.end_s / end;
    const y = top + i * band + band * (0.8 - 0.6 * p / Math.max(places.length - 1, 1));
    dots[p].push("M" + x.toFixed(1) + " " + y.toFixed(1) + "h0");
    marks++;
  }
  dots.forEach((d, p) => {
    if (d.length) svg.appendChild(svgEl("path", { d: d.join(""), stroke: PLACE_COLOURS[(p + 1) % PLACE_COLOURS.length],
                                                   "stroke-width": 5, "stroke-linecap": "round", fill: "none" }));
  });
  svg.dataset.marks = String(marks);
}
function renderPerHour() {
  const svg = $("per-hour");
  clear(svg);
  const hours = S.team.trips_per_hour;
  const width = svg.clientWidth || 400, height = 200, left = 36, bottom = 22;
  const top = Math.max(1, ...hours);
  svg.appendChild(svgEl("line", { x1: left, y1: height - bottom, x2: width - 6, y2: height - bottom, class: "axis" }));
  svg.appendChild(svgEl("text", { x: 4, y: 14 }, String(top)));
  const w = (width - left - 10) / Math.max(hours.length, 1);
  hours.forEach((n, h) => {
    const bar = (height - bottom - 20) * n / top;
    svg.appendChild(svgEl("rect", { x: left + h * w + 4, y: height - bottom - bar, width: Math.max(w - 8, 2), height: bar, fill: "#5c6bc0" }));
    svg.appendChild(svgEl("text", { x: left + h * w + w / 2, y: height - 6, "text-anchor": "middle" }, "h" + (h + 1) + ": " + n));
  });
  if (!hours.length) svg.appendChild(svgEl("text", { x: left + 10, y: 40 }, "no trip yet"));
}
function renderDrift() {
  const svg = $("drift");
  clear(svg);
  const width = svg.clientWidth || 400, height = 200, left = 44, bottom = 22, top = 10;
  let lo = -1, hi = 1;
  const end = Math.max(S.now, 60);
  const series = {};
  for (const robot in S.drift) {
    series[robot] = LOST_REPORT === null ? S.drift[robot] : between(S.drift[robot], -Infinity, end);
    for (const s of series[robot]) { lo = Math.min(lo, s[1]); hi = Math.max(hi, s[1]); }
  }
  const x = (t) => left + (width - left - 10) * t / end;
  const y = (d) => top + (height - top - bottom) * (hi - d) / (hi - lo);
  svg.appendChild(svgEl("line", { x1: left, y1: y(0), x2: width - 10, y2: y(0), class: "axis" }));
  svg.appendChild(svgEl("text", { x: 2, y: y(hi) + 10 }, fmt(hi, 1) + "°"));
  svg.appendChild(svgEl("text", { x: 2, y: y(lo) }, fmt(lo, 1) + "°"));
  svg.appendChild(svgEl("text", { x: width - 10, y: height - 6, "text-anchor": "end" }, minutes(end)));
  // A point per 4 pixels across at most: SVG lays out every point of every line at each redraw.
  const room = Math.max((width - left - 10) / 4, 1);
  for (const robot in series) {
    const all = series[robot], step = Math.ceil(all.length / room);
    const kept = step > 1 ? all.filter((s, i) => i % step === 0 || i === all.length - 1) : all;
    const pts = kept.map((s) => x(s[0]).toFixed(1) + "," + y(s[1]).toFixed(1)).join(" ");
    if (pts) svg.appendChild(svgEl("polyline", { points: pts, fill: "none", stroke: colourOf(robot), "stroke-width": 1.5 }));
  }
}
function render() {
  if (!S.team) return;
  if (LOST_REPORT === null) S.now = S.team.robot_time_s;
  renderHeader();
  renderTable();
  renderMap();
  renderEvents();
  renderPerHour();
  renderDrift();
}

// --- live, or a replay of a report ---
function connect() {
  const status = $("connection");
  const stream = new EventSource("api/stream");
  stream.addEventListener("snapshot", (e) => { takeSnapshot(JSON.parse(e.data)); status.textContent = "live"; status.className = "note"; render(); });
  stream.addEventListener("team", (e) => { S.team = JSON.parse(e.data); render(); });
  stream.addEventListener("trips", (e) => { appendTrips(JSON.parse(e.data)); render(); });
  stream.addEventListener("map", (e) => { applyMap(JSON.parse(e.data)); });
  stream.onerror = () => { status.textContent = "connection lost: retrying"; status.className = "down"; };
}
function replay() {
  const R = LOST_REPORT, slider = $("slider");
  $("replay").hidden = false;
  S.windowS = R.window_s;
  S.crumbs = R.crumbs;
  S.poses = R.poses;
  S.drift = R.drift;
  slider.max = String(R.frames.length - 1);
  slider.value = slider.max;
  const show = () => {
    S.team = R.frames[Number(slider.value)];
    S.now = S.team.robot_time_s;
    S.trips = R.trips.filter((t) => t.end_s <= S.now);
    $("slider-time").textContent = minutes(S.now);
    render();
  };
  slider.addEventListener("input", show);
  $("connection").textContent = "report: " + (R.about || "");
  show();
}
installMapControls();
window.addEventListener("resize", render);
if (LOST_REPORT === null) connect(); else if (LOST_REPORT.frames.length) replay();
