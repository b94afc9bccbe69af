// The report's page (report.hpp): one HTML file with its styles and script inline, so that it
// opens from disk with no network. The script draws everything from the run's data object: a
// time slider moves the frame, the plan tree and the marks on the timeline and the resource
// chart together (index.html#t=TICK opens at that tick). When drawn, the body carries counts for
// tests (data-timeline, data-plan-nodes, data-frames), the frame's width once its image has loaded
// (data-frame-width) and, once the browser has decoded the run's video, its size and length
// (data-video: "640x480 40.0 s").
#include "tools/report/report.hpp"

namespace osm::report {

const char* const kReportPage = R"html(<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>OSM run report</title>
<style>
body { font: 13px/1.4 system-ui, sans-serif; margin: 16px; color: #222; background: #fafafa; }
h1 { font-size: 18px; margin: 0 0 4px; } h2 { font-size: 14px; margin: 14px 0 6px; }
.row { display: flex; gap: 16px; align-items: flex-start; }
.panel { background: #fff; border: 1px solid #ddd; border-radius: 4px; padding: 8px; }
#frame { width: 640px; height: 480px; image-rendering: pixelated; background: #333; }
#slider { width: 100%; }
#timeline { list-style: none; padding: 0; margin: 0; max-height: 480px; overflow-y: auto; width: 420px; }
#timeline li { padding: 2px 4px; cursor: pointer; border-left: 3px solid #ccc; margin-bottom: 1px; }
#timeline li.future { color: #aaa; }
#timeline li.event { border-color: #2a7; } #timeline li.said { border-color: #27c; }
#timeline li.plan { border-color: #a5c; } #timeline li.failure { border-color: #d33; }
#timeline li.outcome { border-color: #3a3; } #timeline li.schema { border-color: #bb4; }
.plan-tree, .plan-tree ul { list-style: none; padding-left: 16px; margin: 0; }
.plan-tree { padding-left: 0; }
.kind { font-size: 10px; color: #fff; border-radius: 3px; padding: 0 4px; margin-right: 4px; }
.k-condition { background: #a5c; } .k-plan_fragment { background: #27c; } .k-action { background: #d71; }
.k-sensory { background: #2a7; } .k-reaction_control { background: #777; } .k-root { background: #333; }
table { border-collapse: collapse; } td, th { border: 1px solid #ddd; padding: 2px 6px; text-align: left; vertical-align: top; }
tr.future td { color: #bbb; } .met { color: #3a3; } .failed { color: #d33; font-weight: bold; }
.mono { font-family: ui-monospace, monospace; font-size: 12px; }
details { margin-bottom: 6px; } summary { cursor: pointer; }
</style>
</head>
<body>
<h1 id="title"></h1>
<div id="summary"></div>
<div class="panel"><input type="range" id="slider" min="0" value="0"> <span id="now"></span></div>
<div class="row">
  <div class="panel"><h2>Camera view with the belief context</h2><img id="frame" alt="camera frame with overlay">
    <h2>The run as a video</h2><video id="video" controls muted preload="auto" width="640"></video></div>
  <div class="panel"><h2>Timeline</h2><ol id="timeline"></ol></div>
</div>
<div class="row">
  <div class="panel" style="min-width: 420px"><h2>Plan hierarchy <span id="plan-at"></span></h2><div id="plan"></div></div>
  <div class="panel"><h2>Motivations</h2><table id="motivations"></table></div>
</div>
<div class="panel"><h2>Resource holders</h2><svg id="resources" width="1100" height="10"></svg></div>
<div class="panel"><h2>Expectations</h2><table id="expectations"></table></div>
<div class="panel"><h2>Object schemas: interaction histories</h2><div id="histories"></div></div>
<script>
const DATA = /*DATA*/;
const TICK = 0.01;
const $ = (id) => document.getElementById(id);
const esc = (s) => String(s).replace(/[&<>"]/g, (c) => ({'&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;'})[c]);
const secs = (t) => (t * TICK).toFixed(2) + ' s';
const cls = (pid) => (DATA.processes[pid] || ['?'])[0];
function latest(list, t) {  // the last item whose tick is at or before t
  let found = null;
  for (const item of list) { if (item[0] <= t) found = item; else break; }
  return found;
}
function drawPlan(t) {
  const snap = latest(DATA.snapshots, t);
  const nodes = snap ? snap[1] : [];
  $('plan-at').textContent = snap ? '(as of ' + secs(snap[0]) + ')' : '';
  let i = 0;
  const render = (depth) => {  // the nodes come depth first: a node's children follow it
    let out = '';
    while (i < nodes.length && nodes[i][0] === depth) {
      const [d, pid, name, kind, bind] = nodes[i++];
      const root = DATA.roots.find((r) => r[0] === pid);
      const badge = root ? '<span class="kind k-root">' + esc(root[1]) + ' ' + root[2] + '</span>' : '';
      const children = i < nodes.length && nodes[i][0] > depth ? '<ul>' + render(depth + 1) + '</ul>' : '';
      out += '<li>' + badge + '<span class="kind k-' + kind + '">' + esc(kind.replace('_', ' ')) + '</span>' +
             esc(name) + '(' + bind.join(', ') + ') <span class="mono">#' + pid + '</span>' + children + '</li>';
    }
    return out;
  };
  const html = '<ul class="plan-tree">' + render(0) + '</ul>';
  $('plan').innerHTML = nodes.length ? html : '<i>no plan</i>';
  document.body.dataset.planNodes = nodes.length;
}
function drawResources(t) {
  const names = [...new Set(DATA.resources.map((r) => r[0]))].sort();
  const width = 1100, left = 60, row = 22, end = Math.max(DATA.end, 1);
  const x = (tick) => left + (width - left - 10) * tick / end;
  let svg = '';
  names.forEach((name, i) => {
    svg += '<text x="0" y="' + (i * row + 15) + '">' + esc(name) + '</text>';
    for (const [res, pid, from, to] of DATA.resources.filter((r) => r[0] === name)) {
      const hue = (pid * 47) % 360;
      svg += '<rect x="' + x(from) + '" y="' + (i * row + 3) + '" width="' + Math.max(1, x(to) - x(from)) +
             '" height="' + (row - 6) + '" fill="hsl(' + hue + ',55%,60%)"><title>' + esc(cls(pid)) + ' #' + pid +
             ': ' + secs(from) + ' to ' + secs(to) + '</title></rect>';
      if (x(to) - x(from) > 60) svg += '<text x="' + (x(from) + 3) + '" y="' + (i * row + 15) + '" font-size="10">' + esc(cls(pid)) + '</text>';
    }
  });
  svg += '<line x1="' + x(t) + '" x2="' + x(t) + '" y1="0" y2="' + names.length * row + '" stroke="#d33"/>';
  const el = $('resources');
  el.setAttribute('height', names.length * row + 4);
  el.innerHTML = svg;
}
function show(t) {
  $('slider').value = t;
  $('now').textContent = secs(t);
  const frame = latest(DATA.frames, t);
  if (frame && $('frame').getAttribute('src') !== frame[1]) $('frame').setAttribute('src', frame[1]);
  if (DATA.video && Math.abs($('video').currentTime - t * TICK) > 0.2) $('video').currentTime = t * TICK;
  drawPlan(t);
  drawResources(t);
  document.querySelectorAll('#timeline li').forEach((li) => li.classList.toggle('future', +li.dataset.t > t));
  document.querySelectorAll('tr[data-t]').forEach((tr) => tr.classList.toggle('future', +tr.dataset.t > t));
}
function init() {
  const met = DATA.expectations.filter((x) => x[2]).length;
  $('title').textContent = DATA.name + ' (seed ' + DATA.seed + ')';
  $('summary').innerHTML = met + ' of ' + DATA.expectations.length + ' expectations met; ' +
      DATA.duration + ' s simulated; trace hash <span class="mono">' + DATA.hash + '</span>';
  $('slider').max = DATA.end;
  $('slider').addEventListener('input', (e) => show(+e.target.value));
  $('timeline').innerHTML = DATA.timeline.map(([t, kind, text]) =>
      '<li class="' + kind + '" data-t="' + t + '"><span class="mono">' + secs(t) + '</span> ' + esc(text) + '</li>').join('');
  $('timeline').addEventListener('click', (e) => { const li = e.target.closest('li'); if (li) show(+li.dataset.t); });
  $('motivations').innerHTML = '<tr><th>motivation</th><th>supports</th><th>score</th><th>from</th><th>to</th></tr>' +
      DATA.roots.map(([pid, m, score, from, to]) => '<tr data-t="' + from + '"><td>' + esc(m) + '</td><td>' + esc(cls(pid)) +
      ' #' + pid + '</td><td>' + score + '</td><td>' + secs(from) + '</td><td>' + (to < 0 ? 'the end' : secs(to)) + '</td></tr>').join('');
  $('expectations').innerHTML = '<tr><th>line</th><th>expectation</th><th>result</th><th>observed</th></tr>' +
      DATA.expectations.map(([line, text, ok, seen]) => '<tr><td>' + line + '</td><td class="mono">' + esc(text) +
      '</td><td class="' + (ok ? 'met">met' : 'failed">FAILED') + '</td><td>' + esc(seen) + '</td></tr>').join('');
  $('histories').innerHTML = DATA.schemas.map(([id, label, created, deleted, fields, outcomes]) => {
    let rows = '';
    for (const [field, entries] of Object.entries(fields)) {
      for (const [t, value, src] of entries) {
        const shown = Array.isArray(value) ? '[' + value.map((v) => +v.toFixed(3)).join(', ') + ']' : String(value);
        rows += '<tr data-t="' + t + '"><td>' + esc(field) + '</td><td>' + secs(t) + '</td><td class="mono">' + esc(shown) +
                '</td><td>' + esc(cls(src)) + ' #' + src + '</td></tr>';
      }
    }
    for (const [t, name, ok, reason] of outcomes) {
      rows += '<tr data-t="' + t + '"><td>outcome</td><td>' + secs(t) + '</td><td class="' + (ok ? 'met">' + esc(name) + ' succeeded' :
              'failed">' + esc(name) + ' failed: ' + esc(reason)) + '</td><td></td></tr>';
    }
    return '<details><summary>object schema #' + id + ' — ' + secs(created) + ' to ' + (deleted < 0 ? 'the end' : secs(deleted)) +
           '</summary><table><tr><th>field</th><th>at</th><th>value</th><th>written by</th></tr>' + rows + '</table></details>';
  }).join('');
  $('frame').addEventListener('load', () => { document.body.dataset.frameWidth = $('frame').naturalWidth; });
  if (DATA.video) {
    const v = $('video');
    v.addEventListener('loadeddata', () => { document.body.dataset.video = v.videoWidth + 'x' + v.videoHeight + ' ' + v.duration.toFixed(1) + ' s'; });
    v.addEventListener('error', () => { document.body.dataset.videoError = String(v.error && v.error.code); });
    v.src = DATA.video;
  }
  document.body.dataset.timeline = DATA.timeline.length;
  document.body.dataset.frames = DATA.frames.length;
  // Start at the tick the address names (index.html#t=700), else where the plan hierarchy is
  // largest.
  let best = DATA.snapshots[0] || [DATA.end, []];
  for (const s of DATA.snapshots) if (s[1].length > best[1].length) best = s;
  const asked = /t=(\d+)/.exec(location.hash);
  show(asked ? +asked[1] : best[0]);
}
init();
</script>
</body>
</html>
)html";

}  // namespace osm::report
