// What the browser tests of the demo share: headless Chromium (Debian's /usr/bin/chromium, or
// $SMAP_CHROMIUM) driven by playwright-core on the demo page served from a loopback server, with
// every page error, console error and failed request collected, and a scratch folder for
// screenshots ($SMAP_TEST_SCRATCH, or a fresh folder under the system's temp dir).
import assert from 'node:assert/strict';
import { existsSync } from 'node:fs';
import { mkdir, mkdtemp, rm } from 'node:fs/promises';
import os from 'node:os';
import path from 'node:path';
import process from 'node:process';
import { chromium } from 'playwright-core';
import { repositoryRoot, startServer } from './static_server.mjs';

export const wasmDir = path.resolve(process.env.SMAP_WASM_DIR ?? path.join(repositoryRoot, 'build-wasm'));
const chromiumPath = process.env.SMAP_CHROMIUM ?? '/usr/bin/chromium';

const FLAGS = [
    '--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
    '--disable-background-networking', '--disable-component-update', '--disable-sync',
    // WebGL without a GPU: Chromium's software rasterizer, which newer releases only enable
    // when asked.
    '--enable-unsafe-swiftshader', '--use-angle=swiftshader',
];

async function scratchDir() {
    const base = process.env.SMAP_TEST_SCRATCH;
    if (base) {
        await mkdir(base, { recursive: true });
        return base;
    }
    return mkdtemp(path.join(os.tmpdir(), 'smap-web-'));
}

// The demo page, loaded and its wasm module ready: { page, pageErrors, scratch }. Everything is
// closed when the test t ends.
export async function openDemo(t, { viewport = { width: 1280, height: 900 } } = {}) {
    assert.ok(existsSync(path.join(wasmDir, 'smap_core.wasm')),
        `no wasm module in ${wasmDir}: build it first (scripts/test.sh wasm)`);
    assert.ok(existsSync(chromiumPath), `no Chromium at ${chromiumPath} (apt-get install chromium)`);
    const scratch = await scratchDir();
    const server = await startServer({ mounts: { '/build-wasm/': wasmDir } });
    const profile = await mkdtemp(path.join(os.tmpdir(), 'smap-chromium-'));
    const context = await chromium.launchPersistentContext(profile, {
        executablePath: chromiumPath, headless: true, args: FLAGS, viewport,
    });
    t.after(async () => {
        await context.close();
        await server.close();
        await rm(profile, { recursive: true, force: true });
    });

    const page = await context.newPage();
    const pageErrors = [];
    page.on('pageerror', (e) => pageErrors.push(`page error: ${e.message}`));
    page.on('console', (m) => { if (m.type() === 'error') pageErrors.push(`console error: ${m.text()}`); });
    page.on('requestfailed', (r) => pageErrors.push(`request failed: ${r.url()} (${r.failure()?.errorText})`));

    await page.goto(`${server.url}/web/?wasm=/build-wasm/`);
    await page.waitForFunction(() => ['ready', 'error'].includes(document.body.dataset.state), null, { timeout: 60000 });
    assert.equal(await page.evaluate(() => window.smapDemo.error), null, 'the wasm module loads');
    return { page, pageErrors, scratch };
}
