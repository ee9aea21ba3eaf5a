// People in view (live tracks with their identity and vote) and the identity event log.
// Each row offers the enrolment and correction actions for its track.
import { post } from '../api.js';
import { clock, el, fmt } from '../dom.js';
import { kRoleColors, label_of, role_of } from '../colors.js';
import { Panel } from '../panel.js';

/** Why the latest match named or refused the face: distance against threshold, margin to the next person. */
export function why(id) {
  if (typeof id?.distance !== 'number' || typeof id.threshold !== 'number') return '';
  const against = `${fmt(id.distance, 2)} ${id.distance <= id.threshold ? '≤' : '>'} ${fmt(id.threshold, 2)}`;
  const margin = typeof id.margin === 'number' ? `, next +${fmt(id.margin, 2)}` : '';
  return id.verdict === 'nearer_stranger' ? `${against}, nearer a stranger` : `${against}${margin}`;
}

function describe(track_id, id) {
  const votes = id.votes ?? 0;
  const because = why(id);
  const share = `${votes} vote${votes === 1 ? '' : 's'}, ${Math.round((id.share ?? 0) * 100)}%${because ? `; ${because}` : ''}`;
  if (id.role === 'stranger' || id.person_id === null || id.person_id === undefined) return `#${track_id} is a stranger (${share})`;
  return `#${track_id} is ${id.name ?? `person ${id.person_id}`}${id.role === 'master' ? ' — the master' : ''} (${share})`;
}

export function people_panel(host, stream, { on_enrol, gallery, toast }) {
  const panel = new Panel(host, { id: 'people', title: 'People in view' });
  const events_panel = new Panel(host, { id: 'identity-events', title: 'Identity events' });
  const events = [];
  let tracks = [];
  const last_identity = new Map();  // track id -> identity key, to log changes seen in tracks
  let identity_stream = false;

  function log(entry) {
    const at = Date.now() / 1000;
    // The same decision can arrive from a tracks message and its identity message.
    if (events.some((e) => e.text === entry.text && at - e.at < 3)) return;
    events.unshift({ at, ...entry });
    events.length = Math.min(events.length, 40);
    render_events();
  }

  function render_events() {
    events_panel.set_badge(events.length ? String(events.length) : '');
    events_panel.show(events.length
      ? el('ol.events', {}, events.map((e) => el('li', {}, el('time', {}, clock(e.at)),
        el('span.dot', { style: `background:${kRoleColors[e.role] ?? kRoleColors.undecided}` }), e.text)))
      : el('p.muted', {}, 'Identity decisions appear here.'));
  }

  async function correct(track, person_id) {
    try {
      await post(`/tracks/${track.id}/identity`, { person_id });
      toast(person_id === null ? `Track #${track.id}: identity cleared` : `Track #${track.id} is now ${gallery.name_of(person_id)}`);
    } catch (e) {
      toast(e.missing ? 'Identity correction is not available on this server yet.' : e.message, 'bad');
    }
  }

  function row(t) {
    const role = role_of(t.identity);
    const id = t.identity ?? {};
    const people = gallery.people();
    const pick = el('select.small', { title: 'this is…', onchange: (e) => { if (e.target.value) correct(t, Number(e.target.value)); } },
      el('option', { value: '' }, 'this is…'), people.map((p) => el('option', { value: p.id }, p.name)));
    return el('li.person', { dataset: { track: t.id, role } },
      el('span.swatch', { style: `background:${kRoleColors[role]}` }),
      el('div.who', {}, el('b', {}, label_of(t)),
        el('span.muted', {}, `${t.state} · score ${fmt(t.score, 2)} · ${Math.round(t.box[2])}px · votes ${id.votes ?? 0}/${id.window ?? 0}`),
        why(id) ? el('span.muted.why', { title: 'latest match: distance against the threshold, margin to the next person' }, why(id)) : null,
        el('meter', { min: 0, max: 1, value: id.share ?? 0, title: 'vote share' })),
      el('div.actions', {},
        gallery.supported === false ? null
          : el('button.small.primary', { onclick: () => on_enrol(t), title: 'capture samples of this face' }, 'Enrol…'),
        id.person_id !== null && id.person_id !== undefined
          ? el('button.small', { onclick: () => correct(t, null), title: 'wrong identity' }, `not ${id.name ?? id.person_id}`) : null,
        people.length ? pick : null));
  }

  function render() {
    panel.set_badge(String(tracks.length), tracks.length ? 'ok' : '');
    panel.show(tracks.length ? el('ul.people', {}, tracks.map(row)) : el('p.muted', {}, 'No faces in view.'));
  }

  stream.on('tracks', (msg) => {
    const before = tracks.map((t) => `${t.id}:${t.identity?.person_id}:${role_of(t.identity)}`).join();
    tracks = msg.tracks ?? [];
    for (const t of tracks) {
      const key = `${t.identity?.person_id}:${role_of(t.identity)}`;
      if (!last_identity.has(t.id)) log({ role: 'undecided', text: `track #${t.id} appeared` });
      // Servers that stream `identity` messages log decisions there; otherwise they are seen here.
      else if (!identity_stream && last_identity.get(t.id) !== key && role_of(t.identity) !== 'undecided')
        log({ role: role_of(t.identity), text: describe(t.id, t.identity) });
      last_identity.set(t.id, key);
    }
    for (const id of [...last_identity.keys()]) if (!tracks.some((t) => t.id === id)) { last_identity.delete(id); log({ role: 'undecided', text: `track #${id} left` }); }
    const after = tracks.map((t) => `${t.id}:${t.identity?.person_id}:${role_of(t.identity)}`).join();
    // Re-render rows only when who is in view changes: keeps the 'this is…' menu usable.
    if (before !== after || !panel.body.childElementCount) render();
    else for (const t of tracks) {
      const meter = panel.body.querySelector(`li[data-track="${t.id}"] meter`);
      if (meter) meter.value = t.identity?.share ?? 0;
      const because = panel.body.querySelector(`li[data-track="${t.id}"] .why`);
      if (because) because.textContent = why(t.identity);
    }
  });
  stream.on('identity', (msg) => (identity_stream = true) && log({ role: msg.role ?? 'known', text: describe(msg.track_id, msg) }));
  gallery.addEventListener('change', render);
  render();
  render_events();
  return { name_of_track: (id) => { const t = tracks.find((x) => x.id === id); return t ? label_of(t) : `#${id}`; }, tracks: () => tracks };
}
