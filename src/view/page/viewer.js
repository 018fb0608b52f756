// crater view: the page. Every picture is drawn by the server (GET /api/frame) at the
// canvas's size in device pixels, for the world window the page asks; the page only draws
// the projectile's path, the picked disk's ring, the colour bar and the plots on top.
'use strict';

const $ = (id) => document.getElementById(id);

const state = {
  run: null,          // GET /api/run
  count: 0,           // stored states
  index: 0,           // the state shown
  window: null,       // [x0, y0, x1, y1] in m; null: the whole box
  view: null,         // {cx, cy, ppm, width, height} of the picture on screen
  time: 0,            // its simulated time [s]
  bitmap: null,       // the last picture, redrawn shifted while a drag waits for the next
  shift: [0, 0],      // that shift [device px]
  playing: false,
  follow: true,       // live: keep showing the newest state
  trajectory: null,   // GET /api/trajectory
  picked: null,       // GET /api/pick answer
  colours: null,      // 256 "#rrggbb" of the colour map
  frames: 0,          // pictures shown so far (the browser test waits on it)
};

function setStatus(text, error = false) {
  const el = $('status');
  el.textContent = text;
  el.className = error ? 'readout error' : 'readout';
}

async function getJson(url, options) {
  const res = await fetch(url, options);
  if (!res.ok) throw new Error(`${res.status}: ${(await res.text()).trim()}`);
  return res.json();
}

function fmt(v, digits = 4) {
  if (v === null || v === undefined || !Number.isFinite(v)) return '-';
  return Number(v).toPrecision(digits);
}

// ---- the picture ---------------------------------------------------------------------

function canvasSize() {
  const stage = $('stage');
  const ratio = window.devicePixelRatio || 1;
  const limit = state.run ? state.run.max_frame_side : 4096;
  return [Math.max(16, Math.min(limit, Math.round(stage.clientWidth * ratio))),
          Math.max(16, Math.min(limit, Math.round(stage.clientHeight * ratio)))];
}

function frameQuery(width, height) {
  const q = new URLSearchParams({
    state: state.index, width, height,
    colour: $('colour').value, colormap: $('colormap').value,
    chains: $('chains').checked ? 1 : 0,
  });
  if (!$('range-auto').checked) q.set('range', `${$('range-lo').value},${$('range-hi').value}`);
  if (state.window) q.set('window', state.window.map((v) => v.toPrecision(10)).join(','));
  return q;
}

let inFlight = false;
let wanted = false;

// Asks for a new picture; requests made while one is in flight fold into one.
function requestFrame() {
  wanted = true;
  if (!inFlight) drawLoop();
}

async function drawLoop() {
  inFlight = true;
  while (wanted) {
    wanted = false;
    if (state.count === 0) break;
    const [width, height] = canvasSize();
    const started = performance.now();
    try {
      const res = await fetch(`/api/frame?${frameQuery(width, height)}`);
      if (!res.ok) throw new Error(`${res.status}: ${(await res.text()).trim()}`);
      const [cx, cy, ppm] = res.headers.get('X-Crater-View').split(',').map(Number);
      const range = res.headers.get('X-Crater-Range').split(',').map(Number);
      const bitmap = await createImageBitmap(await res.blob());
      state.bitmap = bitmap;
      state.shift = [0, 0];
      state.view = { cx, cy, ppm, width, height };
      state.time = Number(res.headers.get('X-Crater-Time'));
      drawPicture();
      drawColourBar(range, res.headers.get('X-Crater-Label'));
      $('time').textContent = `t = ${(state.time * 1e3).toFixed(3)} ms  (${state.index + 1}/${state.count})`;
      state.frames += 1;
      const canvas = $('view');
      canvas.dataset.frames = String(state.frames);
      canvas.dataset.state = String(state.index);
      setStatus(`frame ${width}x${height} in ${Math.round(performance.now() - started)} ms`);
      drawOverlay();
      drawPlots();
    } catch (error) {
      setStatus(String(error.message || error), true);
    }
  }
  inFlight = false;
  if (state.playing) schedulePlay();
}

function drawPicture() {
  const canvas = $('view');
  if (!state.bitmap) return;
  if (canvas.width !== state.bitmap.width || canvas.height !== state.bitmap.height) {
    canvas.width = state.bitmap.width;
    canvas.height = state.bitmap.height;
  }
  const ctx = canvas.getContext('2d');
  ctx.fillStyle = '#fff';
  ctx.fillRect(0, 0, canvas.width, canvas.height);
  ctx.drawImage(state.bitmap, state.shift[0], state.shift[1]);
}

// World [m] to picture pixels [device px] and back, for the view on screen.
function toPixel(x, y) {
  const v = state.view;
  return [v.width / 2 + (x - v.cx) * v.ppm + state.shift[0],
          v.height / 2 - (y - v.cy) * v.ppm + state.shift[1]];
}
function toWorld(px, py) {
  const v = state.view;
  return [v.cx + (px - v.width / 2) / v.ppm, v.cy - (py - v.height / 2) / v.ppm];
}
function currentWindow() {
  const v = state.view;
  const hw = v.width / 2 / v.ppm, hh = v.height / 2 / v.ppm;
  return [v.cx - hw, v.cy - hh, v.cx + hw, v.cy + hh];
}

function drawOverlay() {
  const canvas = $('overlay');
  const [width, height] = state.view ? [state.view.width, state.view.height] : canvasSize();
  canvas.width = width;
  canvas.height = height;
  const ctx = canvas.getContext('2d');
  ctx.clearRect(0, 0, width, height);
  if (!state.view) return;
  const t = state.trajectory;
  if ($('show-trajectory').checked && t && t.t.length > 1) {
    ctx.lineWidth = Math.max(1.5, (window.devicePixelRatio || 1) * 1.5);
    for (const past of [false, true]) {
      ctx.beginPath();
      ctx.strokeStyle = past ? 'rgba(220, 30, 30, 0.95)' : 'rgba(220, 30, 30, 0.3)';
      let started = false;
      for (let k = 0; k < t.t.length; ++k) {
        if (past && t.t[k] > state.time + 1e-12) break;
        const [px, py] = toPixel(t.x[k], t.y[k]);
        if (started) ctx.lineTo(px, py); else ctx.moveTo(px, py);
        started = true;
      }
      ctx.stroke();
    }
  }
  if (state.picked && state.picked.found) {
    const p = state.picked;
    const [px, py] = toPixel(p.x, p.y);
    ctx.beginPath();
    ctx.strokeStyle = '#ff00ff';
    ctx.lineWidth = 2 * (window.devicePixelRatio || 1);
    ctx.arc(px, py, Math.max(4, p.radius * state.view.ppm + 2), 0, 2 * Math.PI);
    ctx.stroke();
  }
}

function drawColourBar(range, label) {
  const canvas = $('colourbar');
  const ctx = canvas.getContext('2d');
  ctx.clearRect(0, 0, canvas.width, canvas.height);
  $('colour-label').textContent = label || 'colour';
  if (!state.colours) return;
  const w = canvas.width, bar = 16;
  for (let i = 0; i < w; ++i) {
    ctx.fillStyle = state.colours[Math.min(255, Math.floor((i / w) * 256))];
    ctx.fillRect(i, 0, 1, bar);
  }
  ctx.fillStyle = '#222';
  ctx.font = '12px system-ui, sans-serif';
  ctx.textBaseline = 'top';
  ctx.textAlign = 'left';
  ctx.fillText(fmt(range[0], 3), 0, bar + 3);
  ctx.textAlign = 'right';
  ctx.fillText(fmt(range[1], 3), w, bar + 3);
  if ($('range-auto').checked) {
    $('range-lo').value = fmt(range[0], 4);
    $('range-hi').value = fmt(range[1], 4);
  }
}

async function loadColours() {
  state.colours = await getJson(`/api/colormap?name=${$('colormap').value}`);
}

// ---- plots of the projectile against time ---------------------------------------------

function drawPlots() {
  const canvas = $('plots');
  const ctx = canvas.getContext('2d');
  ctx.clearRect(0, 0, canvas.width, canvas.height);
  const t = state.trajectory;
  if (!t || t.t.length < 2) {
    ctx.fillStyle = '#777';
    ctx.fillText('no projectile trajectory', 10, 20);
    return;
  }
  const ms = t.t.map((v) => v * 1e3);
  const panels = [
    { title: 'depth [mm]', series: t.depth.length ? [[t.depth.map((v) => v * 1e3), '#1f77b4']] : [] },
    { title: 'velocity [m/s]  vx, vy', series: [[t.vx, '#2ca02c'], [t.vy, '#d62728']] },
    { title: 'omega [rad/s]', series: [[t.omega, '#9467bd']] },
  ];
  const h = canvas.height / panels.length;
  const left = 46, right = canvas.width - 6;
  const t0 = ms[0], t1 = ms[ms.length - 1] > t0 ? ms[ms.length - 1] : t0 + 1;
  panels.forEach((panel, n) => {
    const top = n * h + 16, bottom = (n + 1) * h - 18;
    let lo = Infinity, hi = -Infinity;
    for (const [values] of panel.series) {
      for (const v of values) { lo = Math.min(lo, v); hi = Math.max(hi, v); }
    }
    if (!(hi > lo)) { lo -= 1; hi += 1; }
    const X = (v) => left + ((v - t0) / (t1 - t0)) * (right - left);
    const Y = (v) => bottom - ((v - lo) / (hi - lo)) * (bottom - top);
    ctx.strokeStyle = '#bbb';
    ctx.lineWidth = 1;
    ctx.strokeRect(left, top, right - left, bottom - top);
    if (lo < 0 && hi > 0) {
      ctx.beginPath(); ctx.moveTo(left, Y(0)); ctx.lineTo(right, Y(0)); ctx.stroke();
    }
    ctx.fillStyle = '#222';
    ctx.font = '11px system-ui, sans-serif';
    ctx.textAlign = 'left';
    ctx.textBaseline = 'bottom';
    ctx.fillText(panel.title, left, top - 2);
    ctx.textAlign = 'right';
    ctx.textBaseline = 'middle';
    ctx.fillText(fmt(hi, 3), left - 3, top);
    ctx.fillText(fmt(lo, 3), left - 3, bottom);
    ctx.textBaseline = 'top';
    ctx.textAlign = 'left';
    ctx.fillText(`${fmt(t0, 3)} ms`, left, bottom + 2);
    ctx.textAlign = 'right';
    ctx.fillText(`${fmt(t1, 3)} ms`, right, bottom + 2);
    for (const [values, colour] of panel.series) {
      ctx.beginPath();
      ctx.strokeStyle = colour;
      ctx.lineWidth = 1.5;
      values.forEach((v, k) => (k ? ctx.lineTo(X(ms[k]), Y(v)) : ctx.moveTo(X(ms[k]), Y(v))));
      ctx.stroke();
    }
    const now = X(state.time * 1e3);
    ctx.strokeStyle = '#000';
    ctx.setLineDash([3, 3]);
    ctx.beginPath(); ctx.moveTo(now, top); ctx.lineTo(now, bottom); ctx.stroke();
    ctx.setLineDash([]);
  });
}

async function loadTrajectory() {
  try {
    state.trajectory = await getJson('/api/trajectory');
  } catch (error) {
    state.trajectory = null;
  }
  drawOverlay();
  drawPlots();
}

// ---- time: slider, play, step ----------------------------------------------------------

function showState(index) {
  const clamped = Math.max(0, Math.min(state.count - 1, index));
  state.index = clamped;
  $('slider').value = String(clamped);
  state.follow = clamped === state.count - 1;
  if (state.picked && state.picked.found) follow(state.picked.id);
  requestFrame();
}

let playTimer = null;
function schedulePlay() {
  clearTimeout(playTimer);
  // 10 stored states a second at 1x.
  const delay = 100 / Number($('speed').value);
  playTimer = setTimeout(() => {
    if (!state.playing) return;
    if (state.index >= state.count - 1) { setPlaying(false); return; }
    showState(state.index + 1);
  }, delay);
}

function setPlaying(on) {
  state.playing = on;
  $('play').innerHTML = on ? '&#10073;&#10073;' : '&#9654;';
  if (on) {
    if (state.index >= state.count - 1) showState(0); else schedulePlay();
  } else {
    clearTimeout(playTimer);
  }
}

function setCount(count) {
  const grew = count > state.count;
  state.count = count;
  $('slider').max = String(Math.max(0, count - 1));
  $('movie-last').value = String(Math.max(0, count - 1));
  if (count > 0 && grew && (state.follow || state.index >= count)) showState(count - 1);
}

// ---- pan, zoom, pick ------------------------------------------------------------------

function setupPointer() {
  const stage = $('stage');
  let drag = null;
  const ratio = () => window.devicePixelRatio || 1;
  stage.addEventListener('pointerdown', (e) => {
    if (!state.view) return;
    stage.setPointerCapture(e.pointerId);
    drag = { x: e.clientX, y: e.clientY, window: currentWindow(), moved: false };
  });
  stage.addEventListener('pointermove', (e) => {
    if (!drag) return;
    const dx = (e.clientX - drag.x) * ratio(), dy = (e.clientY - drag.y) * ratio();
    if (Math.hypot(dx, dy) > 4) drag.moved = true;
    if (!drag.moved) return;
    const ppm = state.view.ppm;
    const w = drag.window;
    state.window = [w[0] - dx / ppm, w[1] + dy / ppm, w[2] - dx / ppm, w[3] + dy / ppm];
    // The old picture follows the pointer until the new one comes.
    const v = state.view;
    state.shift = [(v.cx - (state.window[0] + state.window[2]) / 2) * ppm,
                   ((state.window[1] + state.window[3]) / 2 - v.cy) * ppm];
    drawPicture();
    drawOverlay();
    requestFrame();
  });
  stage.addEventListener('pointerup', (e) => {
    if (!drag) return;
    const wasClick = !drag.moved;
    drag = null;
    if (wasClick && state.view) {
      const rect = stage.getBoundingClientRect();
      const [x, y] = toWorld((e.clientX - rect.left) * ratio(), (e.clientY - rect.top) * ratio());
      pickAt(x, y);
    }
  });
  stage.addEventListener('wheel', (e) => {
    e.preventDefault();
    if (!state.view) return;
    const rect = stage.getBoundingClientRect();
    const px = (e.clientX - rect.left) * ratio(), py = (e.clientY - rect.top) * ratio();
    const [wx, wy] = toWorld(px, py);
    const factor = Math.exp(Math.max(-1, Math.min(1, e.deltaY * 0.0015)));
    const ppm = state.view.ppm / factor;
    const v = state.view;
    const x0 = wx - px / ppm, y1 = wy + py / ppm;
    state.window = [x0, y1 - v.height / ppm, x0 + v.width / ppm, y1];
    requestFrame();
  }, { passive: false });
}

async function pick(query) {
  try {
    const answer = await getJson(`/api/pick?state=${state.index}&${query}`);
    state.picked = answer;
    showDisk(answer);
    drawOverlay();
  } catch (error) {
    setStatus(String(error.message || error), true);
  }
}
// The disk under a click; then the same disk (by id) as time moves.
const pickAt = (x, y) => pick(`x=${x}&y=${y}`);
const follow = (id) => pick(`id=${id}`);

function showDisk(d) {
  const panel = $('disk');
  if (!d.found) {
    panel.dataset.id = '';
    $('disk-id').textContent = 'none here';
    for (const id of ['kind', 'radius', 'position', 'velocity', 'omega', 'contacts', 'force']) {
      $(`disk-${id}`).textContent = '-';
    }
    return;
  }
  panel.dataset.id = String(d.id);
  $('disk-id').textContent = String(d.id);
  $('disk-kind').textContent = d.kind;
  $('disk-radius').textContent = `${fmt(d.radius * 1e3)} mm`;
  $('disk-position').textContent = `(${fmt(d.x * 1e3, 5)}, ${fmt(d.y * 1e3, 5)}) mm`;
  $('disk-velocity').textContent = `(${fmt(d.vx)}, ${fmt(d.vy)}) m/s`;
  $('disk-omega').textContent = `${fmt(d.omega)} rad/s`;
  $('disk-contacts').textContent = String(d.contacts);
  $('disk-force').textContent = `${fmt(d.force)} N`;
}

// ---- export ---------------------------------------------------------------------------

function download(url, name) {
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  document.body.appendChild(a);
  a.click();
  a.remove();
}

function exportPng() {
  const [width, height] = canvasSize();
  download(`/api/export.png?${frameQuery(width, height)}`, `crater_state_${state.index}.png`);
}

async function exportMp4() {
  let [width, height] = canvasSize();
  const scale = Math.min(1, 1920 / width, 1920 / height);
  width = Math.max(16, Math.floor(width * scale / 2) * 2);
  height = Math.max(16, Math.floor(height * scale / 2) * 2);
  const q = frameQuery(width, height);
  q.set('first', $('movie-first').value);
  q.set('last', $('movie-last').value);
  q.set('fps', String(10 * Number($('speed').value)));
  setStatus('encoding the movie...');
  try {
    const res = await fetch(`/api/export.mp4?${q}`);
    if (!res.ok) throw new Error(`${res.status}: ${(await res.text()).trim()}`);
    const url = URL.createObjectURL(await res.blob());
    download(url, `crater_states_${q.get('first')}-${q.get('last')}.mp4`);
    setTimeout(() => URL.revokeObjectURL(url), 10000);
    setStatus('movie saved');
  } catch (error) {
    setStatus(String(error.message || error), true);
  }
}

// ---- live run and pushes --------------------------------------------------------------

let liveVersion = -1;
function showLive(live) {
  // A reply to a button can arrive after a push that is newer: show the newest only.
  if (!live || live.version < liveVersion) return;
  liveVersion = live.version;
  $('live-status').textContent =
    `${live.phase}, t = ${(live.time * 1e3).toFixed(3)} ms${live.message ? ': ' + live.message : ''}`;
  $('live-status').dataset.phase = live.phase;
}

async function liveAction(action) {
  try {
    showLive(await getJson(`/api/live/${action}`, { method: 'POST' }));
  } catch (error) {
    setStatus(String(error.message || error), true);
  }
}

let trajectoryTimer = null;
function listen() {
  const events = new EventSource('/api/events');
  events.onmessage = (e) => {
    const run = JSON.parse(e.data);
    setCount(run.states);
    showLive(run.live);
    // The path grows with the run: fetch it again, at most twice a second.
    if (!trajectoryTimer) {
      trajectoryTimer = setTimeout(() => { trajectoryTimer = null; loadTrajectory(); }, 500);
    }
  };
}

// ---- start ----------------------------------------------------------------------------

function fillSelect(select, values, chosen) {
  select.innerHTML = '';
  for (const v of values) {
    const option = document.createElement('option');
    option.value = option.textContent = v;
    select.appendChild(option);
  }
  if (chosen && values.includes(chosen)) select.value = chosen;
}

async function start() {
  try {
    state.run = await getJson('/api/run');
  } catch (error) {
    setStatus(String(error.message || error), true);
    return;
  }
  const run = state.run;
  $('run-name').textContent = `${run.scene || ''}  ${run.run_dir}`;
  $('run-name').title = $('run-name').textContent;
  fillSelect($('colour'), run.colour_modes, run.colour);
  fillSelect($('colormap'), run.colormaps, run.colormap);
  $('chains').checked = Boolean(run.force_chains);
  if (run.mode === 'live') {
    $('live-bar').hidden = false;
    showLive(run.live);
  }
  await loadColours();
  $('slider').addEventListener('input', () => { state.follow = false; showState(Number($('slider').value)); });
  $('prev').addEventListener('click', () => { setPlaying(false); showState(state.index - 1); });
  $('next').addEventListener('click', () => { setPlaying(false); showState(state.index + 1); });
  $('play').addEventListener('click', () => setPlaying(!state.playing));
  for (const id of ['colour', 'chains']) $(id).addEventListener('change', requestFrame);
  $('colormap').addEventListener('change', async () => { await loadColours(); requestFrame(); });
  $('range-auto').addEventListener('change', () => {
    $('range-lo').disabled = $('range-hi').disabled = $('range-auto').checked;
    requestFrame();
  });
  for (const id of ['range-lo', 'range-hi']) $(id).addEventListener('change', requestFrame);
  $('show-trajectory').addEventListener('change', drawOverlay);
  $('reset').addEventListener('click', () => { state.window = null; requestFrame(); });
  $('export-png').addEventListener('click', exportPng);
  $('export-mp4').addEventListener('click', exportMp4);
  $('live-pause').addEventListener('click', () => liveAction('pause'));
  $('live-resume').addEventListener('click', () => liveAction('resume'));
  $('live-step').addEventListener('click', () => liveAction('step'));
  document.addEventListener('keydown', (e) => {
    if (e.target.tagName === 'INPUT' && e.target.type === 'text') return;
    if (e.key === ' ') { e.preventDefault(); setPlaying(!state.playing); }
    if (e.key === 'ArrowLeft') showState(state.index - 1);
    if (e.key === 'ArrowRight') showState(state.index + 1);
  });
  new ResizeObserver(() => requestFrame()).observe($('stage'));
  setupPointer();
  state.follow = run.mode === 'live';
  setCount(run.states);
  if (run.states > 0 && run.mode !== 'live') showState(0);
  if (run.states === 0) setStatus('no stored states yet');
  await loadTrajectory();
  listen();
}

start();
