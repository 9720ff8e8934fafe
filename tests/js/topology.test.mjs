// Genus of the primitives, computed in wasm: the topology survives compilation to 32-bit wasm.
import assert from 'node:assert/strict';
import { test } from 'node:test';

import { loadSmap } from './support.mjs';

const smap = await loadSmap();

function topologyOf(kind, resolution, ...params) {
    const mesh = smap.Mesh.primitive(kind, resolution, ...params);
    try {
        return mesh.topology();
    } finally {
        mesh.dispose();
    }
}

test('torus primitive has genus 1 and chi 0 at several resolutions', () => {
    for (const n of [8, 16, 32]) {
        const t = topologyOf('torus', n, 2.0, 0.5);
        assert.equal(t.genus, 1, `resolution ${n}`);
        assert.equal(t.euler, 0, `resolution ${n}`);
        assert.equal(t.vertices - t.edges + t.faces, t.euler);
        assert.equal(t.boundaryLoops, 0);
        assert.equal(t.components, 1);
    }
});

test('genus-g primitives have genus g and chi 2 - 2g', () => {
    for (const g of [2, 3]) {
        const t = topologyOf('genus_g', 16, g);
        assert.equal(t.genus, g);
        assert.equal(t.euler, 2 - 2 * g);
    }
});

test('disk and annulus have one and two boundary loops', () => {
    const disk = topologyOf('disk', 16, 1.0);
    assert.deepEqual([disk.genus, disk.boundaryLoops, disk.euler], [0, 1, 1]);
    const annulus = topologyOf('annulus', 16, 0.5, 1.0);
    assert.deepEqual([annulus.genus, annulus.boundaryLoops, annulus.euler], [0, 2, 0]);
});

test('primitive kinds are named like the C enum, case-insensitively', () => {
    const a = topologyOf('UV_SPHERE', 12, 1.0);
    const b = topologyOf(smap.constants.SMAP_PRIMITIVE_UV_SPHERE, 12, 1.0);
    assert.deepEqual(a, b);
    assert.equal(a.genus, 0);
});
