// The token flow against a minderd with both tokens (api.token for changes, api.read_token for
// watching): the page asks for a token, tells a wrong token from a read-only one, keeps the
// token in this tab's sessionStorage only, and works once given the right one.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { browser, eventually, frames_drawn, hold_request, kTestConfig, screenshot_path, start_server } from './harness.mjs';

const kWrite = 'write-secret-7f3a';
const kRead = 'read-secret-91c2';

/** Waits for the token dialog to be open with a message matching `re`. */
async function token_asked(page, re) {
  await page.waitForSelector('#token-dialog[open]');
  await page.locator('#token-message').filter({ hasText: re }).waitFor();
}

async function enter_token(page, value) {
  await page.fill('#token-input', value);
  await page.press('#token-input', 'Enter');  // Enter submits "Use token"
}

test('token: asked for, kept in this tab only, wrong and read-only tokens told apart', async () => {
  const server = await start_server({ config: { ...kTestConfig, api: { token: kWrite, read_token: kRead } }, token: kWrite });
  const chromium = await browser();
  try {
    const page = await chromium.page();
    await page.goto(server.url);
    // The stream's upgrade is refused without a token: the page says so instead of spinning.
    await token_asked(page, /needs a token to watch/);
    assert.notEqual(await page.getAttribute('#connection', 'data-state'), 'connected');

    await enter_token(page, 'not-the-token');
    await token_asked(page, /refused this token/);
    assert.notEqual(await page.getAttribute('#connection', 'data-state'), 'connected');

    // A request sent with the wrong token is answered only after the read token replaced it
    // (held here; a loaded server does it by itself): its 403 must not ask for a token again.
    const hold = await hold_request(page, '**/api/v1/people', (request) => request.headers().authorization === 'Bearer not-the-token');
    const stale = page.evaluate(() => window.minder.gallery.refresh());
    await hold.arrived;

    // The read token: video flows; the token lives in sessionStorage and nowhere else.
    await enter_token(page, kRead);
    await page.waitForSelector('#connection[data-state=connected]');
    await hold.release();
    await stale;
    assert.ok(await eventually(async () => (await frames_drawn(page)) >= 2), 'frames drawn with the read token');
    assert.equal(await page.isVisible('#token-dialog'), false, 'the dialog is closed');
    assert.deepEqual(await page.evaluate(() => [sessionStorage.getItem('minder.token'), localStorage.length, document.cookie]),
      [kRead, 0, '']);
    assert.deepEqual(await chromium.context.cookies(), []);

    // A change with the read token is refused, and the dialog says this token may only watch.
    await page.click('[data-view=gallery]');
    await page.fill('#add-person-name', 'Dora');
    await page.click('.add-person button[type=submit]');
    await token_asked(page, /may watch but not make changes \(POST \/people/);
    await page.screenshot({ path: screenshot_path('token.png') });
    assert.deepEqual((await server.api('GET', '/people')).body.people, [], 'nobody was created');

    // The write token: the same change goes through.
    await enter_token(page, kWrite);
    await page.waitForSelector('#token-dialog', { state: 'hidden' });
    await page.fill('#add-person-name', 'Dora');
    await page.click('.add-person button[type=submit]');
    await page.waitForSelector('.cards article.card input.name[value="Dora"]');
    assert.deepEqual((await server.api('GET', '/people')).body.people.map((p) => p.name), ['Dora']);
    assert.equal((await server.api('POST', '/people', { name: 'Eve' }, kRead)).status, 403, 'the server refuses the read token a write');

    // A reload of the tab keeps the token; a new tab starts without one.
    await page.reload();
    await page.waitForSelector('#connection[data-state=connected]');
    assert.equal(await page.isVisible('#token-dialog'), false, 'no token prompt after a reload');
    const other = await chromium.page();
    await other.goto(server.url);
    await token_asked(other, /needs a token to watch/);
    assert.equal(await other.evaluate(() => sessionStorage.getItem('minder.token')), null);
    assert.deepEqual([...(page.errors ?? []), ...(other.errors ?? [])], [], 'no uncaught page errors');
    await other.close();
    await page.close();
  } finally { await server.stop(); }
});

test('token: a server on every interface with only the write token is private, the page shell is not', async () => {
  const server = await start_server({ host: '0.0.0.0', config: { ...kTestConfig, api: { ...kTestConfig.api, token: kWrite } }, token: kWrite });
  const chromium = await browser();
  try {
    // The shell loads without a token; everything else needs one, reads too.
    for (const path of ['/', '/index.html', '/js/main.js', '/css/app.css', '/favicon.svg']) {
      const r = await fetch(`${server.url}${path}`);
      assert.equal(r.status, 200, `${path} is served without a token`);
    }
    assert.equal((await server.api('GET', '/health', undefined, '')).status, 200);
    for (const path of ['/people', '/config', '/status']) assert.equal((await server.api('GET', path, undefined, '')).status, 401, path);
    assert.equal((await fetch(`${server.url}/metrics`)).status, 401, '/metrics');

    const page = await chromium.page();
    const sockets = [];
    page.on('websocket', (ws) => sockets.push(ws.url()));
    await page.goto(server.url);
    await token_asked(page, /needs a token to watch/);
    await enter_token(page, kWrite);
    await page.waitForSelector('#connection[data-state=connected]');
    assert.ok(await eventually(async () => (await frames_drawn(page)) >= 2), 'frames drawn with the token');
    assert.ok(sockets.some((u) => u.includes(`access_token=${encodeURIComponent(kWrite)}`)), `the stream got the token: ${sockets}`);
    assert.equal(await page.evaluate(() => sessionStorage.getItem('minder.token')), kWrite);

    // Fetches carry it as a bearer.
    const people = page.waitForRequest((r) => r.url().endsWith('/api/v1/people') && r.method() === 'GET');
    await page.evaluate(() => window.minder.gallery.refresh());
    assert.equal((await people).headers().authorization, `Bearer ${kWrite}`);
    assert.deepEqual(page.errors ?? [], [], 'no uncaught page errors');
    await page.close();
  } finally { await server.stop(); }
});
