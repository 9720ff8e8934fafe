// Failures surface as SmapError with the C status, its name and the library's own message.
import assert from 'node:assert/strict';
import { test } from 'node:test';

import { loadSmap, octahedron } from './support.mjs';

const smap = await loadSmap();
const { SmapError, constants } = smap;

function expectSmapError(fn, statusName, messagePart) {
    assert.throws(fn, (e) => {
        assert.ok(e instanceof SmapError, `expected SmapError, got ${e}`);
        assert.equal(e.statusName, statusName);
        assert.equal(e.status, constants[statusName]);
        if (messagePart) assert.match(e.message, messagePart);
        return true;
    });
}

test('a non-manifold edge is reported with its status and the edge it names', () => {
    // Three triangles on edge (0, 1).
    const positions = [0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1];
    expectSmapError(() => smap.Mesh.fromArrays(positions, [0, 1, 2, 1, 0, 3, 0, 1, 4]),
        'SMAP_ERROR_NON_MANIFOLD_EDGE', /non-manifold edge \(0, 1\)/);
});

test('an index past the last vertex names the face', () => {
    const bad = octahedron.triangles.slice();
    bad[16] = 99;  // face 5
    expectSmapError(() => smap.Mesh.fromArrays(octahedron.positions, bad), 'SMAP_ERROR_INDEX_OUT_OF_RANGE', /face 5/);
});

test('a Uint32 index too large for int32 is out of range, not wrapped into a valid one', () => {
    const bad = octahedron.triangles.slice();
    bad[0] = 2 ** 32 - 1;  // becomes -1 as int32
    expectSmapError(() => smap.Mesh.fromArrays(octahedron.positions, new Uint32Array(bad)), 'SMAP_ERROR_INDEX_OUT_OF_RANGE');
});

test('NaN coordinates are refused', () => {
    const p = octahedron.positions.slice();
    p[7] = NaN;
    expectSmapError(() => smap.Mesh.fromArrays(p, octahedron.triangles), 'SMAP_ERROR_NON_FINITE_COORDINATE', /vertex 2/);
});

test('array lengths that are not multiples of 3 are refused before calling wasm', () => {
    expectSmapError(() => smap.Mesh.fromArrays([0, 0, 0, 1], [0, 1, 2]), 'SMAP_ERROR_INVALID_ARGUMENT');
});

test('a disposed mesh gives SMAP_ERROR_INVALID_HANDLE, and dispose twice is harmless', () => {
    const mesh = smap.Mesh.fromArrays(octahedron.positions, octahedron.triangles);
    mesh.dispose();
    mesh.dispose();
    assert.equal(mesh.disposed, true);
    expectSmapError(() => mesh.topology(), 'SMAP_ERROR_INVALID_HANDLE', /smap_mesh/);
});

test('a GLB cut short is reported as truncated', () => {
    const mesh = smap.Mesh.primitive('icosphere', 1, 1.0);
    let glb;
    try { glb = mesh.save('glb'); } finally { mesh.dispose(); }
    expectSmapError(() => smap.Mesh.fromBytes(glb.subarray(0, glb.length >> 1), 'glb'), 'SMAP_ERROR_TRUNCATED', /bytes/);
});

test('a GLB header with another version is an unsupported format, and says which', () => {
    const bytes = new Uint8Array(64);
    bytes.set(new TextEncoder().encode('glTF'));
    new DataView(bytes.buffer).setUint32(4, 1, true);   // glTF 1.0 binary
    new DataView(bytes.buffer).setUint32(8, 64, true);
    expectSmapError(() => smap.Mesh.fromBytes(bytes, 'glb'), 'SMAP_ERROR_UNSUPPORTED_FORMAT', /version 1/);
});

test('unknown primitive kinds list the known ones', () => {
    expectSmapError(() => smap.Mesh.primitive('dodecahedron', 3), 'SMAP_ERROR_INVALID_ARGUMENT', /torus/);
});

test('the library rejects bad primitive parameters itself', () => {
    expectSmapError(() => smap.Mesh.primitive('torus', 16, 0.5, 2.0), 'SMAP_ERROR_INVALID_ARGUMENT');
});

test('statusName covers every status constant', () => {
    for (const [name, code] of Object.entries(constants)) {
        if (name === 'SMAP_OK' || name.startsWith('SMAP_ERROR_')) assert.equal(smap.statusName(code), name);
    }
});

test('enum names are looked up among their own type: a volume method is no placement', () => {
    const ball = smap.Mesh.primitive('icosphere', 1, 1.0);
    try {
        // SMAP_VOLMAP_QR exists, but as a method; the message lists the placements.
        expectSmapError(() => smap.VolumeMap.create(ball, { placement: 'qr' }), 'SMAP_ERROR_INVALID_ARGUMENT',
            /unknown placement 'qr' \(known: offset_surface, bounding_sphere, feature_adaptive\)/);
        expectSmapError(() => smap.VolumeMap.create(ball, { method: 'bounding_sphere' }), 'SMAP_ERROR_INVALID_ARGUMENT',
            /unknown method/);
    } finally {
        ball.dispose();
    }
    // Sentinels are no names.
    expectSmapError(() => smap.Mesh.primitive('kind_max_enum', 4), 'SMAP_ERROR_INVALID_ARGUMENT', /primitive kind/);
});
