// Meshes cross the JS/wasm boundary intact: arrays in, the same arrays out, and topology that
// follows from V - E + F.
import assert from 'node:assert/strict';
import { test } from 'node:test';

import { loadSmap, octahedron } from './support.mjs';

const smap = await loadSmap();

test('octahedron from Float64Array and Uint32Array reads back exactly', () => {
    const mesh = smap.Mesh.fromArrays(new Float64Array(octahedron.positions), new Uint32Array(octahedron.triangles));
    try {
        assert.equal(mesh.vertexCount, 6);
        assert.equal(mesh.triangleCount, 8);
        assert.equal(mesh.edgeCount, 12);
        const p = mesh.positions();
        assert.ok(p instanceof Float64Array);
        assert.deepEqual(Array.from(p), octahedron.positions);
        const t = mesh.triangles();
        assert.ok(t instanceof Uint32Array);
        assert.deepEqual(Array.from(t), octahedron.triangles);
        assert.equal(mesh.uvs(), null);
        assert.equal(mesh.texture(), null);
        assert.equal(mesh.repairReport(), '');
    } finally {
        mesh.dispose();
    }
});

test('Float32Array and Int32Array inputs are accepted and converted', () => {
    const scaled = octahedron.positions.map((x) => x * 0.1);  // not exact in float32
    const mesh = smap.Mesh.fromArrays(new Float32Array(scaled), new Int32Array(octahedron.triangles));
    try {
        const p = mesh.positions();
        const expected = Float32Array.from(scaled);
        for (let i = 0; i < p.length; i++) assert.equal(p[i], expected[i]);  // float32 widened exactly
    } finally {
        mesh.dispose();
    }
});

test('octahedron topology: chi = 6 - 12 + 8 = 2, genus 0, closed, one component', () => {
    const mesh = smap.Mesh.fromArrays(octahedron.positions, octahedron.triangles);
    try {
        assert.deepEqual(mesh.topology(), {
            vertices: 6, edges: 12, faces: 8, components: 1, boundaryLoops: 0, euler: 2, genus: 0, orientable: true,
        });
    } finally {
        mesh.dispose();
    }
});

test('returned arrays are copies: later edits of the mesh do not change them', () => {
    const mesh = smap.Mesh.fromArrays(octahedron.positions, octahedron.triangles);
    try {
        const before = mesh.positions();
        mesh.setPositions(before.map((x) => 2 * x));
        assert.deepEqual(Array.from(before), octahedron.positions);
        assert.deepEqual(Array.from(mesh.positions()), octahedron.positions.map((x) => 2 * x));
    } finally {
        mesh.dispose();
    }
});

test('a clone is independent of its original', () => {
    const mesh = smap.Mesh.fromArrays(octahedron.positions, octahedron.triangles);
    const copy = mesh.clone();
    try {
        mesh.setPositions(octahedron.positions.map((x) => x + 1));
        assert.deepEqual(Array.from(copy.positions()), octahedron.positions);
    } finally {
        mesh.dispose();
        copy.dispose();
    }
});

test('OBJ, OFF and PLY encodings written by the wasm build load back to the same mesh', () => {
    const mesh = smap.Mesh.primitive('icosphere', 2, 1.0);
    try {
        for (const format of ['obj', 'off', 'ply']) {
            const bytes = mesh.save(format);
            assert.ok(bytes instanceof Uint8Array && bytes.length > 0, format);
            const back = smap.Mesh.fromBytes(bytes, format);
            try {
                assert.deepEqual(back.triangles(), mesh.triangles(), format);
                const a = mesh.positions(), b = back.positions();
                assert.equal(b.length, a.length, format);
                // Text formats print enough digits for doubles to survive; allow one float's ulp.
                for (let i = 0; i < a.length; i++) assert.ok(Math.abs(a[i] - b[i]) <= 1e-7, `${format} ${i}`);
            } finally {
                back.dispose();
            }
        }
    } finally {
        mesh.dispose();
    }
});
