// Gallery: people with thumbnails, sample counts and roles; rename, delete, set the master,
// upload photos, delete samples. Also the shared people list other panels read (Gallery is an
// EventTarget firing 'change'). Hidden gracefully while /api/v1/people answers 404.
import { del, get, image_url, patch_json, put, request } from '../api.js';
import { el, fill } from '../dom.js';
import { kRoleColors } from '../colors.js';

export const person_id = (p) => p.id ?? p.person_id;
const sample_id = (s) => s.id ?? s.sample_id;
const plural = (n, what) => `${n} ${what}${n === 1 ? '' : 's'}`;
const list_of = (r, key) => (Array.isArray(r) ? r : r?.[key] ?? []);

export class Gallery extends EventTarget {
  constructor(host, { toast }) {
    super();
    this.toast = toast;
    this.list = [];
    this.master = null;
    this.supported = null;    // null = not probed yet
    this.open_person = null;
    this.root = el('div.gallery');
    host.append(this.root);
    this.refresh();
  }

  people() { return this.list; }
  name_of(id) { return this.list.find((p) => String(person_id(p)) === String(id))?.name ?? `person ${id}`; }

  async refresh() {
    try {
      this.list = list_of(await get('/people'), 'people');
      this.supported = true;
      const master = this.list.find((p) => p.role === 'master');
      this.master = master ? person_id(master) : null;
    } catch (e) {
      this.supported = !e.missing && this.supported;
      if (e.missing) this.list = [];
      else if (e.status !== 401 && e.status !== 403) this.toast(`Gallery: ${e.message}`, 'bad');  // the token dialog says it
    }
    this.render();
    this.dispatchEvent(new Event('change'));
  }

  async act(what, fn) {
    try { await fn(); } catch (e) { this.toast(`${what}: ${e.message}`, 'bad'); }
    await this.refresh();
  }

  render() {
    if (this.supported === false) {
      fill(this.root, el('div.empty', {}, el('h3', {}, 'Gallery not available'),
        el('p.muted', {}, 'This server does not offer /api/v1/people yet. Enrolment and identity correction appear here when it does.')));
      return;
    }
    const pick = el('button.small', { type: 'button', onclick: () => upload_new.click() }, 'photos…');
    const upload_new = el('input', { type: 'file', accept: 'image/*', multiple: true, hidden: true, id: 'add-person-photos',
      onchange: () => { const n = upload_new.files.length; pick.textContent = n ? `${n} photo${n > 1 ? 's' : ''}` : 'photos…'; } });
    const name = el('input', { type: 'text', placeholder: 'name', 'aria-label': 'new person name', id: 'add-person-name' });
    const add = el('form.add-person', { onsubmit: (e) => {
      e.preventDefault();
      const n = name.value.trim();
      if (!n) return;
      this.act('Add person', async () => {
        const p = await request('POST', '/people', { name: n });
        if (upload_new.files.length) await this.upload(person_id(p?.person ?? p), upload_new.files);
      });
    } }, name, pick, upload_new,
    el('button.primary.small', { type: 'submit' }, 'Add person'));
    fill(this.root, el('div.gallery-head', {}, el('h3', {}, `${this.list.length} people`), add),
      this.list.length ? el('div.cards', {}, this.list.map((p) => this.card(p)))
        : el('p.muted', {}, 'Nobody enrolled yet: click a face in the live view, or add a person with photos.'));
  }

  card(p) {
    const id = person_id(p);
    const is_master = String(this.master) === String(id) || p.role === 'master';
    const role = is_master ? 'master' : p.role ?? 'known';
    const thumb = el('div.thumb', {}, el('span', {}, p.name?.[0]?.toUpperCase() ?? '?'));
    const count = p.samples ?? p.sample_count ?? p.samples_count;
    const upload = el('input', { type: 'file', accept: 'image/*', multiple: true, hidden: true,
      onchange: (e) => this.act('Upload', () => this.upload(id, e.target.files)) });
    const samples = el('div.samples');
    const card = el('article.card', { dataset: { person: id } },
      thumb,
      el('div.card-main', {},
        el('input.name', { value: p.name ?? '', 'aria-label': 'name', onchange: (e) => this.act('Rename', () => patch_json(`/people/${id}`, { name: e.target.value.trim() })) }),
        el('div.card-meta', {}, el('span.pill', { style: `--c:${kRoleColors[role]}` }, role),
          el('span.muted', {}, count === undefined ? '' : plural(Array.isArray(count) ? count.length : count, 'sample')))),
      el('div.card-actions', {},
        is_master ? null : el('button.small', { onclick: () => this.act('Set master', () => put('/master', { person_id: id })) }, '★ master'),
        el('button.small', { onclick: () => upload.click() }, 'photos…'), upload,
        el('button.small', { onclick: () => { this.open_person = this.open_person === id ? null : id; this.render(); } }, this.open_person === id ? 'hide samples' : 'samples'),
        el('button.small.danger', { onclick: () => { if (confirm(`Delete ${p.name} and all samples?`)) this.act('Delete', () => del(`/people/${id}`)); } }, 'delete')),
      samples);
    this.load_thumbs(id, thumb, this.open_person === id ? samples : null);
    return card;
  }

  async load_thumbs(id, thumb, samples_host) {
    let list;
    try { list = list_of(await get(`/people/${id}/samples`), 'samples'); } catch { return; }
    if (list.length) {
      try { fill(thumb, el('img', { src: await image_url(`/people/${id}/samples/${sample_id(list[0])}/image`), alt: '' })); } catch { /* keep the initial */ }
    }
    if (!samples_host) return;
    fill(samples_host, list.map((s) => {
      const img = el('img', { alt: `sample ${sample_id(s)}` });
      image_url(`/people/${id}/samples/${sample_id(s)}/image`).then((u) => { img.src = u; }).catch(() => {});
      return el('figure.sample', {}, img, el('button.x', { title: 'delete sample',
        onclick: () => this.act('Delete sample', () => del(`/people/${id}/samples/${sample_id(s)}`)) }, '×'));
    }));
  }

  async upload(id, files) {
    let ok = 0;
    for (const file of files) {
      try { await request('POST', `/people/${id}/samples`, file, { content_type: file.type || 'image/jpeg' }); ok += 1; } catch (e) {
        this.toast(`${file.name}: ${e.message}`, 'bad');
      }
    }
    if (ok) this.toast(`${plural(ok, 'photo')} added`);
  }
}
