// Genus-0 conformal maps from JavaScript: the buffer call and the refined call agree where the
// mesh's own triangles carry the map, and the refined call returns the surface a coarse real
// mesh's map is certified on (checked from the returned arrays alone).
import assert from 'node:assert/strict';
import { existsSync, readFileSync } from 'node:fs';
import path from 'node:path';
import { test } from 'node:test';
import { fileURLToPath } from 'node:url';

import { loadSmap } from './support.mjs';

const smap = await loadSmap();
const corpus = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..', '..', 'shared', 'meshes');

test('disk and annulus maps: the refined call returns the mesh itself and the same points', () => {
    for (const [kind, map, p0, p1] of [['disk', smap.diskMap, 1.0, 0], ['annulus', smap.annulusMap, 1.0, 2.0]]) {
        const mesh = smap.Mesh.primitive(kind, 24, p0, p1);
        try {
            const plain = map(mesh);
            const refined = map(mesh, { refined: true });
            try {
                assert.equal(refined.surface.vertexCount, mesh.vertexCount, kind);
                assert.deepEqual(refined.uv, plain.uv, kind);
                assert.deepEqual(refined.surface.positions(), mesh.positions(), kind);
                assert.equal(refined.report.distortion.bijective, true, kind);
                for (let v = 0; v < mesh.vertexCount; v++) {
                    const r = Math.hypot(plain.uv[2 * v], plain.uv[2 * v + 1]);
                    if (kind === 'disk') assert.ok(r <= 1 + 1e-12, `|z| = ${r}`);
                    else assert.ok(r >= 1 - 1e-12 && r <= plain.report.modulus * (1 + 1e-12), `|z| = ${r}`);
                }
            } finally {
                refined.surface.dispose();
            }
        } finally {
            mesh.dispose();
        }
    }
});

test('sphere map of the decimated knight: certified on the common subdivision, input vertices first', (t) => {
    const file = path.join(corpus, 'decimated-knight.off');
    if (!existsSync(file)) {
        t.skip(`${file} not found`);
        return;
    }
    const mesh = smap.Mesh.fromBytes(new Uint8Array(readFileSync(file)), 'off');
    try {
        assert.throws(() => smap.sphereMap(mesh), (e) => e.statusName === 'SMAP_ERROR_NOT_BIJECTIVE' &&
            /_map_refined/.test(e.message));
        const { surface, positions, report } = smap.sphereMap(mesh, { refined: true });
        try {
            const n = mesh.vertexCount;
            assert.ok(surface.vertexCount > n, `${surface.vertexCount} vertices`);
            assert.equal(positions.length, 3 * surface.vertexCount);
            assert.deepEqual(surface.positions().subarray(0, 3 * n), mesh.positions());
            for (let v = 0; v < surface.vertexCount; v++) {
                const r = Math.hypot(positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]);
                assert.ok(Math.abs(r - 1) < 1e-12, `|p| = ${r}`);
            }
            const d = smap.imageDistortion(surface, positions, 3);
            assert.equal(d.bijective, true);
            assert.equal(d.flippedCount, 0);
            assert.equal(report.distortion.bijective, true);
        } finally {
            surface.dispose();
        }
    } finally {
        mesh.dispose();
    }
});
