// Browser test of the demo as a tool (web/landmarks.js): two GLBs go in through the file inputs
// (the source a glTF scene of two nodes, one with a transform, and a JPEG texture: the bundled
// data/figure_scene.glb), the pair is mapped, four landmark pairs are placed by clicking points
// of the rendered surfaces, one is deleted from the list and one marker is dragged to another
// point; after each change the page maps again. Then: every pinned source point's image lies
// within 1% of the target's diagonal of its partner, the target shows the texture, the page says
// what it merged when reading the scene, and the saved landmark file gives the same map through
// the native CLI (`smap map --landmarks`). The overlay layout, the bundled pants-map sample (its
// three landmark pairs held, certified) and a phone-sized viewport are checked to draw. Any page error fails
// the test.
//
//   SMAP_WASM_DIR=build-wasm SMAP_CLI=build-release/smap node tests/web/landmarks.test.mjs
//
// The screenshots go to $SMAP_TEST_SCRATCH (or a fresh folder under the system's temp dir).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { readFile, writeFile } from 'node:fs/promises';
import path from 'node:path';
import process from 'node:process';
import { openDemo } from './lib/browser.mjs';
import { repositoryRoot } from './lib/static_server.mjs';

const cli = path.resolve(process.env.SMAP_CLI ?? path.join(repositoryRoot, 'build-release', 'smap'));
const sourceFile = path.join(repositoryRoot, 'data', 'figure_scene.glb');
const targetFile = path.join(repositoryRoot, 'data', 'blob.glb');

const settled = (page) => page.waitForFunction(() => ['done', 'error'].includes(document.body.dataset.state), null,
                                               { timeout: 120000 });

// Waits for the map that follows a landmark change, and for it to be shown.
async function remapped(page, runsBefore) {
    await page.waitForFunction((n) => window.smapDemo.runs > n || document.body.dataset.state === 'error', runsBefore,
                               { timeout: 120000 });
    await settled(page);
    assert.equal(await page.evaluate(() => window.smapDemo.error), null, 'the map with landmarks succeeds');
}

// Points of a view's canvas where the surface is drawn (the page's test hook).
const drawnPoints = (page, role, fractions) =>
    page.evaluate(([r, fs]) => window.smapDemo.drawnPoints(r, fs), [role, fractions]);

async function clickOn(page, role, point) {
    await page.locator(`#${role}-view`).scrollIntoViewIfNeeded();  // mouse coordinates are the viewport's
    const box = await page.locator(`#${role}-view`).boundingBox();
    await page.mouse.click(box.x + point.x, box.y + point.y);
}

// Per landmark, how far its source point's image is from its partner, over the target's diagonal.
const landmarkErrors = (page) => page.evaluate(() => {
    const { landmarks, image, targetPositions: t } = window.smapDemo;
    let lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
    for (let i = 0; i < t.length; i += 3)
        for (let k = 0; k < 3; ++k) [lo[k], hi[k]] = [Math.min(lo[k], t[i + k]), Math.max(hi[k], t[i + k])];
    const diagonal = Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
    return landmarks.pairs.map(({ source: s, target: v }) =>
        Math.hypot(image[3 * s] - t[3 * v], image[3 * s + 1] - t[3 * v + 1], image[3 * s + 2] - t[3 * v + 2]) / diagonal);
});

test('landmarks clicked on both surfaces pin the map, and the saved file repeats it through the CLI', { timeout: 600000 }, async (t) => {
    assert.ok(existsSync(cli), `no native CLI at ${cli} (scripts/test.sh native, or set SMAP_CLI)`);
    const { page, pageErrors, scratch } = await openDemo(t);

    // The two files through the file inputs, then the map without landmarks.
    await page.setInputFiles('#source-file', sourceFile);
    await page.setInputFiles('#target-file', targetFile);
    await page.click('#run-files');
    await settled(page);
    assert.equal(await page.evaluate(() => window.smapDemo.error), null, 'the scene maps onto the blob');
    assert.match(await page.textContent('#load-notes'), /merged 2 primitives of 2 nodes into one surface/,
                 'the page says the scene\'s nodes were merged');
    await page.screenshot({ path: path.join(scratch, 'landmarks-0-mapped.png'), fullPage: true });

    // Four pairs: source and target points at matching places of the drawn silhouettes.
    const fractions = [[0.5, 0.12], [0.3, 0.6], [0.7, 0.6], [0.5, 0.88]];
    const sourcePoints = await drawnPoints(page, 'source', fractions);
    const targetPoints = await drawnPoints(page, 'target', fractions);
    for (let i = 0; i < fractions.length; ++i) {
        const runs = await page.evaluate(() => window.smapDemo.runs);
        await clickOn(page, 'source', sourcePoints[i]);
        assert.ok(await page.evaluate(() => window.smapDemo.landmarks.pending !== null), `landmark ${i + 1} waits for its partner`);
        await clickOn(page, 'target', targetPoints[i]);
        await remapped(page, runs);
        assert.equal(await page.evaluate(() => window.smapDemo.landmarks.pairs.length), i + 1);
    }
    await page.screenshot({ path: path.join(scratch, 'landmarks-1-four-pairs.png'), fullPage: true });

    // Delete the fourth from the list (its button, from the keyboard).
    let runs = await page.evaluate(() => window.smapDemo.runs);
    await page.focus('#landmark-list button[data-landmark="3"]');
    await page.keyboard.press('Enter');
    await remapped(page, runs);
    assert.equal(await page.evaluate(() => window.smapDemo.landmarks.pairs.length), 3, 'three pairs after the delete');

    // Drag the first pair's target marker to another drawn point.
    const before = await page.evaluate(() => window.smapDemo.landmarks.pairs[0].target);
    const from = await page.evaluate(() => window.smapDemo.screenOf('target', window.smapDemo.landmarks.pairs[0].target));
    const [to] = await drawnPoints(page, 'target', [[0.45, 0.25]]);
    await page.locator('#target-view').scrollIntoViewIfNeeded();  // the delete's focus scrolled the page
    const box = await page.locator('#target-view').boundingBox();
    runs = await page.evaluate(() => window.smapDemo.runs);
    await page.mouse.move(box.x + from.x, box.y + from.y);
    await page.mouse.down();
    for (let k = 1; k <= 8; ++k)
        await page.mouse.move(box.x + from.x + (to.x - from.x) * k / 8, box.y + from.y + (to.y - from.y) * k / 8);
    await page.mouse.up();
    await remapped(page, runs);
    const pairs = await page.evaluate(() => window.smapDemo.landmarks.pairs);
    assert.notEqual(pairs[0].target, before, 'the drag moved the landmark');
    console.log(`landmarks: ${JSON.stringify(pairs)}`);

    // Every pinned point lands on its partner.
    const errors = await landmarkErrors(page);
    console.log(`landmark images from their partners: ${errors.map((e) => `${(100 * e).toFixed(4)}%`).join(', ')} of the diagonal`);
    assert.equal(errors.length, 3);
    for (const [i, e] of errors.entries()) assert.ok(e < 0.01, `landmark ${i + 1}: ${e} of the diagonal`);
    const demo = await page.evaluate(() => ({ report: window.smapDemo.report, textured: window.smapDemo.targetTextured }));
    assert.equal(demo.report.quality.bijective, true, 'certified bijective');
    assert.equal(demo.textured, true, 'the target has the transferred texture');
    await page.waitForTimeout(600);
    const target = await page.evaluate(() => window.smapDemo.canvasStats('target'));
    assert.ok(target.colours >= 24, `the target shows the texture (${target.colours} colour bins)`);
    assert.match(await page.textContent('#verdict'), /one-to-one.*All 3 pinned points land on their partners/s);
    await page.screenshot({ path: path.join(scratch, 'landmarks-2-dragged.png'), fullPage: true });

    // The saved landmark file, through the CLI: the same map.
    const [download] = await Promise.all([page.waitForEvent('download'), page.click('#landmark-save')]);
    const saved = path.join(scratch, 'page.landmarks.json');
    await download.saveAs(saved);
    assert.deepEqual(JSON.parse(await readFile(saved, 'utf8')), pairs.map((p) => [p.source, p.target]));
    const mapFile = path.join(scratch, 'cli-map.json');
    execFileSync(cli, ['map', sourceFile, targetFile, '-o', mapFile, '--landmarks', saved], { stdio: 'pipe' });
    const cliMap = JSON.parse(await readFile(mapFile, 'utf8'));
    const { image, targetPositions, triangles } = await page.evaluate(() => {
        const d = window.smapDemo;
        return { image: Array.from(d.image), targetPositions: Array.from(d.targetPositions), triangles: Array.from(d.targetTriangles) };
    });
    assert.equal(cliMap.forward.face.length, image.length / 3, 'the same source vertices');
    let worst = 0, lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
    for (let i = 0; i < targetPositions.length; i += 3)
        for (let k = 0; k < 3; ++k) [lo[k], hi[k]] = [Math.min(lo[k], targetPositions[i + k]), Math.max(hi[k], targetPositions[i + k])];
    const diagonal = Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
    cliMap.forward.face.forEach((f, v) => {
        const b = cliMap.forward.barycentric[v];
        let d2 = 0;
        for (let k = 0; k < 3; ++k) {
            let p = 0;
            for (let c = 0; c < 3; ++c) p += b[c] * targetPositions[3 * triangles[3 * f + c] + k];
            d2 += (p - image[3 * v + k]) ** 2;
        }
        worst = Math.max(worst, Math.sqrt(d2) / diagonal);
    });
    console.log(`CLI map against the page's: worst image distance ${worst.toExponential(2)} of the diagonal`);
    assert.ok(worst < 1e-4, `the CLI's map with the saved landmarks is the page's (${worst})`);

    // Overlay layout: one view, the source's wireframe over the target.
    await page.selectOption('#layout', 'overlay');
    await page.waitForTimeout(500);
    assert.equal(await page.isHidden('#source-panel'), true, 'the overlay shows one view');
    const overlay = await page.evaluate(() => window.smapDemo.canvasStats('target'));
    assert.ok(overlay.covered > 0.05 * overlay.pixels, 'the overlay is drawn');
    await page.screenshot({ path: path.join(scratch, 'landmarks-3-overlay.png'), fullPage: true });
    await page.selectOption('#layout', 'side-by-side');

    // The bundled pants-map sample: three poles pinned, through consistent pants decompositions.
    await page.selectOption('#sample-pair',
                            'checker_sphere.glb blob.glb landmarks=checker_sphere_to_blob.three_poles.landmarks.json method=pants');
    runs = await page.evaluate(() => window.smapDemo.runs);
    await page.click('#run-sample');
    await remapped(page, runs);
    assert.equal(await page.evaluate(() => window.smapDemo.report.construction), 'pants');
    const pantsErrors = await landmarkErrors(page);
    assert.equal(pantsErrors.length, 3, 'the sample\'s three landmark pairs');
    assert.equal(await page.evaluate(() => window.smapDemo.report.quality.bijective), true, 'the pants map is certified');
    for (const [i, e] of pantsErrors.entries()) assert.ok(e < 0.01, `pants map, landmark ${i + 1}: ${e} of the diagonal`);
    await page.screenshot({ path: path.join(scratch, 'landmarks-4-pants.png'), fullPage: true });

    // A phone-sized viewport: the views stack and still draw, nothing is wider than the screen.
    await page.setViewportSize({ width: 390, height: 844 });
    await page.waitForTimeout(600);
    const phone = await page.evaluate(() => ({ width: document.documentElement.scrollWidth,
                                               source: window.smapDemo.canvasStats('source') }));
    assert.ok(phone.width <= 390 + 1, `no horizontal scrolling on a phone (${phone.width} px wide)`);
    assert.ok(phone.source.covered > 0.05 * phone.source.pixels, 'the source view draws on a phone');
    await page.screenshot({ path: path.join(scratch, 'landmarks-5-phone.png'), fullPage: true });

    assert.deepEqual(pageErrors, [], 'no page errors');
    await writeFile(path.join(scratch, 'landmarks-result.json'), JSON.stringify({ pairs, errors, worst }, null, 2));
});
