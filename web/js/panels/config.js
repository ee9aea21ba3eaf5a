// Settings: a form generated from GET /api/v1/config/schema (types, enum, min/max,
// descriptions), filled from GET /api/v1/config. Every change is sent at once as a merge patch
// of that one field; the server's error is shown next to the field it names.
import { get, patch } from '../api.js';
import { el, fill } from '../dom.js';

const types_of = (node) => (Array.isArray(node.type) ? node.type : [node.type]);
const value_at = (obj, path) => path.reduce((o, k) => (o === null || o === undefined ? undefined : o[k]), obj);
const nest = (path, value) => path.reduceRight((inner, key) => ({ [key]: inner }), value);

export class ConfigForm {
  constructor(host, { toast }) {
    this.toast = toast;
    this.root = el('div.config');
    host.append(this.root);
    this.fields = new Map();  // dotted path -> {input, error, read, path}
  }

  async load() {
    try {
      const [schema, config] = await Promise.all([get('/config/schema'), get('/config')]);
      this.schema = schema;
      this.config = config;
      this.render();
    } catch (e) {
      fill(this.root, el('p.error-text', {}, `Cannot load the configuration: ${e.message}`));
    }
  }

  render() {
    this.fields.clear();
    const search = el('input.search', { type: 'search', placeholder: 'filter settings (e.g. jpeg, vote, sonar)…',
      oninput: (e) => this.filter(e.target.value.trim().toLowerCase()) });
    const sections = Object.entries(this.schema.properties ?? {}).map(([key, node]) => {
      const body = this.node([key], node);
      return types_of(node).includes('object') && node.properties && !types_of(node).includes('null')
        ? el('details.section', { open: key === 'stream', dataset: { path: key } },
          el('summary', {}, el('b', {}, key), el('span.muted', {}, node.description ?? '')), body)
        : el('div.section.flat', { dataset: { path: key } }, body);
    });
    fill(this.root, el('div.config-head', {}, search,
      el('span.muted', {}, 'Changes apply when a field loses focus; ↻ marks settings that need a restart.')), sections);
  }

  filter(text) {
    for (const [path, f] of this.fields) f.row.hidden = Boolean(text) && !path.toLowerCase().includes(text) && !(f.description ?? '').toLowerCase().includes(text);
    for (const section of this.root.querySelectorAll('details.section')) {
      const any = [...section.querySelectorAll('.field')].some((r) => !r.hidden);
      section.hidden = !any;
      if (text) section.open = any;
    }
  }

  /** Fields of one schema node at `path`; nested objects become fieldsets. */
  node(path, node) {
    const types = types_of(node);
    if (types.includes('object') && node.properties) {
      const nullable = types.includes('null');
      const children = el('div.fields', {}, Object.entries(node.properties).map(([k, child]) => this.node([...path, k], child)));
      if (path.length === 1 && !nullable) return children;
      const fieldset = el('fieldset.group', {}, el('legend', {}, path[path.length - 1]), children);
      if (!nullable) return fieldset;
      // A nullable object (an optional device): a switch creates it with its defaults or removes it.
      const present = value_at(this.config, path) !== null && value_at(this.config, path) !== undefined;
      const toggle = el('input', { type: 'checkbox', checked: present, name: path.join('.') });
      children.hidden = !present;
      const row = this.row(path, node, toggle, () => (toggle.checked ? {} : null));
      toggle.addEventListener('change', () => { children.hidden = !toggle.checked; });
      return el('div.optional', {}, row, fieldset);
    }
    return this.row(path, node, this.input(path, node), null);
  }

  input(path, node) {
    const types = types_of(node);
    const value = value_at(this.config, path);
    const name = path.join('.');
    if (types.includes('boolean')) return el('input', { type: 'checkbox', name, checked: Boolean(value) });
    if (node.enum) return el('select', { name }, node.enum.map((v) => el('option', { value: String(v), selected: v === value }, String(v))));
    // A value that may be a string or a number (devices.ptz.port: a device path or a port number) is typed as text.
    if ((types.includes('integer') || types.includes('number')) && !types.includes('string')) {
      return el('input', { type: 'number', name, value: value ?? '', min: node.minimum ?? node.exclusiveMinimum, max: node.maximum ?? node.exclusiveMaximum,
        step: types.includes('integer') ? 1 : 'any', placeholder: types.includes('null') ? 'auto' : '' });
    }
    if (types.includes('array')) return el('input', { type: 'text', name, value: (value ?? []).join(', '), placeholder: 'comma-separated' });
    return el('input', { type: 'text', name, value: value ?? '', placeholder: types.includes('null') ? 'none' : '', pattern: node.pattern });
  }

  /** Reads an input back as the JSON value the schema expects. */
  read(input, node) {
    const types = types_of(node);
    if (input.type === 'checkbox') return input.checked;
    const raw = input.value.trim();
    if (raw === '' && types.includes('null')) return null;
    if (node.enum) return node.enum.find((v) => String(v) === raw) ?? raw;
    const numeric = types.includes('integer') || types.includes('number');
    if (numeric && types.includes('string')) return /^-?\d+(\.\d+)?$/.test(raw) ? Number(raw) : raw;
    if (numeric) return raw === '' ? null : Number(raw);
    if (types.includes('array')) return raw ? raw.split(',').map((s) => s.trim()).filter(Boolean) : [];
    return raw;
  }

  row(path, node, input, reader) {
    const name = path.join('.');
    const error = el('span.field-error', { dataset: { errorFor: name }, role: 'alert' });
    const saved = el('span.saved');
    input.id = `cfg-${name}`;
    const row = el('div.field', { dataset: { path: name } },
      el('label', { for: input.id }, path[path.length - 1], node['x-restart'] ? el('span.restart', { title: 'needs a restart' }, ' ↻') : null),
      el('div.control', {}, input, saved),
      el('small.muted', {}, node.description ?? ''), error);
    this.fields.set(name, { row, error, description: node.description });
    input.addEventListener('change', () => this.apply(path, reader ? reader() : this.read(input, node), saved));
    return row;
  }

  async apply(path, value, saved) {
    const name = path.join('.');
    for (const f of this.fields.values()) { f.error.textContent = ''; f.row.classList.remove('invalid'); }
    saved.textContent = '…';
    try {
      const r = await patch('/config', nest(path, value));
      this.config = r.config ?? this.config;
      saved.textContent = '✓';
      setTimeout(() => { saved.textContent = ''; }, 2500);
      if (r.restart_required) this.toast(`${name} is saved; it takes effect after a restart.`);
    } catch (e) {
      saved.textContent = '';
      const target = this.fields.get(e.field ?? '') ?? this.fields.get(name);
      target.error.textContent = e.message;
      target.row.classList.add('invalid');
      target.row.closest('details')?.setAttribute('open', '');
      target.row.scrollIntoView({ block: 'nearest' });
    }
  }
}
