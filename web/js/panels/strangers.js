// Strangers: the anonymous people the robot keeps seeing (recognition.strangers), shown under
// the gallery with a thumbnail, when they were first and last seen and how often. Each can be
// enrolled as a person (its thumbnails become the samples) or forgotten; "forget all" purges.
// Hidden while /api/v1/strangers answers 404. A card is rebuilt only when what it shows
// changed, so a name being typed survives the periodic refresh.
import { del, get, image_url, post } from '../api.js';
import { el, fill, sync_children } from '../dom.js';

const kRefreshMs = 5000;
const when = (iso) => (iso ? new Date(iso).toLocaleString([], { hour12: false }) : '–');

export class Strangers {
  constructor(host, { toast, on_enrolled }) {
    this.toast = toast;
    this.on_enrolled = on_enrolled;
    this.cards = new Map();  // stranger id -> { key, node }
    this.title = el('h3', {}, 'Strangers');
    this.note = el('p.muted');
    this.grid = el('div.cards.strangers');
    this.purge = el('button.small.danger', { id: 'strangers-purge', onclick: () => this.forget_all() }, 'forget all');
    this.root = el('section.strangers-section', { id: 'strangers', hidden: true },
      el('div.gallery-head', {}, this.title, this.purge), this.note, this.grid);
    host.append(this.root);
    this.refresh();
    setInterval(() => { if (!host.hidden) this.refresh(); }, kRefreshMs);  // while the gallery is shown
  }

  async refresh() {
    let r;
    try { r = await get('/strangers'); } catch (e) {
      this.root.hidden = true;  // not on this server (404), or no token yet
      return;
    }
    this.root.hidden = false;
    const list = r.strangers ?? [];
    this.title.textContent = list.length === 1 ? '1 stranger' : `${list.length} strangers`;
    this.note.textContent = r.enabled
      ? `Faces nobody enrolled are grouped here and forgotten after ${r.retention_days} days unseen.`
      : 'Stranger grouping is off (recognition.strangers.enabled in Settings).';
    this.purge.hidden = !list.length;
    const ids = new Set(list.map((s) => String(s.id)));
    for (const id of this.cards.keys()) if (!ids.has(id)) this.cards.delete(id);
    sync_children(this.grid, list.map((s) => this.card_of(s)));
  }

  card_of(s) {
    const key = JSON.stringify([s.last_seen, s.times_seen, s.thumbnails.map((t) => t.id)]);
    const cached = this.cards.get(String(s.id));
    if (cached?.key === key) return cached.node;
    const node = this.card(s);
    this.cards.set(String(s.id), { key, node });
    return node;
  }

  card(s) {
    const thumb = el('div.thumb', {}, el('span', {}, '?'));
    const newest = s.thumbnails[s.thumbnails.length - 1];
    if (newest) image_url(newest.href.replace(/^\/api\/v1/, '')).then((u) => fill(thumb, el('img', { src: u, alt: s.label }))).catch(() => {});
    const name = el('input', { type: 'text', placeholder: 'name', 'aria-label': `name for ${s.label}` });
    const role = el('select.small', { 'aria-label': 'role' }, el('option', { value: 'known' }, 'known'), el('option', { value: 'master' }, 'master'));
    const enrol = el('form.enrol-as', { onsubmit: (e) => {
      e.preventDefault();
      const n = name.value.trim();
      if (n) this.enrol(s, n, role.value);
    } }, name, role, el('button.small.primary', { type: 'submit' }, 'Enrol as…'));
    return el('article.card', { dataset: { stranger: s.id } },
      thumb,
      el('div.card-main', {}, el('b', {}, s.label),
        el('div.card-meta', {}, el('span.muted', {}, `seen ${s.times_seen}× · first ${when(s.first_seen)} · last ${when(s.last_seen)}`))),
      el('div.card-actions', {}, enrol,
        el('button.small.danger', { onclick: () => this.act(`Forget ${s.label}`, () => del(`/strangers/${s.id}`)) }, 'forget')));
  }

  async enrol(s, name, role) {
    await this.act(`Enrol ${s.label}`, async () => {
      const p = await post(`/strangers/${s.id}/enrol`, { name, role });
      this.toast(`${s.label} is now ${p.name} (${p.samples} samples)`);
      this.on_enrolled?.();
    });
  }

  async forget_all() {
    if (!confirm('Forget every stranger and their thumbnails?')) return;
    await this.act('Forget all', () => post('/strangers/purge'));
  }

  async act(what, fn) {
    try { await fn(); } catch (e) { this.toast(`${what}: ${e.message}`, 'bad'); }
    await this.refresh();
  }
}
