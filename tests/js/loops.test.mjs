// Loops from JavaScript (smap.Loops, smap.intersectionNumber): the system of loops of a genus-2
// surface cuts it into an octagon with paired sides, a torus has a shorter handle than tunnel
// loop, and a sphere has no loops at all.
import assert from 'node:assert/strict';
import { test } from 'node:test';

import { loadSmap } from './support.mjs';

const smap = await loadSmap();

function withMesh(mesh, body) {
    try {
        return body(mesh);
    } finally {
        mesh.dispose();
    }
}

test('a system of loops of a genus-2 surface: 4 loops at the base vertex, unimodular, cut into an octagon', () => {
    withMesh(smap.Mesh.primitive('genus_g', 30, 2), (mesh) => {
        const loops = smap.Loops.compute(mesh, 'system');
        try {
            assert.equal(loops.genus, 2);
            assert.equal(loops.count, 4);
            const base = loops.baseVertex;
            for (const { vertices, role, length } of loops.list()) {
                assert.equal(role, 'system');
                assert.equal(vertices[0], base);
                assert.equal(vertices[vertices.length - 1], base);
                assert.ok(length > 0);
            }
            // The intersection form is antisymmetric and, unimodular, has no zero row.
            for (let i = 0; i < 4; i++) {
                let crossings = 0;
                for (let j = 0; j < 4; j++) {
                    assert.equal(loops.intersection(i, j) + loops.intersection(j, i), 0, `loops ${i}, ${j}`);
                    crossings += Math.abs(loops.intersection(i, j));
                }
                assert.ok(crossings > 0, `loop ${i}`);
            }
            withMesh(loops.mesh(), (surface) => {
                assert.ok(surface.vertexCount >= mesh.vertexCount);
                assert.equal(smap.intersectionNumber(surface, loops.loop(0), loops.loop(1)), loops.intersection(0, 1));
            });
            assert.throws(() => loops.cut('corners'), (e) => e.statusName === 'SMAP_ERROR_INVALID_ARGUMENT');
            withMesh(loops.cutToDisk(), (disk) => {
                assert.equal(disk.topology().boundaryLoops, 1);
                assert.equal(loops.cut('corners').length, 8);
                const partner = loops.cut('side_partner');
                assert.equal(partner.length, 8);
                for (let s = 0; s < 8; s++) assert.equal(partner[partner[s]], s);
                assert.equal(loops.cut('disk_to_surface').length, disk.vertexCount);
            });
        } finally {
            loops.dispose();
        }
    });
});

test('handle and tunnel loops of a torus, homology loops, and none on a sphere', () => {
    withMesh(smap.Mesh.primitive('torus', 64, 2.0, 0.7), (torus) => {
        const ht = smap.Loops.compute(torus, 'handle_tunnel');
        try {
            assert.deepEqual(ht.list().map((l) => l.role), ['handle', 'tunnel']);
            assert.ok(ht.length(0) < ht.length(1));
            assert.throws(() => ht.cutToDisk(), /SMAP_LOOPS_SYSTEM/);
        } finally {
            ht.dispose();
        }
        const homology = smap.Loops.compute(torus, smap.constants.SMAP_LOOPS_HOMOLOGY, { baseVertex: 0 });
        try {
            assert.equal(homology.count, 2);
            assert.equal(Math.abs(homology.intersection(0, 1)), 1);
        } finally {
            homology.dispose();
        }
        let calls = 0;
        assert.throws(() => smap.Loops.compute(torus, 'system', {}, () => ++calls > 0),
            (e) => e.statusName === 'SMAP_ERROR_CANCELLED');
        assert.throws(() => smap.Loops.compute(torus, 'tree'), /unknown loops kind 'tree' \(known: homology, system, handle_tunnel\)/);
    });
    withMesh(smap.Mesh.primitive('icosphere', 2, 1.0), (sphere) => {
        const none = smap.Loops.compute(sphere, 'system');
        try {
            assert.equal(none.count, 0);
            assert.deepEqual(none.list(), []);
        } finally {
            none.dispose();
        }
    });
});
