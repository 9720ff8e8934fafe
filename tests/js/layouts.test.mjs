// Struct layouts come from include/smap.h (wasm/generate.cmake writes smap_layouts.mjs; the
// module's build asserts each offset against the compiler's). Here: the generated figures agree
// with the JS rules of defineStruct, options start from the library's defaults, and a leading
// `size_t struct_size;` added to every options struct of the header is laid out and left to
// the library: JS never writes it.
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { test } from 'node:test';
import { fileURLToPath, pathToFileURL } from 'node:url';

import { loadSmap, wasmDir } from './support.mjs';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const smap = await loadSmap();
const { layouts } = await import(pathToFileURL(path.join(wasmDir, 'smap_layouts.mjs')).href);
const structs = await import(pathToFileURL(path.join(wasmDir, 'smap_structs.mjs')).href);

test('every generated layout has the offsets and size the JS layout rules give', () => {
    assert.ok(Object.keys(layouts).length >= 18);
    for (const [name, layout] of Object.entries(layouts)) {
        // Arrays and nested structs as runs of scalars: the same rules must land on the same offsets.
        const flat = layout.fields.flatMap((f) => (f.type in structs.TYPES
            ? Array.from({ length: f.count }, (_, k) => [`${f.name}${k}`, f.type])
            : structs.structFromLayouts(layouts, f.type).fields.map((g) => [`${f.name}.${g.name}`, g.type])));
        const described = structs.defineStruct(flat);
        assert.equal(described.size, layout.size, name);
        let k = 0;
        for (const f of layout.fields) {
            assert.equal(described.fields[k].offset, f.offset, `${name}.${f.name}`);
            k += f.type in structs.TYPES ? f.count : structs.structFromLayouts(layouts, f.type).fields.length;
        }
    }
    assert.deepEqual(layouts.smap_sphere_map_options.fields.map((f) => [f.name, f.count]),
        [['method', 1], ['tolerance', 1], ['max_iterations', 1], ['time_step', 1], ['puncture_face', 1], ['markers', 3],
            ['targets', 9]]);
    assert.equal(layouts.smap_conformal_report.fields[0].type, 'smap_distortion');
});

test('options start from the library\'s defaults; only the fields given are written', () => {
    const struct = structs.headerStruct('smap_disk_map_options');
    const rt = smap.runtime;
    const values = rt.frame((f) => rt.readStruct(struct, f.inOptions('smap_disk_map_options', { marker: 3, tangent: [1, 0] })));
    assert.deepEqual(values, {
        method: smap.constants.SMAP_DISK_FAST, marker: 3, directionVertex: -1, tangent: [1, 0, 0], tolerance: 1e-6,
        maxIterations: 1000,
    });
    assert.throws(() => rt.frame((f) => f.inOptions('smap_disk_map_options', { tangent: [1, 2, 3, 4] })), /at most 3/);
});

test('a leading struct_size in every options struct: laid out first, and never written from JS', async (t) => {
    const work = mkdtempSync(path.join(tmpdir(), 'smap-layouts-'));
    try {
        const header = readFileSync(path.join(root, 'include', 'smap.h'), 'utf8')
            .replace(/^(typedef struct smap_[a-z0-9_]*_options \{)$/gm, '$1\n    size_t struct_size;');
        writeFileSync(path.join(work, 'smap.h'), header);
        try {
            execFileSync('cmake', [`-DSMAP_HEADER=${path.join(work, 'smap.h')}`, `-DSMAP_GENERATED_DIR=${work}`,
                '-P', path.join(root, 'wasm', 'generate.cmake')], { stdio: 'pipe' });
        } catch (e) {
            if (e.code === 'ENOENT') return t.skip('no cmake');
            throw e;
        }
        const { layouts: changed } = await import(pathToFileURL(path.join(work, 'smap_layouts.mjs')).href);
        const options = Object.keys(changed).filter((n) => n.endsWith('_options'));
        assert.ok(options.length >= 9, options.join(' '));
        for (const name of options) {
            const [first, ...rest] = changed[name].fields;
            assert.deepEqual([first.name, first.type, first.offset], ['struct_size', 'size', 0], name);
            assert.deepEqual(rest.map((f) => f.name), layouts[name].fields.map((f) => f.name), name);
        }
        // A fake heap holding the volume options as *_options_default would leave them.
        const struct = structs.structFromLayouts(changed, 'smap_volmap_options');
        const buffer = new ArrayBuffer(struct.size);
        const heap = { buffer, u8: new Uint8Array(buffer), i32: new Int32Array(buffer), u32: new Uint32Array(buffer),
            f32: new Float32Array(buffer), f64: new Float64Array(buffer) };
        structs.initOutput(heap, struct, 0);
        assert.equal(heap.u32[0], struct.size);
        heap.u32[0] = 12345;  // whatever the library's default set
        structs.writeFields(heap, struct, 0, { structSize: 1, offsetRatio: 0.25, seed: 7 });
        const read = structs.readStruct(heap, struct, 0);
        assert.equal(heap.u32[0], 12345);
        assert.equal(read.offsetRatio, 0.25);
        assert.equal(read.seed, 7);
        assert.equal('structSize' in read, false);
    } finally {
        rmSync(work, { recursive: true, force: true });
    }
});

