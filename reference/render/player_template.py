"""The page ``html_player`` fills in: markup, style and the player's JavaScript (no network).

Placeholders: ``__TITLE__`` (HTML-escaped), ``__WIDTH__``, ``__HEIGHT__`` (canvas size in CSS
pixels) and ``__DATA__`` (the recording as JSON, with ``</`` escaped).

The player reads the JSON, decodes the base64 arrays (little-endian float32 positions, uint8
colours) and draws frame k on the canvas the way ``raster`` does: background, paths, edges,
discs, time. Controls: play/pause (space), step back/forward (arrow keys), a time slider.
``#autoplay`` in the address starts playing on load, ``#frame=K`` shows frame K. The current
frame is mirrored in ``document.body.dataset.frame`` and ``window.player`` for tests.
"""

PAGE = r"""<!doctype html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>__TITLE__</title>
<style>
  html, body { margin: 0; padding: 0; background: #20232a; color: #e8e8e8;
               font: 14px system-ui, -apple-system, "Segoe UI", sans-serif; }
  #view { display: block; }
  #controls { display: flex; align-items: center; gap: 8px; padding: 6px 8px; width: __WIDTH__px;
              box-sizing: border-box; }
  #controls button { min-width: 3.2em; font: inherit; padding: 2px 8px; }
  #slider { flex: 1; }
  #time { font-variant-numeric: tabular-nums; min-width: 6.5em; text-align: right; }
  #about { padding: 0 8px 8px; width: __WIDTH__px; box-sizing: border-box; color: #aab; font-size: 12px; }
</style>
</head>
<body data-frame="0" data-playing="0">
<canvas id="view" width="__WIDTH__" height="__HEIGHT__" style="width: __WIDTH__px; height: __HEIGHT__px"></canvas>
<div id="controls">
  <button id="play" title="play / pause (space)">Play</button>
  <button id="back" title="one frame back (left arrow)">&#9664;</button>
  <button id="step" title="one frame forward (right arrow)">&#9654;</button>
  <input id="slider" type="range" min="0" max="0" value="0" step="1" aria-label="time">
  <span id="time">t = 0.00 s</span>
</div>
<div id="about"></div>
<script id="recording" type="application/json">__DATA__</script>
<script>
"use strict";
(function () {
  const D = JSON.parse(document.getElementById("recording").textContent);
  function bytes(b64) {
    const s = atob(b64), out = new Uint8Array(s.length);
    for (let i = 0; i < s.length; i++) out[i] = s.charCodeAt(i);
    return out;
  }
  function floats(b64) { const b = bytes(b64); return new Float32Array(b.buffer, 0, b.length >> 2); }

  const F = D.frames, N = D.particles, W = D.size[0], H = D.size[1];
  const X = floats(D.x), T = floats(D.t);
  const trailT = floats(D.trail_t), trailX = floats(D.trail_x), P = D.trail_particles.length;
  const [xmin, xmax, ymin, ymax] = D.viewport, scale = W / (xmax - xmin);
  const radius = D.radius.map(r => Math.max(r * scale, 1.0));
  const edgeWidth = D.edge_radius.map(r => Math.max(2 * r * scale, 1));
  const css = (c, i) => "rgb(" + c[3 * i] + "," + c[3 * i + 1] + "," + c[3 * i + 2] + ")";
  function keyed(keys) {  // [[frame, base64 rgb bytes], ...] -> the colours in force at each frame
    const decoded = keys.map(k => [k[0], bytes(k[1])]), at = new Array(F);
    let j = 0;
    for (let k = 0; k < F; k++) {
      while (j + 1 < decoded.length && decoded[j + 1][0] <= k) j++;
      at[k] = decoded[j][1];
    }
    return at;
  }
  const particleColor = keyed(D.particle_color), edgeColor = keyed(D.edge_color);
  const canvas = document.getElementById("view"), ctx = canvas.getContext("2d");
  const dpr = window.devicePixelRatio || 1;
  canvas.width = Math.round(W * dpr); canvas.height = Math.round(H * dpr);
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  const px = x => (x - xmin) * scale, py = y => (ymax - y) * scale;
  const playButton = document.getElementById("play"), slider = document.getElementById("slider");
  const timeLabel = document.getElementById("time");
  slider.max = String(F - 1);
  document.getElementById("about").textContent = D.description + (D.blow_up ? "  [" + D.blow_up + "]" : "");

  function lowerBound(a, v) {  // the first index whose value is >= v, in a sorted array
    let lo = 0, hi = a.length;
    while (lo < hi) { const m = (lo + hi) >> 1; if (a[m] < v) lo = m + 1; else hi = m; }
    return lo;
  }

  function draw(k) {
    const t = T[k], base = 2 * N * k;
    ctx.fillStyle = D.background; ctx.fillRect(0, 0, W, H);
    ctx.lineCap = "round"; ctx.lineJoin = "round";
    for (const path of D.paths) {
      const eps = 1e-6 * (1 + Math.abs(t));  // times are float32
      const first = lowerBound(trailT, t - path.duration - eps), last = lowerBound(trailT, t + eps);
      const i = D.trail_particles[path.column];
      ctx.beginPath(); ctx.strokeStyle = path.color; ctx.lineWidth = 1.5;
      let started = false;
      for (let s = first; s < last; s++) {
        const o = 2 * (P * s + path.column);
        if (started) ctx.lineTo(px(trailX[o]), py(trailX[o + 1]));
        else { ctx.moveTo(px(trailX[o]), py(trailX[o + 1])); started = true; }
      }
      if (started) { ctx.lineTo(px(X[base + 2 * i]), py(X[base + 2 * i + 1])); ctx.stroke(); }
    }
    ctx.lineCap = "butt";
    const ec = edgeColor[k];
    for (let e = 0; e < D.edges.length; e += 2) {
      const a = D.edges[e], b = D.edges[e + 1];
      ctx.beginPath(); ctx.strokeStyle = css(ec, e >> 1); ctx.lineWidth = edgeWidth[e >> 1];
      ctx.moveTo(px(X[base + 2 * a]), py(X[base + 2 * a + 1]));
      ctx.lineTo(px(X[base + 2 * b]), py(X[base + 2 * b + 1]));
      ctx.stroke();
    }
    const pc = particleColor[k];
    for (let i = 0; i < N; i++) {
      ctx.beginPath(); ctx.fillStyle = css(pc, i);
      ctx.arc(px(X[base + 2 * i]), py(X[base + 2 * i + 1]), radius[i], 0, 2 * Math.PI);
      ctx.fill();
    }
    ctx.fillStyle = D.readout; ctx.font = "15px system-ui, sans-serif"; ctx.textBaseline = "top";
    const label = "t = " + t.toFixed(2) + " s";
    ctx.fillText(label, 8, 6);
    timeLabel.textContent = label;
  }

  let frame = 0, playing = false, timer = null, startWall = 0, startFrame = 0;
  function show(k) {
    frame = Math.max(0, Math.min(F - 1, k | 0));
    slider.value = String(frame);
    document.body.dataset.frame = String(frame);
    draw(frame);
  }
  function tick() {
    const k = startFrame + Math.floor((performance.now() - startWall) * D.fps / 1000);
    if (k >= F - 1) { show(F - 1); pause(); return; }
    if (k !== frame) show(k);
  }
  function play() {
    if (playing) return;
    if (frame >= F - 1) show(0);
    playing = true; startWall = performance.now(); startFrame = frame;
    timer = setInterval(tick, Math.max(4, 500 / D.fps));
    playButton.textContent = "Pause"; document.body.dataset.playing = "1";
  }
  function pause() {
    playing = false; if (timer !== null) clearInterval(timer); timer = null;
    playButton.textContent = "Play"; document.body.dataset.playing = "0";
  }
  function step(d) { pause(); show(frame + d); }
  playButton.addEventListener("click", () => (playing ? pause() : play()));
  document.getElementById("back").addEventListener("click", () => step(-1));
  document.getElementById("step").addEventListener("click", () => step(1));
  slider.addEventListener("input", () => {
    const wasPlaying = playing;
    pause(); show(+slider.value);
    if (wasPlaying) play();
  });
  document.addEventListener("keydown", ev => {
    if (ev.target === slider) return;
    if (ev.key === " ") { ev.preventDefault(); playing ? pause() : play(); }
    else if (ev.key === "ArrowRight") step(1);
    else if (ev.key === "ArrowLeft") step(-1);
  });
  window.player = { get frame() { return frame; }, get playing() { return playing; }, frames: F,
                    play, pause, step, show };
  const hash = location.hash.replace(/^#/, "");
  const start = /(?:^|&)frame=(\d+)/.exec(hash);
  show(start ? +start[1] : 0);
  if (/(?:^|&)autoplay(?:&|$)/.test(hash)) play();
})();
</script>
</body>
</html>
"""
