// Dashboard entry point: one stream, the views and panels, the header (connection, mode,
// token, e-stop) and the keyboard e-stop.
import { get, on_auth_required, post, set_token, token } from './api.js';
import { $, el } from './dom.js';
import { Stream } from './stream.js';
import { VideoView } from './video.js';
import { people_panel } from './panels/people.js';
import { attention_panel } from './panels/attention.js';
import { robot_panel } from './panels/robot.js';
import { devices_panel } from './panels/devices.js';
import { performance_panel } from './panels/performance.js';
import { laser_panel } from './panels/laser.js';
import { Gallery } from './panels/gallery.js';
import { Strangers } from './panels/strangers.js';
import { enrolment } from './panels/enrol.js';
import { ConfigForm } from './panels/config.js';

function toast(text, tone = 'ok') {
  const node = el(`div.toast.${tone}`, {}, text);
  $('#toasts').append(node);
  setTimeout(() => node.remove(), tone === 'bad' ? 6000 : 3500);
}

const stream = new Stream({ fps: 12 });
const video = new VideoView($('#video'), stream);

// Connection indicator.
const connection = $('#connection');
const kLabels = { connecting: 'connecting…', connected: 'connected', disconnected: 'reconnecting…' };
stream.addEventListener('state', (e) => {
  connection.dataset.state = e.detail;
  connection.querySelector('.label').textContent = kLabels[e.detail] ?? e.detail;
});

// Views.
const gallery = new Gallery($('#view-gallery'), { toast });
const strangers = new Strangers($('#view-gallery'), { toast, on_enrolled: () => gallery.refresh() });
const config = new ConfigForm($('#view-settings'), { toast });
function show_view(name) {
  for (const tab of document.querySelectorAll('.tabs [data-view]')) tab.setAttribute('aria-selected', String(tab.dataset.view === name));
  for (const view of document.querySelectorAll('.view')) view.hidden = view.id !== `view-${name}`;
  if (name === 'settings') config.load();
  if (name === 'gallery') { gallery.refresh(); strangers.refresh(); }
  history.replaceState(null, '', `#${name}`);
}
for (const tab of document.querySelectorAll('.tabs [data-view]')) tab.addEventListener('click', () => show_view(tab.dataset.view));
show_view(['live', 'gallery', 'settings'].includes(location.hash.slice(1)) ? location.hash.slice(1) : 'live');

// Panels.
const side = $('#side'), below = $('#below-video');
const open_enrolment = enrolment(gallery, video, stream, { toast });
const people = people_panel(side, stream, { on_enrol: open_enrolment, gallery, toast });
robot_panel(side, stream, { toast });
side.append($('#identity-events'));  // after the robot: its pads stay on screen at 1280×800
attention_panel(side, stream, (track_id, msg) => msg?.name ?? people.name_of_track(track_id));
laser_panel(below, stream);
const devices = devices_panel(below, stream);
performance_panel(below, { on_status: devices.from_status });
video.addEventListener('select', (e) => open_enrolment(e.detail));

// Objects registered for attention are drawn on the video when the server has them.
async function load_objects() {
  try { const r = await get('/objects'); video.objects = Array.isArray(r) ? r : r.objects ?? []; } catch { video.objects = []; }
}
load_objects();
setInterval(load_objects, 10000);

// Control: e-stop and mode, in the header so they are always visible.
async function control(path, body, what) {
  try {
    const snapshot = await post(path, body);
    // The answer is the control state after the command: shown now, not at the next frame.
    if (snapshot?.type === 'control') stream.emit('control', snapshot);
    toast(what);
    return true;
  } catch (e) {
    toast(e.missing ? 'Robot control is not available on this server yet.' : `${what} failed: ${e.message}`, 'bad');
    return false;
  }
}
const estop = $('#estop');
async function emergency_stop() {
  estop.classList.add('pressed');
  setTimeout(() => estop.classList.remove('pressed'), 400);
  await control('/control/stop', {}, 'STOPPED');
}
estop.addEventListener('click', emergency_stop);
for (const b of document.querySelectorAll('.mode [data-mode]')) b.addEventListener('click', () => control('/control/mode', { mode: b.dataset.mode }, `mode ${b.dataset.mode}`));
stream.on('control', (msg) => {
  const mode = msg.mode ?? (msg.state === 'stopped' ? 'stopped' : msg.state === 'manual' ? 'manual' : 'auto');
  for (const b of document.querySelectorAll('.mode [data-mode]')) b.classList.toggle('active', b.dataset.mode === mode);
});
document.addEventListener('keydown', (e) => {
  // Space stops too, except while typing (a focused button's Space click is replaced by the stop).
  const typing = (e.target instanceof HTMLInputElement && !['checkbox', 'radio', 'range'].includes(e.target.type)) || e.target instanceof HTMLSelectElement || e.target instanceof HTMLTextAreaElement;
  if (e.key === 'Escape' || (e.key === ' ' && !typing)) {
    if (e.key === ' ') e.preventDefault();  // Escape still closes an open dialog as well
    emergency_stop();
  }
});

// Token: asked for when the server answers 401/403 to a request or to the stream's upgrade
// (probed with GET /status, since a browser cannot see the upgrade's status), kept in
// sessionStorage. The message says which case it is: no token, a wrong one, or one that may
// read but not change anything.
const token_dialog = $('#token-dialog');
function token_message(error) {
  const what = error.method === 'GET' ? 'watch' : 'make changes';
  const action = `${error.method} ${error.path}`;
  if (error.status === 401) return `This server needs a token to ${what} (${action} was refused).`;
  if (error.method === 'GET') return 'The server refused this token: it is not this server\'s token. Check it and enter it again.';
  return `This token may watch but not make changes (${action} was refused). Enter the server's write token.`;
}
function ask_token(error) {
  // A request sent with a token that has been replaced since says nothing about the new one.
  if (error && error.bearer !== token()) return;
  $('#token-message').textContent = error ? token_message(error) : '';
  if (token_dialog.open) return;
  $('#token-input').value = token();
  token_dialog.showModal();
  $('#token-input').select();
}
$('#token-button').addEventListener('click', () => ask_token(null));
token_dialog.addEventListener('close', () => {
  if (token_dialog.returnValue === 'save') set_token($('#token-input').value.trim());
  else if (token_dialog.returnValue === 'clear') set_token('');
  else return;
  $('#token-button').classList.toggle('has-token', Boolean(token()));
  stream.reconnect();
  gallery.refresh();
});
$('#token-button').classList.toggle('has-token', Boolean(token()));
on_auth_required(ask_token);
stream.addEventListener('refused', () => get('/status').catch(() => {}));

window.minder = { stream, video, gallery, config };
