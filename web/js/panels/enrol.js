// Enrolment dialog for one live track: enrol as a new or existing person, capture N samples
// from the track (with a live quality indicator), review thumbnails, save or discard.
import { del, image_url, post, put, request } from '../api.js';
import { el, fill } from '../dom.js';
import { person_id } from './gallery.js';

export function enrolment(gallery, video, stream, { toast }) {
  const dialog = el('dialog.enrol', { id: 'enrol-dialog' });
  document.body.append(dialog);

  return function open(track) {
    const track_id = track.id;
    const people = gallery.people();
    const preview = el('canvas.face-preview', { width: 120, height: 120 });
    const quality = el('div.quality', {}, el('meter', { min: 0, max: 1, value: 0 }), el('span'));
    const mode_new = el('input', { type: 'radio', name: 'enrol-mode', value: 'new', checked: true });
    const mode_old = el('input', { type: 'radio', name: 'enrol-mode', value: 'existing', disabled: !people.length });
    const name = el('input', { type: 'text', id: 'enrol-name', placeholder: 'name', required: true });
    const role = el('select', { id: 'enrol-role' }, el('option', { value: 'known' }, 'known'), el('option', { value: 'master' }, 'master'));
    const existing = el('select', { id: 'enrol-existing' }, people.map((p) => el('option', { value: person_id(p) }, p.name)));
    const count = el('input', { type: 'number', id: 'enrol-count', min: 1, max: 50, value: 8 });
    const thumbs = el('div.samples');
    const status = el('p.enrol-status.muted');
    const capture = el('button.primary', { id: 'enrol-capture', type: 'button' }, 'Capture samples');
    const save = el('button.primary', { id: 'enrol-save', type: 'button', disabled: true }, 'Save');
    const cancel = el('button', { type: 'button' }, 'Cancel');
    let created = null;      // person created by this dialog (deleted on cancel)
    let target = null;       // person id the samples go to
    let captured = [];

    const live = () => {
      const t = (video.tracks?.tracks ?? []).find((x) => x.id === track_id);
      const ctx = preview.getContext('2d');
      if (!t) { quality.querySelector('span').textContent = 'track lost'; quality.querySelector('meter').value = 0; return; }
      if (video.bitmap) {
        const s = video.scale();
        const [x, y, w, h] = t.box.map((v) => v * s);
        const m = 0.2 * w;
        ctx.drawImage(video.bitmap, x - m, y - m, w + 2 * m, h + 2 * m, 0, 0, 120, 120);
      }
      // Quality: a confirmed, confident, large-enough face is a good sample.
      const size = Math.min(1, t.box[2] / 80);
      const q = (t.state === 'confirmed' ? 1 : 0.5) * Math.min(1, t.score) * size;
      quality.querySelector('meter').value = q;
      quality.querySelector('span').textContent = `${q > 0.6 ? 'good' : q > 0.3 ? 'fair' : 'poor'} · ${Math.round(t.box[2])} px · ${t.state}`;
    };
    const timer = setInterval(live, 200);

    capture.addEventListener('click', async () => {
      capture.disabled = true;
      try {
        if (!target) {
          if (mode_new.checked) {
            if (!name.value.trim()) { status.textContent = 'Enter a name first.'; capture.disabled = false; return; }
            const r = await request('POST', '/people', { name: name.value.trim() });
            created = person_id(r?.person ?? r);
            target = created;
          } else target = existing.value;
        }
        status.textContent = `Capturing ${count.value} samples from track #${track_id}…`;
        const r = await post(`/people/${target}/samples/from-track`, { track_id, count: Number(count.value) });
        const got = Array.isArray(r) ? r : r?.samples ?? [];
        captured.push(...got);
        status.textContent = `${captured.length} samples captured. Capture more, or save.`;
        for (const s of got) {
          const img = el('img', { alt: 'sample' });
          image_url(`/people/${target}/samples/${s.id ?? s.sample_id}/image`).then((u) => { img.src = u; }).catch(() => {});
          thumbs.append(el('figure.sample', {}, img));
        }
        save.disabled = captured.length === 0;
      } catch (e) {
        status.textContent = e.missing ? 'Enrolment is not available on this server yet.' : `Failed: ${e.message}`;
        status.className = 'enrol-status error-text';
      } finally {
        capture.disabled = false;
      }
    });

    save.addEventListener('click', async () => {
      try {
        if (created !== null && role.value === 'master') await put('/master', { person_id: created });
        toast(`Enrolled ${created !== null ? name.value.trim() : gallery.name_of(target)} with ${captured.length} samples`);
        created = null;
        close(false);
      } catch (e) { status.textContent = `Failed: ${e.message}`; }
    });

    async function close(discard) {
      clearInterval(timer);
      if (discard && created !== null) await del(`/people/${created}`).catch(() => {});
      else if (discard) for (const s of captured) await del(`/people/${target}/samples/${s.id ?? s.sample_id}`).catch(() => {});
      dialog.close();
      gallery.refresh();
    }
    cancel.addEventListener('click', () => close(true));
    dialog.oncancel = (e) => { e.preventDefault(); close(true); };

    fill(dialog, el('form', { method: 'dialog', onsubmit: (e) => e.preventDefault() },
      el('h3', {}, `Enrol track #${track_id}`),
      el('div.enrol-top', {}, preview, el('div', {}, el('span.muted', {}, 'live quality'), quality)),
      el('fieldset', {}, el('legend', {}, 'Enrol as'),
        el('label.choice', {}, mode_new, ' new person ', name, role),
        el('label.choice', {}, mode_old, ' existing ', existing)),
      el('label.choice', {}, 'samples per capture ', count),
      status, thumbs,
      el('div.dialog-actions', {}, cancel, capture, save)));
    dialog.showModal();
    live();
  };
}
