// The runtime every module of smap.mjs shares: calls into the C ABI, the allocations of one
// call, errors, enum names, and the base class of the objects that own a C handle.
//
// A call copies typed arrays into the wasm heap, calls the C function, copies results out
// (slice(), so nothing returned aliases wasm memory) and frees what it allocated in `finally`.
// Views of the heap are re-created whenever the memory has grown: growth detaches old views,
// and on a threaded core a Worker may have grown the shared memory during the call.
//
// Adding a C function: declare it in include/smap.h (it is exported automatically), then write a
// method with `rt.frame((f) => { ... rt.call('smap_x', ...); ... })`: f.in*/f.out* allocate
// inputs and out-pointers, rt.call throws on failure, f.read*/rt.copyOut read results. The
// header's structs come laid out (headerStruct); options start from the library's defaults
// (f.inOptions). Progress callbacks: pass f.progress(onProgress) as the smap_progress_fn
// argument and 0 as its user pointer.
import { constants } from './smap_constants.mjs';
import { headerStruct, initOutput, readScalar, readStruct, writeFields, writeScalar } from './smap_structs.mjs';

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

// A refusal by the wrapper itself, before anything reaches the library.
export function invalidArgument(message, functionName = 'smap.mjs') {
    return new SmapError(constants.SMAP_ERROR_INVALID_ARGUMENT, message, functionName);
}

// A closed curve as the C ABI takes it: per point the vertex a, the other end b of the edge it
// lies on (-1: the vertex itself) and t. Points are vertex numbers, { vertex: v } or
// { edge: [a, b], t } (CURVES.json's two forms), mixed as needed; anything else is refused
// naming the point.
export function polylineArrays(points, what = 'points') {
    const list = Array.from(points ?? []);
    const a = new Int32Array(list.length), b = new Int32Array(list.length), t = new Float64Array(list.length);
    const index = (value, i) => {
        const n = Number(value);
        if (!Number.isInteger(n) || n < -2147483648 || n > 2147483647)
            throw invalidArgument(`${what}: point ${i}: '${value}' is not a vertex index`);
        return n;
    };
    list.forEach((p, i) => {
        if (p !== null && typeof p === 'object' && p.edge !== undefined) {
            if (p.edge.length !== 2 || p.t === undefined)
                throw invalidArgument(`${what}: point ${i}: an edge point is { edge: [a, b], t }`);
            a[i] = index(p.edge[0], i);
            b[i] = index(p.edge[1], i);
            t[i] = Number(p.t);
            if (!Number.isFinite(t[i])) throw invalidArgument(`${what}: point ${i}: t '${p.t}' is not a number`);
        } else {
            if (p !== null && typeof p === 'object' && p.vertex === undefined)
                throw invalidArgument(`${what}: point ${i}: a point is a vertex number, { vertex } or { edge: [a, b], t }`);
            a[i] = index(p !== null && typeof p === 'object' ? p.vertex : p, i);
            b[i] = -1;
        }
    });
    return { a, b, t };
}

const enumKey = (prefix, value) => prefix + String(value).toUpperCase().replace(/[- ]/g, '_');
const isName = (prefix) => (k) => k.startsWith(prefix) && !k.endsWith('_MAX_ENUM');

// The code of a name: prefix + the name in upper case (hyphens and spaces as underscores),
// looked up among `values`, the header's values of one enum type (enums.smap_volmap_method:
// smap_constants.mjs groups them by type, so that names of other enums with the same prefix
// are refused), or, for the untyped flags, among the constants with that prefix.
export function enumValue(prefix, value, what, values = constants) {
    if (typeof value === 'number') return value;
    const key = enumKey(prefix, value);
    if (!(key in values) || !isName(prefix)(key)) {
        const known = Object.keys(values).filter(isName(prefix)).map((k) => k.slice(prefix.length).toLowerCase());
        throw invalidArgument(`unknown ${what} '${value}' (known: ${known.join(', ')})`);
    }
    return values[key];
}

// The name of a code among one enum type's values ('handle' for SMAP_LOOP_HANDLE), or the code.
export function enumName(prefix, code, values) {
    const key = Object.keys(values).find((k) => k.startsWith(prefix) && values[k] === code);
    return key ? key.slice(prefix.length).toLowerCase() : code;
}

export class Runtime {
    constructor(core) {
        this.core = core;
        this.pendingCallbackError = null;
        this.heapViews = null;
        this.classes = {};  // the handle classes bound to this runtime, by name (bindHandleClass)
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

    // call() of a function that writes its best result also when it returns
    // SMAP_ERROR_NOT_CONVERGED: that result, read(), is then attached to the error as error.result.
    callKeepingBest(read, name, ...args) {
        try {
            this.call(name, ...args);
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

    readScalar(type, ptr) { return readScalar(this.heap, type, ptr); }
    writeScalar(type, ptr, value) { writeScalar(this.heap, type, ptr, value); }
    readStruct(struct, ptr) { return readStruct(this.heap, struct, ptr); }
    readString(ptr) { return this.core.UTF8ToString(ptr); }

    // A size_t result of fn(handle, size_t*).
    count(fn, handle) {
        return this.frame((f) => {
            const out = f.outSize();
            this.call(fn, handle, out);
            return f.readOut('size', out);
        });
    }

    // `length` elements of Ctor that fill(f, dst, length) writes (dst: the heap address).
    output(Ctor, length, fill) {
        return this.frame((f) => {
            const dst = f.alloc(length * Ctor.BYTES_PER_ELEMENT);
            fill(f, dst, length);
            return this.read(Ctor, dst, length);
        });
    }

    // The count-then-copy pattern of the C ABI: countFn(handle, size_t*) gives a count, the
    // result holds count * perItem elements of Ctor, copyFn(handle, dst, capacity) fills it.
    copyOut(handle, countFn, perItem, copyFn, Ctor) {
        const length = this.count(countFn, handle) * perItem;
        return this.output(Ctor, length, (f, dst) => this.call(copyFn, handle, dst, length));
    }

    // A vertex path or cycle of mesh: fn(mesh, ...args, dst, capacity, size_t* count) with a
    // capacity of the vertex count, which always suffices; one call, no size query.
    vertexList(mesh, fn, ...args) {
        const capacity = mesh.vertexCount;
        return this.frame((f) => {
            const dst = f.alloc(4 * capacity), count = f.outSize();
            this.call(fn, mesh.handle, ...args, dst, capacity, count);
            return this.read(Int32Array, dst, f.readOut('size', count));
        });
    }

    // The size-query pattern: query(f, dst, capacity, outSize) once with dst 0 for the size, then
    // with a buffer of that size; read(dst, size) takes the result (default: the bytes).
    sized(query, read = (dst, size) => this.read(Uint8Array, dst, size)) {
        return this.frame((f) => {
            const size = f.outSize();
            query(f, 0, 0, size);
            const n = f.readOut('size', size);
            const dst = f.alloc(n);
            query(f, dst, n, size);
            return read(dst, f.readOut('size', size));
        });
    }

    // The struct cName of smap.h that fill(f, out) writes at out, read.
    structResult(cName, fill) {
        const struct = headerStruct(cName);
        return this.frame((f) => {
            const out = f.outStruct(struct);
            fill(f, out);
            return this.readStruct(struct, out);
        });
    }

    // A new object of the bound handle class `className` around the handle that
    // create(f, out) writes to the out-pointer `out`.
    create(className, create) {
        return this.frame((f) => {
            const out = f.outPtr();
            create(f, out);
            return new this.classes[className](f.readOut('ptr', out));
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
        const ptr = this.outStruct(struct);
        writeFields(this.rt.heap, struct, ptr, values);
        return ptr;
    }

    // The options struct `cName` of smap.h as the library's defaults (cName + '_default_sized'
    // fills it at this header's size), then the fields `values` names: a field the header gains
    // keeps its default.
    inOptions(cName, values = {}) {
        const struct = headerStruct(cName);
        const ptr = this.outStruct(struct);
        this.rt.call(`${cName}_default_sized`, ptr, struct.size);
        writeFields(this.rt.heap, struct, ptr, values);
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
    outStruct(struct) {
        const ptr = this.alloc(struct.size);
        initOutput(this.rt.heap, struct, ptr);
        return ptr;
    }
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

// --- objects owning a C handle ---------------------------------------------------------------

// The runtime of a bound handle class and of its objects; modules read it as this[RUNTIME].
export const RUNTIME = Symbol('smap runtime');
const FINALIZER = Symbol('smap finalizer');

// The base of Mesh, SurfaceMap, VolumeMap, Loops and Layout. Subclasses name their C destructor
// (static destroyFunction); each createSmap instance binds its own subclass of each
// (bindHandleClass), so that objects of two instances never mix.
export class Handle {
    #handle;
    #disposed = false;

    // Wraps a handle the caller owns (from a C function's out-pointer).
    constructor(handle) {
        this.#handle = handle;
        this.constructor[FINALIZER]?.register(this, handle, this);
    }

    get [RUNTIME]() { return this.constructor[RUNTIME]; }

    // The C handle, for functions that take the C object.
    get handle() { return this.#handle; }
    get disposed() { return this.#disposed; }

    // Frees the C object's wasm memory (a FinalizationRegistry frees forgotten ones eventually,
    // but do not rely on it). Later calls on it throw SMAP_ERROR_INVALID_HANDLE.
    dispose() {
        if (this.#disposed) return;
        this.#disposed = true;
        const Class = this.constructor;
        Class[FINALIZER]?.unregister(this);
        Class[RUNTIME].core['_' + Class.destroyFunction](this.#handle);
    }
}

// Base (a subclass of Handle) bound to the runtime rt, and registered as rt.classes[Base.name].
export function bindHandleClass(Base, rt) {
    const destroy = (handle) => rt.core['_' + Base.destroyFunction](handle);
    const Bound = class extends Base {};
    Object.defineProperties(Bound, {
        name: { value: Base.name },
        [RUNTIME]: { value: rt },
        [FINALIZER]: { value: typeof FinalizationRegistry === 'function' ? new FinalizationRegistry(destroy) : null },
    });
    rt.classes[Base.name] = Bound;
    return Bound;
}
