// The strangers section of the gallery view against one minderd with recognition.strangers
// enabled and nobody enrolled: the drawn faces of the synthetic source become strangers with a
// thumbnail, one is enrolled as a person from its card ("Enrol as…"), and the rest forgotten.
import assert from 'node:assert/strict';
import { after, before, describe, test } from 'node:test';
import { eventually, kTestConfig, open_dashboard, screenshot_path, start_server } from './harness.mjs';

let server;

describe('strangers (one server)', () => {
  before(async () => {
    server = await start_server({ config: { ...kTestConfig, recognition: { ...kTestConfig.recognition, strangers: { enabled: true } } } });
  });
  after(async () => { await server?.stop(); });

  test('a stranger the server grouped shows a thumbnail and is enrolled as a person from its card', async () => {
    const first = await eventually(async () => (await server.api('GET', '/strangers')).body?.strangers?.[0], 60000);
    assert.ok(first, 'the server grouped a stranger from the synthetic faces within 60 s');
    const page = await open_dashboard(server, 'gallery');
    const card = page.locator(`#strangers article.card[data-stranger="${first.id}"]`);
    await card.waitFor();
    await card.locator('.thumb img').waitFor();
    assert.match(await card.textContent(), new RegExp(`stranger ${first.id}`));
    assert.match(await page.textContent('#strangers .muted'), /grouped here and forgotten after 30 days/);
    await page.screenshot({ path: screenshot_path('strangers.png'), fullPage: true });

    await card.locator('input[type=text]').fill('Visitor');
    await card.locator('button', { hasText: 'Enrol as…' }).click();
    const visitor = await eventually(async () => (await server.api('GET', '/people')).body.people.find((p) => p.name === 'Visitor'));
    assert.ok(visitor, 'the person exists');
    assert.ok(visitor.samples >= 1, 'with the stranger\'s thumbnails as samples');
    await page.locator(`.cards article.card[data-person="${visitor.id}"]`).waitFor();
    assert.equal((await server.api('GET', `/strangers/${first.id}`)).status, 404, 'the stranger is gone');
    await card.waitFor({ state: 'detached' });

    // "forget all" purges whatever the server has grouped since (new faces keep coming).
    if (await eventually(() => page.isVisible('#strangers-purge'), 15000)) {
      page.once('dialog', (d) => d.accept());
      const [purge] = await Promise.all([page.waitForResponse((r) => r.url().endsWith('/api/v1/strangers/purge')),
        page.click('#strangers-purge')]);
      assert.equal(purge.status(), 200);
    }
    assert.deepEqual(page.errors ?? [], [], 'no uncaught page errors');
    await page.close();
  });
});
