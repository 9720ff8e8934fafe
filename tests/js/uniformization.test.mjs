// Uniformization from JavaScript (smap.uniformizationMetric, smap.Layout): a torus lays out flat
// with translations gluing its sides, a genus-2 surface gets a hyperbolic metric of area 4 pi,
// and an iteration cap gives the best metric with SMAP_ERROR_NOT_CONVERGED.
import assert from 'node:assert/strict';
import { test } from 'node:test';

import { loadSmap } from './support.mjs';

const smap = await loadSmap();

// z -> (a z + b) / (c z + d) of the 8 numbers deck[8 s ...], at z = [x, y].
function moebius(deck, s, [x, y]) {
    const [ar, ai, br, bi, cr, ci, dr, di] = deck.subarray(8 * s, 8 * s + 8);
    const nr = ar * x - ai * y + br, ni = ar * y + ai * x + bi;
    const mr = cr * x - ci * y + dr, mi = cr * y + ci * x + di;
    const m2 = mr * mr + mi * mi;
    return [(nr * mr + ni * mi) / m2, (ni * mr - nr * mi) / m2];
}

test('a torus lays out flat: four sides glued by translations, the input first in the surface', () => {
    const torus = smap.Mesh.primitive('torus', 32, 1.0, 0.4);
    let calls = 0;
    const layout = smap.Layout.uniformize(torus, {}, () => { ++calls; });
    try {
        const info = layout.info();
        assert.ok(calls > 0);
        assert.equal(info.genus, 1);
        assert.equal(info.geometry, 'flat');
        assert.equal(info.converged, true);
        assert.equal(info.sideCount, 4);
        assert.ok(info.maxGluingError < 1e-8, `${info.maxGluingError}`);
        const { corners, partners, deck } = layout.sides();
        for (let s = 0; s < 4; s++) {
            const p = partners[s], pEnd = (p + 1) % 4;
            const image = moebius(deck, s, [corners[2 * pEnd], corners[2 * pEnd + 1]]);
            assert.ok(Math.hypot(image[0] - corners[2 * s], image[1] - corners[2 * s + 1]) < 1e-8);
            assert.equal(deck[8 * s + 4], 0);  // c = 0: a translation
        }
        const { positions, triangles } = layout.surface();
        assert.equal(positions.length, 3 * info.vertexCount);
        assert.equal(triangles.length, 3 * info.faceCount);
        assert.deepEqual(positions.subarray(0, 3 * torus.vertexCount), torus.positions());
        const uv = layout.cornerPositions();
        assert.equal(uv.length, 6 * info.faceCount);
        const { u, lengths } = layout.metric();
        assert.equal(u.length, info.vertexCount);
        assert.equal(lengths.length, 3 * info.faceCount);
        assert.equal(layout.edgeSides().length, 3 * info.faceCount);
        // A face corner is where locate puts its vertex.
        const at = layout.locate(0, [1, 0, 0]);
        assert.ok(Math.hypot(at[0] - uv[0], at[1] - uv[1]) < 1e-9);
    } finally {
        layout.dispose();
        torus.dispose();
    }
});

test('the metric of a genus-2 surface is hyperbolic of area 4 pi; too few iterations give the best one', () => {
    const mesh = smap.Mesh.primitive('genus_g', 20, 2);
    try {
        const { u, lengths, info } = smap.uniformizationMetric(mesh);
        assert.equal(u.length, mesh.vertexCount);
        assert.equal(lengths.length, 3 * mesh.triangleCount);
        assert.equal(info.geometry, 'hyperbolic');
        assert.equal(info.converged, true);
        assert.ok(Math.abs(info.totalArea / (4 * Math.PI) - 1) < 1e-6, `${info.totalArea}`);
        assert.throws(() => smap.uniformizationMetric(mesh, { maxIterations: 1 }), (e) => {
            assert.equal(e.statusName, 'SMAP_ERROR_NOT_CONVERGED');
            assert.equal(e.result.info.converged, false);
            assert.equal(e.result.info.iterations, 1);
            assert.equal(e.result.u.length, mesh.vertexCount);
            return true;
        });
        assert.throws(() => smap.Layout.uniformize(mesh, { flips: 'sometimes' }), /unknown flip policy/);
    } finally {
        mesh.dispose();
    }
});

test('genus 0 is refused with the topology it has', () => {
    const sphere = smap.Mesh.primitive('icosphere', 2, 1.0);
    try {
        assert.throws(() => smap.Layout.uniformize(sphere), (e) => e.statusName === 'SMAP_ERROR_WRONG_TOPOLOGY');
    } finally {
        sphere.dispose();
    }
});
