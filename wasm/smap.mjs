// smap for JavaScript: a thin wrapper over the C ABI compiled to WebAssembly (smap_core.mjs).
//
//   import { createSmap } from './smap.mjs';
//   const smap = await createSmap();            // in Node the .wasm beside this file is read
//   const mesh = smap.Mesh.primitive('torus', 48, 2, 0.5);
//   try { console.log(mesh.topology().genus); } finally { mesh.dispose(); }
//
// The wrapper copies typed arrays into the wasm heap, calls the C function, copies results out
// (slice(), so nothing returned aliases wasm memory) and frees what it allocated in `finally`.
// Views of the heap are re-created whenever the memory has grown: growth detaches old views,
// and on a threaded core (below) a Worker may have grown the shared memory during the call.
// A non-zero status becomes a thrown SmapError carrying the status code, its C name and the
// library's message. Meshes own wasm memory: call dispose() when done (a FinalizationRegistry
// frees forgotten ones eventually, but do not rely on it).
//
// Adding a C function: declare it in include/smap.h (it is exported automatically), then write a
// method with `rt.frame((f) => { ... rt.call('smap_x', ...); ... })`: f.in*/f.out* allocate
// inputs and out-pointers, rt.call throws on failure, f.read*/rt.copyOut read results. Structs
// are described once with defineStruct (C layout rules of wasm32). Progress callbacks: pass
// f.progress(onProgress) as the smap_progress_fn argument and 0 as its user pointer.
//
// Threads: a build configured with -DSMAP_WASM_THREADS=ON has smap_core_mt.mjs (+ .wasm and
// .worker.js) in place of smap_core.mjs, and createSmap({ threads: true }) loads it: the
// volumetric maps then factor and evaluate on Web Workers. Browsers only, and only on a cross-origin
// isolated page (COOP same-origin + COEP require-corp), which SharedArrayBuffer needs; Node
// cannot load it (Emscripten 3.1.6's ES module output has no Node path that starts workers).
import { constants, enums } from './smap_constants.mjs';

export { constants };

const STATUS_NAMES = new Map(
    Object.entries(constants)
        .filter(([name]) => name === 'SMAP_OK' || name.startsWith('SMAP_ERROR_'))
        .map(([name, code]) => [code, name]));

export function statusName(status) {
    return STATUS_NAMES.get(status) ?? `SMAP_STATUS_${status}`;
}

export class SmapError extends Error {
    constructor(status, message, functionName) {
        super(message);
        this.name = 'SmapError';
        this.status = status;                // numeric smap_status
        this.statusName = statusName(status);  // e.g. 'SMAP_ERROR_NON_MANIFOLD_EDGE'
        this.functionName = functionName;    // the C function that failed
    }
}

const isNode = typeof process === 'object' && typeof process.versions?.node === 'string';

// Creates an instance of the library. options.wasmBinary: the bytes of smap_core.wasm (read from
// beside this file in Node if omitted); options.locateFile: Emscripten's hook to find the .wasm
// (and the threaded core's worker script) in a browser when they are not served next to the
// core; options.threads: load the threaded core smap_core_mt.mjs (see the top of this file).
export async function createSmap(options = {}) {
    if (options.threads) return makeApi(new Runtime(await createThreadedCore(options)));
    const { default: createSmapCore } = await import('./smap_core.mjs');
    const moduleArgs = {};
    let wasmBinary = options.wasmBinary;
    if (!wasmBinary && isNode) {
        // Emscripten 3.1.6 cannot load the .wasm itself under Node 20 (its fetch path breaks),
        // so hand it the bytes.
        const { readFile } = await import('node:fs/promises');
        wasmBinary = await readFile(new URL('./smap_core.wasm', import.meta.url));
    }
    if (wasmBinary) moduleArgs.wasmBinary = wasmBinary;
    if (options.locateFile) moduleArgs.locateFile = options.locateFile;
    const core = await createSmapCore(moduleArgs);
    return makeApi(new Runtime(core));
}

async function createThreadedCore(options) {
    if (isNode) {
        throw new Error('createSmap({ threads: true }) needs a browser: Emscripten 3.1.6 cannot start ' +
            'the threaded core\'s workers from an ES module under Node');
    }
    if (typeof SharedArrayBuffer === 'undefined' || globalThis.crossOriginIsolated === false) {
        throw new Error('createSmap({ threads: true }) needs SharedArrayBuffer: serve the page with ' +
            'Cross-Origin-Opener-Policy: same-origin and Cross-Origin-Embedder-Policy: require-corp');
    }
    const { default: createSmapCore } = await import('./smap_core_mt.mjs');
    const moduleArgs = {};
    if (options.wasmBinary) moduleArgs.wasmBinary = options.wasmBinary;
    if (options.locateFile) moduleArgs.locateFile = options.locateFile;
    return createSmapCore(moduleArgs);
}

// --- runtime helpers shared by every API family --------------------------------------------

// C types as laid out by wasm32: size_t and pointers are 4 bytes.
const TYPES = {
    i32: { size: 4, align: 4 },
    u32: { size: 4, align: 4 },
    size: { size: 4, align: 4 },
    ptr: { size: 4, align: 4 },
    i64: { size: 8, align: 8 },
    f32: { size: 4, align: 4 },
    f64: { size: 8, align: 8 },
};

// A C struct: defineStruct([['name', 'type'], ...]) in declaration order. JS field names may
// differ from C names; only order and types matter.
export function defineStruct(fields) {
    let offset = 0, align = 1;
    const layout = fields.map(([name, type]) => {
        const t = TYPES[type];
        if (!t) throw new TypeError(`unknown field type ${type}`);
        offset = Math.ceil(offset / t.align) * t.align;
        const field = { name, type, offset };
        offset += t.size;
        align = Math.max(align, t.align);
        return field;
    });
    return { fields: layout, size: Math.ceil(offset / align) * align, align };
}

class Runtime {
    constructor(core) {
        this.core = core;
        this.pendingCallbackError = null;
        this.heapViews = null;
    }

    // Typed-array views of the whole heap, current. The core's own HEAP* views are refreshed by
    // the core only when this thread grew the memory; a threaded core's Workers grow the shared
    // memory too, and then the old views (never detached) just end at the old size.
    get heap() {
        const buffer = this.core.wasmMemory ? this.core.wasmMemory.buffer : this.core.HEAPU8.buffer;
        if (this.heapViews?.buffer !== buffer) {
            this.heapViews = {
                buffer, u8: new Uint8Array(buffer), i32: new Int32Array(buffer), u32: new Uint32Array(buffer),
                f32: new Float32Array(buffer), f64: new Float64Array(buffer),
            };
        }
        return this.heapViews;
    }

    // Calls smap_<name>(...args) and throws SmapError unless it returns SMAP_OK.
    call(name, ...args) {
        const fn = this.core['_' + name];
        if (typeof fn !== 'function') throw new TypeError(`${name} is not exported by smap_core.wasm`);
        const status = fn(...args);
        const callbackError = this.pendingCallbackError;
        this.pendingCallbackError = null;
        if (callbackError) throw callbackError;  // a JS callback threw: report that, not "cancelled"
        if (status !== 0) {
            const message = this.core.UTF8ToString(this.core._smap_last_error()) ||
                this.core.UTF8ToString(this.core._smap_status_string(status));
            throw new SmapError(status, message, name);
        }
    }

    // Runs body(frame) and frees everything the frame allocated, whatever happens.
    frame(body) {
        const f = new Frame(this);
        try {
            return body(f);
        } finally {
            f.release();
        }
    }

    // Copies `length` elements of type Ctor at byte address ptr into a fresh array.
    read(Ctor, ptr, length) {
        return new Ctor(this.heap.buffer, ptr, length).slice();
    }

    readScalar(type, ptr) {
        const h = this.heap;
        switch (type) {
            case 'i32': return h.i32[ptr >> 2];
            case 'u32': case 'size': case 'ptr': return h.u32[ptr >> 2];
            case 'f32': return h.f32[ptr >> 2];
            case 'f64': return h.f64[ptr >> 3];
            case 'i64': return Number(new BigInt64Array(h.buffer, ptr, 1)[0]);
        }
        throw new TypeError(`unknown type ${type}`);
    }

    writeScalar(type, ptr, value) {
        const h = this.heap;
        switch (type) {
            case 'i32': h.i32[ptr >> 2] = value; return;
            case 'u32': case 'size': case 'ptr': h.u32[ptr >> 2] = value; return;
            case 'f32': h.f32[ptr >> 2] = value; return;
            case 'f64': h.f64[ptr >> 3] = value; return;
            case 'i64': new BigInt64Array(h.buffer, ptr, 1)[0] = BigInt(value); return;
        }
        throw new TypeError(`unknown type ${type}`);
    }

    readStruct(struct, ptr) {
        const out = {};
        for (const f of struct.fields) out[f.name] = this.readScalar(f.type, ptr + f.offset);
        return out;
    }

    readString(ptr) {
        return this.core.UTF8ToString(ptr);
    }

    // The count-then-copy pattern of the C ABI: countFn(handle, size_t*) gives a count, the
    // result holds count * perItem elements of Ctor, copyFn(handle, dst, capacity) fills it.
    copyOut(handle, countFn, perItem, copyFn, Ctor) {
        return this.frame((f) => {
            const count = f.outSize();
            this.call(countFn, handle, count);
            const length = this.readScalar('size', count) * perItem;
            const dst = f.alloc(length * Ctor.BYTES_PER_ELEMENT);
            this.call(copyFn, handle, dst, length);
            return this.read(Ctor, dst, length);
        });
    }
}

// The allocations of one call. Everything is released together by Runtime.frame.
class Frame {
    constructor(rt) {
        this.rt = rt;
        this.pointers = [];
        this.functions = [];
    }

    alloc(bytes) {
        const ptr = this.rt.core._malloc(Math.max(bytes, 8)) >>> 0;
        if (ptr === 0) {
            throw new SmapError(constants.SMAP_ERROR_OUT_OF_MEMORY,
                `out of memory allocating ${bytes} bytes in the wasm heap`, 'malloc');
        }
        this.pointers.push(ptr);
        return ptr;
    }

    // Copies an array-like of numbers into the heap as the given element type; returns the address.
    inArray(Ctor, values) {
        const ptr = this.alloc(values.length * Ctor.BYTES_PER_ELEMENT);
        new Ctor(this.rt.heap.buffer, ptr, values.length).set(values);
        return ptr;
    }
    inF64(values) { return this.inArray(Float64Array, values); }
    inF32(values) { return this.inArray(Float32Array, values); }
    inI32(values) { return this.inArray(Int32Array, values); }
    inU8(values) { return this.inArray(Uint8Array, values); }

    // A NUL-terminated UTF-8 copy of str.
    inString(str) {
        const bytes = this.rt.core.lengthBytesUTF8(str) + 1;
        const ptr = this.alloc(bytes);
        this.rt.core.stringToUTF8(str, ptr, bytes);
        return ptr;
    }

    // A zeroed struct, optionally filled from values (an object with the struct's field names).
    inStruct(struct, values = {}) {
        const ptr = this.alloc(struct.size);
        this.rt.heap.u8.fill(0, ptr, ptr + struct.size);
        for (const f of struct.fields)
            if (values[f.name] !== undefined) this.rt.writeScalar(f.type, ptr + f.offset, values[f.name]);
        return ptr;
    }

    // Out-pointers (zeroed), read back with readOut / rt.readScalar.
    out(type) {
        const ptr = this.alloc(8);
        this.rt.heap.u32[ptr >> 2] = 0;
        this.rt.heap.u32[(ptr >> 2) + 1] = 0;
        return ptr;
    }
    outSize() { return this.out('size'); }
    outPtr() { return this.out('ptr'); }
    outStruct(struct) { return this.inStruct(struct); }
    readOut(type, ptr) { return this.rt.readScalar(type, ptr); }

    // An smap_progress_fn for onProgress(fraction): return a truthy value to cancel. If the
    // callback throws, the call is cancelled and rt.call rethrows the callback's exception.
    // Without onProgress, 0 (NULL).
    progress(onProgress) {
        if (!onProgress) return 0;
        const rt = this.rt;
        const fn = rt.core.addFunction((user, fraction) => {
            try {
                return onProgress(fraction) ? 1 : 0;
            } catch (e) {
                rt.pendingCallbackError = e;
                return 1;
            }
        }, 'iid');
        this.functions.push(fn);
        return fn;
    }

    release() {
        for (const ptr of this.pointers) this.rt.core._free(ptr);
        for (const fn of this.functions) this.rt.core.removeFunction(fn);
        this.pointers.length = 0;
        this.functions.length = 0;
    }
}

// --- structs of include/smap.h ---------------------------------------------------------------

const MESH_OPTIONS = defineStruct([['repair', 'u32'], ['weldTolerance', 'f64'], ['areaEpsilon', 'f64']]);

const TOPOLOGY_INFO = defineStruct([
    ['vertices', 'size'], ['edges', 'size'], ['faces', 'size'], ['components', 'size'],
    ['boundaryLoops', 'size'], ['euler', 'i64'], ['genus', 'i64'], ['orientable', 'i32'],
]);

// Looks a name up among the constants with a prefix: ('SMAP_PRIMITIVE_', 'torus') -> 6.
// The code of a name: prefix + the name in upper case (hyphens and spaces as underscores),
// looked up among `values`, the header's values of one enum type (enums.smap_volmap_method:
// smap_constants.mjs groups them by type, so that names of other enums with the same prefix
// are refused), or, for the untyped flags, among the constants with that prefix.
function enumValue(prefix, value, what, values = constants) {
    if (typeof value === 'number') return value;
    const key = prefix + String(value).toUpperCase().replace(/[- ]/g, '_');
    const valid = (k) => k.startsWith(prefix) && !k.endsWith('_MAX_ENUM');
    if (!(key in values) || !valid(key)) {
        const known = Object.keys(values).filter(valid).map((k) => k.slice(prefix.length).toLowerCase());
        throw new SmapError(constants.SMAP_ERROR_INVALID_ARGUMENT,
            `unknown ${what} '${value}' (known: ${known.join(', ')})`, 'smap.mjs');
    }
    return values[key];
}

// { repair: 'weld_duplicates' | ['orient', ...] | number, weldTolerance, areaEpsilon }
function meshOptionsValues(options) {
    let repair = options.repair ?? 0;
    if (typeof repair === 'string') repair = [repair];
    if (Array.isArray(repair)) repair = repair.reduce((m, r) => m | enumValue('SMAP_REPAIR_', r, 'repair'), 0);
    return { repair, weldTolerance: options.weldTolerance ?? 0, areaEpsilon: options.areaEpsilon ?? 0 };
}

// --- meshes ----------------------------------------------------------------------------------

function defineMesh(rt) {
    const finalizer = typeof FinalizationRegistry === 'function'
        ? new FinalizationRegistry((handle) => rt.core._smap_mesh_destroy(handle))
        : null;

    // Runs create(f, outHandle) and wraps the handle it produced.
    const createMesh = (create) => rt.frame((f) => {
        const out = f.outPtr();
        create(f, out);
        return new Mesh(f.readOut('ptr', out));
    });

    const optionsPointer = (f, options) => (options ? f.inStruct(MESH_OPTIONS, meshOptionsValues(options)) : 0);

    class Mesh {
        #handle;
        #disposed = false;

        // Wraps a handle the caller owns (from a C function returning smap_mesh**).
        constructor(handle) {
            this.#handle = handle;
            finalizer?.register(this, handle, this);
        }

        // positions: 3 * V numbers (Float64Array, Float32Array or Array); triangles: 3 * F
        // vertex indices (Uint32Array, Int32Array or Array). options: see meshOptionsValues.
        static fromArrays(positions, triangles, options) {
            if (positions.length % 3 !== 0 || triangles.length % 3 !== 0) {
                throw new SmapError(constants.SMAP_ERROR_INVALID_ARGUMENT,
                    `positions (${positions.length}) and triangles (${triangles.length}) must hold multiples of 3 values`,
                    'smap_mesh_create');
            }
            return createMesh((f, out) => rt.call('smap_mesh_create', f.inF64(positions), positions.length / 3,
                f.inI32(triangles), triangles.length / 3, optionsPointer(f, options), out));
        }

        // bytes: Uint8Array of a .obj .off .ply .gltf (self-contained) or .glb file; formatHint:
        // 'glb', '.obj', 'model.ply', or '' to detect from the content.
        static fromBytes(bytes, formatHint = '', options) {
            return createMesh((f, out) => rt.call('smap_mesh_load_memory', f.inU8(bytes), bytes.length,
                f.inString(formatHint), optionsPointer(f, options), out));
        }

        // kind: 'uv_sphere', 'icosphere', 'disk', 'annulus', 'cylinder', 'ellipsoid', 'torus',
        // 'genus_g', 'rectangle' (or an SMAP_PRIMITIVE_* number); params as in smap.h.
        static primitive(kind, resolution, p0 = 0, p1 = 0, p2 = 0) {
            const k = enumValue('SMAP_PRIMITIVE_', kind, 'primitive kind', enums.smap_primitive_kind);
            return createMesh((f, out) => rt.call('smap_mesh_primitive', k, resolution, p0, p1, p2, out));
        }

        // The C handle, for functions that take an smap_mesh*.
        get handle() { return this.#handle; }
        get disposed() { return this.#disposed; }

        get vertexCount() { return this.#count('smap_mesh_vertex_count'); }
        get triangleCount() { return this.#count('smap_mesh_triangle_count'); }
        get edgeCount() { return this.#count('smap_mesh_edge_count'); }

        #count(fn) {
            return rt.frame((f) => {
                const out = f.outSize();
                rt.call(fn, this.#handle, out);
                return f.readOut('size', out);
            });
        }

        positions() {
            return rt.copyOut(this.#handle, 'smap_mesh_vertex_count', 3, 'smap_mesh_copy_positions', Float64Array);
        }

        triangles() {
            const t = rt.copyOut(this.#handle, 'smap_mesh_triangle_count', 3, 'smap_mesh_copy_triangles', Int32Array);
            return new Uint32Array(t.buffer);  // indices are never negative
        }

        // Per-corner texture coordinates (u, v for each corner of each triangle), or null.
        uvs() {
            const has = rt.frame((f) => {
                const out = f.out('i32');
                rt.call('smap_mesh_has_uvs', this.#handle, out);
                return f.readOut('i32', out) !== 0;
            });
            if (!has) return null;
            return rt.copyOut(this.#handle, 'smap_mesh_triangle_count', 6, 'smap_mesh_copy_uvs', Float32Array);
        }

        // The base-color texture as encoded bytes (PNG or JPEG), or null.
        texture() {
            const size = this.#count('smap_mesh_texture_size');
            if (size === 0) return null;
            return rt.frame((f) => {
                const dst = f.alloc(size);
                rt.call('smap_mesh_copy_texture', this.#handle, dst, size);
                return rt.read(Uint8Array, dst, size);
            });
        }

        topology() {
            return rt.frame((f) => {
                const info = f.outStruct(TOPOLOGY_INFO);
                rt.call('smap_mesh_topology', this.#handle, info);
                const t = rt.readStruct(TOPOLOGY_INFO, info);
                return { ...t, orientable: t.orientable !== 0 };
            });
        }

        // Text of the repairs applied when the mesh was built ('' if none).
        repairReport() {
            return rt.frame((f) => {
                const out = f.outPtr();
                rt.call('smap_mesh_repair_report', this.#handle, out);
                return rt.readString(f.readOut('ptr', out));
            });
        }

        setPositions(positions) {
            rt.frame((f) => rt.call('smap_mesh_set_positions', this.#handle, f.inF64(positions), positions.length));
        }

        setUVs(uvs) {
            rt.frame((f) => rt.call('smap_mesh_set_uvs', this.#handle, f.inF32(uvs), uvs.length));
        }

        setTexture(bytes) {
            rt.frame((f) => rt.call('smap_mesh_set_texture', this.#handle, f.inU8(bytes), bytes.length));
        }

        clone() {
            return createMesh((f, out) => rt.call('smap_mesh_clone', this.#handle, out));
        }

        // Encodes the mesh: format 'glb', 'gltf', 'obj', 'off' or 'ply'. Returns a Uint8Array.
        save(format) {
            return rt.frame((f) => {
                const fmt = f.inString(format);
                const size = f.outSize();
                rt.call('smap_mesh_save_memory', this.#handle, fmt, 0, 0, size);
                const n = f.readOut('size', size);
                const dst = f.alloc(n);
                rt.call('smap_mesh_save_memory', this.#handle, fmt, dst, n, size);
                return rt.read(Uint8Array, dst, f.readOut('size', size));
            });
        }

        // Frees the mesh's wasm memory. Later calls on it throw SMAP_ERROR_INVALID_HANDLE.
        dispose() {
            if (this.#disposed) return;
            this.#disposed = true;
            finalizer?.unregister(this);
            rt.core._smap_mesh_destroy(this.#handle);
        }
    }
    return Mesh;
}

// --- the public object -----------------------------------------------------------------------

// struct mallinfo of Emscripten's dlmalloc: ten 32-bit fields, uordblks (bytes in use) is the 8th.
const MALLINFO = defineStruct([
    ['arena', 'size'], ['ordblks', 'size'], ['smblks', 'size'], ['hblks', 'size'], ['hblkhd', 'size'],
    ['usmblks', 'size'], ['fsmblks', 'size'], ['uordblks', 'size'], ['fordblks', 'size'], ['keepcost', 'size'],
]);

function makeApi(rt) {
    const versionNumber = rt.core._smap_version();
    // wasm memory (heapBytes) never shrinks; inUseBytes is what malloc has handed out and not
    // had back (including the few bytes of this call's own out-struct).
    const heapStats = () => rt.frame((f) => {
        const info = f.outStruct(MALLINFO);
        rt.core._mallinfo(info);  // returns the struct through a hidden pointer (wasm32 C ABI)
        return { heapBytes: rt.heap.buffer.byteLength, inUseBytes: rt.readStruct(MALLINFO, info).uordblks };
    });
    return Object.freeze({
        Mesh: defineMesh(rt),
        SmapError,
        constants,
        statusName,
        // Run-time version number, major * 10000 + minor * 100 + patch.
        version: versionNumber,
        versionString: `${Math.floor(versionNumber / 10000)}.${Math.floor(versionNumber / 100) % 100}.${versionNumber % 100}`,
        heapStats,
        // For extensions and tests: the raw Emscripten module and the call helpers.
        core: rt.core,
        runtime: rt,
    });
}

// --- conformal maps (src/conformal; smap.h section "conformal") -----------------------------
//
//   import { createSmap, diskMap } from './smap.mjs';
//   const { uv, report } = diskMap(smap, mesh, { method: 'fast', marker: 12 });
//
// Each map returns the per-vertex parameter points (uv: 2 numbers per vertex, or positions: 3
// per vertex on the unit sphere) and the report of smap_conformal_report, with
// report.distortion as in smap_distortion. onProgress(fraction) may return true to cancel. A
// heat flow that stops at its iteration cap throws SmapError SMAP_ERROR_NOT_CONVERGED with the
// best result attached as error.result (the same object a success returns).

const DISTORTION_FIELDS = [
    ['meanDilatation', 'f64'], ['maxDilatation', 'f64'], ['meanAngleError', 'f64'], ['maxAngleError', 'f64'],
    ['meanAreaDistortion', 'f64'], ['maxAreaDistortion', 'f64'], ['harmonicEnergy', 'f64'],
    ['flippedCount', 'size'], ['degenerateCount', 'size'], ['boundaryInjective', 'i32'], ['bijective', 'i32'],
];
const DISTORTION = defineStruct(DISTORTION_FIELDS);
// smap_distortion is 72 bytes, a multiple of 8, so the report's fields follow it flat.
const CONFORMAL_REPORT = defineStruct([
    ...DISTORTION_FIELDS,
    ['method', 'i32'], ['iterations', 'i32'], ['residual', 'f64'], ['converged', 'i32'], ['marker', 'i32'],
    ['modulus', 'f64'], ['cotangentFlips', 'i32'],
]);
const DISK_MAP_OPTIONS = defineStruct([
    ['method', 'i32'], ['marker', 'i32'], ['directionVertex', 'i32'],
    ['tangent0', 'f64'], ['tangent1', 'f64'], ['tangent2', 'f64'], ['tolerance', 'f64'], ['maxIterations', 'i32'],
]);
const SPHERE_MAP_OPTIONS = defineStruct([
    ['method', 'i32'], ['tolerance', 'f64'], ['maxIterations', 'i32'], ['timeStep', 'f64'], ['punctureFace', 'i32'],
    ['marker0', 'i32'], ['marker1', 'i32'], ['marker2', 'i32'],
    ...Array.from({ length: 9 }, (_, k) => [`target${k}`, 'f64']),
]);
const ANNULUS_MAP_OPTIONS = defineStruct([['innerVertex', 'i32'], ['marker', 'i32']]);
const HARMONIC_MAP_OPTIONS = defineStruct([
    ['weights', 'i32'], ['corners', 'ptr'], ['cornerPositions', 'ptr'], ['cornerCount', 'size'], ['startVertex', 'i32'],
]);


function conformalReport(raw) {
    const distortion = {};
    for (const [name] of DISTORTION_FIELDS) distortion[name] = raw[name];
    distortion.boundaryInjective = raw.boundaryInjective !== 0;
    distortion.bijective = raw.bijective !== 0;
    return {
        distortion, method: METHOD_NAMES[raw.method] ?? raw.method, iterations: raw.iterations,
        residual: raw.residual, converged: raw.converged !== 0, marker: raw.marker, modulus: raw.modulus,
        cotangentFlips: raw.cotangentFlips,
    };
}

// Calls the C function fnName (smap_disk_map, ...) with an options struct built by
// optionValues(f); returns { [pointsKey]: the points, report }.
function runConformalMap(smap, mesh, fnName, perVertex, pointsKey, optionsStruct, optionValues, onProgress) {
    const rt = smap.runtime;
    const n = mesh.vertexCount;
    return rt.frame((f) => {
        const options = f.inStruct(optionsStruct, optionValues(f));
        const out = f.alloc(perVertex * n * 8);
        const report = f.outStruct(CONFORMAL_REPORT);
        const read = () => ({
            [pointsKey]: rt.read(Float64Array, out, perVertex * n),
            report: conformalReport(rt.readStruct(CONFORMAL_REPORT, report)),
        });
        try {
            rt.call(fnName, mesh.handle, options, f.progress(onProgress), 0, out, perVertex * n, report);
        } catch (e) {
            if (e instanceof SmapError && e.status === constants.SMAP_ERROR_NOT_CONVERGED) e.result = read();
            throw e;
        }
        return read();
    });
}

// The *_map_refined call: the surface the map is certified on (the mesh, or its common
// subdivision with the intrinsic Delaunay triangulation: the mesh's vertices first) as a new
// smap.Mesh the caller disposes, and the points per vertex of that surface.
function runRefinedConformalMap(smap, mesh, fnName, perVertex, pointsKey, optionsStruct, optionValues, onProgress) {
    const rt = smap.runtime;
    return rt.frame((f) => {
        const options = f.inStruct(optionsStruct, optionValues(f));
        const surfaceOut = f.outPtr();
        const imageOut = f.outPtr();
        const report = f.outStruct(CONFORMAL_REPORT);
        const read = () => {
            const surface = new smap.Mesh(f.readOut('ptr', surfaceOut));
            const image = new smap.Mesh(f.readOut('ptr', imageOut));
            try {
                const xyz = image.positions();
                const points = perVertex === 3 ? xyz : xyz.filter((_, i) => i % 3 !== 2);
                return { [pointsKey]: points, report: conformalReport(rt.readStruct(CONFORMAL_REPORT, report)), surface };
            } catch (e) {
                surface.dispose();
                throw e;
            } finally {
                image.dispose();
            }
        };
        try {
            rt.call(`${fnName}_refined`, mesh.handle, options, f.progress(onProgress), 0, surfaceOut, imageOut, report);
        } catch (e) {
            if (e instanceof SmapError && e.status === constants.SMAP_ERROR_NOT_CONVERGED) {
                try {
                    e.result = read();
                } catch {
                    // The status says more than a failure to read the best result would.
                }
            }
            throw e;
        }
        return read();
    });
}

// Both calls of one map: options.refined picks the one that returns its surface.
function conformalMap(smap, mesh, fnName, perVertex, pointsKey, optionsStruct, optionValues, options, onProgress) {
    const run = options.refined ? runRefinedConformalMap : runConformalMap;
    return run(smap, mesh, fnName, perVertex, pointsKey, optionsStruct, optionValues, onProgress);
}

const DISK_METHODS = { fast: constants.SMAP_DISK_FAST, 'double-cover': constants.SMAP_DISK_DOUBLE_COVER };
// The library's names for its sphere methods (conformal::sphere_method_name); the first is the default.
const SPHERE_METHODS = {
    auto: constants.SMAP_SPHERE_AUTO, fast: constants.SMAP_SPHERE_FAST,
    'heat-flow': constants.SMAP_SPHERE_HEAT_FLOW, punctured: constants.SMAP_SPHERE_PUNCTURED,
};
const HARMONIC_WEIGHTS = {
    automatic: constants.SMAP_HARMONIC_AUTOMATIC, cotangent: constants.SMAP_HARMONIC_COTANGENT,
    'mean-value': constants.SMAP_HARMONIC_MEAN_VALUE,
};
// The name of every method code a report can carry (report.method), from the tables above.
const METHOD_NAMES = Object.fromEntries([
    ...Object.entries(DISK_METHODS), ...Object.entries(SPHERE_METHODS),
    ['conjugate', constants.SMAP_ANNULUS_CONJUGATE], ...Object.entries(HARMONIC_WEIGHTS),
].map(([name, code]) => [code, name]));

function methodCode(table, value, what) {
    if (value === undefined) return Object.values(table)[0];
    if (typeof value === 'number') return value;
    if (!(value in table)) {
        throw new SmapError(constants.SMAP_ERROR_INVALID_ARGUMENT,
            `unknown ${what} '${value}' (known: ${Object.keys(table).join(', ')})`, 'smap.mjs');
    }
    return table[value];
}

// options: method 'fast' | 'double-cover', marker, directionVertex, tangent [x, y, z],
// tolerance, maxIterations, refined. Returns { uv, report }; with refined: true, also surface
// (an smap.Mesh to dispose), the surface the map is certified on, which uv then indexes (the
// mesh's vertices first; more where the map had to be drawn on a refinement).
export function diskMap(smap, mesh, options = {}, onProgress) {
    const tangent = options.tangent ?? [0, 0, 0];
    return conformalMap(smap, mesh, 'smap_disk_map', 2, 'uv', DISK_MAP_OPTIONS, () => ({
        method: methodCode(DISK_METHODS, options.method, 'disk method'), marker: options.marker ?? -1,
        directionVertex: options.directionVertex ?? -1, tangent0: tangent[0], tangent1: tangent[1], tangent2: tangent[2],
        tolerance: options.tolerance ?? 1e-6, maxIterations: options.maxIterations ?? 1000,
    }), options, onProgress);
}

// options: method 'auto' | 'fast' | 'heat-flow' | 'punctured', tolerance, maxIterations, timeStep, punctureFace,
// markers [a, b, c] with targets [[x, y, z] x 3], refined (as for diskMap). Returns { positions, report }.
export function sphereMap(smap, mesh, options = {}, onProgress) {
    const markers = options.markers ?? [-1, -1, -1];
    const targets = (options.targets ?? [[1, 0, 0], [0, 1, 0], [0, 0, 1]]).flat();
    return conformalMap(smap, mesh, 'smap_sphere_map', 3, 'positions', SPHERE_MAP_OPTIONS, () => {
        const v = {
            method: methodCode(SPHERE_METHODS, options.method, 'sphere method'), tolerance: options.tolerance ?? 1e-6,
            maxIterations: options.maxIterations ?? 1000, timeStep: options.timeStep ?? 0,
            punctureFace: options.punctureFace ?? -1, marker0: markers[0], marker1: markers[1], marker2: markers[2],
        };
        targets.forEach((t, k) => { v[`target${k}`] = t; });
        return v;
    }, options, onProgress);
}

// options: innerVertex, marker, refined (as for diskMap). Returns { uv, report } with report.modulus = R.
export function annulusMap(smap, mesh, options = {}, onProgress) {
    return conformalMap(smap, mesh, 'smap_annulus_map', 2, 'uv', ANNULUS_MAP_OPTIONS, () => ({
        innerVertex: options.innerVertex ?? -1, marker: options.marker ?? -1,
    }), options, onProgress);
}

// options: weights 'automatic' | 'cotangent' | 'mean-value', corners [v...] with
// cornerPositions [[u, v]...] (a convex counter-clockwise polygon), startVertex.
export function harmonicMap(smap, mesh, options = {}, onProgress) {
    const corners = options.corners ?? [];
    return runConformalMap(smap, mesh, 'smap_harmonic_map', 2, 'uv', HARMONIC_MAP_OPTIONS, (f) => ({
        weights: methodCode(HARMONIC_WEIGHTS, options.weights, 'harmonic weights'),
        corners: corners.length ? f.inI32(corners) : 0,
        cornerPositions: corners.length ? f.inF64((options.cornerPositions ?? []).flat()) : 0,
        cornerCount: corners.length, startVertex: options.startVertex ?? -1,
    }), onProgress);
}

// Distortion of the map sending vertex i to image[dimension * i ...] (dimension 2 or 3).
export function mapDistortion(smap, mesh, image, dimension) {
    const rt = smap.runtime;
    return rt.frame((f) => {
        const out = f.outStruct(DISTORTION);
        rt.call('smap_map_distortion', mesh.handle, f.inF64(image), dimension, image.length, out);
        const d = rt.readStruct(DISTORTION, out);
        return { ...d, boundaryInjective: d.boundaryInjective !== 0, bijective: d.bijective !== 0 };
    });
}

// --- surface maps and transfer (src/surfacemap, src/apps; smap.h section "surfacemap") --------
//
//   import { createSmap, createMapApi } from './smap.mjs';
//   const smap = await createSmap();
//   const { SurfaceMap } = createMapApi(smap);
//   const map = SurfaceMap.genus0(source, target, { landmarks: [[0, 12], ...] }, (f) => false);
//   try { const textured = map.transferTexture(); ... } finally { map.dispose(); }
//
// Points on a mesh are { triangles: Int32Array, barycentric: Float64Array (3 per point) }.
// Meshes returned (transferTexture, bakeTexture, source, target) are new smap.Mesh objects the
// caller disposes.

const MAP_OPTIONS = defineStruct([
    ['sphereMethod', 'i32'], ['sphereTolerance', 'f64'], ['sphereMaxIterations', 'i32'], ['landmarks', 'ptr'],
    ['landmarkCount', 'size'],
]);
const MAP_QUALITY = defineStruct([
    ['meanDilatation', 'f64'], ['maxDilatation', 'f64'], ['areaRatio', 'f64'], ['meanAreaDistortion', 'f64'],
    ['maxAreaDistortion', 'f64'], ['harmonicEnergy', 'f64'], ['conformalEnergyRatio', 'f64'], ['roundTripError', 'f64'],
    ['flippedTriangles', 'i32'], ['degenerateTriangles', 'i32'], ['pointLocationMisses', 'i32'],
    ['domainFlippedTriangles', 'i32'], ['bijective', 'i32'],
]);

export function createMapApi(smap) {
    const rt = smap.runtime;
    const Mesh = smap.Mesh;
    const finalizer = typeof FinalizationRegistry === 'function'
        ? new FinalizationRegistry((handle) => rt.core._smap_map_destroy(handle))
        : null;

    const count = (fn, handle) => rt.frame((f) => {
        const out = f.outSize();
        rt.call(fn, handle, out);
        return f.readOut('size', out);
    });
    const newHandle = (call) => rt.frame((f) => {
        const out = f.outPtr();
        call(f, out);
        return f.readOut('ptr', out);
    });
    const text = (fn, handle) => rt.frame((f) => {
        const size = f.outSize();
        rt.call(fn, handle, 0, 0, size);
        const n = f.readOut('size', size);
        const dst = f.alloc(n);
        rt.call(fn, handle, dst, n, size);
        return rt.readString(dst);
    });

    const landmarkPairs = (pairs) => {
        const flat = (pairs ?? []).flat();
        if (flat.length % 2 !== 0) {
            throw new SmapError(constants.SMAP_ERROR_INVALID_ARGUMENT,
                'landmarks must be [source_vertex, target_vertex] pairs', 'smap.mjs');
        }
        return flat;
    };

    class SurfaceMap {
        #handle;
        #disposed = false;

        constructor(handle) {
            this.#handle = handle;
            finalizer?.register(this, handle, this);
        }

        // Closed genus-0 source and target (smap.Mesh). options: landmarks [[s, t], ...],
        // sphereMethod 'auto' (default) | 'fast' | 'heat-flow' | 'punctured'. onProgress(fraction) may return true to cancel.
        static genus0(source, target, options = {}, onProgress) {
            const landmarks = landmarkPairs(options.landmarks);
            const method = methodCode(SPHERE_METHODS, options.sphereMethod, 'sphere method');
            return new SurfaceMap(newHandle((f, out) => {
                const opts = f.inStruct(MAP_OPTIONS, {
                    sphereMethod: method, sphereTolerance: options.sphereTolerance ?? 0,
                    sphereMaxIterations: options.sphereMaxIterations ?? 0,
                    landmarks: landmarks.length ? f.inI32(landmarks) : 0, landmarkCount: landmarks.length / 2,
                });
                rt.call('smap_map_create_genus0', source.handle, target.handle, opts, f.progress(onProgress), 0, out);
            }));
        }

        // Closed genus-1 source and target: the affine harmonic map between their flat tori
        // (smap_map_create_torus). options: landmarks [[s, t], ...] fix only its translation.
        static torus(source, target, options = {}, onProgress) {
            const landmarks = landmarkPairs(options.landmarks);
            return new SurfaceMap(newHandle((f, out) => {
                const opts = f.inStruct(MAP_OPTIONS, {
                    landmarks: landmarks.length ? f.inI32(landmarks) : 0, landmarkCount: landmarks.length / 2,
                });
                rt.call('smap_map_create_torus', source.handle, target.handle, opts, f.progress(onProgress), 0, out);
            }));
        }

        get handle() { return this.#handle; }
        get sourceVertexCount() { return count('smap_map_source_vertex_count', this.#handle); }
        get targetVertexCount() { return count('smap_map_target_vertex_count', this.#handle); }
        get sourceTriangleCount() { return count('smap_map_source_triangle_count', this.#handle); }
        get targetTriangleCount() { return count('smap_map_target_triangle_count', this.#handle); }

        invert() { return new SurfaceMap(newHandle((f, out) => rt.call('smap_map_invert', this.#handle, out))); }
        // second after this.
        compose(second) {
            return new SurfaceMap(newHandle((f, out) => rt.call('smap_map_compose', this.#handle, second.handle, out)));
        }
        source() { return new Mesh(newHandle((f, out) => rt.call('smap_map_source', this.#handle, out))); }
        target() { return new Mesh(newHandle((f, out) => rt.call('smap_map_target', this.#handle, out))); }

        #points(fn, n) {
            return rt.frame((f) => {
                const triangles = f.alloc(4 * n), bary = f.alloc(24 * n);
                rt.call(fn, this.#handle, triangles, n, bary, 3 * n);
                return { triangles: rt.read(Int32Array, triangles, n), barycentric: rt.read(Float64Array, bary, 3 * n) };
            });
        }
        // Per source vertex, its image on the target.
        forward() { return this.#points('smap_map_copy_forward', this.sourceVertexCount); }
        // Per target vertex, its preimage on the source.
        inverse() { return this.#points('smap_map_copy_inverse', this.targetVertexCount); }
        imagePositions() {
            const n = 3 * this.sourceVertexCount;
            return rt.frame((f) => {
                const dst = f.alloc(8 * n);
                rt.call('smap_map_copy_image_positions', this.#handle, dst, n);
                return rt.read(Float64Array, dst, n);
            });
        }

        #evaluate(fn, points) {
            const n = points.triangles.length;
            return rt.frame((f) => {
                const t = f.alloc(4 * n), b = f.alloc(24 * n);
                rt.call(fn, this.#handle, f.inI32(points.triangles), f.inF64(points.barycentric), n, t, b);
                return { triangles: rt.read(Int32Array, t, n), barycentric: rt.read(Float64Array, b, 3 * n) };
            });
        }
        evaluate(points) { return this.#evaluate('smap_map_evaluate', points); }
        evaluateInverse(points) { return this.#evaluate('smap_map_evaluate_inverse', points); }

        quality() {
            return rt.frame((f) => {
                const out = f.outStruct(MAP_QUALITY);
                rt.call('smap_map_quality', this.#handle, out);
                const q = rt.readStruct(MAP_QUALITY, out);
                return { ...q, bijective: q.bijective !== 0 };
            });
        }
        // D' per source triangle (ofTarget false) or, of the inverse map, per target triangle.
        triangleDilatation(ofTarget = false) {
            const n = ofTarget ? this.targetTriangleCount : this.sourceTriangleCount;
            return rt.frame((f) => {
                const dst = f.alloc(8 * n);
                rt.call('smap_map_triangle_dilatation', this.#handle, ofTarget ? 1 : 0, dst, n);
                return rt.read(Float64Array, dst, n);
            });
        }
        // The MAP.json document and the report, parsed.
        tables() { return JSON.parse(text('smap_map_tables_json', this.#handle)); }
        report() { return JSON.parse(text('smap_map_report_json', this.#handle)); }

        transferTexture() { return new Mesh(newHandle((f, out) => rt.call('smap_map_transfer_texture', this.#handle, out))); }
        bakeTexture(size, onProgress) {
            return new Mesh(newHandle((f, out) =>
                rt.call('smap_map_bake_texture', this.#handle, size, f.progress(onProgress), 0, out)));
        }
        // values: source vertex count * dimension numbers; returns target vertex count * dimension.
        transferVertexValues(values, dimension = 1) {
            const n = this.targetVertexCount * dimension;
            return rt.frame((f) => {
                const dst = f.alloc(8 * n);
                rt.call('smap_map_transfer_vertex_values', this.#handle, f.inF64(values), values.length / dimension,
                    dimension, dst, n);
                return rt.read(Float64Array, dst, n);
            });
        }
        #labels(fn, labels, n) {
            return rt.frame((f) => {
                const dst = f.alloc(4 * n);
                rt.call(fn, this.#handle, f.inI32(labels), labels.length, dst, n);
                return rt.read(Int32Array, dst, n);
            });
        }
        transferVertexLabels(labels) { return this.#labels('smap_map_transfer_vertex_labels', labels, this.targetVertexCount); }
        transferTriangleLabels(labels) {
            return this.#labels('smap_map_transfer_triangle_labels', labels, this.targetTriangleCount);
        }
        morphPositions(t) {
            const n = 3 * this.sourceVertexCount;
            return rt.frame((f) => {
                const dst = f.alloc(8 * n);
                rt.call('smap_map_morph_positions', this.#handle, t, dst, n);
                return rt.read(Float64Array, dst, n);
            });
        }
        morphGlb() {
            return rt.frame((f) => {
                const size = f.outSize();
                rt.call('smap_map_morph_glb', this.#handle, 0, 0, size);
                const n = f.readOut('size', size);
                const dst = f.alloc(n);
                rt.call('smap_map_morph_glb', this.#handle, dst, n, size);
                return rt.read(Uint8Array, dst, n);
            });
        }

        dispose() {
            if (this.#disposed) return;
            this.#disposed = true;
            finalizer?.unregister(this);
            rt.core._smap_map_destroy(this.#handle);
        }
    }
    return { SurfaceMap };
}

// --- volumetric maps (src/volume; smap.h section "volume") -----------------------------------
//
//   import { createSmap, createVolumeApi } from './smap.mjs';
//   const smap = await createSmap();
//   const { VolMap } = createVolumeApi(smap);
//   const map = VolMap.create(boundary, { offsetRatio: 0.1 }, (fraction) => false);
//   try {
//       map.solve(targetPositions);                     // Float64Array, 3 per boundary vertex
//       const { values, jacobians } = map.evaluate(points, { jacobians: true });
//       const png = map.slicePng({ axis: 2, quantity: 'harmonic_density' });
//   } finally { map.dispose(); }
//
// A boundary condition costs one multiplication with the factorization computed by create(), so
// solve() can be called for every frame of a sequence. Options and results use the C field
// names in camelCase; quantities are 'harmonic_density', 'elastic_density',
// 'jacobian_determinant', 'strain_norm', 'displacement' (or SMAP_VOLMAP_* numbers).

const VOLMAP_OPTIONS = defineStruct([
    ['placement', 'i32'], ['offsetRatio', 'f64'], ['sphereRadiusRatio', 'f64'], ['sourceRatio', 'f64'],
    ['collocationRatio', 'f64'], ['sourceCount', 'i32'], ['collocationCount', 'i32'], ['method', 'i32'],
    ['rankTolerance', 'f64'], ['allowRankDeficient', 'i32'], ['threads', 'i32'], ['seed', 'i64'],
]);
const VOLMAP_INFO = defineStruct([
    ['boundaryVertexCount', 'size'], ['sourceCount', 'size'], ['collocationCount', 'size'], ['rank', 'size'],
    ['dimension', 'size'], ['method', 'i32'], ['conditionIsEstimate', 'i32'], ['conditionNumber', 'f64'],
    ['rankTolerance', 'f64'], ['modelSize', 'f64'], ['offsetDistance', 'f64'], ['sphereRadius', 'f64'],
    ['minSourceDistance', 'f64'], ['placementSeconds', 'f64'], ['factorizationSeconds', 'f64'],
]);
const VOLMAP_FIT = defineStruct([
    ['effectiveRank', 'f64'], ['regularization', 'f64'], ['collocationError', 'f64'], ['heldOutError', 'f64'],
    ['heldOutTolerance', 'f64'],
]);
const VOLMAP_MEASURE_OPTIONS = defineStruct([['gridResolution', 'i32'], ['lambda', 'f64'], ['mu', 'f64']]);
const VOLMAP_MEASURES = defineStruct([
    ['cError', 'f64'], ['cErrorRms', 'f64'], ['cErrorMax', 'f64'], ['heldOutRms', 'f64'], ['heldOutMax', 'f64'],
    ['harmonicEnergy', 'f64'], ['normalizedHarmonicEnergy', 'f64'], ['deformationEnergy', 'f64'],
    ['maxStrain', 'f64'], ['minJacobianDeterminant', 'f64'], ['foldFraction', 'f64'], ['gridVolume', 'f64'],
    ['sourceVolume', 'f64'], ['targetVolume', 'f64'], ['gridSampleCount', 'size'], ['foldedCount', 'size'],
]);

export function createVolumeApi(smap) {
    const rt = smap.runtime;
    const finalizer = typeof FinalizationRegistry === 'function'
        ? new FinalizationRegistry((handle) => rt.core._smap_volmap_destroy(handle))
        : null;

    // A struct filled with the C defaults, then with the fields the caller gave.
    const structWithDefaults = (f, struct, defaultFn, values) => {
        const ptr = f.outStruct(struct);
        rt.call(defaultFn, ptr);
        for (const field of struct.fields)
            if (values?.[field.name] !== undefined) rt.writeScalar(field.type, ptr + field.offset, values[field.name]);
        return ptr;
    };
    const optionsPointer = (f, options = {}) => structWithDefaults(f, VOLMAP_OPTIONS, 'smap_volmap_options_default', {
        ...options,
        placement: options.placement === undefined ? undefined
            : enumValue('SMAP_VOLMAP_', options.placement, 'placement', enums.smap_volmap_placement),
        method: options.method === undefined ? undefined
            : enumValue('SMAP_VOLMAP_', options.method, 'method', enums.smap_volmap_method),
        allowRankDeficient: options.allowRankDeficient === undefined ? undefined : (options.allowRankDeficient ? 1 : 0),
    });
    const measurePointer = (f, options) => (options
        ? structWithDefaults(f, VOLMAP_MEASURE_OPTIONS, 'smap_volmap_measure_options_default', options)
        : 0);
    // Byte results by the size-query pattern: call(dst, capacity, outSize) twice.
    const bytes = (call) => rt.frame((f) => {
        const size = f.outSize();
        call(f, 0, 0, size);
        const n = f.readOut('size', size);
        const dst = f.alloc(n);
        call(f, dst, n, size);
        return rt.read(Uint8Array, dst, f.readOut('size', size));
    });

    class VolMap {
        #handle;
        #disposed = false;

        constructor(handle) {
            this.#handle = handle;
            finalizer?.register(this, handle, this);
        }

        // boundary: a closed smap.Mesh (the solid's surface). options: { placement:
        // 'offset_surface' | 'bounding_sphere', offsetRatio, sphereRadiusRatio, sourceRatio,
        // collocationRatio, sourceCount, collocationCount, method: 'regularized_qr' (default) |
        // 'qr' | 'complete_orthogonal' | 'truncated_svd', rankTolerance (for 'regularized_qr' the
        // relative Tikhonov parameter), allowRankDeficient, threads, seed }.
        static create(boundary, options = {}, onProgress) {
            return rt.frame((f) => {
                const out = f.outPtr();
                rt.call('smap_volmap_create', boundary.handle, optionsPointer(f, options), f.progress(onProgress), 0, out);
                return new VolMap(f.readOut('ptr', out));
            });
        }

        // The same with given source points (3 numbers each), all outside the solid.
        static createWithSources(boundary, sources, options = {}, onProgress) {
            return rt.frame((f) => {
                const out = f.outPtr();
                rt.call('smap_volmap_create_with_sources', boundary.handle, f.inF64(sources), sources.length / 3,
                    optionsPointer(f, options), f.progress(onProgress), 0, out);
                return new VolMap(f.readOut('ptr', out));
            });
        }

        get handle() { return this.#handle; }

        info() {
            return rt.frame((f) => {
                const info = f.outStruct(VOLMAP_INFO);
                rt.call('smap_volmap_get_info', this.#handle, info);
                const i = rt.readStruct(VOLMAP_INFO, info);
                return { ...i, conditionIsEstimate: i.conditionIsEstimate !== 0 };
            });
        }

        // The identity map's fit at construction: { effectiveRank, regularization,
        // collocationError, heldOutError, heldOutTolerance } (errors relative to the model size).
        fit() {
            return rt.frame((f) => {
                const fit = f.outStruct(VOLMAP_FIT);
                rt.call('smap_volmap_get_fit', this.#handle, fit);
                return rt.readStruct(VOLMAP_FIT, fit);
            });
        }

        #points(fn, count) {
            return rt.frame((f) => {
                const dst = f.alloc(3 * count * 8);
                rt.call(fn, this.#handle, dst, 3 * count);
                return rt.read(Float64Array, dst, 3 * count);
            });
        }
        sources() { return this.#points('smap_volmap_copy_sources', this.info().sourceCount); }
        collocationPoints() { return this.#points('smap_volmap_copy_collocation_points', this.info().collocationCount); }

        // Target positions of the boundary vertices (3 per vertex).
        solve(targets) {
            rt.frame((f) => rt.call('smap_volmap_solve', this.#handle, f.inF64(targets), targets.length));
        }
        // A target smap.Mesh with the boundary's connectivity.
        solveMesh(target) { rt.call('smap_volmap_solve_mesh', this.#handle, target.handle); }
        // A SurfaceMap (createMapApi) whose source is the boundary: vertices go to their images.
        solveSurfaceMap(surfaceMap) { rt.call('smap_volmap_solve_surface_map', this.#handle, surfaceMap.handle); }
        // Any per-vertex values, `dimension` per vertex (texture coordinates: 2).
        solveValues(values, dimension) {
            rt.frame((f) => rt.call('smap_volmap_solve_values', this.#handle, f.inF64(values),
                values.length / dimension, dimension));
        }

        // points: 3 numbers each. Returns { values (dimension per point), jacobians (3 * dimension
        // per point, row-major d f_c / d x_j) or null }.
        evaluate(points, { jacobians = false } = {}) {
            const n = points.length / 3;
            const k = this.info().dimension;
            return rt.frame((f) => {
                const values = f.alloc(Math.max(1, n * k) * 8);
                const jac = jacobians ? f.alloc(Math.max(1, 3 * n * k) * 8) : 0;
                rt.call('smap_volmap_evaluate', this.#handle, f.inF64(points), n, values, n * k, jac, jacobians ? 3 * n * k : 0);
                return {
                    values: rt.read(Float64Array, values, n * k),
                    jacobians: jacobians ? rt.read(Float64Array, jac, 3 * n * k) : null,
                };
            });
        }

        // { gridResolution, lambda, mu } -> C-Error, energies, fold-overs of the last map.
        measure(options) {
            return rt.frame((f) => {
                const out = f.outStruct(VOLMAP_MEASURES);
                rt.call('smap_volmap_measure', this.#handle, measurePointer(f, options), out);
                return rt.readStruct(VOLMAP_MEASURES, out);
            });
        }

        // frames: all frames' target positions one after another (3 per vertex per frame).
        sequenceEnergies(frames, frameCount, options, onProgress) {
            return rt.frame((f) => {
                const deformation = f.alloc(Math.max(1, frameCount) * 8);
                const harmonic = f.alloc(Math.max(1, frameCount) * 8);
                rt.call('smap_volmap_sequence_energies', this.#handle, f.inF64(frames), frames.length, frameCount,
                    measurePointer(f, options), f.progress(onProgress), 0, deformation, harmonic, frameCount);
                return {
                    deformation: rt.read(Float64Array, deformation, frameCount),
                    normalizedHarmonic: rt.read(Float64Array, harmonic, frameCount),
                };
            });
        }

        // PNG bytes of a cross-section x_axis = coordinate, `width` pixels along its longer side.
        slicePng({ axis = 2, coordinate = 0, quantity = 'harmonic_density', width = 256, material } = {}) {
            const q = enumValue('SMAP_VOLMAP_', quantity, 'quantity', enums.smap_volmap_quantity);
            return bytes((f, dst, capacity, size) => rt.call('smap_volmap_slice_png', this.#handle, axis, coordinate, q,
                width, measurePointer(f, material), dst, capacity, size));
        }
        // PNG of the solid texture synthesized from a textured smap.Mesh with the boundary's vertices.
        textureSlicePng(textured, { axis = 2, coordinate = 0, width = 256 } = {}) {
            return bytes((f, dst, capacity, size) => rt.call('smap_volmap_texture_slice_png', this.#handle,
                textured.handle, axis, coordinate, width, dst, capacity, size));
        }
        // Binary PLY of the grid samples with harmonic, deformation, jacobian and strain fields.
        samplesPly(options) {
            return bytes((f, dst, capacity, size) => rt.call('smap_volmap_samples_ply', this.#handle,
                measurePointer(f, options), dst, capacity, size));
        }

        // A scalar field on M2 given on a grid (values[i + nx * (j + ny * k)]), sampled at the
        // images of `points`.
        transferGrid(points, gridValues, dims, origin, spacing) {
            const n = points.length / 3;
            return rt.frame((f) => {
                const out = f.alloc(Math.max(1, n) * 8);
                rt.call('smap_volmap_transfer_grid', this.#handle, f.inF64(points), n, f.inF64(gridValues),
                    f.inI32(dims), f.inF64(origin), f.inF64(spacing), out, n);
                return rt.read(Float64Array, out, n);
            });
        }

        dispose() {
            if (this.#disposed) return;
            this.#disposed = true;
            finalizer?.unregister(this);
            rt.core._smap_volmap_destroy(this.#handle);
        }
    }
    return { VolMap };
}
