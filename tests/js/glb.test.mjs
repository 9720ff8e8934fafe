// GLB bytes in and out of the wasm build: what the browser does with a dropped file.
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { test } from 'node:test';

import { validateBytes } from 'gltf-validator';

import { cliPath, encodePng, hasCli, loadSmap, repositoryRoot } from './support.mjs';

const smap = await loadSmap();

async function validatorErrors(bytes) {
    const report = await validateBytes(bytes, { maxIssues: 0, writeTimestamp: false });
    return report.issues.messages.filter((m) => m.severity === 0).map((m) => `${m.code}: ${m.message}`);
}

// A 4 x 2 checker image, and per-corner UVs that map each face's corners to distinct texels.
function texturedMesh() {
    const mesh = smap.Mesh.primitive('uv_sphere', 12, 1.0);
    const rgba = new Uint8Array(4 * 2 * 4);
    for (let i = 0; i < 8; i++) rgba.set((i + (i >> 2)) % 2 ? [255, 255, 255, 255] : [200, 30, 30, 255], 4 * i);
    const png = encodePng(4, 2, rgba);
    const uvs = new Float32Array(6 * mesh.triangleCount);
    for (let c = 0; c < 3 * mesh.triangleCount; c++) {
        uvs[2 * c] = ((c * 7) % 64) / 64;
        uvs[2 * c + 1] = ((c * 3) % 32) / 32;
    }
    mesh.setUVs(uvs);
    mesh.setTexture(png);
    return { mesh, png, uvs };
}

test('a GLB saved by the wasm build loads back with the same positions, faces, UVs and texture bytes', () => {
    const { mesh, png, uvs } = texturedMesh();
    try {
        const glb = mesh.save('glb');
        assert.equal(new TextDecoder().decode(glb.subarray(0, 4)), 'glTF');
        const back = smap.Mesh.fromBytes(glb, 'glb');
        try {
            assert.deepEqual(back.triangles(), mesh.triangles());
            // glTF stores float32 positions: the round trip is exact to float32 precision.
            const a = mesh.positions(), b = back.positions();
            assert.equal(b.length, a.length);
            for (let i = 0; i < a.length; i++) assert.equal(b[i], Math.fround(a[i]));
            assert.deepEqual(back.uvs(), uvs);
            assert.deepEqual(back.texture(), png);
        } finally {
            back.dispose();
        }
        // The format is detected from the bytes when no hint is given.
        const detected = smap.Mesh.fromBytes(glb);
        try {
            assert.equal(detected.triangleCount, mesh.triangleCount);
        } finally {
            detected.dispose();
        }
    } finally {
        mesh.dispose();
    }
});

test('the GLB written by the wasm build has no glTF validator errors', async () => {
    const { mesh } = texturedMesh();
    let glb;
    try {
        glb = mesh.save('glb');
    } finally {
        mesh.dispose();
    }
    assert.deepEqual(await validatorErrors(glb), []);
});

test('a GLB written by the native CLI loads in wasm with the same topology', { skip: !hasCli && `no native CLI at ${cliPath}` }, () => {
    const dir = mkdtempSync(path.join(tmpdir(), 'smap-js-'));
    try {
        const file = path.join(dir, 'torus.glb');
        execFileSync(cliPath, ['generate', 'torus', file, '--resolution', '24', '--major-radius', '2', '--minor-radius', '0.5']);
        const mesh = smap.Mesh.fromBytes(new Uint8Array(readFileSync(file)), 'glb');
        const reference = smap.Mesh.primitive('torus', 24, 2, 0.5);
        try {
            assert.deepEqual(mesh.topology(), reference.topology());
            assert.equal(mesh.topology().genus, 1);
            assert.deepEqual(mesh.triangles(), reference.triangles());
        } finally {
            mesh.dispose();
            reference.dispose();
        }
    } finally {
        rmSync(dir, { recursive: true, force: true });
    }
});

test('the bundled two-node scene loads as one closed surface, says what it merged, and keeps its JPEG texture', async () => {
    const bytes = new Uint8Array(readFileSync(path.join(repositoryRoot, 'data', 'figure_scene.glb')));
    assert.deepEqual(await validatorErrors(bytes), [], 'the scene is valid glTF');
    const mesh = smap.Mesh.fromBytes(bytes, 'figure_scene.glb');
    try {
        const t = mesh.topology();
        assert.equal(t.components, 1);
        assert.equal(t.boundaryLoops, 0);
        assert.equal(t.genus, 0);
        assert.match(mesh.loadReport(), /^merged 2 primitives of 2 nodes into one surface$/m);
        assert.match(mesh.loadReport(), /welded \d+ of the file's \d+ vertices/);
        const texture = mesh.texture();
        assert.deepEqual([texture[0], texture[1]], [0xff, 0xd8], 'a JPEG');
        assert.deepEqual(mesh.textureWrap(), { s: 'repeat', t: 'repeat' });
    } finally {
        mesh.dispose();
    }
});
