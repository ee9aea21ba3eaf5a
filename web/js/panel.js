// A dashboard card: title, optional badge and body; hidden with a reason while the endpoint
// it depends on is not there (404) so half-built servers still get a clean page.
import { el, fill } from './dom.js';

export class Panel {
  constructor(host, { id, title, wide = false }) {
    this.badge = el('span.badge');
    this.body = el('div.panel-body');
    this.note = el('p.panel-note');
    this.root = el(`section.panel${wide ? '.wide' : ''}`, { id, dataset: { state: 'ready' } },
      el('header.panel-head', {}, el('h2', {}, title), this.badge), this.note, this.body);
    host.append(this.root);
  }

  set_badge(text, tone = '') {
    this.badge.textContent = text;
    this.badge.className = `badge ${tone}`;
  }

  /** Greys the panel out with a reason (e.g. 'not available on this server'). */
  unavailable(reason) {
    this.root.dataset.state = 'unavailable';
    this.note.textContent = reason;
  }

  available() {
    if (this.root.dataset.state !== 'unavailable') return;
    this.root.dataset.state = 'ready';
    this.note.textContent = '';
  }

  show(...children) { fill(this.body, ...children); }
}
