// Robot state from `control` messages: state machine and reason, the laser target distance
// against the 60–120 cm following band, the 32-sector sonar radar, PTZ and wheel commands,
// plus the manual PTZ and wheel pads (press and hold; release = stop).
import { get, post } from '../api.js';
import { el, fmt } from '../dom.js';
import { Panel } from '../panel.js';

const kBand = [60, 120];      // following distance band, cm
const kBarMax = 300;          // distance bar full scale, cm
const kSectors = 32;
const kRadarMax = 300;        // radar full scale, cm
const kPanDps = 80, kTiltDps = 50;  // full-speed manual PTZ, deg/s (the server's manual limits)

export function robot_panel(host, stream, { toast }) {
  const panel = new Panel(host, { id: 'robot', title: 'Robot' });
  const mode = el('span.pill');
  const state = el('div.robot-state', {}, el('b.state-name', {}, 'waiting for control data…'), mode, el('span.muted.reason'));
  const bar = el('div.band-bar', {}, el('div.band', { style: `left:${(kBand[0] / kBarMax) * 100}%;width:${((kBand[1] - kBand[0]) / kBarMax) * 100}%` }),
    el('div.band-marker'), el('span.band-label', {}, `${kBand[0]}–${kBand[1]} cm`));
  const distance = el('span.distance', {}, '– cm');
  const radar = el('canvas.radar', { width: 220, height: 220 });
  const readout = el('dl.readout');
  const pads = manual_pads(toast, () => panel);
  panel.show(state, el('div.row', {}, el('span.muted', {}, 'target distance'), distance), bar,
    el('div.robot-grid', {}, radar, readout), pads);

  let sectors = new Array(kSectors).fill(null);
  let obstacle = null;

  function on_control(msg) {
    panel.available();
    pads.dataset.mode = msg.mode ?? '';
    state.querySelector('.state-name').textContent = msg.state ?? '?';
    state.dataset.state = msg.state ?? '';
    state.dataset.mode = msg.mode ?? '';
    mode.textContent = msg.mode ? `mode ${msg.mode}` : '';
    mode.className = `pill ${msg.mode === 'stopped' ? 'bad' : msg.mode === 'manual' ? 'warn' : 'ok'}`;
    // The state machine's reason repeats the mode when the mode is why it is idle.
    const reason = state.querySelector('.reason');
    reason.textContent = msg.reason && msg.reason !== `mode ${msg.mode}` ? msg.reason : '';
    reason.title = reason.textContent;
    panel.set_badge(msg.mode === 'stopped' ? 'STOPPED' : msg.state ?? '', msg.mode === 'stopped' ? 'bad' : msg.state === 'following' ? 'ok' : '');
    document.body.dataset.robotMode = msg.mode ?? '';
    const d = msg.distance_cm;
    distance.textContent = typeof d === 'number' ? `${fmt(d, 0)} cm` : '– cm';
    const marker = bar.querySelector('.band-marker');
    marker.style.display = typeof d === 'number' ? '' : 'none';
    if (typeof d === 'number') {
      marker.style.left = `${Math.min(100, (d / kBarMax) * 100)}%`;
      marker.dataset.inBand = String(d >= kBand[0] && d <= kBand[1]);
    }
    obstacle = msg.obstacle ?? null;
    if (Array.isArray(msg.sonar?.sectors_cm)) sectors = msg.sonar.sectors_cm;
    const p = msg.ptz ?? {}, w = msg.wheels ?? {};
    readout.replaceChildren(
      el('dt', {}, 'target'), el('dd', {}, msg.target_track ?? '–'),
      el('dt', {}, 'PTZ'), el('dd', {}, `${p.command ?? '–'} · pan ${fmt(p.pan_deg)}° tilt ${fmt(p.tilt_deg)}°${p.zoom !== undefined ? ` zoom ${fmt(p.zoom)}` : ''}`),
      el('dt', {}, 'PTZ speed'), el('dd', {}, `${fmt(p.pan_speed, 2)} / ${fmt(p.tilt_speed, 2)}`),
      el('dt', {}, 'wheels'), el('dd', {}, `${w.command ?? '–'} · L ${fmt(w.left, 2)} R ${fmt(w.right, 2)}`),
      el('dt', {}, 'obstacle'), el('dd', {}, obstacle ? `sector ${obstacle.sector} at ${fmt(obstacle.range_cm, 0)} cm` : 'none'));
    draw_radar();
  }

  function on_devices(msg) {
    const sonar = (msg.devices ?? []).find?.((d) => Array.isArray(d.sectors_cm));
    if (sonar) { sectors = sonar.sectors_cm; draw_radar(); }
  }

  function draw_radar() {
    const ctx = radar.getContext('2d');
    const { width: w, height: h } = radar;
    const cx = w / 2, cy = h / 2, r = w / 2 - 8;
    ctx.clearRect(0, 0, w, h);
    ctx.strokeStyle = 'rgba(255,255,255,0.12)';
    for (const f of [1 / 3, 2 / 3, 1]) { ctx.beginPath(); ctx.arc(cx, cy, r * f, 0, 2 * Math.PI); ctx.stroke(); }
    // The following band as a ring.
    ctx.fillStyle = 'rgba(62,207,142,0.10)';
    ctx.beginPath();
    ctx.arc(cx, cy, (kBand[1] / kRadarMax) * r, 0, 2 * Math.PI);
    ctx.arc(cx, cy, (kBand[0] / kRadarMax) * r, 0, 2 * Math.PI, true);
    ctx.fill();
    const step = (2 * Math.PI) / kSectors;
    for (let k = 0; k < kSectors; k++) {
      // Sector 0 is straight ahead (up on screen), counter-clockwise positive.
      const mid = -Math.PI / 2 - k * step;
      const range = sectors[k];
      const hot = obstacle && obstacle.sector === k;
      const reach = typeof range === 'number' ? Math.min(range, kRadarMax) / kRadarMax : 1;
      ctx.fillStyle = typeof range !== 'number' ? 'rgba(255,255,255,0.04)'
        : hot ? 'rgba(255,93,93,0.85)' : range < kBand[0] ? 'rgba(255,143,93,0.7)' : 'rgba(77,163,255,0.45)';
      ctx.beginPath();
      ctx.moveTo(cx, cy);
      ctx.arc(cx, cy, reach * r, mid - step / 2 + 0.02, mid + step / 2 - 0.02);
      ctx.closePath();
      ctx.fill();
    }
    ctx.fillStyle = '#e8edf4';
    ctx.beginPath();
    ctx.moveTo(cx, cy - 9); ctx.lineTo(cx - 6, cy + 6); ctx.lineTo(cx + 6, cy + 6); ctx.closePath();
    ctx.fill();
    ctx.fillStyle = 'rgba(200,210,225,0.6)';
    ctx.font = '10px system-ui, sans-serif';
    ctx.fillText(`${kRadarMax} cm`, cx + 4, 12);
  }

  stream.on('control', on_control);
  stream.on('devices', on_devices);
  get('/control').then(on_control).catch((e) => {
    if (e.missing) panel.unavailable('Robot control is not available on this server yet.');
    else if (e.code === 'no_devices') panel.unavailable('No PTZ head or motors configured (devices.ptz, devices.motors in Settings): nothing to drive.');
  });
  draw_radar();
  return panel;
}

/** Press-and-hold pads: a command repeats while held and a stop goes out on release. */
function manual_pads(toast, panel_of) {
  const send = async (path, body) => {
    try { await post(path, body); } catch (e) {
      if (e.missing) panel_of().unavailable('Manual control is not available on this server yet.');
      else toast(e.message, 'bad');
      throw e;
    }
  };
  const hold = (label, title, start, stop) => {
    let timer = null;
    let presses = 0;  // which press a command belongs to
    const button = el('button.pad', { title, 'aria-label': title }, label);
    const release = (send_stop = true) => {
      if (timer === null) return;
      clearInterval(timer);
      timer = null;
      button.classList.remove('held');
      if (send_stop) stop().catch(() => {});
    };
    button.addEventListener('pointerdown', (e) => {
      e.preventDefault();
      button.setPointerCapture?.(e.pointerId);
      if (timer !== null) return;
      button.classList.add('held');
      // The server said why (toast) and nothing is moving: this press ends. A refusal of an
      // earlier press, answered late, leaves a newer press alone.
      const press = ++presses;
      const refused = () => { if (press === presses) release(false); };
      // Repeated so the server's command watchdog keeps the motion alive only while held.
      timer = setInterval(() => start().catch(refused), 250);
      start().catch(refused);
    });
    for (const ev of ['pointerup', 'pointercancel', 'lostpointercapture', 'pointerleave']) button.addEventListener(ev, () => release());
    return button;
  };
  const speed = el('input', { type: 'range', min: 0.1, max: 1, step: 0.05, value: 0.4, title: 'speed' });
  const v = () => Number(speed.value);
  const ptz = (pan, tilt) => hold(pan < 0 ? '◀' : pan > 0 ? '▶' : tilt > 0 ? '▲' : '▼', `PTZ ${pan ? (pan < 0 ? 'left' : 'right') : tilt > 0 ? 'up' : 'down'}`,
    () => send('/control/ptz', { pan_speed: pan * v() * kPanDps, tilt_speed: tilt * v() * kTiltDps }),
    () => send('/control/ptz', { pan_speed: 0, tilt_speed: 0 }));
  // Each command lasts 500 ms and is renewed every 250 ms: a lost release still stops soon.
  const wheels = (left, right, label, title) => hold(label, title,
    () => send('/control/wheels', { left: left * v(), right: right * v(), duration_ms: 500 }),
    () => send('/control/wheels', { left: 0, right: 0, duration_ms: 100 }));
  return el('div.pads', { title: 'manual mode only: press and hold' },
    el('div.pad-group', {}, el('span.muted', {}, 'camera'), el('div.cross', {},
      el('span'), ptz(0, 1), el('span'), ptz(-1, 0), el('span'), ptz(1, 0), el('span'), ptz(0, -1), el('span'))),
    el('div.pad-group', {}, el('span.muted', {}, 'wheels'), el('div.cross', {},
      el('span'), wheels(1, 1, '⬆', 'drive forward'), el('span'),
      wheels(-1, 1, '⟲', 'turn left'), el('span'), wheels(1, -1, '⟳', 'turn right'),
      el('span'), wheels(-1, -1, '⬇', 'drive backward'), el('span'))),
    el('label.speed', {}, el('span.muted', {}, 'speed'), speed));
}
