// Shared by the node:test files: loads the wasm build and makes small test inputs.
//
// SMAP_WASM_DIR names the Emscripten build folder holding smap.mjs, smap_core.mjs/.wasm and
// smap_constants.mjs (default: build-wasm at the top of the checkout). SMAP_CLI names a native
// `smap` program for the tests that cross-check against it (default: build-release/smap).
import { existsSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import zlib from 'node:zlib';

export const repositoryRoot = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
export const wasmDir = path.resolve(process.env.SMAP_WASM_DIR ?? path.join(repositoryRoot, 'build-wasm'));
export const cliPath = path.resolve(process.env.SMAP_CLI ?? path.join(repositoryRoot, 'build-release', 'smap'));
export const hasCli = existsSync(cliPath);

export async function loadSmap(options) {
    const wrapper = path.join(wasmDir, 'smap.mjs');
    if (!existsSync(wrapper)) throw new Error(`${wrapper} not found: build the wasm module first (scripts/test.sh wasm)`);
    const { createSmap } = await import(pathToFileURL(wrapper).href);
    return createSmap(options);
}

// Regular octahedron: V = 6, E = 12, F = 8, outward oriented.
export const octahedron = {
    positions: [1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1],
    triangles: [0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5],
};

// A minimal truecolour PNG (8-bit RGBA, no filtering), written here so the tests need no image files.
export function encodePng(width, height, rgba) {
    const crcTable = Array.from({ length: 256 }, (_, n) => {
        let c = n;
        for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
        return c >>> 0;
    });
    const crc32 = (bytes) => {
        let c = 0xffffffff;
        for (const b of bytes) c = crcTable[(c ^ b) & 0xff] ^ (c >>> 8);
        return (c ^ 0xffffffff) >>> 0;
    };
    const chunk = (type, data) => {
        const out = Buffer.alloc(12 + data.length);
        out.writeUInt32BE(data.length, 0);
        out.write(type, 4, 'latin1');
        Buffer.from(data).copy(out, 8);
        out.writeUInt32BE(crc32(out.subarray(4, 8 + data.length)), 8 + data.length);
        return out;
    };
    const header = Buffer.alloc(13);
    header.writeUInt32BE(width, 0);
    header.writeUInt32BE(height, 4);
    header.set([8, 6, 0, 0, 0], 8);  // 8 bits, RGBA, deflate, no filter method variants, no interlace
    const rows = Buffer.alloc(height * (1 + 4 * width));
    for (let y = 0; y < height; y++) {
        rows[y * (1 + 4 * width)] = 0;  // filter type None
        Buffer.from(rgba.buffer, rgba.byteOffset + y * 4 * width, 4 * width).copy(rows, y * (1 + 4 * width) + 1);
    }
    const signature = Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
    return new Uint8Array(Buffer.concat([signature, chunk('IHDR', header), chunk('IDAT', zlib.deflateSync(rows)),
        chunk('IEND', new Uint8Array(0))]));
}

// The plane section n . p = c of a mesh whose vertices are all off the plane: one point on every
// edge it crosses, in order along the section.
export function planeSection(mesh, n, c) {
    const p = mesh.positions(), t = mesh.triangles();
    const h = (v) => n[0] * p[3 * v] + n[1] * p[3 * v + 1] + n[2] * p[3 * v + 2] - c;
    const key = (a, b) => (a < b ? `${a},${b}` : `${b},${a}`);
    const next = new Map();
    for (let f = 0; f < t.length / 3; ++f) {
        const on = [];
        for (let k = 0; k < 3; ++k) {
            const a = t[3 * f + k], b = t[3 * f + (k + 1) % 3];
            if (h(a) * h(b) < 0) on.push(key(a, b));
        }
        if (on.length !== 2) continue;
        for (const [x, y] of [[on[0], on[1]], [on[1], on[0]]]) next.set(x, [...(next.get(x) ?? []), y]);
    }
    const first = next.keys().next().value;
    const path = [first];
    for (let previous = null; ;) {
        const step = next.get(path[path.length - 1]).find((e) => e !== previous);
        if (step === first) break;
        previous = path[path.length - 1];
        path.push(step);
    }
    return path.map((e) => {
        const [a, b] = e.split(',').map(Number);
        return { edge: [a, b], t: h(a) / (h(a) - h(b)) };
    });
}
