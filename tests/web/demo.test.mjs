// Browser test of the web demo (web/): headless Chromium (Debian's /usr/bin/chromium) driven by
// playwright-core loads the page from a loopback server, runs the bundled sample, and checks
// that the target is drawn with the transferred texture; then runs the bundled genus-2 pair
// (started from the keyboard) and checks both surfaces' loops and the convergence curve are
// drawn; then feeds it a broken file and a torus and checks the page shows a readable message.
// Any page error fails the test.
//
//   SMAP_WASM_DIR=build-wasm node tests/web/demo.test.mjs
//
// The screenshots go to $SMAP_TEST_SCRATCH (or a fresh folder under the system's temp dir).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import { openDemo, wasmDir } from './lib/browser.mjs';

// A GLB of a torus, made by the wasm module itself (a genus-1 target the genus-0 map refuses).
async function torusGlb() {
    const { createSmap } = await import(pathToFileURL(path.join(wasmDir, 'smap.mjs')).href);
    const smap = await createSmap();
    const torus = smap.Mesh.primitive('torus', 24, 1.0, 0.4);
    try {
        return Buffer.from(torus.save('glb'));
    } finally {
        torus.dispose();
    }
}

test('web demo maps the bundled sample and shows the transferred texture', { timeout: 240000 }, async (t) => {
    const { page, pageErrors, scratch } = await openDemo(t);

    // The bundled sample: the checker sphere onto the blob.
    await page.selectOption('#sample-pair', 'checker_sphere.glb blob.glb');
    await page.click('#run-sample');
    await page.waitForFunction(() => ['done', 'error'].includes(document.body.dataset.state), null, { timeout: 120000 });
    const demo = await page.evaluate(() => ({ error: window.smapDemo.error, report: window.smapDemo.report,
                                               textured: window.smapDemo.targetTextured }));
    assert.equal(demo.error, null, 'the sample maps without an error');
    assert.equal(demo.textured, true, 'the target has texture coordinates and the texture');
    assert.equal(demo.report.quality.flipped_triangles, 0);
    assert.equal(demo.report.quality.bijective, true);

    // Let a few frames render, then read the target canvas back.
    await page.waitForTimeout(800);
    const target = await page.evaluate(() => window.smapDemo.canvasStats('target'));
    const source = await page.evaluate(() => window.smapDemo.canvasStats('source'));
    console.log(`target canvas: ${target.covered} of ${target.pixels} pixels drawn, ${target.colours} colour bins; ` +
                `source canvas: ${source.covered} drawn, ${source.colours} bins`);
    assert.ok(target.covered > 0.05 * target.pixels, 'the target canvas is not blank');
    // A grey, untextured surface shades into a handful of bins; the six charts' checkers give many.
    assert.ok(target.colours >= 24, `the target shows the texture (${target.colours} colour bins)`);
    await page.screenshot({ path: path.join(scratch, 'web-demo.png') });

    // Morph slider and heat map keep something on screen.
    await page.evaluate(() => {
        const slider = document.getElementById('morph');
        slider.value = '1';
        slider.dispatchEvent(new Event('input'));
    });
    await page.check('#heatmap');
    await page.waitForTimeout(400);
    const morphed = await page.evaluate(() => window.smapDemo.canvasStats('source'));
    const heat = await page.evaluate(() => window.smapDemo.canvasStats('target'));
    assert.ok(morphed.covered > 0.05 * morphed.pixels, 'the morphed source is drawn');
    assert.ok(heat.covered > 0.05 * heat.pixels, 'the heat map is drawn');
    await page.screenshot({ path: path.join(scratch, 'web-demo-morph-heatmap.png') });
    await page.uncheck('#heatmap');
    assert.equal(await page.isHidden('#convergence'), true, 'the sphere maps have no convergence curve');


    // Download of the result.
    const [download] = await Promise.all([page.waitForEvent('download'), page.click('#download')]);
    assert.match(download.suggestedFilename(), /blob-textured\.glb$/);

    // Genus 2: the hyperbolic harmonic map, started with the keyboard only.
    await page.evaluate(() => {
        const slider = document.getElementById('morph');
        slider.value = '0';
        slider.dispatchEvent(new Event('input'));
    });
    await page.focus('#sample-pair');
    await page.selectOption('#sample-pair', 'checker_genus2.glb bent_genus2.glb');
    await page.keyboard.press('Tab');
    assert.equal(await page.evaluate(() => document.activeElement.id), 'run-sample', 'Tab reaches the run button');
    const genus2Started = Date.now();
    await page.keyboard.press('Enter');
    await page.waitForFunction(() => window.smapDemo.runs === 2 || document.body.dataset.state === 'error', null,
        { timeout: 120000 });
    const genus2 = await page.evaluate(() => ({ error: window.smapDemo.error, report: window.smapDemo.report,
                                                loops: window.smapDemo.loops, convergence: window.smapDemo.convergence,
                                                textured: window.smapDemo.targetTextured }));
    console.log(`genus-2 pair mapped in ${((Date.now() - genus2Started) / 1000).toFixed(1)} s (map ${genus2.report?.mapSeconds?.toFixed(2)} s), ` +
                `${genus2.report?.iterations} iterations, loops ${JSON.stringify(genus2.loops)}`);
    assert.equal(genus2.error, null, 'the genus-2 pair maps without an error');
    assert.equal(genus2.report.construction, 'hyperbolic');
    assert.equal(genus2.report.certificate.bijective, true);
    assert.equal(genus2.report.quality.flipped_triangles, 0);
    assert.equal(genus2.textured, true, 'the genus-2 target gets the texture');
    assert.deepEqual(genus2.loops, { source: 4, target: 4 }, 'a system of 2g = 4 loops on each surface');
    await page.waitForTimeout(800);
    const loopPixels = await page.evaluate(() => [window.smapDemo.loopPixels('source'), window.smapDemo.loopPixels('target')]);
    console.log(`loop pixels: source ${loopPixels[0]}, target ${loopPixels[1]}`);
    assert.ok(loopPixels[0] > 100 && loopPixels[1] > 100, `the loops are drawn on both views (${loopPixels})`);
    // The map's pairing colours its handle pairs: both handles' hues on both views, and the note
    // names the pairing.
    const hues = await page.evaluate(() => [window.smapDemo.loopHues('source'), window.smapDemo.loopHues('target')]);
    console.log(`loop hues: source ${hues[0]}, target ${hues[1]}`);
    assert.deepEqual(hues[0], [0, 1], 'two handle pairs in two hues on the source');
    assert.deepEqual(hues[1], hues[0], 'the target shows the hues of the source pairs it receives');
    assert.match(await page.textContent('#loops-note'), /pairing -?\d,-?\d/);
    // The pixels counted are the loops': hiding them takes them away.
    await page.uncheck('#loops');
    await page.waitForTimeout(400);
    const hidden = await page.evaluate(() => [window.smapDemo.loopPixels('source'), window.smapDemo.loopPixels('target')]);
    assert.ok(hidden[0] < loopPixels[0] / 10 && hidden[1] < loopPixels[1] / 10, `hidden loops leave no pixels (${hidden})`);
    await page.check('#loops');

    // The convergence curve: one polyline per series, a point per history entry, labelled axes.
    assert.equal(await page.isVisible('#convergence'), true, 'the convergence figure is shown');
    const plot = await page.evaluate(() => {
        const svg = document.getElementById('convergence-plot');
        return {
            curves: [...svg.querySelectorAll('polyline.curve')].map((l) => ({
                series: l.dataset.series, points: l.getAttribute('points').trim().split(/\s+/).length })),
            labels: [...svg.querySelectorAll('text.axis-label')].map((t) => t.textContent),
            ticks: svg.querySelectorAll('text').length,
        };
    });
    const entries = genus2.report.history.length;
    assert.ok(entries >= 2, 'the relaxation took at least one iteration');
    assert.deepEqual(plot.curves, [{ series: 'energy', points: entries }, { series: "mean D'", points: entries },
                                   { series: "max D'", points: entries }]);
    assert.ok(plot.labels.includes('iteration') && plot.labels.includes('harmonic energy') && plot.labels.includes("D'"),
        `axis labels: ${plot.labels}`);
    assert.ok(plot.ticks > 10, 'the axes have tick labels');
    assert.equal(genus2.convergence.iterations, entries - 1);
    await page.screenshot({ path: path.join(scratch, 'web-demo-genus2.png'), fullPage: true });

    // Bad input: readable messages in the page, no exceptions.
    const blob = await page.evaluate(async () => Array.from(new Uint8Array(await (await fetch('../data/blob.glb')).arrayBuffer())));
    await page.setInputFiles('#source-file', { name: 'broken.glb', mimeType: 'model/gltf-binary', buffer: Buffer.from('not a mesh') });
    await page.setInputFiles('#target-file', { name: 'blob.glb', mimeType: 'model/gltf-binary', buffer: Buffer.from(blob) });
    await page.click('#run-files');
    await page.waitForFunction(() => document.body.dataset.state === 'error', null, { timeout: 60000 });
    const parseMessage = await page.textContent('#error');
    assert.match(parseMessage, /could not be read/);
    assert.match(parseMessage, /broken\.glb/);

    await page.setInputFiles('#source-file', { name: 'blob.glb', mimeType: 'model/gltf-binary', buffer: Buffer.from(blob) });
    await page.setInputFiles('#target-file', { name: 'torus.glb', mimeType: 'model/gltf-binary', buffer: await torusGlb() });
    await page.click('#run-files');
    // The page is still in the error state of the previous run: wait for the new message.
    await page.waitForFunction(() => document.body.dataset.state === 'error' &&
        !document.getElementById('error').textContent.includes('broken.glb'), null, { timeout: 60000 });
    const topologyMessage = await page.textContent('#error');
    console.log(`error shown for a torus target: ${topologyMessage.split('\n')[0]}`);
    assert.match(topologyMessage, /cannot be mapped/);
    assert.match(topologyMessage, /genus/);
    await page.screenshot({ path: path.join(scratch, 'web-demo-error.png') });

    assert.deepEqual(pageErrors, [], 'no page errors');
    console.log(`screenshots in ${scratch}`);
});

test('web demo maps the genus-0 C onto the torus through its surgery pair', { timeout: 240000 }, async (t) => {
    const { page, pageErrors, scratch } = await openDemo(t);
    await page.selectOption('#sample-pair', { label: 'a checker C (genus 0) onto the squashed torus: its two ends stand for the handle' });
    await page.click('#run-sample');
    await page.waitForFunction(() => ['done', 'error'].includes(document.body.dataset.state), null, { timeout: 120000 });
    const demo = await page.evaluate(() => ({ error: window.smapDemo.error, report: window.smapDemo.report,
                                               textured: window.smapDemo.targetTextured,
                                               sourceVertices: window.smapDemo.sourceVertices,
                                               images: window.smapDemo.image.length / 3 }));
    assert.equal(demo.error, null, 'the surgery sample maps without an error');
    assert.equal(demo.report.construction, 'pants');
    assert.equal(demo.report.surgery.pairs.length, 1);
    assert.equal(demo.report.quality.bijective, true);
    assert.equal(demo.textured, true, 'the torus shows the C\'s texture');
    // The view shows the map's source (the C without the pair's one-rings), an image per vertex.
    assert.equal(demo.images, demo.sourceVertices);
    await page.evaluate(() => {
        const slider = document.getElementById('morph');
        slider.value = '1';
        slider.dispatchEvent(new Event('input'));
    });
    await page.waitForTimeout(400);
    const morphed = await page.evaluate(() => window.smapDemo.canvasStats('source'));
    assert.ok(morphed.covered > 0.05 * morphed.pixels, 'the C morphed onto the torus is drawn');
    await page.screenshot({ path: path.join(scratch, 'web-demo-surgery.png') });

    // Genus 2 onto genus 2 by pants: the pants view colours both surfaces' two pants, partners
    // alike, and gives the textured views back when it is turned off.
    await page.selectOption('#sample-pair', 'checker_genus2.glb bent_genus2.glb method=pants');
    await page.click('#run-sample');
    await page.waitForFunction(() => window.smapDemo.runs === 2 || document.body.dataset.state === 'error', null,
        { timeout: 120000 });
    const genus2 = await page.evaluate(() => ({ error: window.smapDemo.error, report: window.smapDemo.report }));
    assert.equal(genus2.error, null, 'the genus-2 pants sample maps without an error');
    assert.equal(genus2.report.construction, 'pants');
    assert.equal(genus2.report.quality.bijective, true);
    assert.equal(await page.isDisabled('#pants'), false, 'the pants view is offered for a pants map');
    await page.uncheck('#loops');
    await page.check('#pants');
    await page.waitForTimeout(600);
    const pantsColours = await page.evaluate(() => [window.smapDemo.pantsColours('source'),
                                                    window.smapDemo.pantsColours('target')]);
    console.log(`pants colours: source ${pantsColours[0]}, target ${pantsColours[1]}`);
    assert.deepEqual(pantsColours[0], [0, 1], 'both pants of the source are drawn, each in its colour');
    assert.deepEqual(pantsColours[1], pantsColours[0], 'the target shows the same pants colours');
    assert.equal(await page.isDisabled('#morph'), true, 'the morph waits while the pants view is on');
    await page.screenshot({ path: path.join(scratch, 'web-demo-pants.png') });
    await page.uncheck('#pants');
    await page.waitForTimeout(400);
    const after = await page.evaluate(() => [window.smapDemo.pantsColours('source'), window.smapDemo.pantsColours('target')]);
    assert.deepEqual(after, [[], []], 'turned off, the textured views are back');
    assert.equal(await page.isDisabled('#morph'), false);
    await page.check('#loops');
    assert.deepEqual(pageErrors, [], 'no page errors');
});
