// Surface maps from JavaScript: the genus-1 map between two tori of revolution has the
// conformal distortion of their moduli, and each construction refuses the other's genus.
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { test } from 'node:test';

import { cliPath, hasCli, loadSmap, planeSection, repositoryRoot } from './support.mjs';

const smap = await loadSmap();

// A map onto its own source: every vertex image at the vertex, to rounding.
function assertIdentity(images, positions) {
    let worst = 0;
    for (let i = 0; i < positions.length; ++i) worst = Math.max(worst, Math.abs(images[i] - positions[i]));
    assert.ok(worst < 1e-9, `largest displacement ${worst}`);
}
const { SurfaceMap } = smap;

const modulus = (R, r) => r / Math.sqrt(R * R - r * r);

test('torus map between two tori of revolution stretches by the ratio of their moduli', () => {
    const a = smap.Mesh.primitive('torus', 32, 1.0, 0.5);
    const b = smap.Mesh.primitive('torus', 32, 1.0, 0.3);
    let calls = 0;
    const map = SurfaceMap.create(a, b, {}, () => { ++calls; return false; });
    try {
        const q = map.quality();
        const expected = modulus(1.0, 0.5) / modulus(1.0, 0.3);
        assert.ok(calls > 0);
        assert.equal(q.bijective, true);
        assert.equal(q.flippedTriangles, 0);
        assert.ok(Math.abs(q.meanDilatation / expected - 1) < 3e-2, `D' ${q.meanDilatation}, expected ${expected}`);
        assert.equal(map.sourceVertexCount, a.vertexCount);
        const report = map.report();
        assert.equal(report.construction, 'flat-torus');
        assert.ok(Math.abs(report.source_modulus / modulus(1.0, 0.5) - 1) < 3e-2);
    } finally {
        map.dispose();
        a.dispose();
        b.dispose();
    }
});

// The homotopy class is integers (the action on homology, the handle pairing with its signs),
// so wasm and native must agree on it exactly for the same files. (The benchmark pairs, which
// each platform generates with its own libm's sin, can differ in a sign: their inputs differ.)
test('wasm and the native CLI give the same homotopy class for the same genus-3 and genus-4 files',
    { skip: !hasCli && `no native CLI at ${cliPath}` }, () => {
        const dir = mkdtempSync(path.join(tmpdir(), 'smap-js-'));
        try {
            const pairs = [[path.join(repositoryRoot, 'data', 'checker_genus3.glb'), path.join(repositoryRoot, 'data', 'bent_genus3.glb')]];
            const genus4 = [26, 32].map((resolution) => {
                const file = path.join(dir, `genus4_${resolution}.off`);
                execFileSync(cliPath, ['generate', 'genus', file, '--genus', '4', '--resolution', String(resolution)]);
                return file;
            });
            pairs.push(genus4);
            for (const [from, to] of pairs) {
                const reportFile = path.join(dir, 'report.json');
                execFileSync(cliPath, ['map', from, to, '-o', path.join(dir, 'map.json'), '--report', reportFile]);
                const native = JSON.parse(readFileSync(reportFile, 'utf8')).homotopy_class;
                const load = (file) => smap.Mesh.fromBytes(new Uint8Array(readFileSync(file)), path.extname(file).slice(1));
                const a = load(from), b = load(to);
                const map = SurfaceMap.create(a, b, {});
                try {
                    const wasm = map.report().homotopy_class;
                    assert.equal(wasm.pairing, native.pairing, `${path.basename(from)} -> ${path.basename(to)}`);
                    assert.deepEqual(wasm.homology_action, native.homology_action);
                    assert.deepEqual(wasm.source_loop_lengths, native.source_loop_lengths);
                } finally {
                    map.dispose();
                    a.dispose();
                    b.dispose();
                }
            }
        } finally {
            rmSync(dir, { recursive: true, force: true });
        }
    });

test('a genus-2 map is the certified hyperbolic harmonic map, and a forced construction checks the genus', () => {
    const a = smap.Mesh.primitive('genus_g', 24, 2);
    const b = smap.Mesh.primitive('genus_g', 34, 2);
    const map = SurfaceMap.create(a, b, { method: 'auto', relaxationMaxIterations: 50 });
    try {
        const report = map.report();
        assert.equal(report.construction, 'hyperbolic');
        assert.equal(report.certificate.bijective, true);
        // Gauss-Bonnet: the image covers the target's hyperbolic area 4 pi (g - 1) once.
        assert.ok(Math.abs(report.certificate.image_area - 4 * Math.PI) < 1e-5, `area ${report.certificate.image_area}`);
        assert.equal(map.quality().flippedTriangles, 0);
        // The class: its pairing of handles, the loops it refers to, and the relaxation's history.
        const history = map.history();
        assert.equal(history.length, 4 * (report.iterations + 1));
        for (let k = 4; k < history.length; k += 4) assert.ok(history[k] <= history[k - 4], 'energy increased');
        for (const ofTarget of [false, true]) {
            const loops = map.loops(ofTarget);
            assert.equal(loops.length, 4);
            for (const loop of loops) assert.equal(loop[0], loop[loop.length - 1]);
        }
        const pairing = report.homotopy_class.pairing.split(',').map(Number);
        const again = SurfaceMap.create(a, b, { pairing, relaxationMaxIterations: 50 });
        try {
            assert.equal(again.report().homotopy_class.origin, 'caller');
            assert.equal(again.report().homotopy_class.twists, 0);
        } finally {
            again.dispose();
        }
        assert.throws(() => SurfaceMap.create(a, b, { pairing: [1, 1] }), /named twice/);
        assert.throws(() => SurfaceMap.create(a, b, { method: 'flat-torus' }),
            (e) => e.statusName === 'SMAP_ERROR_WRONG_TOPOLOGY' && /genus 2/.test(e.message));
        assert.throws(() => SurfaceMap.create(a, b, { method: 'conformal' }), /unknown map method 'conformal'/);
    } finally {
        map.dispose();
        a.dispose();
        b.dispose();
    }
});

test('a map between surfaces of different genus is refused naming both genera', () => {
    const torus = smap.Mesh.primitive('torus', 16, 1.0, 0.4);
    const sphere = smap.Mesh.primitive('icosphere', 2, 1.0);
    try {
        assert.throws(() => SurfaceMap.create(sphere, torus), (e) => e.statusName === 'SMAP_ERROR_WRONG_TOPOLOGY' &&
            /source has genus 0 and the target genus 1/.test(e.message));
        assert.throws(() => SurfaceMap.create(torus, sphere), (e) => e.statusName === 'SMAP_ERROR_WRONG_TOPOLOGY' &&
            /source has genus 1 and the target genus 0/.test(e.message));
        assert.throws(() => SurfaceMap.create(torus, torus, { landmarks: [[0]] }), /pairs/);
    } finally {
        torus.dispose();
        sphere.dispose();
    }
});

test('the refined image of a coarse sphere on a fine one is the next subdivision, on the target', () => {
    const coarse = smap.Mesh.primitive('icosphere', 1, 1.0);
    const fine = smap.Mesh.primitive('icosphere', 5, 1.0);
    const map = SurfaceMap.create(coarse, fine);
    try {
        const { mesh, info } = map.refinedImage({ tolerance: 0.007, maxGrowth: 3 });
        try {
            assert.equal(info.rounds, 1);
            assert.equal(info.addedVertices, 120);
            assert.equal(info.reached, true);
            const p = mesh.positions();
            assert.equal(p.length, 3 * 162);
            for (let v = 0; v < p.length / 3; ++v) assert.ok(Math.abs(Math.hypot(p[3 * v], p[3 * v + 1], p[3 * v + 2]) - 1) < 1e-3);
        } finally {
            mesh.dispose();
        }
    } finally {
        map.dispose();
        coarse.dispose();
        fine.dispose();
    }
});

test('the map by feature curves of a sphere onto itself is the identity, with the curves as its loops', () => {
    // Parallels 4 and 8 of a 24-vertex UV sphere: two caps and a band.
    const sphere = smap.Mesh.primitive('uv_sphere', 24, 1.0);
    const parallels = [4, 8].map((band) => Array.from({ length: 24 }, (_, k) => 1 + (band - 1) * 24 + k));
    const map = SurfaceMap.create(sphere, sphere, { sourceCurves: parallels, targetCurves: parallels, curvePairing: [0, 1] });
    try {
        const report = map.report();
        assert.equal(report.construction, 'curves');
        assert.deepEqual(report.patches.map((p) => p.kind).sort(), ['annulus', 'disk', 'disk']);
        assert.equal(map.quality().bijective, true);
        const images = map.imagePositions(), positions = sphere.positions();
        assertIdentity(images, positions);
        const loops = map.loops(true);
        assert.equal(loops.length, 2);
        assert.deepEqual(Array.from(loops[1]).slice(0, -1), parallels[1]);
    } finally {
        map.dispose();
    }
    assert.throws(() => SurfaceMap.create(sphere, sphere, { sourceCurves: parallels, targetCurves: parallels.slice(1) }),
        /2 feature curves and the target 1/);
    sphere.dispose();
});

test('the map by polyline curves splits both surfaces along them and maps a sphere onto itself as the identity', () => {
    // Two plane sections of an icosphere, points on its edges, the same on both sides.
    const sphere = smap.Mesh.primitive('icosphere', 3, 1.0);
    const norm = Math.hypot(0.2, -0.1, 1.0);
    const n = [0.2 / norm, -0.1 / norm, 1.0 / norm];
    const curves = [planeSection(sphere, n, 0.45), planeSection(sphere, n, -0.3)];
    const onEdges = curves[0].length + curves[1].length;
    const map = SurfaceMap.create(sphere, sphere, { sourceCurves: curves, targetCurves: curves, curvePairing: [0, 1] });
    const split = map.source();
    try {
        const report = map.report();
        assert.equal(report.construction, 'curves');
        assert.deepEqual(report.polyline_vertices, { source: onEdges, target: onEdges });
        assert.equal(map.quality().bijective, true);
        assert.equal(map.sourceVertexCount, 642 + onEdges);
        const images = map.imagePositions(), positions = split.positions(), original = sphere.positions();
        assert.deepEqual(Array.from(positions.subarray(0, original.length)), Array.from(original));
        assertIdentity(images, positions);
    } finally {
        split.dispose();
        map.dispose();
    }
    const bad = [curves[0].slice(), curves[1]];
    bad[0][3] = { edge: [0, 1] };
    assert.throws(() => SurfaceMap.create(sphere, sphere, { sourceCurves: bad, targetCurves: curves }),
        /sourceCurves: point 3/);
    sphere.dispose();
});

test('a sphere cut into pants at five markers, and the pants map onto itself is the identity', () => {
    const sphere = smap.Mesh.primitive('icosphere', 3, 1.0);
    const p = sphere.positions();
    const directions = [[0.3, 0.2, 1.0], [-0.4, 0.1, 0.9], [0.9, -0.3, 0.1], [0.6, -0.7, -0.4], [-0.5, 0.6, -0.7]];
    const markers = directions.map((d) => {
        const n = Math.hypot(...d);
        let best = 0;
        for (let v = 0; v < p.length / 3; ++v) {
            const dot = (w) => (p[3 * w] * d[0] + p[3 * w + 1] * d[1] + p[3 * w + 2] * d[2]) / n;
            if (dot(v) > dot(best)) best = v;
        }
        return best;
    });
    const d = smap.Decomposition.create(sphere, { markers });
    const surface = d.mesh();
    try {
        assert.equal(d.pantsCount, 3);
        assert.deepEqual(d.cycles().map((c) => c.kind), ['punch', 'punch', 'punch', 'punch', 'punch', 'cut', 'cut']);
        assert.deepEqual(d.pantsCycles(0), [0, 1, 5]);
        // Each pants has Euler characteristic -1, counted here from the faces.
        const labels = d.facePants(), t = surface.triangles();
        assert.equal(labels.length, t.length / 3);
        for (let k = 0; k < 3; ++k) {
            const vertices = new Set(), edges = new Set();
            let faces = 0;
            for (let f = 0; f < labels.length; ++f) {
                if (labels[f] !== k) continue;
                ++faces;
                for (let i = 0; i < 3; ++i) {
                    const a = t[3 * f + i], b = t[3 * f + (i + 1) % 3];
                    vertices.add(a);
                    edges.add(a < b ? `${a},${b}` : `${b},${a}`);
                }
            }
            assert.equal(vertices.size - edges.size + faces, -1, `pants ${k}`);
        }
    } finally {
        surface.dispose();
        d.dispose();
    }
    assert.throws(() => smap.Decomposition.create(sphere, { markers: markers.slice(0, 2) }), /give 1 more marker/);
    // Genus 2: one waist shared by the two handle pants, each bounded by it and its handle cycle twice.
    const genus2 = smap.Mesh.primitive('genus_g', 16, 2);
    const g = smap.Decomposition.create(genus2);
    try {
        assert.deepEqual(g.cycles().map((c) => c.kind), ['waist', 'handle', 'handle']);
        assert.deepEqual([g.pantsCycles(0), g.pantsCycles(1)], [[0, 1, 1], [0, 2, 2]]);
        assert.equal(g.cycles()[1].left, g.cycles()[1].right);
        const swapped = smap.Decomposition.create(genus2, { handleOrder: [1, 0] });
        assert.equal(swapped.pantsCount, 2);
        swapped.dispose();
        assert.throws(() => smap.Decomposition.create(genus2, { handleOrder: [0, 0] }), /handle order must list/);
    } finally {
        g.dispose();
        genus2.dispose();
    }
    const map = SurfaceMap.create(sphere, sphere, { method: 'pants', landmarks: markers.map((m) => [m, m]) });
    const split = map.source();
    try {
        assert.equal(map.report().construction, 'pants');
        assert.equal(map.quality().bijective, true);
        const images = map.imagePositions(), positions = split.positions();
        assertIdentity(images, positions);
    } finally {
        split.dispose();
        map.dispose();
        sphere.dispose();
    }
});

test('a surgery pair maps the bundled genus-0 C onto the torus, its source without the pair\'s one-rings', () => {
    const read = (name) => readFileSync(path.join(repositoryRoot, 'data', name));
    const c = smap.Mesh.fromBytes(new Uint8Array(read('checker_c.glb')), 'glb');
    const torus = smap.Mesh.fromBytes(new Uint8Array(read('squashed_torus.glb')), 'glb');
    const landmarks = JSON.parse(read('checker_c_to_squashed_torus.landmarks.json'));
    const surgery = JSON.parse(read('checker_c.surgery.json'));
    try {
        const map = SurfaceMap.create(c, torus, { landmarks, surgery });
        const opened = map.source();
        try {
            const report = map.report();
            assert.equal(report.construction, 'pants');
            assert.deepEqual(report.surgery.pairs[0].source_vertices, surgery[0]);
            assert.equal(report.surgery.source_vertices_removed, 2);
            const q = map.quality();
            assert.equal(q.bijective, true);
            assert.equal(q.flippedTriangles, 0);
            assert.equal(opened.topology().boundaryLoops, 2);
            assert.ok(report.relaxation.mean_dilatation_after < report.relaxation.mean_dilatation_before);
            // One pants on each (the torus's marker has its cap, -1), per triangle of each surface.
            for (const ofTarget of [false, true]) {
                const labels = map.facePants(ofTarget);
                assert.ok(labels instanceof Int32Array);
                assert.equal(labels.length, ofTarget ? map.targetTriangleCount : map.sourceTriangleCount);
                assert.deepEqual([...new Set(labels)].sort(), [-1, 0]);
            }
            const composed = SurfaceMap.create(c, torus, { landmarks, surgery, pantsRelaxationIterations: -1 });
            try {
                assert.equal(composed.report().relaxation.hexagons, undefined);
                assert.equal(composed.quality().bijective, true);
                assert.ok(composed.quality().meanDilatation > q.meanDilatation);
            } finally {
                composed.dispose();
            }
        } finally {
            opened.dispose();
            map.dispose();
        }
        assert.throws(() => SurfaceMap.create(c, torus, { landmarks, surgery: [[1, 2, 3]] }), /surgery must be \[p, q\] pairs/);
        assert.throws(() => SurfaceMap.create(torus, torus, { landmarks: [[0, 0]], surgery }), /the source must have genus 0/);
    } finally {
        c.dispose();
        torus.dispose();
    }
});

test('a guide steers the cut of a UV sphere onto the equator', () => {
    const sphere = smap.Mesh.primitive('uv_sphere', 32, 1.0);
    const markers = [65, 81, 385, 401];
    const p = sphere.positions();
    const sketch = [];
    for (let v = 225; v <= 240; ++v) sketch.push([p[3 * v], p[3 * v + 1], p[3 * v + 2]]);
    const n = p.length / 3;
    const onEquator = (cycle) => cycle.every((v) => (v >= 225 && v <= 256) || v >= n);
    const guided = smap.Decomposition.create(sphere, { markers, guides: [{ cycle: 4, points: sketch }] });
    const plain = smap.Decomposition.create(sphere, { markers });
    try {
        assert.equal(onEquator(guided.cycles()[4].vertices), true);
        assert.equal(onEquator(plain.cycles()[4].vertices), false);
        assert.throws(() => smap.Decomposition.create(sphere, { markers, guides: [{ cycle: 1, points: sketch.flat() }] }),
                      /guide 0 steers cycle 1/);
    } finally {
        guided.dispose();
        plain.dispose();
        sphere.dispose();
    }
});

test('the pants map takes guides for both decompositions', () => {
    const a = smap.Mesh.primitive('uv_sphere', 32, 1.0), b = smap.Mesh.primitive('uv_sphere', 48, 1.0);
    const nearest = (mesh, d) => {
        const p = mesh.positions();
        let best = 0;
        for (let v = 0; 3 * v < p.length; ++v)
            if (Math.hypot(p[3 * v] - d[0], p[3 * v + 1] - d[1], p[3 * v + 2] - d[2]) <
                Math.hypot(p[3 * best] - d[0], p[3 * best + 1] - d[1], p[3 * best + 2] - d[2])) best = v;
        return best;
    };
    const r = Math.hypot(0.4, 0.9);
    const directions = [[0.4 / r, 0, 0.9 / r], [-0.4 / r, 0, 0.9 / r], [0.4 / r, 0, -0.9 / r], [-0.4 / r, 0, -0.9 / r]];
    const landmarks = directions.map((d) => [nearest(a, d), nearest(b, d)]);
    const equator = [{ cycle: 4, points: Array.from({ length: 32 }, (_, k) => [Math.cos(Math.PI * k / 16), Math.sin(Math.PI * k / 16), 0]) }];
    const map = SurfaceMap.create(a, b, { method: 'pants', landmarks, sourceGuides: equator, targetGuides: equator });
    try {
        assert.equal(map.quality().bijective, true);
        for (const [ofTarget, mesh] of [[false, a], [true, b]]) {
            const p = mesh.positions(), n = p.length / 3;
            const cut = map.loops(ofTarget)[4].filter((v) => v < n);
            assert.ok(Math.max(...cut.map((v) => Math.abs(p[3 * v + 2]))) < 0.05);
        }
    } finally {
        map.dispose();
        a.dispose();
        b.dispose();
    }
});
