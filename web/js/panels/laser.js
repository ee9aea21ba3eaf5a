// Laser people: a top-down view of the latest scan (robot at the bottom, ahead is up), the leg
// detections and the person tracks with the identity each carries, from `persons` messages
// (GET /api/v1/persons for the first picture); a list of the persons below it.
import { get } from '../api.js';
import { el, fmt } from '../dom.js';
import { kRoleColors } from '../colors.js';
import { Panel } from '../panel.js';

const kSize = 320;          // canvas pixels (square)
const kMinReachM = 3;       // the view shows at least this far ahead

function who(p) {
  const id = p.identity;
  if (!id) return p.face_track !== null ? `face #${p.face_track}` : 'unknown';
  return `${id.name}${id.role === 'master' ? ' ★' : ''}${id.source === 'held' ? ` (held ${fmt(id.held_s, 0)} s)` : ''}`;
}

function draw(canvas, msg) {
  const g = canvas.getContext('2d');
  g.fillStyle = '#10161e';
  g.fillRect(0, 0, kSize, kSize);
  const points = [];
  const scan = msg.scan;
  if (scan) scan.ranges_m.forEach((r, i) => {
    if (r === null) return;
    const a = (scan.angle_min_deg + scan.angle_increment_deg * i) * Math.PI / 180;
    points.push([r * Math.cos(a), r * Math.sin(a)]);
  });
  const reach = Math.max(kMinReachM, ...msg.persons.map((p) => p.range_m + 0.5));
  const scale = (kSize - 20) / reach;
  // Robot frame (x ahead, y left) to canvas: ahead is up, left is left.
  const at = ([x, y]) => [kSize / 2 - y * scale, kSize - 10 - x * scale];
  g.strokeStyle = '#263243';
  for (let m = 1; m <= reach; m += 1) {
    g.beginPath();
    g.arc(kSize / 2, kSize - 10, m * scale, Math.PI, 2 * Math.PI);
    g.stroke();
  }
  g.fillStyle = '#5d6b7d';
  for (const p of points) { const [u, v] = at(p); g.fillRect(u - 1, v - 1, 2, 2); }
  g.strokeStyle = '#4fc3f7';
  for (const l of msg.legs) { const [u, v] = at(l); g.beginPath(); g.arc(u, v, 4, 0, 2 * Math.PI); g.stroke(); }
  g.font = '12px system-ui, sans-serif';
  for (const p of msg.persons) {
    const colour = kRoleColors[p.identity?.role ?? 'undecided'];
    const [u, v] = at(p.position);
    const [du, dv] = at([p.position[0] + p.velocity[0], p.position[1] + p.velocity[1]]);
    g.strokeStyle = colour;
    g.lineWidth = 2;
    g.beginPath(); g.arc(u, v, Math.max(6, p.position_sd_m * scale), 0, 2 * Math.PI); g.stroke();
    g.beginPath(); g.moveTo(u, v); g.lineTo(du, dv); g.stroke();
    g.lineWidth = 1;
    g.fillStyle = colour;
    g.fillText(`#${p.id} ${who(p)}`, u + 9, v - 6);
  }
  g.fillStyle = '#e6ebf2';
  g.beginPath(); g.moveTo(kSize / 2, kSize - 18); g.lineTo(kSize / 2 - 7, kSize - 4); g.lineTo(kSize / 2 + 7, kSize - 4); g.fill();
}

export function laser_panel(host, stream) {
  const panel = new Panel(host, { id: 'laser', title: 'Laser people' });
  const canvas = el('canvas.laser-view', { width: kSize, height: kSize, 'aria-label': 'top-down view of the laser scan' });
  const list = el('ul.laser-persons');

  function render(msg) {
    if (!msg.enabled) {
      panel.set_badge('off');
      panel.show(el('p.muted', {}, 'No laser people: no laser is configured, or people.enabled is off.'));
      return;
    }
    panel.set_badge(`${msg.persons.length}`);
    draw(canvas, msg);
    canvas.dataset.persons = String(msg.persons.length);
    list.replaceChildren(...msg.persons.map((p) => el('li', { dataset: { person: p.id, role: p.identity?.role ?? '' } },
      el('b', {}, `#${p.id}`), ` ${who(p)} `,
      el('span.muted', {}, `${fmt(p.range_m, 1)} m at ${fmt(p.bearing_deg, 0)}°, ±${fmt(p.position_sd_m, 2)} m`))));
    panel.show(canvas, list);
  }

  stream.on('persons', (msg) => { panel.available(); render(msg); });
  get('/persons').then(render).catch((e) => { if (e.missing) panel.unavailable('Laser people are not available on this server yet.'); });
  return panel;
}
