// Device links and their health: from GET /api/v1/status (devices), refined by
// GET /api/v1/devices and live `devices` messages when the server has them.
import { get } from '../api.js';
import { el } from '../dom.js';
import { Panel } from '../panel.js';

const kHealthy = new Set(['up', 'ok', 'connected', 'running', 'scanning', 'ready']);

// A link's state: `status` in minderd's link JSON (connected, connecting, reconnecting, …).
const state_of = (d) => String(d.status ?? d.state ?? d.link ?? 'unknown');

export function devices_panel(host, stream) {
  const panel = new Panel(host, { id: 'devices', title: 'Devices' });
  let devices = [];

  function render() {
    if (!devices.length) {
      panel.set_badge('none');
      panel.show(el('p.muted', {}, 'No devices configured (devices.* in Settings).'));
      return;
    }
    const bad = devices.filter((d) => !kHealthy.has(state_of(d).toLowerCase())).length;
    panel.set_badge(bad ? `${bad} down` : 'all up', bad ? 'bad' : 'ok');
    panel.show(el('ul.devices', {}, devices.map((d) => {
      const state = state_of(d);
      const tone = kHealthy.has(state.toLowerCase()) ? 'ok' : ['connecting', 'reconnecting'].includes(state) ? 'warn' : 'bad';
      const errors = d.counters?.errors ?? d.errors;
      return el('li', { dataset: { device: d.name ?? '', status: state } }, el(`span.dot.${tone}`), el('b', {}, d.name ?? d.kind ?? '?'),
        el('span.muted', {}, d.driver ?? d.kind ?? ''), el(`span.pill.${tone}`, {}, state),
        errors ? el('span.muted', {}, `${errors} errors`) : null,
        tone !== 'ok' && (d.reason || d.last_error) ? el('span.error-text', {}, d.reason || d.last_error) : null);
    })));
  }

  function update(list) {
    if (!Array.isArray(list)) list = Object.entries(list ?? {}).map(([name, v]) => ({ name, ...v }));
    devices = list;
    render();
  }

  get('/devices').then((r) => update(r.devices ?? r)).catch(() => { /* status polling still fills it */ });
  stream.on('devices', (msg) => update(msg.devices ?? []));
  render();
  return { panel, from_status: (s) => { if (Array.isArray(s.devices) && s.devices.length) update(s.devices); } };
}
