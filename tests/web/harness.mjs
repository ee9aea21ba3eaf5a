// Test harness: a real minderd on 127.0.0.1 with a temp data dir, and headless Debian Chromium
// driven by playwright-core with a fresh profile. Paths come from the environment the ctest
// registration sets (MINDERD, MINDER_CHROMIUM, MINDER_WEB_SCREENSHOTS).
import { spawn } from 'node:child_process';
import { mkdtempSync, mkdirSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { after } from 'node:test';
import { chromium } from 'playwright-core';

const repo = resolve(dirname(fileURLToPath(import.meta.url)), '../..');
export const kMinderd = resolve(process.env.MINDERD ?? join(repo, 'build/bin/minderd'));
export const kWebRoot = join(repo, 'web');
export const kChromium = process.env.MINDER_CHROMIUM ?? '/usr/bin/chromium';
export const kScreenshots = process.env.MINDER_WEB_SCREENSHOTS ?? join(tmpdir(), 'minder-web-screenshots');
// Start-up loads the face models (dlib landmarks alone is ~100 MB): slow on a loaded machine.
const kStartTimeoutMs = Number(process.env.MINDER_WEB_START_TIMEOUT_S ?? 90) * 1000;
/** The deadline of a step that names none (page actions, eventually, server_tracks). */
export const kStepTimeoutMs = 30000;
export const kChromiumFlags = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync'];

// No test looks at head pose, and the attention stage's landmark model costs ~5 s per start.
// The Haar detector finds the synthetic source's cartoon faces, so tracks appear without any
// camera or data files, and its results stay the ones these tests were written against.
// 10 fps rather than 30: the Haar detector on every 640×480 frame would take a core on its
// own, and the browser needs the CPU more on a loaded 2-core machine. No rate limit: the tests
// and the page share one client address and poll.
export const kTestSource = 'synthetic?fps=10';
// Attention and eye alignment off: the 100 MB landmark model is not loaded by every test server.
export const kTestConfig = {
  attention: { enabled: false },
  recognition: { normalize: { align_eyes: false } },
  detector: { method: 'haar' },
  api: { rate_limit_per_s: 0 },
};

/**
 * Starts minderd and resolves once it prints `listening on http://HOST:PORT`.
 * `port` 0 picks a free one; pass the previous port to restart on the same address. `host` is
 * the address it binds (0.0.0.0: every interface, so the server is private); the page and the
 * REST calls reach it through 127.0.0.1 either way.
 */
export async function start_server({ host = '127.0.0.1', port = 0, data_dir, source = kTestSource, config = kTestConfig, token } = {}) {
  const dir = data_dir ?? mkdtempSync(join(tmpdir(), 'minder-web-data-'));
  const config_file = join(dir, 'web-test-config.json');
  // This checkout's web/ is served whatever web root the minderd binary was built with.
  writeFileSync(config_file, JSON.stringify({ ...config, api: { ...config.api, web_root: kWebRoot } }));
  const args = ['--listen', `${host}:${port}`, '--data-dir', dir, '--source', source, '--config', config_file, '--log-level', 'info'];
  const child = spawn(kMinderd, args, { stdio: ['ignore', 'ignore', 'pipe'] });
  let log = '';
  const url = await new Promise((ok, fail) => {
    const timer = setTimeout(() => {
      child.kill('SIGKILL');
      fail(new Error(`minderd did not start in ${kStartTimeoutMs / 1000} s:\n${log}`));
    }, kStartTimeoutMs);
    child.stderr.setEncoding('utf8');
    child.stderr.on('data', (chunk) => {
      log += chunk;
      const m = /listening on http:\/\/[^\s]+:(\d+)/.exec(log);
      if (m) { clearTimeout(timer); ok(`http://127.0.0.1:${m[1]}`); }
    });
    child.on('exit', (code) => { clearTimeout(timer); fail(new Error(`minderd exited with ${code}:\n${log}`)); });
    child.on('error', (e) => { clearTimeout(timer); fail(new Error(`cannot start ${kMinderd}: ${e.message}`)); });
  });
  child.removeAllListeners('exit');
  const exited = new Promise((ok) => child.on('exit', ok));
  return {
    url,
    port: Number(new URL(url).port),
    data_dir: dir,
    log: () => log,
    /** A REST call; `token` (default: the one given to start_server) goes as the bearer. */
    async api(method, path, body, bearer = token) {
      const headers = body ? { 'Content-Type': 'application/json' } : {};
      if (bearer) headers.Authorization = `Bearer ${bearer}`;
      const r = await fetch(`${url}/api/v1${path}`, { method, headers, body: body ? JSON.stringify(body) : undefined });
      const text = await r.text();
      return { status: r.status, body: text ? JSON.parse(text) : null };
    },
    /** POSTs `bytes` as the raw body with its content type (a photo upload). */
    async upload(path, bytes, type = 'image/jpeg') {
      const headers = { 'Content-Type': type };
      if (token) headers.Authorization = `Bearer ${token}`;
      const r = await fetch(`${url}/api/v1${path}`, { method: 'POST', headers, body: bytes });
      return { status: r.status, body: await r.json() };
    },
    /** SIGTERM and wait; keeps the data dir unless `cleanup`. */
    async stop({ cleanup = true } = {}) {
      if (child.exitCode === null && child.signalCode === null) child.kill('SIGTERM');
      const timer = setTimeout(() => child.kill('SIGKILL'), 5000);
      await exited;
      clearTimeout(timer);
      if (cleanup && !data_dir) rmSync(dir, { recursive: true, force: true });
    },
  };
}

let shared = null;
// Launching Chromium costs seconds on a loaded machine: every test of the process shares one.
after(async () => { if (shared) await (await shared).close(); });

/** The one browser of this test process (fresh profile), launched on first use, closed after the last test. */
export function browser() {
  shared ??= launch_browser();
  return shared;
}

/** A fresh Chromium profile (removed by close()). */
export async function launch_browser() {
  const profile = mkdtempSync(join(tmpdir(), 'minder-web-profile-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: kChromium,
    headless: true,
    args: kChromiumFlags,
    viewport: { width: 1280, height: 800 },
  });
  // One deadline for every step that names none: generous, because a loaded 2-core machine can
  // take seconds for a click or a REST answer. A passing step never waits it out; a broken one
  // fails in 30 s.
  context.setDefaultTimeout(kStepTimeoutMs);
  return {
    context,
    async page() {
      const page = await context.newPage();
      page.on('pageerror', (e) => { page.errors ??= []; page.errors.push(e); });
      return page;
    },
    async close() {
      await context.close();
      rmSync(profile, { recursive: true, force: true });
    },
  };
}

export function screenshot_path(name) {
  mkdirSync(kScreenshots, { recursive: true });
  return join(kScreenshots, name);
}

/**
 * Holds the first request to `glob` for which `matches(request)` is true until release(), as a
 * slow server would; every other request passes. `arrived` resolves once that request is held;
 * release() lets it go on to the server and removes the route.
 */
export async function hold_request(page, glob, matches) {
  let arrived;
  let go;
  const held = new Promise((ok) => { arrived = ok; });
  const released = new Promise((ok) => { go = ok; });
  let sent = null;  // the held request's route.continue(), once released
  await page.route(glob, async (route) => {
    if (sent || !matches(route.request())) return route.continue();
    sent = released.then(() => route.continue());
    arrived();
    return sent;
  });
  return {
    arrived: held,
    async release() {
      go();
      await sent;  // continued before the route goes: an unrouted request would be continued twice
      await page.unroute(glob);
    },
  };
}

/** Polls `fn` until it returns a truthy value or `ms` pass (then returns the last value). */
export async function eventually(fn, ms = kStepTimeoutMs, every = 200) {
  const end = Date.now() + ms;
  let v;
  do {
    v = await fn();
    if (v) return v;
    await new Promise((r) => setTimeout(r, every));
  } while (Date.now() < end);
  return v;
}

/** Opens the dashboard on `server` in a new tab and waits for the connection indicator to say connected. */
export async function open_dashboard(server, view = '') {
  const page = await (await browser()).page();
  await page.goto(`${server.url}/${view ? `#${view}` : ''}`);
  await page.waitForSelector('#connection[data-state=connected]');
  return page;
}

export const frames_drawn = (page) => page.$eval('#video', (c) => Number(c.dataset.frames ?? 0));

/** Waits until the server itself reports `n` tracks; their list, or null when it does not. */
export async function server_tracks(server, n = 1, ms = kStepTimeoutMs) {
  return eventually(async () => {
    const tracks = (await server.api('GET', '/tracks')).body?.tracks ?? [];
    return tracks.length >= n ? tracks : null;
  }, ms);
}
