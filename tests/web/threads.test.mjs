// Browser test of the threaded module (CMake option SMAP_WASM_THREADS): in headless Chromium, on
// a cross-origin isolated page, createSmap({ threads: true }) loads smap_core_mt.mjs, a
// volumetric map is factored and evaluated on its Web Workers and reproduces an affine boundary
// map inside the solid. Without isolation the wrapper says what the page lacks. Node cannot load
// that module (see wasm/smap.mjs), hence a browser.
//
//   SMAP_WASM_MT_DIR=build-wasm-mt node tests/web/threads.test.mjs
//
// Skipped when that folder holds no threaded module (scripts/test.sh wasm-mt builds it).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync } from 'node:fs';
import { mkdtemp, rm } from 'node:fs/promises';
import os from 'node:os';
import path from 'node:path';
import process from 'node:process';
import { chromium } from 'playwright-core';
import { repositoryRoot, startServer } from './lib/static_server.mjs';

const wasmDir = path.resolve(process.env.SMAP_WASM_MT_DIR ?? path.join(repositoryRoot, 'build-wasm-mt'));
const chromiumPath = process.env.SMAP_CHROMIUM ?? '/usr/bin/chromium';
const built = existsSync(path.join(wasmDir, 'smap_core_mt.wasm'));
const FLAGS = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
    '--disable-background-networking', '--disable-component-update', '--disable-sync'];
const ISOLATION = { 'Cross-Origin-Opener-Policy': 'same-origin', 'Cross-Origin-Embedder-Policy': 'require-corp' };

// Runs in the page: an affine map of the unit icosphere's vertices, extended inside by the MFS
// (offset 0.3 as in tests/volume/test_mfs_maps.cpp), with all threads and with one.
async function affineReproduction(base) {
    const { createSmap } = await import(`${base}smap.mjs`);
    const smap = await createSmap({ threads: true });
    const a = [[1.2, 0.1, -0.2], [0.05, 0.9, 0.3], [0.1, -0.15, 1.1]], shift = [0.3, -0.2, 0.1];
    const affine = (p, i) => [0, 1, 2].map((r) => a[r][0] * p[i] + a[r][1] * p[i + 1] + a[r][2] * p[i + 2] + shift[r]);
    const ball = smap.Mesh.primitive('icosphere', 3, 1.0);
    const map = smap.VolumeMap.create(ball, { offsetRatio: 0.3, threads: 0 });
    const serial = smap.VolumeMap.create(ball, { offsetRatio: 0.3, threads: 1 });
    try {
        const positions = ball.positions();
        const targets = new Float64Array(positions.length);
        for (let i = 0; i < positions.length; i += 3) targets.set(affine(positions, i), i);
        map.solve(targets);
        serial.solve(targets);
        // A deterministic cloud well inside the solid (radius <= 0.7).
        const points = new Float64Array(3 * 2000);
        let seed = 12345;
        const random = () => ((seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648);
        for (let i = 0; i < points.length; i += 3) {
            const p = [random() * 2 - 1, random() * 2 - 1, random() * 2 - 1];
            const scale = 0.7 * Math.cbrt(random()) / Math.hypot(...p);
            points.set(p.map((x) => x * scale), i);
        }
        const { values } = map.evaluate(points);
        const single = serial.evaluate(points).values;
        let error = 0, size = 0, difference = 0;
        for (let i = 0; i < points.length; i += 3) {
            const expected = affine(points, i);
            for (let c = 0; c < 3; c++) {
                error = Math.max(error, Math.abs(values[i + c] - expected[c]));
                difference = Math.max(difference, Math.abs(values[i + c] - single[i + c]));
                size = Math.max(size, Math.abs(expected[c]));
            }
        }
        const info = map.info();
        return { isolated: crossOriginIsolated, cores: navigator.hardwareConcurrency, relativeError: error / size,
                 threadDifference: difference / size, sources: info.sourceCount };
    } finally {
        serial.dispose();
        map.dispose();
        ball.dispose();
    }
}

test('the threaded module maps a solid on Web Workers of a cross-origin isolated page',
    { skip: !built && `no threaded module in ${wasmDir}`, timeout: 180000 }, async (t) => {
        assert.ok(existsSync(chromiumPath), `no Chromium at ${chromiumPath} (apt-get install chromium)`);
        const isolated = await startServer({ mounts: { '/build-wasm-mt/': wasmDir }, headers: ISOLATION });
        const plain = await startServer({ mounts: { '/build-wasm-mt/': wasmDir } });
        const profile = await mkdtemp(path.join(os.tmpdir(), 'smap-chromium-'));
        const context = await chromium.launchPersistentContext(profile, { executablePath: chromiumPath, headless: true, args: FLAGS });
        t.after(async () => {
            await context.close();
            await isolated.close();
            await plain.close();
            await rm(profile, { recursive: true, force: true });
        });

        const page = await context.newPage();
        const pageErrors = [];
        page.on('pageerror', (e) => pageErrors.push(`page error: ${e.message}`));
        page.on('console', (m) => { if (m.type() === 'error') pageErrors.push(`console error: ${m.text()}`); });
        await page.goto(`${isolated.url}/tests/web/lib/blank.html`);
        const result = await page.evaluate(affineReproduction, '/build-wasm-mt/');
        // No timing here: the first calls on fresh Workers run before V8 has optimized their
        // code (bench/bench_volume.cpp under Node measures the threads).
        console.log(`threaded module, ${result.cores} cores: ${result.sources} sources, affine map reproduced to ` +
                    `${result.relativeError.toExponential(2)}`);
        assert.equal(result.isolated, true);
        assert.ok(result.relativeError < 1e-6, `relative error ${result.relativeError}`);
        assert.ok(result.threadDifference < 1e-12, `threads change the map by ${result.threadDifference}`);
        assert.deepEqual(pageErrors, []);

        const unisolated = await context.newPage();
        await unisolated.goto(`${plain.url}/tests/web/lib/blank.html`);
        const message = await unisolated.evaluate(async (base) => {
            const { createSmap } = await import(`${base}smap.mjs`);
            try {
                await createSmap({ threads: true });
                return 'loaded';
            } catch (e) {
                return e.message;
            }
        }, '/build-wasm-mt/');
        assert.match(message, /Cross-Origin-Opener-Policy: same-origin/);
    });
