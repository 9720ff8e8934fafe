// Struct layouts come from include/smap.h (wasm/generate.cmake writes smap_layouts.mjs; the
// module's build asserts each offset against the compiler's). Here: the generated figures agree
// with the JS rules of defineStruct, options start from the library's defaults, and a leading
// `size_t struct_size;` added to every options struct of the header is laid out and left to
// the library: JS never writes it.
import assert from 'node:assert/strict';
import path from 'node:path';
import { test } from 'node:test';
import { pathToFileURL } from 'node:url';

import { loadSmap, wasmDir } from './support.mjs';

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
        [['struct_size', 1], ['method', 1], ['tolerance', 1], ['max_iterations', 1], ['time_step', 1], ['puncture_face', 1], ['markers', 3],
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

test('every options struct starts with struct_size, which the default call sets and JS never writes', () => {
    const options = Object.keys(layouts).filter((n) => n.endsWith('_options'));
    assert.ok(options.length >= 9, options.join(' '));
    for (const name of options) {
        const [first] = layouts[name].fields;
        assert.deepEqual([first.name, first.type, first.offset], ['struct_size', 'size', 0], name);
    }
    // Through the real module: the library's default fills the size, a caller's structSize is
    // ignored, and results do not carry it.
    const rt = smap.runtime;
    const struct = structs.headerStruct('smap_volmap_options');
    const [size, read] = rt.frame((f) => {
        const ptr = f.inOptions('smap_volmap_options', { structSize: 1, offsetRatio: 0.25, seed: 7 });
        return [rt.heap.u32[ptr >> 2], rt.readStruct(struct, ptr)];
    });
    assert.equal(size, layouts.smap_volmap_options.size);
    assert.equal(read.offsetRatio, 0.25);
    assert.equal(read.seed, 7);
    assert.equal('structSize' in read, false);
});
