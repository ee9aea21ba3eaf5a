// Attention: who looks at what and for how long, from `attention` messages
// (GET /api/v1/attention for the first picture).
import { get } from '../api.js';
import { el, fmt } from '../dom.js';
import { Panel } from '../panel.js';

export function attention_panel(host, stream, names) {
  const panel = new Panel(host, { id: 'attention', title: 'Attention' });
  const rows = new Map();

  function render() {
    const now = performance.now();
    for (const [id, r] of rows) if (now - r.seen > 3000) rows.delete(id);
    if (!rows.size) {
      panel.set_badge('');
      panel.show(el('p.muted', {}, 'Nobody is looking at anything yet.'));
      return;
    }
    panel.set_badge(`${rows.size}`);
    panel.show(el('table.grid', {}, el('tr', {}, el('th', {}, 'who'), el('th', {}, 'looks at'), el('th', {}, 'pose'), el('th', {}, 'dwell')),
      [...rows.values()].map(({ msg }) => el('tr', {},
        el('td', {}, names(msg.track_id, msg)),
        el('td', {}, msg.target ? `${msg.target.name ?? msg.target.object_id} (${fmt(msg.target.angle_deg, 0)}°)` : el('span.muted', {}, 'nothing')),
        el('td', {}, `${msg.pose_class ?? ''} ${fmt(msg.yaw, 0)}°/${fmt(msg.pitch, 0)}°`),
        el('td', {}, `${fmt((msg.dwell_ms ?? 0) / 1000, 1)} s`)))));
  }

  const take = (msg) => rows.set(msg.track_id, { msg, seen: performance.now() });
  stream.on('attention', (msg) => { panel.available(); take(msg); render(); });
  get('/attention').then((r) => { (r.attention ?? r.tracks ?? []).forEach(take); render(); })
    .catch((e) => { if (e.missing) panel.unavailable('Attention is not available on this server yet.'); });
  setInterval(render, 1000);
  render();
  return panel;
}
