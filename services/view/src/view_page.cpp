#include "view/view_page.hpp"

#include <string_view>

namespace gridgaze::view {

namespace {

// Pixels per metre 80: a 5 cm cell is 4 pixels, as grid::kDefaultPixelsPerCell draws the PNGs.
// Field lines are pure cyan, a colour neither map scale (grey, inferno) contains, so that the
// browser test finds them by colour.
constexpr std::string_view kPage = R"gg(<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>gridgaze-view team @TEAM@</title>
<style>
body { margin: 0; font: 13px/1.35 sans-serif; background: #1d1f21; color: #ddd; }
header { height: 28px; padding: 6px 8px 0 8px; background: #2b2e31; white-space: nowrap; }
header b { color: #fff; }
section.robot { margin: 6px 8px 0 8px; }
section.robot h2 { font-size: 14px; margin: 0 0 3px 0; height: 18px; }
.maps { display: flex; gap: 8px; }
figure { margin: 0; }
canvas.map { display: block; background: #444; }
figcaption { height: 16px; font-size: 12px; color: #bbb; }
.info { font-size: 12px; color: #bbb; height: 16px; white-space: nowrap; overflow: hidden; }
#legend { margin: 6px 8px; display: flex; gap: 24px; align-items: center; font-size: 12px; }
#legend canvas { vertical-align: middle; border: 1px solid #888; }
.key { display: inline-block; width: 10px; height: 10px; margin: 0 3px 0 10px; }
table { border-collapse: collapse; margin: 4px 8px; font-size: 12px; }
td, th { border: 1px solid #555; padding: 1px 6px; text-align: right; }
td.l, th.l { text-align: left; }
#notes { margin: 4px 8px; font-size: 12px; color: #aaa; }
</style></head><body>
<header><b>gridgaze-view</b> · team @TEAM@ · <span id="conn">connecting</span> ·
updates <span id="update-rate">0</span>/s (every @PERIOD@ ms; <span id="events">0</span> events) ·
world time <span id="sim-time">-</span> s · view rejected <span id="view-rejected">0</span></header>
<div id="robots"></div>
<div id="legend">
 <span>occupancy <canvas id="bar-occ" width="160" height="12"></canvas> free 0 · 0.5 unknown · 1 occupied</span>
 <span>entropy <canvas id="bar-ent" width="160" height="12"></canvas> 0 · <span id="ent-max">1.5</span> bits and more</span>
 <span><span class="key" style="background:#ff2020"></span>pose, field of view
  <span class="key" style="background:#ff8c00"></span>own ball (ring: gaze's ball, dashed: team ball)
  <span class="key" style="background:#3070ff"></span>teammate
  <span class="key" style="background:#ff00ff"></span>opponent
  <span class="key" style="background:#00ff00"></span>gaze target, candidates
  <span class="key" style="background:#00ffff"></span>field lines</span>
</div>
<table id="services"><thead><tr><th>robot</th><th class="l">service</th><th>rate Hz</th>
<th>cycles</th><th>cycle min / median / max ms</th><th>latency median / p99 ms</th>
<th>received</th><th>rejected</th><th class="l">rejections</th><th class="l">stats</th></tr></thead>
<tbody id="services-body"></tbody></table>
<p id="notes">Ground truth: gridgaze-world publishes no ground truth topic, so the view has no
truth overlay. Read-only: the view publishes nothing and takes no input that reaches the team.</p>
<script>
"use strict";
const FIELD = @FIELD@;
const PPM = 80;
const ENT_MAX = 1.5;
const W = Math.round(FIELD.carpet.size[0] * PPM), H = Math.round(FIELD.carpet.size[1] * PPM);
const robots = new Map();   // robot -> {occ, ent, maps: {occupancy, entropy}, data}
const eventTimes = [];
let events = 0;

const INFERNO = [[0,0,4],[40,11,84],[101,21,110],[159,42,99],[212,72,66],[245,125,21],
                 [250,193,39],[252,255,164]];
function inferno(t) {
  t = Math.min(1, Math.max(0, t)) * (INFERNO.length - 1);
  const i = Math.min(INFERNO.length - 2, Math.floor(t)), f = t - i;
  const a = INFERNO[i], b = INFERNO[i + 1];
  return [a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]), a[2] + f * (b[2] - a[2])];
}
function px(x) { return (x - FIELD.carpet.origin[0]) * PPM; }
function py(y) { return H - (y - FIELD.carpet.origin[1]) * PPM; }

function robotEntry(r) {
  let e = robots.get(r);
  if (e) return e;
  const s = document.createElement("section");
  s.className = "robot"; s.id = "robot-" + r;
  s.innerHTML = `<h2>robot ${r}</h2><div class="maps">
   <figure><canvas class="map" id="occ-${r}" width="${W}" height="${H}"></canvas>
   <figcaption id="occ-${r}-cap">OccupancyGridMap</figcaption></figure>
   <figure><canvas class="map" id="ent-${r}" width="${W}" height="${H}"></canvas>
   <figcaption id="ent-${r}-cap">EntropyGridMap</figcaption></figure></div>
   <div class="info" id="info-${r}"></div>`;
  const list = document.getElementById("robots");
  const after = [...robots.keys()].filter(k => k > r).sort((a, b) => a - b)[0];
  list.insertBefore(s, after === undefined ? null : document.getElementById("robot-" + after));
  e = {occ: document.getElementById("occ-" + r), ent: document.getElementById("ent-" + r),
       maps: {}, data: {robot: r, objects: []}};
  robots.set(r, e);
  return e;
}

function decodeMap(m) {
  const bytes = atob(m.cells);
  const off = document.createElement("canvas");
  off.width = m.width; off.height = m.height;
  const ctx = off.getContext("2d");
  const img = ctx.createImageData(m.width, m.height);
  for (let y = 0; y < m.height; ++y) {
    for (let x = 0; x < m.width; ++x) {
      const v = bytes.charCodeAt(y * m.width + x) / 255;
      const o = ((m.height - 1 - y) * m.width + x) * 4;
      let c;
      if (m.kind === "entropy") c = inferno(v * m.scale / ENT_MAX);
      else { const g = 255 * (1 - v); c = [g, g, g]; }
      img.data[o] = c[0]; img.data[o + 1] = c[1]; img.data[o + 2] = c[2]; img.data[o + 3] = 255;
    }
  }
  ctx.putImageData(img, 0, 0);
  return {canvas: off, meta: m};
}

function circle(ctx, x, y, radius, stroke, fill, width, dash) {
  ctx.beginPath(); ctx.arc(px(x), py(y), Math.max(2, radius * PPM), 0, 2 * Math.PI);
  if (fill) { ctx.fillStyle = fill; ctx.fill(); }
  if (stroke) { ctx.setLineDash(dash || []); ctx.strokeStyle = stroke; ctx.lineWidth = width || 1.5;
                ctx.stroke(); ctx.setLineDash([]); }
}

function drawCanvas(canvas, map, d) {
  const ctx = canvas.getContext("2d");
  ctx.fillStyle = "#444"; ctx.fillRect(0, 0, W, H);
  if (map) {
    const m = map.meta, s = m.resolution * PPM;
    ctx.save(); ctx.imageSmoothingEnabled = false;
    ctx.translate(px(m.origin[0]), py(m.origin[1])); ctx.rotate(-m.origin[2]);
    ctx.drawImage(map.canvas, 0, -m.height * s, m.width * s, m.height * s);
    ctx.restore();
  }
  // The goals, then the field lines over them (a goal's mouth is on its goal line).
  ctx.strokeStyle = "#e0c000"; ctx.lineWidth = 1;
  for (const g of FIELD.goals) {
    ctx.strokeRect(px(g.centre[0] - g.size[0] / 2), py(g.centre[1] + g.size[1] / 2),
                   g.size[0] * PPM, g.size[1] * PPM);
  }
  ctx.strokeStyle = "#00ffff"; ctx.lineWidth = 2;
  ctx.beginPath();
  for (const l of FIELD.lines) { ctx.moveTo(px(l[0]), py(l[1])); ctx.lineTo(px(l[2]), py(l[3])); }
  ctx.stroke();
  for (const c of FIELD.circles) {
    ctx.beginPath(); ctx.arc(px(c[0]), py(c[1]), c[2] * PPM, 0, 2 * Math.PI); ctx.stroke();
  }
  for (const l of FIELD.landmarks) if (l.pole) circle(ctx, l.at[0], l.at[1], FIELD.poleRadius, "#fff");
  if (d.fov) {
    ctx.beginPath(); ctx.moveTo(px(d.fov[0][0]), py(d.fov[0][1]));
    for (const c of d.fov.slice(1)) ctx.lineTo(px(c[0]), py(c[1]));
    ctx.closePath(); ctx.strokeStyle = "#ff3030"; ctx.lineWidth = 1.5; ctx.stroke();
  }
  for (const o of d.objects || []) {
    circle(ctx, o.x, o.y, Math.max(0.1, o.size / 2), o.opponent ? "#ff00ff" : "#3070ff", null, 2);
  }
  if (d.gaze) {
    d.gaze.candidates.forEach((c, i) => {
      circle(ctx, c[0], c[1], 0.03 + 0.05 * Math.min(1, c[3]), "#00c000", null, 1.5);
    });
    const tx = px(d.gaze.target[0]), ty = py(d.gaze.target[1]);
    ctx.strokeStyle = "#00ff00"; ctx.lineWidth = 3; ctx.beginPath();
    ctx.moveTo(tx - 8, ty - 8); ctx.lineTo(tx + 8, ty + 8); ctx.moveTo(tx - 8, ty + 8);
    ctx.lineTo(tx + 8, ty - 8); ctx.stroke();
  }
  if (d.gazeBall) circle(ctx, d.gazeBall.x, d.gazeBall.y, 0.09, "#ff8c00", null, 2,
                         d.gazeBall.team ? [4, 3] : []);
  if (d.ball) circle(ctx, d.ball.x, d.ball.y, 0.05, null, "#ff8c00");
  if (d.pose) {
    const p = d.pose;
    circle(ctx, p.x, p.y, 0.2, "#ff2020", "rgba(255,32,32,0.25)", 2);
    ctx.beginPath(); ctx.moveTo(px(p.x), py(p.y));
    ctx.lineTo(px(p.x + 0.3 * Math.cos(p.theta)), py(p.y + 0.3 * Math.sin(p.theta)));
    ctx.strokeStyle = "#ff2020"; ctx.lineWidth = 2; ctx.stroke();
  }
  // Scale: 1 m in the bottom-left corner.
  ctx.fillStyle = "#000"; ctx.fillRect(8, H - 14, PPM + 4, 8);
  ctx.fillStyle = "#fff"; ctx.fillRect(10, H - 12, PPM, 4);
  ctx.font = "12px sans-serif"; ctx.lineWidth = 3; ctx.strokeStyle = "#000";
  ctx.strokeText("1 m", 16 + PPM, H - 6); ctx.fillText("1 m", 16 + PPM, H - 6);
  const rect = canvas.getBoundingClientRect();
  canvas.dataset.rect = [rect.left + scrollX, rect.top + scrollY, rect.width, rect.height]
                            .map(Math.round).join(",");
}

function fmt(v, digits) { return v === null || v === undefined ? "-" : v.toFixed(digits); }

function renderRobot(e) {
  const d = e.data;
  drawCanvas(e.occ, e.maps.occupancy, d);
  drawCanvas(e.ent, e.maps.entropy, d);
  for (const [kind, id] of [["occupancy", "occ"], ["entropy", "ent"]]) {
    const m = e.maps[kind];
    document.getElementById(`${id}-${d.robot}-cap`).textContent =
        (kind === "occupancy" ? "OccupancyGridMap" : "EntropyGridMap") +
        (m ? ` · ${m.meta.width}×${m.meta.height} cells of ${m.meta.resolution * 100} cm · t = ${fmt(m.meta.time, 1)} s`
           : " · none yet");
  }
  let info = "";
  if (d.pose) info += `pose (${fmt(d.pose.x, 2)}, ${fmt(d.pose.y, 2)}) m ${fmt(d.pose.theta * 180 / Math.PI, 0)}° · reliability ${fmt(d.pose.reliability, 2)}${d.pose.fallen ? " · FALLEN" : ""}`;
  if (d.ball) info += ` · ball (${fmt(d.ball.x, 2)}, ${fmt(d.ball.y, 2)}) validity ${fmt(d.ball.validity, 2)}`;
  if (d.gazeBall && d.gazeBall.team) info += ` · team ball (${fmt(d.gazeBall.x, 2)}, ${fmt(d.gazeBall.y, 2)})`;
  if (d.gaze) {
    info += ` · ${d.gaze.behavior} → (${fmt(d.gaze.target[0], 2)}, ${fmt(d.gaze.target[1], 2)})`;
    info += " · candidates " + d.gaze.candidates.slice(0, 3).map(c =>
        `(${fmt(c[0], 1)}, ${fmt(c[1], 1)}) ${fmt(c[4], 2)} b`).join(", ");
  }
  document.getElementById("info-" + d.robot).textContent = info;
}

function renderServices(services) {
  const body = document.getElementById("services-body");
  const rows = [];
  for (const s of services) {
    const id = `svc-${s.robot}-${s.service}`;
    const lat = s.stats.latency_us_median !== undefined
        ? `${fmt(s.stats.latency_us_median / 1000, 1)} / ${fmt(s.stats.latency_us_p99 / 1000, 1)}` : "-";
    const rej = Object.entries(s.rejections).map(([k, v]) => `${k}: ${v}`).join(", ");
    const stats = Object.entries(s.stats).filter(([k]) => !k.startsWith("latency_us"))
        .map(([k, v]) => `${k}: ${v}`).join(", ");
    rows.push(`<tr id="${id}"><td>${s.robot}</td><td class="l">${s.service}</td>
      <td id="${id}-rate">${fmt(s.rate, 1)}</td><td id="${id}-cycles">${s.cycles}</td>
      <td id="${id}-cycle">${fmt(s.cycleMs[0], 2)} / <span id="${id}-median">${fmt(s.cycleMs[1], 2)}</span> / ${fmt(s.cycleMs[2], 2)}</td>
      <td id="${id}-latency">${lat}</td><td id="${id}-received">${s.received}</td>
      <td id="${id}-rejected">${s.rejected}</td><td class="l">${rej}</td>
      <td class="l" style="max-width:380px;overflow:hidden;white-space:nowrap">${stats}</td></tr>`);
  }
  body.innerHTML = rows.join("");
}

function onEvent(msg) {
  const state = JSON.parse(msg.data);
  const now = performance.now();
  eventTimes.push(now); ++events;
  while (eventTimes.length && eventTimes[0] < now - 2000) eventTimes.shift();
  // Events per second over the last 2 s: intervals between the first and the last of them.
  const span = now - eventTimes[0];
  document.getElementById("update-rate").textContent =
      (span > 0 ? (eventTimes.length - 1) * 1000 / span : 0).toFixed(1);
  document.getElementById("events").textContent = events;
  document.getElementById("view-rejected").textContent = state.rejected;
  if (state.time !== null) document.getElementById("sim-time").textContent = state.time.toFixed(1);
  for (const m of state.maps) robotEntry(m.robot).maps[m.kind] = decodeMap(m);
  for (const d of state.robots) robotEntry(d.robot).data = d;
  for (const e of robots.values()) renderRobot(e);
  renderServices(state.services);
}

function bars() {
  for (const [id, f] of [["bar-occ", t => { const g = 255 * (1 - t); return [g, g, g]; }],
                         ["bar-ent", inferno]]) {
    const c = document.getElementById(id), ctx = c.getContext("2d");
    for (let x = 0; x < c.width; ++x) {
      const v = f(x / (c.width - 1));
      ctx.fillStyle = `rgb(${v[0]},${v[1]},${v[2]})`; ctx.fillRect(x, 0, 1, c.height);
    }
  }
  document.getElementById("ent-max").textContent = ENT_MAX;
}

bars();
const source = new EventSource("events");
source.onopen = () => { document.getElementById("conn").textContent = "live"; };
source.onerror = () => { document.getElementById("conn").textContent = "reconnecting"; };
source.onmessage = onEvent;
</script>@SETTLE@</body></html>
)gg";

std::string replaceAll(std::string text, std::string_view from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at)) {
    text.replace(at, from.size(), to);
    at += to.size();
  }
  return text;
}

}  // namespace

std::string pageHtml(int team, const std::string& fieldJson, int updatePeriodMs, int settleEvents) {
  std::string page = replaceAll(std::string(kPage), "@TEAM@", std::to_string(team));
  // A parser-blocking script after the one that opened the event stream: the document's load
  // event, which a headless browser's --screenshot and --dump-dom wait for, then comes after the
  // server has streamed that many events.
  page = replaceAll(
      std::move(page), "@SETTLE@",
      settleEvents > 0
          ? "<script src=\"settle?events=" + std::to_string(settleEvents) + "\"></script>"
          : std::string());
  page = replaceAll(std::move(page), "@PERIOD@", std::to_string(updatePeriodMs));
  return replaceAll(std::move(page), "@FIELD@", fieldJson);
}

}  // namespace gridgaze::view
