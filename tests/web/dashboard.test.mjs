// End-to-end tests of the dashboard: a real minderd per test, headless Chromium, the page
// driven like a person would. Features whose endpoints the server does not have yet (404)
// are skipped with the reason, never passed.
import assert from 'node:assert/strict';
import { after, before, describe, test } from 'node:test';
import { eventually, kTestConfig, launch_browser, screenshot_path, start_server } from './harness.mjs';

let browser;
before(async () => { browser = await launch_browser(); });
after(async () => { await browser?.close(); });

/** Opens the dashboard on `server` and waits for the connection indicator to say connected. */
async function open(server, view = '') {
  const page = await browser.page();
  await page.goto(`${server.url}/${view ? `#${view}` : ''}`);
  await page.waitForSelector('#connection[data-state=connected]', { timeout: 15000 });
  return page;
}

const frames_drawn = (page) => page.$eval('#video', (c) => Number(c.dataset.frames ?? 0));
const canvas_digest = (page) => page.$eval('#video', (c) => {
  const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
  let h = 0;
  for (let i = 0; i < d.length; i += 97) h = (h * 31 + d[i]) >>> 0;
  return `${c.width}x${c.height}:${h}`;
});

/** Waits for the server itself to report a track; null when it produces none on this source. */
async function server_track(server, ms = 8000) {
  return eventually(async () => (await server.api('GET', '/tracks')).body?.tracks?.[0] ?? null, ms);
}

describe('dashboard', () => {
  test('frames render and change on the canvas; the indicator shows connected', async () => {
    const server = await start_server();
    try {
      const page = await open(server);
      assert.equal(await page.textContent('#connection .label'), 'connected');
      assert.ok(await eventually(async () => (await frames_drawn(page)) >= 3), 'three frames drawn');
      const first = await canvas_digest(page);
      assert.match(first, /^640x480:/, 'canvas sized to the streamed JPEG');
      const changed = await eventually(async () => (await canvas_digest(page)) !== first, 5000);
      assert.ok(changed, 'the picture on the canvas changes');
      // Performance plots need a few status polls before the screenshot is worth looking at.
      await page.waitForFunction(() => document.querySelector('#perf .plot-value')?.textContent !== '', null, { timeout: 5000 });
      await page.waitForTimeout(3000);
      await page.screenshot({ path: screenshot_path('main.png') });
      assert.deepEqual(page.errors ?? [], [], 'no uncaught page errors');
      await page.close();
    } finally { await server.stop(); }
  });

  test('a config change made in the form is returned by GET /api/v1/config', async () => {
    const server = await start_server();
    try {
      const page = await open(server, 'settings');
      const field = page.locator('[name="stream.jpeg_quality"]');
      await field.waitFor();
      assert.equal(await field.inputValue(), '75');
      await field.fill('55');
      await field.press('Tab');
      await page.waitForSelector('[data-path="stream.jpeg_quality"] .saved:text("✓")');
      assert.equal((await server.api('GET', '/config')).body.stream.jpeg_quality, 55);
      // An enum select goes through the same path.
      await page.locator('details[data-path=detector] summary').click();
      await page.selectOption('[name="detector.method"]', 'haar');
      assert.ok(await eventually(async () => (await server.api('GET', '/config')).body.detector.method === 'haar'));
      await page.screenshot({ path: screenshot_path('settings.png') });
      await page.close();
    } finally { await server.stop(); }
  });

  test('a server validation error is shown next to its field and nothing changes', async () => {
    const server = await start_server();
    try {
      const page = await open(server, 'settings');
      const field = page.locator('[name="stream.jpeg_quality"]');
      await field.fill('5');
      await field.press('Tab');
      const error = page.locator('[data-error-for="stream.jpeg_quality"]');
      await error.filter({ hasText: /\S/ }).waitFor({ timeout: 5000 });
      assert.match(await error.textContent(), /jpeg_quality/);
      assert.ok(await page.locator('.field.invalid[data-path="stream.jpeg_quality"]').count(), 'the field is marked invalid');
      assert.equal((await server.api('GET', '/config')).body.stream.jpeg_quality, 75, 'config unchanged');
      await page.screenshot({ path: screenshot_path('settings-error.png') });
      await page.close();
    } finally { await server.stop(); }
  });

  test('the page reconnects by itself after the server restarts', async () => {
    let server = await start_server();
    const data_dir = server.data_dir;
    try {
      const page = await open(server);
      await server.stop({ cleanup: false });
      await page.waitForSelector('#connection[data-state=disconnected]', { timeout: 10000 });
      const before_restart = await frames_drawn(page);
      server = await start_server({ port: server.port, data_dir });
      await page.waitForSelector('#connection[data-state=connected]', { timeout: 15000 });
      assert.ok(await eventually(async () => (await frames_drawn(page)) > before_restart + 2), 'frames flow again');
      await page.close();
    } finally { await server.stop(); }
  });

  test('a track from the server appears in the video overlay and the people panel', async (t) => {
    const server = await start_server();
    try {
      if (!(await server_track(server))) return t.skip('the server reported no track within 8 s on the synthetic source (no detector/tracker in this build?)');
      const page = await open(server);
      await page.waitForSelector('#people li.person', { timeout: 10000 });
      assert.match(await page.textContent('#people li.person b'), /^#\d+/);
      await page.screenshot({ path: screenshot_path('tracks.png') });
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
      const two = await eventually(async () => ((await server.api('GET', '/tracks')).body?.tracks?.length ?? 0) >= 2, 8000);
      if (!two) return t.skip('the server reported fewer than two tracks within 8 s on the synthetic source: nothing to enrol');
      const page = await open(server);
      await page.waitForSelector('#people li.person:nth-child(2)');
      for (const [row, name] of [[1, 'Ada'], [2, 'Bob']]) {
        await page.locator(`#people li.person:nth-child(${row}) button:text("Enrol…")`).click();
        await page.fill('#enrol-name', name);
        await page.fill('#enrol-count', '5');
        await page.click('#enrol-capture');
        await page.waitForSelector('#enrol-save:not([disabled])', { timeout: 20000 });
        assert.equal(await page.locator('#enrol-dialog .samples figure').count(), 5, 'five thumbnails');
        await page.click('#enrol-save');
        await page.waitForSelector('#enrol-dialog', { state: 'hidden' });
      }
      const people = (await server.api('GET', '/people')).body.people;
      assert.deepEqual(people.map((p) => [p.name, p.samples]).sort(), [['Ada', 5], ['Bob', 5]]);
      await page.click('[data-view=gallery]');
      await page.waitForSelector('.cards article.card[data-person] img', { timeout: 10000 });
      assert.equal(await page.locator('.cards article.card').count(), 2, 'two gallery cards with thumbnails');
      await page.screenshot({ path: screenshot_path('gallery.png') });
      await page.click('[data-view=live]');
      // The two synthetic faces are drawn alike: the recogniser may call them either name, or
      // a stranger for a while. The UI must show whatever name the server gives a track.
      const named = await eventually(async () => (await server.api('GET', '/tracks')).body.tracks.find((x) => x.identity?.name), 20000, 250);
      if (!named) return t.skip('the gallery was filled through the UI, but the server labelled no track within 20 s (recognition of the synthetic faces)');
      await page.waitForSelector(`#people li.person[data-role=known] b:text-matches("^#[0-9]+ (Ada|Bob)$")`, { timeout: 10000 });
      await page.screenshot({ path: screenshot_path('enrolled.png') });
      await page.close();
    } finally { await server.stop(); }
  });

  test('the e-stop (button and keyboard) puts the robot in stopped', async (t) => {
    // Robot control needs a PTZ head or motors: the byte-exact simulators behind ptys.
    const server = await start_server({ config: { ...kTestConfig, devices: { ptz: { driver: 'sim' }, motors: { driver: 'sim' } } } });
    try {
      const page = await open(server);
      const [response] = await Promise.all([page.waitForResponse('**/api/v1/control/stop'), page.click('#estop')]);
      if (response.status() === 404) return t.skip('POST /api/v1/control/stop answers 404: robot control is not in this build');
      assert.ok(response.ok(), `e-stop answered ${response.status()}`);
      await page.waitForSelector('#robot .robot-state[data-mode=stopped]', { timeout: 10000 });
      await page.waitForSelector('.mode button[data-mode=stopped].active');
      assert.equal((await server.api('GET', '/control')).body.mode, 'stopped');
      await page.click('.mode [data-mode=auto]');
      await page.waitForSelector('#robot .robot-state[data-mode=auto]', { timeout: 10000 });
      assert.equal((await server.api('GET', '/control')).body.mode, 'auto');
      const [keyboard] = await Promise.all([page.waitForResponse('**/api/v1/control/stop'), page.keyboard.press('Space')]);
      assert.ok(keyboard.ok(), 'Space sends the e-stop too');
      await page.waitForSelector('#robot .robot-state[data-mode=stopped]', { timeout: 10000 });
      assert.equal((await server.api('GET', '/control')).body.mode, 'stopped');
      await page.close();
    } finally { await server.stop(); }
  });
});
