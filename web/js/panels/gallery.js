// Gallery: people with thumbnails, sample counts and roles; rename, delete, set the master,
// add a person with photos, upload photos, delete samples. Also the shared people list other
// panels read (Gallery is an EventTarget firing 'change'). Hidden gracefully while
// /api/v1/people answers 404.
//
// A refresh never throws away what a person is doing: the add-person form is built once, and a
// card is rebuilt only when what it shows changed, so a name being typed or photos being chosen
// survive the refreshes that other actions (or a token change) set off. Only the newest
// refresh's answer is shown: an older one that arrives late is dropped.
import { del, get, image_url, patch_json, put, request } from '../api.js';
import { el, fill, sync_children } from '../dom.js';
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
    this.generation = 0;      // of the newest refresh
    this.cards = new Map();   // person id -> { key, node }
    this.title = el('h3');
    this.head = el('div.gallery-head', {}, this.title, this.add_person_form());
    this.grid = el('div.cards');
    this.body = el('div.gallery-body');
    this.root = el('div.gallery', {}, this.head, this.body);
    host.append(this.root);
    this.refresh();
  }

  people() { return this.list; }
  name_of(id) { return this.list.find((p) => String(person_id(p)) === String(id))?.name ?? `person ${id}`; }

  async refresh() {
    const generation = ++this.generation;
    try {
      const list = list_of(await get('/people'), 'people');
      if (generation !== this.generation) return;  // a newer refresh asked later: its answer wins
      this.list = list;
      this.supported = true;
      const master = this.list.find((p) => p.role === 'master');
      this.master = master ? person_id(master) : null;
    } catch (e) {
      if (generation !== this.generation) return;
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

  add_person_form() {
    const name = el('input', { type: 'text', placeholder: 'name', 'aria-label': 'new person name', id: 'add-person-name' });
    const pick = el('button.small', { type: 'button', onclick: () => photos.click() }, 'photos…');
    const show_chosen = () => { pick.textContent = photos.files.length ? plural(photos.files.length, 'photo') : 'photos…'; };
    const photos = el('input', { type: 'file', accept: 'image/*', multiple: true, hidden: true, id: 'add-person-photos', onchange: show_chosen });
    return el('form.add-person', { onsubmit: (e) => {
      e.preventDefault();
      const n = name.value.trim();
      if (!n) return;
      const files = [...photos.files];
      this.act('Add person', async () => {
        const added = await this.add_person(n, files);
        // Added: the form is ready for the next person. Refused: the name stays for other photos.
        if (added) name.value = '';
        photos.value = '';
        show_chosen();
      });
    } }, name, pick, photos, el('button.primary.small', { type: 'submit' }, 'Add person'));
  }

  /**
   * Creates the person, then uploads `files` to them. When photos were given and the server
   * refused every one, the person is deleted again: a person with no samples is not what was
   * asked for. True when the person stays.
   */
  async add_person(name, files) {
    const p = await request('POST', '/people', { name });
    const id = person_id(p?.person ?? p);
    if (!files.length || await this.upload(id, files)) return true;
    try {
      await del(`/people/${id}`);
    } catch (e) {
      this.toast(`${name} was created, but without samples, and could not be removed: ${e.message}`, 'bad');
      return true;
    }
    this.toast(`${name} was not added: the server refused ${files.length === 1 ? 'the photo' : `all ${files.length} photos`}`, 'bad');
    return false;
  }

  render() {
    this.head.hidden = this.supported === false;
    if (this.supported === false) {
      this.cards.clear();
      fill(this.body, el('div.empty', {}, el('h3', {}, 'Gallery not available'),
        el('p.muted', {}, 'This server does not offer /api/v1/people yet. Enrolment and identity correction appear here when it does.')));
      return;
    }
    this.title.textContent = this.list.length === 1 ? '1 person' : `${this.list.length} people`;
    const ids = new Set(this.list.map((p) => String(person_id(p))));
    for (const id of this.cards.keys()) if (!ids.has(id)) this.cards.delete(id);
    sync_children(this.grid, this.list.map((p) => this.card_of(p)));
    const content = this.list.length ? this.grid
      : el('p.muted', {}, 'Nobody enrolled yet: click a face in the live view, or add a person with photos.');
    if (this.body.firstElementChild !== this.grid || content !== this.grid) fill(this.body, content);
  }

  /** The card of `p`: the one on the page while what it shows is the same, else a new one. */
  card_of(p) {
    const id = String(person_id(p));
    const key = JSON.stringify([p.name, p.role, p.samples ?? p.sample_count ?? p.samples_count, this.master, String(this.open_person) === id]);
    const cached = this.cards.get(id);
    if (cached?.key === key) return cached.node;
    const node = this.card(p);
    this.cards.set(id, { key, node });
    return node;
  }

  card(p) {
    const id = person_id(p);
    const is_master = String(this.master) === String(id) || p.role === 'master';
    const role = is_master ? 'master' : p.role ?? 'known';
    const thumb = el('div.thumb', {}, el('span', {}, p.name?.[0]?.toUpperCase() ?? '?'));
    const count = p.samples ?? p.sample_count ?? p.samples_count;
    const upload = el('input', { type: 'file', accept: 'image/*', multiple: true, hidden: true,
      onchange: (e) => {
        const files = [...e.target.files];
        e.target.value = '';  // the card may stay as it is: the same photo can be picked again
        this.act('Upload', () => this.upload(id, files));
      } });
    const samples = el('div.samples');
    const card = el('article.card', { dataset: { person: id } },
      thumb,
      el('div.card-main', {},
        el('input.name', { value: p.name ?? '', 'aria-label': 'name', onchange: (e) => this.act('Rename', async () => {
          try { await patch_json(`/people/${id}`, { name: e.target.value.trim() }); } catch (error) {
            e.target.value = p.name ?? '';  // refused (a name in use): the card shows the name the server has
            throw error;
          }
        }) }),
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
    return ok;
  }
}
