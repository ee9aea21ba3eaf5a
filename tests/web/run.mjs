// ctest entry point of the browser tests: exits 77 (ctest SKIP_RETURN_CODE) with the reason
// when playwright-core (npm ci --prefix tests/web) or Chromium is missing, else runs node --test.
import { spawnSync } from 'node:child_process';
import { accessSync, constants } from 'node:fs';
import { createRequire } from 'node:module';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const kSkip = 77;

try {
  createRequire(join(here, 'package.json')).resolve('playwright-core');
} catch {
  console.log(`SKIP: playwright-core is not installed; run: npm ci --prefix ${here}`);
  process.exit(kSkip);
}
const chromium = process.env.MINDER_CHROMIUM ?? '/usr/bin/chromium';
try {
  accessSync(chromium, constants.X_OK);
} catch {
  console.log(`SKIP: no Chromium at ${chromium} (apt-get install chromium, or set MINDER_CHROMIUM)`);
  process.exit(kSkip);
}
const minderd = process.env.MINDERD && resolve(process.env.MINDERD);
if (minderd) {
  process.env.MINDERD = minderd;  // the tests run from this directory
  try { accessSync(minderd, constants.X_OK); } catch {
    console.log(`FAIL: MINDERD=${minderd} is not an executable (build the minderd target)`);
    process.exit(1);
  }
}
const r = spawnSync(process.execPath, ['--test', '--test-concurrency=1', '--test-reporter=spec', join(here, 'dashboard.test.mjs')],
  { stdio: 'inherit', cwd: here });
process.exit(r.status ?? 1);
