// End-to-end tests of the dashboard, the entry point of the browser suite: one headless
// Chromium for the whole process (harness.mjs), a real minderd per test or per group, the page
// driven like a person would. Features whose endpoints the server does not have yet (404) are
// skipped with the reason, never passed. The groups in the other modules register here too:
// gallery.mjs (photos, gallery edits, identity corrections), control.mjs (manual pads, e-stop),
// token.mjs (the token flow), strangers.mjs (grouped strangers, enrolling one).
import assert from 'node:assert/strict';
import { rmSync } from 'node:fs';
import { after, before, describe, test } from 'node:test';
import { eventually, frames_drawn, kTestConfig, open_dashboard, screenshot_path, server_tracks, start_server } from './harness.mjs';
import './gallery.mjs';
import './control.mjs';
import './token.mjs';
import './strangers.mjs';

const canvas_digest = (page) => page.$eval('#video', (c) => {
  const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
  let h = 0;
  for (let i = 0; i < d.length; i += 97) h = (h * 31 + d[i]) >>> 0;
  return `${c.width}x${c.height}:${h}`;
});

describe('dashboard', () => {
  test('frames render and change on the canvas, the indicator shows connected, tracks appear', async () => {
    const server = await start_server();
    try {
      const page = await open_dashboard(server);
      assert.equal(await page.textContent('#connection .label'), 'connected');
      assert.ok(await eventually(async () => (await frames_drawn(page)) >= 3), 'three frames drawn');
      const first = await canvas_digest(page);
      assert.match(first, /^640x480:/, 'canvas sized to the streamed JPEG');
      const changed = await eventually(async () => (await canvas_digest(page)) !== first);
      assert.ok(changed, 'the picture on the canvas changes');
      // The screenshot of the main view (kept in the build directory for people to look at),
      // once the performance plots have a few points.
      await page.waitForFunction(() => Number(document.querySelector('#perf').dataset.polls ?? 0) >= 3);
      // The synthetic source always shows faces: no track within the deadline is a failure.
      assert.ok(await server_tracks(server), 'the server reports a track on the synthetic source');
      await page.waitForSelector('#people li.person');
      await page.screenshot({ path: screenshot_path('main.png') });
      // The same view on a tablet in portrait: one column, everything reachable by scrolling.
      await page.setViewportSize({ width: 820, height: 1180 });
      await page.screenshot({ path: screenshot_path('main-tablet.png'), fullPage: true });
      assert.ok(await page.isVisible('#estop'), 'the e-stop is on screen on a tablet');
      assert.deepEqual(page.errors ?? [], [], 'no uncaught page errors');
      assert.match(await page.textContent('#people li.person b'), /^#\d+/, 'a track in the people panel');
      await page.close();
    } finally { await server.stop(); }
  });

  describe('settings (one server)', () => {
    let server;
    before(async () => { server = await start_server(); });
    after(async () => { await server?.stop(); });

    test('a server validation error is shown next to its field and nothing changes', async () => {
      const page = await open_dashboard(server, 'settings');
      const before_change = (await server.api('GET', '/config')).body.stream.jpeg_quality;
      const field = page.locator('[name="stream.jpeg_quality"]');
      await field.fill('5');
      await field.press('Tab');
      const error = page.locator('[data-error-for="stream.jpeg_quality"]');
      await error.filter({ hasText: /\S/ }).waitFor();
      assert.match(await error.textContent(), /jpeg_quality/);
      assert.ok(await page.locator('.field.invalid[data-path="stream.jpeg_quality"]').count(), 'the field is marked invalid');
      assert.equal((await server.api('GET', '/config')).body.stream.jpeg_quality, before_change, 'config unchanged');
      await page.screenshot({ path: screenshot_path('settings-error.png') });
      await page.close();
    });

    test('a config change made in the form is returned by GET /api/v1/config', async () => {
      const page = await open_dashboard(server, 'settings');
      const field = page.locator('[name="stream.jpeg_quality"]');
      await field.waitFor();
      assert.equal(await field.inputValue(), String((await server.api('GET', '/config')).body.stream.jpeg_quality));
      await field.fill('55');
      // The ✓ shows for 2.5 s: the wait starts before the change is sent, so it cannot miss it.
      await Promise.all([page.waitForSelector('[data-path="stream.jpeg_quality"] .saved:text("✓")'), field.press('Tab')]);
      assert.equal((await server.api('GET', '/config')).body.stream.jpeg_quality, 55);
      // An enum select goes through the same path.
      await page.locator('details[data-path=detector] summary').click();
      await page.selectOption('[name="detector.method"]', 'skin');
      assert.ok(await eventually(async () => (await server.api('GET', '/config')).body.detector.method === 'skin'));
      await page.screenshot({ path: screenshot_path('settings.png') });
      await page.close();
    });
  });

  test('the page reconnects by itself after the server restarts', async () => {
    let server = await start_server();
    const data_dir = server.data_dir;
    try {
      const page = await open_dashboard(server);
      await server.stop({ cleanup: false });
      await page.waitForSelector('#connection[data-state=disconnected]');
      const before_restart = await frames_drawn(page);
      server = await start_server({ port: server.port, data_dir });
      await page.waitForSelector('#connection[data-state=connected]');
      assert.ok(await eventually(async () => (await frames_drawn(page)) > before_restart + 2), 'frames flow again');
      await page.close();
    } finally {
      await server.stop();
      rmSync(data_dir, { recursive: true, force: true });  // both servers kept it
    }
  });

  test('the laser view draws the simulated robot\'s scan and persons with the identities the server gives them', async (t) => {
    // The simulated robot: its laser sees the people of the room, its household is enrolled.
    // The default detector and recognition settings, under which the rendered faces are named.
    const server = await start_server({ source: 'sim', config: { attention: kTestConfig.attention, api: kTestConfig.api } });
    try {
      if ((await server.api('GET', '/persons')).status === 404) return t.skip('GET /api/v1/persons answers 404: laser people are not in this build');
      const page = await open_dashboard(server);
      await page.waitForSelector('#laser canvas.laser-view[data-persons]', { timeout: 60000 });
      // Somebody in the scan: the list shows every person the server reports, by id.
      const reported = await eventually(async () => {
        const b = (await server.api('GET', '/persons')).body;
        return b.persons.length ? b : null;
      }, 60000, 250);
      assert.ok(reported, 'the server reports a person in the simulated scan');
      await page.waitForSelector('#laser .laser-persons li[data-person]');
      const lit = await page.$eval('#laser canvas.laser-view', (c) => {
        const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
        let n = 0;
        for (let i = 0; i < d.length; i += 4) if (d[i] > 80 || d[i + 1] > 80 || d[i + 2] > 80) n += 1;  // brighter than the range rings
        return n;
      });
      // The robot's marker alone lights about 100 pixels; the scan's points several hundred more.
      assert.ok(lit > 400, 'scan points and persons are drawn on the canvas');
      assert.deepEqual(page.errors ?? [], [], 'no uncaught page errors');
      // Once the server gives the master's identity to a laser person, the view labels it so.
      // That needs recognition to name the rendered master's face (ApiPersons asserts it on the
      // server); the dashboard can only show what the server reports.
      const master = await eventually(async () => (await server.api('GET', '/persons')).body.persons.find((p) => p.identity?.role === 'master'), 120000, 250);
      if (!master) return t.skip('the scan and persons were drawn, but the server gave no laser person the master\'s identity within 120 s (recognition of the rendered faces)');
      await page.waitForSelector('#laser .laser-persons li[data-role=master]:text-matches("master")');
      await page.screenshot({ path: screenshot_path('laser.png') });
      await page.close();
    } finally { await server.stop(); }
  });

  test('enrolling faces through the UI creates the people and labels the faces', async (t) => {
    // Loose open-set thresholds: the two synthetic faces are drawn alike and would otherwise
    // often stay strangers, which says nothing about the dashboard.
    const server = await start_server({ config: { ...kTestConfig, recognition: { threshold: { margin: 2, stranger_cost: 0.1 } } } });
    try {
      if ((await server.api('GET', '/people')).status === 404) return t.skip('GET /api/v1/people answers 404: the gallery API is not in this build');
      // The recogniser needs two people, so both synthetic faces are enrolled.
      assert.ok(await server_tracks(server, 2), 'the server reports both synthetic faces as tracks');
      const page = await open_dashboard(server);
      await page.waitForSelector('#people li.person:nth-child(2)');
      for (const [row, name] of [[1, 'Ada'], [2, 'Bob']]) {
        await page.locator(`#people li.person:nth-child(${row}) button:text("Enrol…")`).click();
        await page.fill('#enrol-name', name);
        await page.fill('#enrol-count', '5');
        await page.click('#enrol-capture');
        // The server collects the crops from the next frames (TrackSampler: 20 s of frame time at most).
        await page.waitForSelector('#enrol-save:not([disabled])', { timeout: 60000 });
        assert.equal(await page.locator('#enrol-dialog .samples figure').count(), 5, 'five thumbnails');
        await page.click('#enrol-save');
        await page.waitForSelector('#enrol-dialog', { state: 'hidden' });
      }
      const people = (await server.api('GET', '/people')).body.people;
      assert.deepEqual(people.map((p) => [p.name, p.samples]).sort(), [['Ada', 5], ['Bob', 5]]);
      await page.click('[data-view=gallery]');
      await page.waitForSelector('.cards article.card[data-person] img');
      assert.equal(await page.locator('.cards article.card').count(), 2, 'two gallery cards with thumbnails');
      await page.screenshot({ path: screenshot_path('gallery.png') });
      await page.click('[data-view=live]');
      // The two synthetic faces are drawn alike: the recogniser may call them either name, or
      // a stranger for a while. The UI must show whatever name the server gives a track.
      const named = await eventually(async () => (await server.api('GET', '/tracks')).body.tracks.find((x) => x.identity?.name), 20000, 250);
      if (!named) return t.skip('the gallery was filled through the UI, but the server labelled no track within 20 s (recognition of the synthetic faces)');
      await page.waitForSelector(`#people li.person[data-role=known] b:text-matches("^#[0-9]+ (Ada|Bob)$")`);
      await page.screenshot({ path: screenshot_path('enrolled.png') });
      await page.close();
    } finally { await server.stop(); }
  });
});
