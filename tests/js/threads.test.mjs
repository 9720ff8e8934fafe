// createSmap({ threads: true }) asks for the threaded core, which only a browser can start (see
// wasm/smap.mjs; tests/web/threads.test.mjs runs it there): under Node the wrapper must refuse
// with that explanation, not fail inside Emscripten's loader, and leave the default core usable.
import assert from 'node:assert/strict';
import { test } from 'node:test';

import { loadSmap } from './support.mjs';

test('the threaded core is refused under Node with the reason, before anything is loaded', async () => {
    await assert.rejects(loadSmap({ threads: true }), /needs a browser/);
    const smap = await loadSmap();
    const mesh = smap.Mesh.primitive('icosphere', 1, 1.0);
    try {
        assert.equal(mesh.topology().genus, 0);
    } finally {
        mesh.dispose();
    }
});
