// `cmake --install` of the wasm build puts the whole distributable in one folder
// (<prefix>/share/smap/js): the entry, every module it imports and every declaration file, the
// generated tables and the core. Checked by loading the installed copy and mapping with it.
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, readdirSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { test } from 'node:test';
import { pathToFileURL } from 'node:url';

import { wasmDir } from './support.mjs';

// The relative imports of a module's source (static and dynamic).
const importsOf = (file) => [...readFileSync(file, 'utf8').matchAll(/(?:from|import\()\s*'(\.\/[^']+)'/g)].map((m) => m[1]);

test('the installed folder holds every module smap.mjs imports, their declarations, and works', async (t) => {
    if (!existsSync(path.join(wasmDir, 'cmake_install.cmake'))) return t.skip(`${wasmDir} is no CMake build folder`);
    const prefix = mkdtempSync(path.join(tmpdir(), 'smap-js-install-'));
    try {
        execFileSync('cmake', ['--install', wasmDir, '--prefix', prefix], { stdio: 'pipe' });
        const dir = path.join(prefix, 'share', 'smap', 'js');
        const installed = new Set(readdirSync(dir));
        // Everything reachable from the entry, transitively, and the declarations of the wrapper's own.
        const generated = ['smap_constants.mjs', 'smap_layouts.mjs'];
        const pending = ['./smap.mjs'], seen = new Set();
        while (pending.length) {
            const name = pending.pop().slice(2);
            if (seen.has(name) || name === 'smap_core_mt.mjs') continue;  // the threaded build's own core
            seen.add(name);
            assert.ok(installed.has(name), `${name} is not installed`);
            if (name.startsWith('smap_core') || generated.includes(name)) continue;
            assert.ok(installed.has(name.replace(/\.mjs$/, '.d.mts')), `${name}'s declarations are not installed`);
            pending.push(...importsOf(path.join(dir, name)));
        }
        assert.ok(seen.size >= 12, [...seen].join(' '));
        assert.ok(installed.has('smap_core.wasm'));
        const { createSmap } = await import(pathToFileURL(path.join(dir, 'smap.mjs')).href);
        const smap = await createSmap();
        const disk = smap.Mesh.primitive('disk', 12, 1.0);
        try {
            assert.equal(smap.diskMap(disk).uv.length, 2 * disk.vertexCount);
        } finally {
            disk.dispose();
        }
    } finally {
        rmSync(prefix, { recursive: true, force: true });
    }
});
