// Browser test of the demo's curve-signature view (web/signature_view.js): in headless Chromium
// it loads the bundled blob, takes the plane-section preset from the keyboard and a curve clicked
// on the rendered surface (canvas points read back from the pixels the surface covers), waits for
// both signatures, and checks from the page's state that each is monotone, has 512 samples over
// theta in [0, 2 pi], and equals the signature of the same vertex cycle computed directly in
// Node with the JS API (to 1e-9); that the library's distance of the two curves is not zero and
// of a curve against itself is; that both are drawn on the surface and in the plot; that Cancel
// stops a computation; that too few points, a curve that is not simple and a torus get readable
// messages; that the last map's source can be loaded; and that the page fits a phone's width. Any
// page error fails the test.
//
//   SMAP_WASM_DIR=build-wasm node tests/web/signature.test.mjs
//
// The screenshots go to $SMAP_TEST_SCRATCH (or a fresh folder under the system's temp dir).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import { openDemo, wasmDir } from './lib/browser.mjs';
import { repositoryRoot } from './lib/static_server.mjs';

const SAMPLES = 512;

const view = (page) => page.evaluate(() => {
    const s = window.smapDemo.signature;
    return {
        state: s.state, error: s.error, picks: s.picks.slice(), cycle: s.cycle.slice(), curveSource: s.curveSource,
        surface: s.surface && { name: s.surface.name, vertices: s.surface.vertices, genus: s.surface.genus },
        curves: s.curves.map((c) => ({ id: c.id, name: c.name, cycle: c.cycle, samples: Array.from(c.samples),
                                       density: Array.from(c.density) })),
        distance: s.distance, plot: s.plot,
    };
});

const settled = (page) => page.waitForFunction(() => ['ready', 'error'].includes(window.smapDemo.signature.state),
    null, { timeout: 120000 });

// Clicks the surface view at (x, y), CSS pixels inside its canvas, and waits for the curve update.
async function pick(page, x, y) {
    const box = await page.locator('#sig-view').boundingBox();
    const before = (await view(page)).picks.length;
    await page.mouse.click(box.x + x, box.y + y);
    await page.waitForFunction((n) => window.smapDemo.signature.picks.length === n + 1, before, { timeout: 30000 });
    await settled(page);
}

// Compute, and wait for the new curve or an error.
async function compute(page) {
    const before = (await view(page)).curves.length;
    await page.click('#sig-compute');
    await page.waitForFunction((n) => window.smapDemo.signature.curves.length > n ||
        window.smapDemo.signature.state === 'error', before, { timeout: 120000 });
    await settled(page);
}

function checkSignature(curve) {
    const psi = curve.samples;
    assert.equal(psi.length, SAMPLES, `${curve.name}: ${SAMPLES} samples`);
    for (let k = 1; k < psi.length; ++k) assert.ok(psi[k] > psi[k - 1], `${curve.name}: Psi increases at sample ${k}`);
    assert.ok(psi[0] >= 0 && psi[0] < 2 * Math.PI, `${curve.name}: Psi(0) = ${psi[0]} in [0, 2 pi)`);
    // Psi(theta + 2 pi) = Psi(theta) + 2 pi: the last sample stays below the first's next turn.
    assert.ok(psi[psi.length - 1] < psi[0] + 2 * Math.PI, `${curve.name}: one turn over [0, 2 pi)`);
    assert.equal(curve.density.length, SAMPLES);
    assert.ok(curve.density.every((d) => d > 0), `${curve.name}: positive density`);
}

test('the signature view computes, plots and compares curve signatures on a genus-0 surface', { timeout: 300000 },
    async (t) => {
        const { page, pageErrors, scratch } = await openDemo(t);
        const { createSmap } = await import(pathToFileURL(path.join(wasmDir, 'smap.mjs')).href);
        const smap = await createSmap();
        const blobBytes = await readFile(path.join(repositoryRoot, 'data', 'blob.glb'));
        const blob = smap.Mesh.fromBytes(new Uint8Array(blobBytes), 'blob.glb');
        t.after(() => blob.dispose());

        // The bundled blob.
        await page.selectOption('#sig-surface', 'blob.glb');
        await page.click('#sig-load');
        await page.waitForFunction(() => window.smapDemo.signature.surface?.name === 'blob.glb' &&
            window.smapDemo.signature.state === 'ready', null, { timeout: 60000 });
        let s = await view(page);
        assert.equal(s.error, null);
        assert.equal(s.surface.vertices, blob.vertexCount);
        assert.equal(s.surface.genus, 0);

        // The preset, from the keyboard: the preset button, then Tab to Compute (the point
        // buttons are disabled while nothing is picked).
        await page.focus('#sig-preset');
        await page.keyboard.press('Tab');
        assert.equal(await page.evaluate(() => document.activeElement.id), 'sig-preset-use', 'Tab reaches Use preset');
        await page.keyboard.press('Enter');
        await page.waitForFunction(() => window.smapDemo.signature.curveSource === 'preset', null, { timeout: 30000 });
        await settled(page);
        await page.keyboard.press('Tab');
        assert.equal(await page.evaluate(() => document.activeElement.id), 'sig-compute', 'Tab reaches Compute');
        await page.keyboard.press('Enter');
        await page.waitForFunction(() => window.smapDemo.signature.curves.length === 1 ||
            window.smapDemo.signature.state === 'error', null, { timeout: 120000 });
        s = await view(page);
        assert.equal(s.error, null, 'the preset curve has a signature');

        // A curve picked on the rendered surface: three points around the middle of the pixels
        // it covers, a third of the way to their edge.
        await page.waitForTimeout(500);
        const covered = await page.evaluate(() => window.smapDemo.signature.coverage());
        assert.ok(covered, 'the surface is drawn');
        const cx = (covered.left + covered.right) / 2, cy = (covered.top + covered.bottom) / 2;
        const r = 0.33 * Math.min(covered.right - covered.left, covered.bottom - covered.top) / 2;
        for (const angle of [90, 210, 330]) {
            const a = angle * Math.PI / 180;
            await pick(page, cx + r * Math.cos(a), cy - r * Math.sin(a));
        }
        s = await view(page);
        assert.equal(s.picks.length, 3);
        assert.ok(s.cycle.length > 6, `the picks close into a curve of ${s.cycle.length} vertices`);
        await compute(page);
        s = await view(page);
        assert.equal(s.error, null, 'the picked curve has a signature');
        assert.equal(s.curves.length, 2);
        await page.waitForTimeout(500);
        await page.screenshot({ path: path.join(scratch, 'signature-view.png'), fullPage: true });

        // Each signature: monotone, 512 samples over theta in [0, 2 pi], and the JS API's own.
        assert.deepEqual(s.plot.thetaRange, [0, 2 * Math.PI], 'theta spans [0, 2 pi] in the plot');
        assert.equal(s.plot.curves, 2);
        for (const curve of s.curves) {
            checkSignature(curve);
            const direct = smap.Signature.compute(blob, curve.cycle);
            try {
                const psi = direct.samples(), density = direct.density();
                const dPsi = Math.max(...curve.samples.map((v, k) => Math.abs(v - psi[k])));
                const dDensity = Math.max(...curve.density.map((v, k) => Math.abs(v - density[k])));
                console.log(`${curve.name}: ${curve.cycle.length} vertices, Psi from ${curve.samples[0].toFixed(4)} to ` +
                            `${curve.samples[SAMPLES - 1].toFixed(4)}; page vs Node: max |dPsi| ${dPsi}, ` +
                            `max |dPsi'| ${dDensity}`);
                assert.ok(dPsi < 1e-9 && dDensity < 1e-9, `${curve.name}: the page's signature is the JS API's`);
            } finally {
                direct.dispose();
            }
        }
        assert.notDeepEqual(s.curves[0].cycle, s.curves[1].cycle, 'two different curves');

        // Both drawn: on the surface in their hues, and in the plot.
        const drawn = await page.evaluate(() => [0, 1].map((i) => ({
            surface: window.smapDemo.signature.hueCount(i), plot: window.smapDemo.signature.plotHueCount(i) })));
        console.log(`pixels in the curves' hues: ${JSON.stringify(drawn)}`);
        for (const [i, d] of drawn.entries()) {
            assert.ok(d.surface > 50, `curve ${i} is drawn on the surface (${d.surface} pixels)`);
            assert.ok(d.plot > 200, `curve ${i} is plotted (${d.plot} pixels)`);
        }

        // The library's distance: the two curves apart, a curve against itself zero.
        const distance = async (first, second) => {
            await page.selectOption('#sig-first', String(first.id));
            await page.selectOption('#sig-second', String(second.id));
            await page.evaluate(() => { window.smapDemo.signature.distance = null; });
            await page.click('#sig-distance');
            await page.waitForFunction(() => window.smapDemo.signature.distance !== null ||
                window.smapDemo.signature.state === 'error', null, { timeout: 60000 });
            const d = (await view(page)).distance;
            assert.ok(d, 'a distance is shown');
            assert.deepEqual([d.first, d.second], [first.id, second.id]);
            return d.distance;
        };
        const apart = await distance(s.curves[0], s.curves[1]);
        const itself = await distance(s.curves[1], s.curves[1]);
        const a = smap.Signature.fromSamples(s.curves[0].samples), b = smap.Signature.fromSamples(s.curves[1].samples);
        const direct = smap.signatureDistance(a, b).distance;
        a.dispose();
        b.dispose();
        console.log(`signature distance: ${s.curves[0].name} to ${s.curves[1].name} ${apart} (Node: ${direct}), ` +
                    `${s.curves[1].name} to itself ${itself}`);
        assert.ok(apart > 1e-2, `different curves are apart (${apart})`);
        assert.ok(Math.abs(apart - direct) < 1e-9, 'the page shows the library\'s distance');
        assert.ok(itself < 1e-9, `a curve is at distance 0 of itself (${itself})`);
        assert.match(await page.textContent('#sig-distance-value'), /d\(.+\) = /);

        // Cancel: a computation stopped at once leaves the kept curves as they were.
        await page.selectOption('#sig-preset', '2');
        await page.click('#sig-preset-use');
        await page.waitForFunction(() => window.smapDemo.signature.curveSource === 'preset' &&
            window.smapDemo.signature.state === 'ready', null, { timeout: 30000 });
        await page.evaluate(() => {
            document.getElementById('sig-compute').click();
            document.getElementById('sig-cancel').click();
        });
        await page.waitForFunction(() => window.smapDemo.signature.state === 'ready' &&
            /cancelled/.test(document.getElementById('sig-status').textContent), null, { timeout: 60000 });
        s = await view(page);
        assert.equal(s.curves.length, 2, 'the cancelled curve is not kept');
        assert.equal(s.error, null);
        assert.equal(s.curveSource, 'preset', 'the curve is still there to compute');

        // Too few points.
        await pick(page, cx, cy);
        await page.click('#sig-compute');
        await page.waitForFunction(() => window.smapDemo.signature.state === 'error', null, { timeout: 30000 });
        assert.match(await page.textContent('#sig-error'), /Too few points: 1 picked/);

        // Not simple: left, right, then the middle, whose paths run back over the first.
        await page.click('#sig-clear');
        await settled(page);
        for (const [x, y] of [[cx - 1.5 * r, cy], [cx + 1.5 * r, cy], [cx, cy]]) await pick(page, x, y);
        await compute(page);
        s = await view(page);
        const notSimple = await page.textContent('#sig-error');
        console.log(`error shown for a curve that is not simple: ${notSimple.split('\n')[0]}`);
        assert.equal(s.state, 'error');
        assert.match(notSimple, /must be simple/);
        assert.equal(s.curves.length, 2);

        // A torus: the library names its genus.
        await page.selectOption('#sig-surface', 'checker_torus.glb');
        await page.click('#sig-load');
        await page.waitForFunction(() => window.smapDemo.signature.surface?.name === 'checker_torus.glb', null,
            { timeout: 60000 });
        await settled(page);
        await page.click('#sig-preset-use');
        await page.waitForFunction(() => window.smapDemo.signature.curveSource === 'preset', null, { timeout: 30000 });
        await settled(page);
        await compute(page);
        const genusMessage = await page.textContent('#sig-error');
        console.log(`error shown for a torus: ${genusMessage}`);
        assert.match(genusMessage, /no curve signatures/);
        assert.match(genusMessage, /genus 1/);
        await page.screenshot({ path: path.join(scratch, 'signature-view-error.png'), fullPage: true });

        // The source of the last map is offered as a surface once a map has run.
        assert.equal(await page.isDisabled('#sig-surface-source'), true, 'no map source before a map ran');
        await page.selectOption('#sample-pair', 'checker_sphere.glb blob.glb');
        await page.click('#run-sample');
        await page.waitForFunction(() => ['done', 'error'].includes(document.body.dataset.state), null, { timeout: 120000 });
        assert.equal(await page.evaluate(() => window.smapDemo.error), null, 'the sample maps');
        await page.selectOption('#sig-surface', 'source');
        await page.click('#sig-load');
        await page.waitForFunction(() => window.smapDemo.signature.surface?.name === 'checker_sphere.glb', null,
            { timeout: 60000 });
        await settled(page);
        s = await view(page);
        assert.equal(s.error, null);
        assert.equal(s.surface.genus, 0);
        assert.equal(s.curves.length, 0, 'a new surface starts without curves');

        // A phone's width: nothing wider than the screen, the view and the plot on it.
        await page.setViewportSize({ width: 390, height: 844 });
        await page.waitForTimeout(500);
        const layout = await page.evaluate(() => ({
            page: document.documentElement.scrollWidth, screen: window.innerWidth,
            view: document.getElementById('sig-view').getBoundingClientRect().width,
            plot: document.getElementById('sig-plot').getBoundingClientRect().width,
        }));
        console.log(`phone layout: ${JSON.stringify(layout)}`);
        assert.ok(layout.page <= layout.screen, `the page fits the phone's width (${layout.page} > ${layout.screen})`);
        assert.ok(layout.view > 300 && layout.plot > 300, 'the view and the plot take the width');
        await page.locator('#signature-view').screenshot({ path: path.join(scratch, 'signature-view-phone.png') });

        assert.deepEqual(pageErrors, [], 'no page errors');
        console.log(`screenshots in ${scratch}`);
    });
