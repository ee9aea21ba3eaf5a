// Robot control against one minderd whose PTZ head and motors are the byte-exact simulators
// behind ptys. Manual pads: press and hold drives (past one command's 500 ms lifetime), release
// stops, outside manual mode the server refuses and the page says so. E-stop: the button and
// the keyboard put the robot in `stopped`, also in the middle of a manual drive. Checked on the
// devices (GET /api/v1/devices/{ptz,motors}: what the drivers sent) and in GET /api/v1/control.
import assert from 'node:assert/strict';
import { after, before, describe, test } from 'node:test';
import { eventually, kTestConfig, open_dashboard, screenshot_path, start_server } from './harness.mjs';

let server;
const ptz = async () => (await server.api('GET', '/devices/ptz')).body.ptz;
const motors = async () => (await server.api('GET', '/devices/motors')).body.motors;
const control = async () => (await server.api('GET', '/control')).body;
const driving = async () => { const m = await motors(); return m.target_left > 0 && m.target_right > 0; };
const wheels_stopped = async () => { const m = await motors(); return m.target_left === 0 && m.target_right === 0; };

/** Presses and holds the pointer on `locator` until the returned release() is called. */
async function hold(page, locator) {
  await locator.scrollIntoViewIfNeeded();
  await locator.hover();
  await page.mouse.down();
  return () => page.mouse.up();
}

/** Opens the dashboard once the simulated devices answer, in `mode`. */
async function open_in_mode(mode) {
  const page = await open_dashboard(server);
  assert.ok(await eventually(async () => typeof (await ptz())?.pan_deg === 'number' && (await motors()) !== undefined), 'devices up');
  await page.click(`.mode [data-mode=${mode}]`);
  await page.waitForSelector(`#robot .robot-state[data-mode=${mode}]`);
  return page;
}

describe('robot control (simulated PTZ head and motors)', () => {
  // The auto controller keeps the head still here (no search sweep, no turning to look at the
  // unnamed faces of the synthetic source), so any motion in auto mode would be the refused pad's.
  const quiet_head = { search_pan_dps: 0, target: { acquire_pan_dps: 0 } };
  before(async () => {
    server = await start_server({ config: { ...kTestConfig, control: quiet_head, devices: { ptz: { driver: 'sim' }, motors: { driver: 'sim' } } } });
  });
  after(async () => { await server?.stop(); });

  test('manual PTZ and wheel pads: press and hold drives, release stops', async () => {
    const page = await open_in_mode('auto');
    // The device links are shown as the server reports them.
    for (const name of ['ptz', 'motors']) await page.waitForSelector(`#devices li[data-device=${name}][data-status=connected]`);
    assert.equal(await page.textContent('#devices .badge'), 'all up');
    const right = page.locator('#robot button.pad[title="PTZ right"]');
    const forward = page.locator('#robot button.pad[title="drive forward"]');

    // The pads stay where they are whatever the state line says: a pointer on a pad stays on it.
    // (Measured within one task of the page, so no control message lands in between.)
    const [top, top_after] = await page.evaluate(() => {
      const pad = document.querySelector('#robot button.pad[title="PTZ right"]');
      const before = pad.getBoundingClientRect().top;
      document.querySelector('#robot .robot-state .reason').textContent = 'a reason too long for one line of the panel '.repeat(6);
      return [before, pad.getBoundingClientRect().top];
    });
    assert.equal(top_after, top, 'a long reason does not move the pads');

    // Not in manual mode: the server refuses (409) and the page says why; nothing moves.
    let release = await hold(page, right);
    await page.locator('.toast.bad').filter({ hasText: /manual/ }).waitFor();
    await release();
    assert.equal((await ptz()).drive_pan_dps, 0, 'the head was not driven in auto mode');

    await page.click('.mode [data-mode=manual]');
    await page.waitForSelector('#robot .robot-state[data-mode=manual]');

    // PTZ: held = panning right on the simulated head, released = stopped.
    const pan0 = (await ptz()).pan_deg;
    release = await hold(page, right);
    assert.ok(await eventually(async () => (await ptz()).drive_pan_dps > 0), 'the head is driven right while held');
    assert.ok(await eventually(async () => (await ptz()).pan_deg > pan0 + 2), 'the simulated head pans right');
    assert.ok(await eventually(async () => (await control()).ptz.pan_speed > 0), 'GET /control reports the manual pan');
    assert.equal(await right.getAttribute('class'), 'pad held');
    await release();
    assert.ok(await eventually(async () => (await ptz()).drive_pan_dps === 0), 'released: the head stops');
    assert.ok(await eventually(async () => (await control()).ptz.pan_speed === 0), 'GET /control reports the stop');

    // Wheels: held for longer than one command lasts (500 ms), the wheels keep turning.
    release = await hold(page, forward);
    assert.ok(await eventually(driving), 'driving forward while held');
    const held_since = Date.now();
    while (Date.now() - held_since < 1200) {
      const m = await motors();
      assert.ok(m.target_left > 0 && m.target_right > 0, `still driving ${Date.now() - held_since} ms into the hold`);
      await new Promise((r) => setTimeout(r, 100));
    }
    const c = await control();
    assert.deepEqual([c.wheels.command, c.wheels.left > 0, c.wheels.right > 0], ['forward', true, true], 'GET /control reports the manual drive');
    await page.screenshot({ path: screenshot_path('manual.png') });
    await release();
    assert.ok(await eventually(wheels_stopped), 'released: the wheels stop');
    assert.ok(await eventually(async () => (await control()).wheels.command === 'stop'), 'GET /control reports the stop');
    // The pads on a tablet in portrait: right under the video, large enough for a finger.
    await page.setViewportSize({ width: 820, height: 1180 });
    await page.screenshot({ path: screenshot_path('manual-tablet.png'), fullPage: true });
    await page.setViewportSize({ width: 1280, height: 800 });
    assert.deepEqual(page.errors ?? [], [], 'no uncaught page errors');
    await page.close();
  });

  test('the e-stop (button and keyboard) puts the robot in stopped, also mid-drive', async () => {
    const page = await open_in_mode('auto');
    const [response] = await Promise.all([page.waitForResponse('**/api/v1/control/stop'), page.click('#estop')]);
    assert.ok(response.ok(), `e-stop answered ${response.status()}`);
    await page.waitForSelector('#robot .robot-state[data-mode=stopped]');
    await page.waitForSelector('.mode button[data-mode=stopped].active');
    assert.equal((await control()).mode, 'stopped');

    // Space while a wheel pad is held: the wheels stop and the mode is stopped.
    await page.click('.mode [data-mode=manual]');
    await page.waitForSelector('#robot .robot-state[data-mode=manual]');
    const release = await hold(page, page.locator('#robot button.pad[title="drive forward"]'));
    assert.ok(await eventually(driving), 'driving forward while held');
    const [keyboard] = await Promise.all([page.waitForResponse('**/api/v1/control/stop'), page.keyboard.press('Space')]);
    assert.ok(keyboard.ok(), 'Space sends the e-stop');
    await page.waitForSelector('#robot .robot-state[data-mode=stopped]');
    assert.ok(await eventually(wheels_stopped), 'the e-stop stops the wheels although the pad is still held');
    assert.equal((await control()).mode, 'stopped');
    await release();
    assert.deepEqual(page.errors ?? [], [], 'no uncaught page errors');
    await page.close();
  });
});
