// Progress callbacks from JavaScript through the runtime helpers of smap.mjs (the pattern other
// wrappers follow): fractions arrive in order, a truthy return cancels with
// SMAP_ERROR_CANCELLED, and an exception thrown by the callback comes back out of the call.
import assert from 'node:assert/strict';
import { test } from 'node:test';

import { loadSmap } from './support.mjs';

const smap = await loadSmap();
const rt = smap.runtime;

// smap_disk_map with default options, no report; returns the uv array.
function diskMap(mesh, onProgress) {
    return rt.frame((f) => {
        const n = 2 * mesh.vertexCount;
        const uv = f.alloc(8 * n);
        rt.call('smap_disk_map', mesh.handle, 0, f.progress(onProgress), 0, uv, n, 0);
        return rt.read(Float64Array, uv, n);
    });
}

test('progress fractions are reported in [0, 1], in order', () => {
    const mesh = smap.Mesh.primitive('disk', 24, 1.0);
    try {
        const fractions = [];
        const uv = diskMap(mesh, (fraction) => { fractions.push(fraction); });
        assert.ok(fractions.length > 0, 'no progress reported');
        for (let i = 0; i < fractions.length; i++) {
            assert.ok(fractions[i] >= 0 && fractions[i] <= 1, `${fractions[i]}`);
            if (i > 0) assert.ok(fractions[i] >= fractions[i - 1], `fraction went back at ${i}`);
        }
        // The map lands in the closed unit disk.
        let maxRadius = 0;
        for (let i = 0; i < uv.length; i += 2) maxRadius = Math.max(maxRadius, Math.hypot(uv[i], uv[i + 1]));
        assert.ok(maxRadius <= 1 + 1e-9, `${maxRadius}`);
    } finally {
        mesh.dispose();
    }
});

test('a truthy return cancels the call with SMAP_ERROR_CANCELLED', () => {
    const mesh = smap.Mesh.primitive('disk', 24, 1.0);
    try {
        assert.throws(() => diskMap(mesh, () => true), (e) => e instanceof smap.SmapError && e.statusName === 'SMAP_ERROR_CANCELLED');
    } finally {
        mesh.dispose();
    }
});

test('an exception thrown by the callback is rethrown, and nothing leaks', () => {
    const mesh = smap.Mesh.primitive('disk', 24, 1.0);
    try {
        diskMap(mesh, () => {});  // first-use allocations
        const before = smap.heapStats().inUseBytes;
        const oops = new Error('stop from JavaScript');
        assert.throws(() => diskMap(mesh, () => { throw oops; }), (e) => e === oops);
        assert.equal(smap.heapStats().inUseBytes, before);
        // The next call is unaffected by the earlier failure.
        assert.equal(diskMap(mesh).length, 2 * mesh.vertexCount);
    } finally {
        mesh.dispose();
    }
});
