// Browser test of the demo's map by feature curves (web/feature_curves.js, segmentation transfer):
// in headless Chromium it maps the bundled checker sphere onto the blob, puts two curves on each
// surface (the plane section across the longest axis, and a loop of three points clicked on the
// rendered surface where it lies farthest from that section), presses "Map by curves", and checks
// from the page's state that the report's construction is 'curves' with 3 patches, the map is
// certified bijective, the texture shows on the target, the curves are drawn in the pairs' hues
// and the pairing is worded; that the CURVES.json files the page saves reproduce the page's map
// through the JS API in Node (the same forward table, to 1e-12); that Cancel stops a map by
// curves; and that different curve counts, a patch bounded by three curves (loaded from a
// CURVES.json of three vertex links) and a torus get the library's messages. Any page error fails it.
//
//   SMAP_WASM_DIR=build-wasm node tests/web/curves.test.mjs
//
// The screenshots go to $SMAP_TEST_SCRATCH (or a fresh folder under the system's temp dir).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import { openDemo, wasmDir } from './lib/browser.mjs';
import { repositoryRoot } from './lib/static_server.mjs';

const curvesState = (page) => page.evaluate(() => {
    const s = window.smapDemo.featureCurves;
    const side = (r) => ({ name: s[r].name, curves: s[r].curves.map((c) => c.cycle.slice()), picks: s[r].picks.slice(),
                           pending: s[r].pending ? s[r].pending.cycle.slice() : null });
    return { source: side('source'), target: side('target'), mapped: s.mapped, waiting: s.waiting };
});

const idle = (page) => page.waitForFunction(() => window.smapDemo.featureCurves.waiting === 0 &&
    ['done', 'ready', 'error'].includes(document.body.dataset.state), null, { timeout: 60000 });

// The plane section across the longest axis on the role's surface.
async function addSection(page, role) {
    const before = (await curvesState(page))[role].curves.length;
    await page.selectOption('#curve-role', role);
    await page.selectOption('#curve-preset', '0');
    await page.click('#curve-preset-add');
    await page.waitForFunction(([r, n]) => window.smapDemo.featureCurves[r].curves.length === n + 1 ||
        document.body.dataset.state === 'error', [role, before], { timeout: 60000 });
    await idle(page);
}

// A loop of three clicked points on the role's view, around a point of the view far from the
// curves already drawn on it (each of the three on the surface and off those curves). Spots are
// tried from the farthest on until the three shortest paths close into a simple curve apart from
// the others (paths between picks can run over each other near a pick).
async function addClickedLoop(page, role) {
    const canvas = page.locator(`#${role}-view`);
    await canvas.scrollIntoViewIfNeeded();  // the clicks below are in the viewport's coordinates
    const box = await canvas.boundingBox();
    const radius = 35;
    const spots = await page.evaluate(([r, w, h, radius]) => {
        const s = window.smapDemo.featureCurves;
        const taken = new Set(s[r].curves.flatMap((c) => c.cycle));
        const drawn = s[r].curves.flatMap((c) => c.cycle.map((u) => s.screenOf(r, u)));
        const found = [];
        for (let y = 0.1 * h; y < 0.9 * h; y += h / 40)
            for (let x = 0.1 * w; x < 0.9 * w; x += w / 40) {
                const ring = [90, 210, 330].map((angle) => [x + radius * Math.cos(angle * Math.PI / 180),
                                                             y - radius * Math.sin(angle * Math.PI / 180)]);
                const vertices = ring.map(([px, py]) => s.vertexAt(r, px, py));
                if (vertices.some((v) => v < 0 || taken.has(v)) || new Set(vertices).size < 3) continue;
                // The screen distance to the nearest drawn vertex of a kept curve (without
                // curves: the nearer the middle of the view, the better).
                const d = drawn.length ? Math.min(...ring.flatMap(([px, py]) => drawn.map((p) => Math.hypot(p.x - px, p.y - py))))
                    : -Math.hypot(x - w / 2, y - h / 2);
                found.push({ ring, d });
            }
        // The best spots, each two radii from the ones before.
        const spread = [];
        for (const f of found.sort((p, q) => q.d - p.d))
            if (spread.every((g) => Math.hypot(g.ring[0][0] - f.ring[0][0], g.ring[0][1] - f.ring[0][1]) > 2 * radius))
                spread.push(f);
        return spread.slice(0, 8);
    }, [role, box.width, box.height, radius]);
    assert.ok(spots.length > 0, `the ${role} is drawn`);
    await page.selectOption('#curve-role', role);
    for (const { ring } of spots) {
        for (const [x, y] of ring) {
            const before = (await curvesState(page))[role].picks.length;
            await page.mouse.click(box.x + x, box.y + y);
            await page.waitForFunction(([r, n]) => window.smapDemo.featureCurves[r].picks.length === n + 1, [role, before],
                { timeout: 30000 });
            await idle(page);
        }
        const side = (await curvesState(page))[role];
        const taken = new Set(side.curves.flat());
        const cycle = side.pending ?? [];
        if (cycle.length >= 3 && new Set(cycle).size === cycle.length && !cycle.some((v) => taken.has(v))) {
            await page.click('#curve-add-picked');
            await idle(page);
            return;
        }
        console.log(`${role}: the clicks at ${ring.map(([x, y]) => `(${x.toFixed(0)}, ${y.toFixed(0)})`)} close into ` +
                    `${cycle.length} vertices, ${new Set(cycle).size} distinct; trying another spot`);
        // The button's own click handler, without Playwright scrolling the page to it and back.
        for (let k = 0; k < 3; ++k) {
            await page.evaluate(() => document.getElementById('curve-undo').click());
            await idle(page);
        }
    }
    assert.fail(`no simple loop of three clicks found on the ${role}`);
}

// The links of the vertices farthest along +x, -x and +y: three simple closed vertex cycles, apart
// from each other on a closed surface of a few hundred vertices or more.
function farApartVertexLinks(positions, triangles) {
    const n = positions.length / 3;
    const extreme = (axis, sign) => {
        let best = 0;
        for (let v = 1; v < n; ++v) if (sign * positions[3 * v + axis] > sign * positions[3 * best + axis]) best = v;
        return best;
    };
    const link = (v) => {
        const next = new Map();
        for (let t = 0; t < triangles.length; t += 3)
            for (let k = 0; k < 3; ++k)
                if (triangles[t + k] === v) next.set(triangles[t + (k + 1) % 3], triangles[t + (k + 2) % 3]);
        const start = next.keys().next().value;
        const cycle = [start];
        for (let u = next.get(start); u !== start; u = next.get(u)) cycle.push(u);
        assert.equal(cycle.length, next.size, `the link of vertex ${v} is one cycle`);
        return cycle;
    };
    const loops = [extreme(0, 1), extreme(0, -1), extreme(1, 1)].map(link);
    const all = loops.flat();
    assert.equal(new Set(all).size, all.length, 'the three links are disjoint');
    return loops;
}

// Waits for the map's result or for a new error (the page may still show the last one).
async function mapByCurves(page) {
    const [runs, before] = await page.evaluate(() => [window.smapDemo.runs, JSON.stringify(window.smapDemo.error)]);
    await page.click('#map-curves');
    await page.waitForFunction(([n, shown]) => window.smapDemo.runs > n ||
        (document.body.dataset.state === 'error' && JSON.stringify(window.smapDemo.error) !== shown), [runs, before],
        { timeout: 180000 });
}

// The CURVES.json the page saves for a role, parsed.
async function saveCurves(page, role) {
    await page.selectOption('#curve-role', role);
    const [download] = await Promise.all([page.waitForEvent('download'), page.click('#curve-save')]);
    const text = await readFile(await download.path(), 'utf8');
    return { name: download.suggestedFilename(), doc: JSON.parse(text) };
}

test('the demo maps a genus-0 pair by feature curves picked on both surfaces', { timeout: 600000 }, async (t) => {
    const { createSmap } = await import(pathToFileURL(path.join(wasmDir, 'smap.mjs')).href);
    const smap = await createSmap();
    const loadMesh = async (name) => smap.Mesh.fromBytes(new Uint8Array(await readFile(path.join(repositoryRoot, 'data', name))), name);
    const { page, pageErrors, scratch } = await openDemo(t);

    // A map first: its source and target are the surfaces the curves go on.
    await page.selectOption('#sample-pair', 'checker_sphere.glb blob.glb');
    await page.click('#run-sample');
    await page.waitForFunction(() => ['done', 'error'].includes(document.body.dataset.state), null, { timeout: 120000 });
    assert.equal(await page.evaluate(() => window.smapDemo.error), null, 'the sample maps');
    assert.equal(await page.evaluate(() => window.smapDemo.report.construction), 'sphere');

    // Clicks on the views pick curve points (by default they place landmarks).
    await page.check('input[name="click-mode"][value="curves"]');
    for (const role of ['source', 'target']) {
        await addSection(page, role);
        await addClickedLoop(page, role);
    }
    let s = await curvesState(page);
    console.log(`curves: source ${s.source.curves.map((c) => c.length)} vertices, target ${s.target.curves.map((c) => c.length)}`);
    for (const role of ['source', 'target']) {
        assert.equal(s[role].curves.length, 2, `two curves on the ${role}`);
        const [a, b] = s[role].curves;
        assert.ok(b.length >= 3 && !b.some((v) => a.includes(v)), `the ${role}'s clicked loop is apart from its section`);
    }
    await page.waitForTimeout(500);
    const editing = await page.evaluate(() => [window.smapDemo.canvasStats('source'), window.smapDemo.canvasStats('target')]);
    await page.screenshot({ path: path.join(scratch, 'curves-picked.png'), fullPage: true });

    // The map by the curves.
    const started = Date.now();
    await mapByCurves(page);
    const demo = await page.evaluate(() => ({ error: window.smapDemo.error, report: window.smapDemo.report,
                                              textured: window.smapDemo.targetTextured, loops: window.smapDemo.loops,
                                              forward: { triangles: Array.from(window.smapDemo.forward.triangles),
                                                         barycentric: Array.from(window.smapDemo.forward.barycentric) } }));
    assert.equal(demo.error, null, 'the map by curves succeeds');
    const r = demo.report;
    console.log(`map by curves in ${((Date.now() - started) / 1000).toFixed(1)} s (map ${r.mapSeconds.toFixed(2)} s): ` +
                `patches ${r.patches.map((p) => p.kind)}, pairing ${r.pairing} (${r.pairing_origin}), reversed ${r.reversed}, ` +
                `D' mean ${r.quality.mean_dilatation.toFixed(3)} max ${r.quality.max_dilatation.toFixed(3)}, ` +
                `flips ${r.quality.flipped_triangles}, ${r.quality.verdict}`);
    assert.equal(r.construction, 'curves');
    assert.equal(r.patches.length, 3, 'two disjoint curves cut each sphere into 3 patches');
    assert.deepEqual(r.patches.map((p) => p.kind).sort(), ['annulus', 'disk', 'disk']);
    assert.equal(r.quality.bijective, true, 'certified bijective');
    assert.equal(r.quality.flipped_triangles, 0);
    assert.equal(demo.textured, true, 'the target gets the texture');
    assert.deepEqual(demo.loops, { source: 2, target: 2 }, 'both curves drawn on both surfaces');
    assert.deepEqual([...r.pairing].sort(), [0, 1]);

    await page.waitForTimeout(800);
    const target = await page.evaluate(() => window.smapDemo.canvasStats('target'));
    console.log(`target canvas: ${target.covered} of ${target.pixels} pixels drawn, ${target.colours} colour bins ` +
                `(before the map: ${editing[1].colours})`);
    assert.ok(target.covered > 0.05 * target.pixels, 'the target is drawn');
    assert.ok(target.colours >= 24, `the target shows the texture (${target.colours} colour bins)`);
    // Loop i of source and target is one pair: both hues on both views.
    const hues = await page.evaluate(() => [window.smapDemo.loopHues('source'), window.smapDemo.loopHues('target')]);
    console.log(`curve hues: source ${hues[0]}, target ${hues[1]}`);
    assert.deepEqual(hues[0], [0, 1], 'the two source curves in two hues');
    assert.deepEqual(hues[1], [0, 1], 'their partners in the same hues');
    const words = await page.textContent('#curve-pairing');
    console.log(`pairing shown: ${words}`);
    const expected = r.pairing.map((j, i) => `source curve ${i + 1} onto target curve ${j + 1}${r.reversed[i] ? ' (reversed)' : ''}`);
    for (const e of expected) assert.ok(words.includes(e), `the page says "${e}"`);
    assert.match(words, /reversed/);
    assert.match(await page.textContent('#report'), /annulus/);
    await page.screenshot({ path: path.join(scratch, 'curves-mapped.png'), fullPage: true });

    // The morph slider keeps the source drawn.
    await page.evaluate(() => {
        const slider = document.getElementById('morph');
        slider.value = '0.5';
        slider.dispatchEvent(new Event('input'));
    });
    await page.waitForTimeout(300);
    const morphed = await page.evaluate(() => window.smapDemo.canvasStats('source'));
    assert.ok(morphed.covered > 0.05 * morphed.pixels, 'the morph is drawn');
    await page.screenshot({ path: path.join(scratch, 'curves-morph.png') });
    await page.evaluate(() => {
        const slider = document.getElementById('morph');
        slider.value = '0';
        slider.dispatchEvent(new Event('input'));
    });

    // The saved CURVES.json files: the page's curves, and the same map through the JS API in Node.
    const saved = { source: await saveCurves(page, 'source'), target: await saveCurves(page, 'target') };
    assert.equal(saved.source.name, 'checker_sphere.curves.json');
    assert.equal(saved.target.name, 'blob.curves.json');
    s = await curvesState(page);
    assert.deepEqual(saved.source.doc, { curves: s.source.curves });
    assert.deepEqual(saved.target.doc, { curves: s.target.curves });
    const sphere = await loadMesh('checker_sphere.glb'), blob = await loadMesh('blob.glb');
    const map = smap.SurfaceMap.create(sphere, blob, { sourceCurves: saved.source.doc.curves, targetCurves: saved.target.doc.curves });
    try {
        const forward = map.forward();
        assert.equal(forward.triangles.length, demo.forward.triangles.length, 'the same source (refined alike)');
        assert.deepEqual(Array.from(forward.triangles), demo.forward.triangles, 'the same image triangles');
        let worst = 0;
        forward.barycentric.forEach((b, k) => { worst = Math.max(worst, Math.abs(b - demo.forward.barycentric[k])); });
        console.log(`Node's map from the saved CURVES.json: ${forward.triangles.length} source vertices, ` +
                    `largest barycentric difference to the page's ${worst}`);
        assert.ok(worst <= 1e-12, `the same forward table (${worst})`);
        assert.deepEqual(map.report().pairing, r.pairing);
    } finally {
        for (const m of [map, blob, sphere]) m.dispose();
    }

    // Loading a saved file gives the same curves back.
    await page.selectOption('#curve-role', 'target');
    await page.setInputFiles('#curve-load', { name: 'blob.curves.json', mimeType: 'application/json',
                                              buffer: Buffer.from(JSON.stringify(saved.target.doc)) });
    await page.waitForFunction(() => window.smapDemo.featureCurves.mapped === null, null, { timeout: 30000 });
    await idle(page);
    assert.deepEqual((await curvesState(page)).target.curves, s.target.curves, 'the loaded curves are the saved ones');

    // Cancel: a map by curves stopped at once leaves the page usable and the curves kept.
    await page.evaluate(() => {
        document.getElementById('map-curves').click();
        document.getElementById('cancel').click();
    });
    await page.waitForFunction(() => ['done', 'ready'].includes(document.body.dataset.state) &&
        /cancelled/.test(document.getElementById('status').textContent), null, { timeout: 60000 });
    s = await curvesState(page);
    assert.equal(s.source.curves.length, 2, 'the curves are kept after Cancel');
    assert.equal(await page.evaluate(() => window.smapDemo.error), null);

    // Different curve counts: the library's message in the page.
    await page.selectOption('#curve-role', 'target');
    await idle(page);
    await page.click('#curve-remove');
    await mapByCurves(page);
    const message = await page.textContent('#error');
    console.log(`error shown for 2 curves against 1: ${message.split('\n')[0]}`);
    assert.match(message, /2 feature curves and the target 1/);
    assert.match(message, /cannot be used/);

    // A patch bounded by three curves (three loops on each sphere: three disks and a pants), loaded
    // as CURVES.json: the links of three vertices far apart.
    for (const [role, name] of [['source', 'checker_sphere.glb'], ['target', 'blob.glb']]) {
        const mesh = await loadMesh(name);
        let loops;
        try {
            loops = farApartVertexLinks(mesh.positions(), mesh.triangles());
        } finally {
            mesh.dispose();
        }
        await page.selectOption('#curve-role', role);
        await page.setInputFiles('#curve-load', { name: `${role}.curves.json`, mimeType: 'application/json',
                                                  buffer: Buffer.from(JSON.stringify({ curves: loops })) });
        await page.waitForFunction(([r, n]) => window.smapDemo.featureCurves[r].curves.length === n, [role, loops.length],
                                   { timeout: 30000 });
        await idle(page);
    }
    s = await curvesState(page);
    assert.deepEqual([s.source.curves.length, s.target.curves.length], [3, 3]);
    await mapByCurves(page);
    const pants = await page.textContent('#error');
    console.log(`error shown for three loops: ${pants.split('\n')[0]}`);
    assert.match(pants, /sphere with 3 holes/);
    assert.match(pants, /cannot be made/);
    await page.screenshot({ path: path.join(scratch, 'curves-error.png'), fullPage: true });

    // Genus 1: the torus pair maps through its flat tori, but not by curves.
    await page.selectOption('#sample-pair', 'checker_torus.glb squashed_torus.glb');
    // The page still shows the pants error: wait for this map's result or for another error.
    const [runs, before] = await page.evaluate(() => [window.smapDemo.runs, JSON.stringify(window.smapDemo.error)]);
    await page.click('#run-sample');
    await page.waitForFunction(([n, shown]) => window.smapDemo.runs > n ||
        (document.body.dataset.state === 'error' && JSON.stringify(window.smapDemo.error) !== shown), [runs, before],
        { timeout: 120000 });
    assert.equal(await page.evaluate(() => window.smapDemo.error), null, 'the torus pair maps');
    s = await curvesState(page);
    assert.deepEqual([s.source.curves.length, s.target.curves.length], [0, 0], 'another pair starts without curves');
    for (const role of ['source', 'target']) await addSection(page, role);
    await mapByCurves(page);
    const genus = await page.textContent('#error');
    console.log(`error shown for a torus: ${genus.split('\n')[0]}`);
    assert.match(genus, /genus-0 surface, found .*genus 1/);

    assert.deepEqual(pageErrors, [], 'no page errors');
    console.log(`screenshots in ${scratch}`);
});
