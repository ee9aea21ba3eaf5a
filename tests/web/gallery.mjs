// The gallery and the people panel against one minderd (synthetic source, Haar detector): photo
// upload enrolment, a photo the server refuses, rename / delete a sample / set the master /
// delete a person, and correcting a live track's identity ("this is Y", "not Y"). The photos are
// made in the test: one face cropped from the live frame the page shows.
import assert from 'node:assert/strict';
import { after, before, describe, test } from 'node:test';
import { eventually, hold_request, open_dashboard, screenshot_path, server_tracks, start_server } from './harness.mjs';

let server;

/**
 * A JPEG of one live face cropped (with a margin) from the frame on the page, taken when no
 * other face comes near it (the synthetic faces cross); or of a plain grey square.
 */
async function photo(page, { blank = false } = {}) {
  const bytes = await page.evaluate(async (blank) => {
    const canvas = new OffscreenCanvas(160, 160);
    const ctx = canvas.getContext('2d');
    const grow = ([x, y, w, h], f) => [x - f * w, y - f * h, w * (1 + 2 * f), h * (1 + 2 * f)];
    const apart = (a, b) => a[0] + a[2] < b[0] || b[0] + b[2] < a[0] || a[1] + a[3] < b[1] || b[1] + b[3] < a[1];
    // The tracks of the frame on the canvas, or of one at most 2 frames (200 ms) from it: the
    // newest tracks message may be ahead, and a loaded server does not process every frame.
    if (!window.tracks_by_seq) {
      window.tracks_by_seq = new Map();
      window.minder.stream.on('tracks', (m) => {
        window.tracks_by_seq.set(m.seq, m);
        for (const seq of window.tracks_by_seq.keys()) if (seq < m.seq - 100) window.tracks_by_seq.delete(seq);
      });
    }
    const lone_face = () => {
      const v = window.minder.video;
      const seq = v.frame_header?.seq;
      const near = [0, -1, 1, -2, 2].map((d) => window.tracks_by_seq.get(seq + d)).find(Boolean);
      const tracks = v.bitmap && near;
      const boxes = (tracks?.tracks ?? []).map((t) => t.box.map((n) => n * v.scale()));
      // Alone: the crop holds no other face's middle (a sliver of a face at its edge is no face).
      return boxes.find((b, i) => boxes.every((o, j) => i === j || apart(grow(b, 0.25), grow(o, -0.25))));
    };
    if (blank) {
      ctx.fillStyle = '#808080';
      ctx.fillRect(0, 0, 160, 160);
    } else {
      const end = Date.now() + 30000;
      let face;
      while (!(face = lone_face())) {
        if (Date.now() > end) throw new Error('no face on its own in the live view within 30 s');
        await new Promise((r) => setTimeout(r, 50));
      }
      ctx.drawImage(window.minder.video.bitmap, ...grow(face, 0.25), 0, 0, 160, 160);
    }
    const blob = await canvas.convertToBlob({ type: 'image/jpeg', quality: 0.92 });
    return Array.from(new Uint8Array(await blob.arrayBuffer()));
  }, blank);
  return Buffer.from(bytes);
}

const person_named = async (name) => (await server.api('GET', '/people')).body.people.find((p) => p.name === name);
const samples_of = async (id) => (await server.api('GET', `/people/${id}/samples`)).body.samples;
const card = (page, id) => page.locator(`.cards article.card[data-person="${id}"]`);

/** A person made through the API, with `n` photo samples of live face 0. */
async function person_with_samples(page, name, n) {
  const p = (await server.api('POST', '/people', { name })).body;
  for (let k = 0; k < n; k++) {
    const r = await server.upload(`/people/${p.id}/samples`, await photo(page));
    assert.equal(r.status, 201, `sample upload: ${JSON.stringify(r.body)}`);
  }
  return p;
}

describe('gallery and identities (one server)', () => {
  before(async () => { server = await start_server(); });
  after(async () => { await server?.stop(); });

  test('uploading photos with a new person creates the person with the samples and a thumbnail', async () => {
    const page = await open_dashboard(server);
    const photos = [await photo(page), await photo(page)];
    await page.click('[data-view=gallery]');
    await page.fill('#add-person-name', 'Ada');
    await page.setInputFiles('#add-person-photos', photos.map((buffer, k) => ({ name: `ada-${k}.jpg`, mimeType: 'image/jpeg', buffer })));
    assert.equal(await page.textContent('.add-person button[type=button]'), '2 photos', 'the chosen photos are shown');
    await page.click('.add-person button[type=submit]');
    // The server runs the detector on each photo: slow on a loaded machine. A refusal shows as a toast.
    await page.waitForFunction(() => document.querySelector('.toast.bad')
      || [...document.querySelectorAll('.cards article.card')].some((c) => c.querySelector('input.name').value === 'Ada' && /2 samples/.test(c.textContent)), null, { timeout: 60000 });
    assert.equal(await page.locator('.toast.bad').count(), 0, `no photo refused: ${await page.locator('.toast.bad').allTextContents()}`);
    const ada = await person_named('Ada');
    assert.equal(ada?.samples, 2, 'Ada has both samples');
    // The card's thumbnail is the first sample's image, decoded.
    await page.waitForFunction((id) => document.querySelector(`article.card[data-person="${id}"] .thumb img`)?.naturalWidth > 0, ada.id);
    assert.match(await card(page, ada.id).textContent(), /2 samples/);
    await page.screenshot({ path: screenshot_path('gallery-upload.png') });
    assert.deepEqual(page.errors ?? [], [], 'no uncaught page errors');
    await page.close();
  });

  test('"Add person" whose photos are all refused leaves nobody behind and says why', async () => {
    const page = await open_dashboard(server, 'gallery');
    const blank = await photo(page, { blank: true });
    await page.fill('#add-person-name', 'Zed');
    await page.setInputFiles('#add-person-photos', [0, 1].map((k) => ({ name: `wall-${k}.jpg`, mimeType: 'image/jpeg', buffer: blank })));
    await page.click('.add-person button[type=submit]');
    // Each photo's refusal is named with the server's reason, then the outcome (toasts stay 6 s).
    await page.locator('.toast.bad').filter({ hasText: /wall-1\.jpg: .*face/ }).waitFor({ timeout: 60000 });
    await page.locator('.toast.bad').filter({ hasText: /Zed was not added: the server refused all 2 photos/ }).waitFor();
    assert.equal(await person_named('Zed'), undefined, 'no person without samples is left on the server');
    assert.equal(await page.inputValue('#add-person-name'), 'Zed', 'the name stays for other photos');
    assert.equal(await page.textContent('.add-person button[type=button]'), 'photos…', 'the refused photos are no longer chosen');
    assert.deepEqual(page.errors ?? [], [], 'no uncaught page errors');
    await page.close();
  });

  test('a gallery refresh that lands while a person types keeps what was typed and chosen', async () => {
    const hal = (await server.api('POST', '/people', { name: 'Hal' })).body;
    const page = await open_dashboard(server, 'gallery');
    await card(page, hal.id).waitFor();
    // The answer to the next GET /people is held until the form is filled: what a slow server
    // does to a person who starts typing right after opening the gallery.
    const hold = await hold_request(page, '**/api/v1/people', (request) => request.method() === 'GET');
    const refreshed = page.evaluate(() => window.minder.gallery.refresh());
    await hold.arrived;
    await page.fill('#add-person-name', 'Ivy');
    await page.setInputFiles('#add-person-photos', { name: 'ivy.jpg', mimeType: 'image/jpeg', buffer: Buffer.from('not looked at') });
    await card(page, hal.id).locator('input.name').fill('Hal 2');  // typed, not yet left (no rename yet)
    await hold.release();
    await refreshed;
    assert.equal(await page.inputValue('#add-person-name'), 'Ivy', 'the new name survives the refresh');
    assert.equal(await page.textContent('.add-person button[type=button]'), '1 photo', 'the chosen photo too');
    assert.equal(await page.$eval('#add-person-photos', (input) => input.files.length), 1);
    assert.equal(await card(page, hal.id).locator('input.name').inputValue(), 'Hal 2', 'and the name being typed on a card');
    await page.close();
  });

  test('a photo without a face is refused with the server\'s reason and adds nothing', async () => {
    const page = await open_dashboard(server);
    const bob = await person_with_samples(page, 'Bob', 1);
    const blank = await photo(page, { blank: true });
    await page.click('[data-view=gallery]');
    await card(page, bob.id).locator('input[type=file]').setInputFiles({ name: 'wall.jpg', mimeType: 'image/jpeg', buffer: blank });
    await page.locator('.toast.bad').filter({ hasText: /wall\.jpg: .*face/ }).waitFor({ timeout: 30000 });
    assert.equal((await samples_of(bob.id)).length, 1, 'no sample added');
    await page.close();
  });

  test('rename, delete a sample, set the master and delete a person', async () => {
    const page = await open_dashboard(server);
    const cleo = await person_with_samples(page, 'Cleo', 2);
    const dan = (await server.api('POST', '/people', { name: 'Dan' })).body;
    await page.click('[data-view=gallery]');

    await card(page, cleo.id).locator('input.name').fill('Cleopatra');
    await card(page, cleo.id).locator('input.name').press('Tab');
    assert.ok(await eventually(async () => (await server.api('GET', `/people/${cleo.id}`)).body.name === 'Cleopatra'), 'renamed on the server');

    await card(page, cleo.id).locator('button', { hasText: 'samples' }).click();
    const figures = card(page, cleo.id).locator('figure.sample');
    await page.waitForFunction((id) => document.querySelectorAll(`article.card[data-person="${id}"] figure.sample img[src]`).length === 2, cleo.id);
    const [first] = await samples_of(cleo.id);
    await figures.first().locator('button.x').click();
    await page.waitForFunction((id) => document.querySelectorAll(`article.card[data-person="${id}"] figure.sample`).length === 1, cleo.id);
    assert.deepEqual((await samples_of(cleo.id)).map((s) => s.id).includes(first.id), false, 'that sample is gone');
    assert.equal((await samples_of(cleo.id)).length, 1);

    await card(page, dan.id).locator('button', { hasText: 'master' }).click();
    assert.ok(await eventually(async () => (await server.api('GET', '/master')).body.person?.id === dan.id), 'Dan is the master');
    await card(page, dan.id).locator('.pill', { hasText: 'master' }).waitFor();
    assert.equal(await card(page, cleo.id).locator('.pill').textContent(), 'known');
    await page.screenshot({ path: screenshot_path('gallery-edit.png'), fullPage: true });
    await page.setViewportSize({ width: 820, height: 1180 });
    await page.screenshot({ path: screenshot_path('gallery-tablet.png'), fullPage: true });
    await page.setViewportSize({ width: 1280, height: 800 });

    page.once('dialog', (d) => d.accept());
    await card(page, dan.id).locator('button.danger', { hasText: 'delete' }).click();
    await card(page, dan.id).waitFor({ state: 'detached' });
    assert.equal((await server.api('GET', `/people/${dan.id}`)).status, 404, 'Dan is deleted');
    await page.close();
  });

  test('a wrong identity on a live track is corrected: "this is Y", then "not Y"', async () => {
    const eve = (await server.api('POST', '/people', { name: 'Eve' })).body;
    const [track] = await server_tracks(server);
    assert.ok(track, 'the synthetic source gives a track');
    const page = await open_dashboard(server);
    const row = page.locator(`#people li.person[data-track="${track.id}"]`);
    await row.locator('select').selectOption({ label: 'Eve' });
    await page.locator(`#people li.person[data-track="${track.id}"][data-role=known] b`, { hasText: 'Eve' }).waitFor();
    const identity = async () => (await server.api('GET', '/tracks')).body.tracks.find((t) => t.id === track.id)?.identity;
    assert.equal((await identity()).person_id, eve.id, 'the server has the track as Eve');
    await page.screenshot({ path: screenshot_path('identity-corrected.png') });

    await row.locator('button', { hasText: 'not Eve' }).click();
    await page.locator(`#people li.person[data-track="${track.id}"][data-role=stranger]`).waitFor();
    assert.equal((await identity()).person_id, null, 'the server has the track as a stranger');
    assert.deepEqual(page.errors ?? [], [], 'no uncaught page errors');
    await page.close();
  });
});
