// The wrapper frees what it allocates, on success and on failure, and meshes release their
// memory on dispose. malloc's in-use byte count must return to the same value exactly.
import assert from 'node:assert/strict';
import { test } from 'node:test';

import { loadSmap, octahedron } from './support.mjs';

const smap = await loadSmap();

// Counts the wrapper's live allocations by watching the module's malloc and free.
function trackAllocations(core) {
    const live = new Set();
    const malloc = core._malloc, free = core._free;
    core._malloc = (n) => { const p = malloc(n); live.add(p); return p; };
    core._free = (p) => { live.delete(p); return free(p); };
    return { live, restore() { core._malloc = malloc; core._free = free; } };
}

const objBytes = (() => {
    const m = smap.Mesh.primitive('icosphere', 1, 1.0);
    try { return m.save('obj'); } finally { m.dispose(); }
})();

function cycle() {
    const mesh = smap.Mesh.primitive('icosphere', 2, 1.0);  // 162 vertices, 320 faces
    try {
        const copy = smap.Mesh.fromArrays(mesh.positions(), mesh.triangles());
        copy.topology();
        copy.dispose();
        smap.Mesh.fromBytes(objBytes, 'obj').dispose();
        assert.throws(() => smap.Mesh.fromArrays(octahedron.positions, octahedron.triangles.map(() => 1)));
    } finally {
        mesh.dispose();
    }
}

test('1000 create/use/dispose cycles leave the heap exactly as they found it', () => {
    for (let i = 0; i < 10; i++) cycle();  // first-use allocations (registry buckets, error text)
    const before = smap.heapStats();
    for (let i = 0; i < 1000; i++) cycle();
    const after = smap.heapStats();
    assert.equal(after.inUseBytes, before.inUseBytes, `${after.inUseBytes - before.inUseBytes} bytes not freed`);
    assert.equal(after.heapBytes, before.heapBytes);
});

test('heapStats sees a mesh that is not disposed (the measure can fail)', () => {
    const before = smap.heapStats();
    const mesh = smap.Mesh.primitive('icosphere', 2, 1.0);
    const held = smap.heapStats();
    mesh.dispose();
    // At least the positions (162 * 3 doubles) and faces (320 * 3 ints) are held.
    assert.ok(held.inUseBytes - before.inUseBytes >= 162 * 24 + 320 * 12, `${held.inUseBytes - before.inUseBytes}`);
    assert.equal(smap.heapStats().inUseBytes, before.inUseBytes);
});

test('every allocation of the wrapper is freed, also when the call fails', () => {
    const tracker = trackAllocations(smap.core);
    try {
        const mesh = smap.Mesh.fromArrays(octahedron.positions, octahedron.triangles);
        mesh.positions();
        mesh.topology();
        mesh.save('obj');
        mesh.dispose();
        assert.throws(() => smap.Mesh.fromArrays(octahedron.positions, octahedron.triangles.map(() => 0)));
        assert.throws(() => smap.Mesh.fromBytes(new Uint8Array([1, 2, 3]), 'ply'));
        assert.throws(() => mesh.positions());
        assert.equal(tracker.live.size, 0, `${tracker.live.size} allocations left`);
    } finally {
        tracker.restore();
    }
});

test('memory growth during a call does not corrupt results (views are re-created)', () => {
    // A mesh larger than the initial 16 MB heap forces growth inside smap_mesh_primitive.
    const before = smap.core.HEAPU8.byteLength;
    const mesh = smap.Mesh.primitive('uv_sphere', 700, 1.0);
    try {
        const p = mesh.positions();
        assert.ok(smap.core.HEAPU8.byteLength > before, 'the heap was expected to grow');
        let maxRadiusError = 0;
        for (let i = 0; i < p.length; i += 3) maxRadiusError = Math.max(maxRadiusError, Math.abs(Math.hypot(p[i], p[i + 1], p[i + 2]) - 1));
        assert.ok(maxRadiusError < 1e-12, `vertices off the unit sphere by ${maxRadiusError}`);
    } finally {
        mesh.dispose();
    }
});
