// Surface maps from JavaScript: the genus-1 map between two tori of revolution has the
// conformal distortion of their moduli, and each construction refuses the other's genus.
import assert from 'node:assert/strict';
import { test } from 'node:test';

import { loadSmap } from './support.mjs';

const smap = await loadSmap();
const { SurfaceMap } = smap;

const modulus = (R, r) => r / Math.sqrt(R * R - r * r);

test('torus map between two tori of revolution stretches by the ratio of their moduli', () => {
    const a = smap.Mesh.primitive('torus', 32, 1.0, 0.5);
    const b = smap.Mesh.primitive('torus', 32, 1.0, 0.3);
    let calls = 0;
    const map = SurfaceMap.torus(a, b, {}, () => { ++calls; return false; });
    try {
        const q = map.quality();
        const expected = modulus(1.0, 0.5) / modulus(1.0, 0.3);
        assert.ok(calls > 0);
        assert.equal(q.bijective, true);
        assert.equal(q.flippedTriangles, 0);
        assert.ok(Math.abs(q.meanDilatation / expected - 1) < 3e-2, `D' ${q.meanDilatation}, expected ${expected}`);
        assert.equal(map.sourceVertexCount, a.vertexCount);
    } finally {
        map.dispose();
        a.dispose();
        b.dispose();
    }
});

test('each map construction refuses the other genus with a message naming the surface', () => {
    const torus = smap.Mesh.primitive('torus', 16, 1.0, 0.4);
    const sphere = smap.Mesh.primitive('icosphere', 2, 1.0);
    try {
        assert.throws(() => SurfaceMap.torus(sphere, torus), (e) => e.statusName === 'SMAP_ERROR_WRONG_TOPOLOGY' &&
            /^source: /.test(e.message));
        assert.throws(() => SurfaceMap.genus0(sphere, torus), (e) => e.statusName === 'SMAP_ERROR_WRONG_TOPOLOGY' &&
            /target/.test(e.message));
        assert.throws(() => SurfaceMap.torus(torus, torus, { landmarks: [[0]] }), /pairs/);
    } finally {
        torus.dispose();
        sphere.dispose();
    }
});
