// TypeScript declarations of smap_runtime.mjs: calls, allocations, errors and the base class of
// the objects that own a C handle. Returned typed arrays are fresh copies, never views of wasm
// memory, hence their <ArrayBuffer> parameter (TypeScript 5.7 or later).
import type { PlanarMapResult, RefinedSurface, SphereMapResult } from './smap_conformal.mjs';
import type { HeapLike, ScalarType, StructLayout } from './smap_structs.mjs';
import type { UniformizationMetricResult } from './smap_uniformization.mjs';

// --- shared shapes -------------------------------------------------------------------------------

/** Progress callback: receives the fraction done in [0, 1]; a truthy return cancels the call. */
export type ProgressCallback = (fraction: number) => boolean | void;

/** A point or vector of three numbers [x, y, z]. */
export type Vec3 = readonly [number, number, number];

/** A point of the plane [u, v]. */
export type Vec2 = readonly [number, number];

// --- constants and errors ------------------------------------------------------------------------

/** Every SMAP_* enum constant of include/smap.h by name (generated into smap_constants.mjs). */
export interface SmapConstants {
    /** Status of a successful call. */
    readonly SMAP_OK: number;
    /** Status of a call given an invalid argument (also thrown by the wrapper for unknown names). */
    readonly SMAP_ERROR_INVALID_ARGUMENT: number;
    /** Status of a call on a disposed or invalid handle. */
    readonly SMAP_ERROR_INVALID_HANDLE: number;
    /** Status of a call cancelled by its progress callback. */
    readonly SMAP_ERROR_CANCELLED: number;
    /** Status of a failed allocation (also thrown by the wrapper when malloc fails). */
    readonly SMAP_ERROR_OUT_OF_MEMORY: number;
    /** Status of an iteration that stopped at its cap (the error carries the best result). */
    readonly SMAP_ERROR_NOT_CONVERGED: number;
    /** Status of a map that fails its bijectivity certificate. */
    readonly SMAP_ERROR_NOT_BIJECTIVE: number;
    /** Any other SMAP_* constant of include/smap.h. */
    readonly [name: string]: number;
}

/** The SMAP_* constants of include/smap.h, by name (frozen). */
export declare const constants: SmapConstants;

/** A polyline point: a vertex, or the point (1 - t) a + t b of the edge [a, b], 0 < t < 1. */
export type PolylinePoint = { vertex: number } | { edge: [number, number]; t: number };

/** A point of a curve: a vertex number or a polyline point (CURVES.json's two forms). */
export type CurvePoint = number | PolylinePoint;

/** A closed curve as the C ABI takes it: per point the vertex a, the other end b of its edge (-1
 * for the vertex itself) and t. `what` names the curve in the error for a malformed point. */
export declare function polylineArrays(points: ArrayLike<CurvePoint> | undefined, what?: string): {
    a: Int32Array<ArrayBuffer>;
    b: Int32Array<ArrayBuffer>;
    t: Float64Array<ArrayBuffer>;
};

/** The C name of a status code, e.g. 'SMAP_ERROR_NON_MANIFOLD_EDGE' ('SMAP_STATUS_<n>' if unknown). */
export declare function statusName(status: number): string;

/** The best result a conformal map or uniformizationMetric had when it stopped with
 * SMAP_ERROR_NOT_CONVERGED (attached as error.result): the object the call returns on success. */
export type NotConvergedResult =
    | ((PlanarMapResult | SphereMapResult) & Partial<RefinedSurface>)
    | UniformizationMetricResult;

/** A non-zero status of a C function, with its code, C name and the library's message. */
export declare class SmapError extends Error {
    /** Creates the error for a status returned by the named C function. */
    constructor(status: number, message: string, functionName: string);
    /** Always 'SmapError'. */
    name: string;
    /** The numeric smap_status. */
    status: number;
    /** The status's C name, e.g. 'SMAP_ERROR_NON_MANIFOLD_EDGE'. */
    statusName: string;
    /** The C function that failed ('smap.mjs' or 'malloc' for errors of the wrapper itself). */
    functionName: string;
    /** Set by the conformal maps and uniformizationMetric on SMAP_ERROR_NOT_CONVERGED: the best result. */
    result?: NotConvergedResult;
}

// --- the runtime ---------------------------------------------------------------------------------

/** A typed-array constructor the runtime can copy through (from its BYTES_PER_ELEMENT). */
export type HeapArrayConstructor =
    | Int8ArrayConstructor | Uint8ArrayConstructor | Int16ArrayConstructor | Uint16ArrayConstructor
    | Int32ArrayConstructor | Uint32ArrayConstructor | Float32ArrayConstructor | Float64ArrayConstructor;

/** The fresh array a HeapArrayConstructor makes. */
export type HeapArrayOf<C extends HeapArrayConstructor> =
    C extends Float64ArrayConstructor ? Float64Array<ArrayBuffer>
    : C extends Float32ArrayConstructor ? Float32Array<ArrayBuffer>
    : C extends Int32ArrayConstructor ? Int32Array<ArrayBuffer>
    : C extends Uint32ArrayConstructor ? Uint32Array<ArrayBuffer>
    : C extends Int16ArrayConstructor ? Int16Array<ArrayBuffer>
    : C extends Uint16ArrayConstructor ? Uint16Array<ArrayBuffer>
    : C extends Uint8ArrayConstructor ? Uint8Array<ArrayBuffer>
    : C extends Int8ArrayConstructor ? Int8Array<ArrayBuffer>
    : never;

/** The raw Emscripten module (smap_core.mjs): the exported C functions and runtime methods. */
export interface SmapCore {
    /** The heap as bytes (refreshed by the core when this thread grew the memory). */
    HEAPU8: Uint8Array;
    /** The heap as 32-bit signed integers. */
    HEAP32: Int32Array;
    /** The heap as 32-bit unsigned integers. */
    HEAPU32: Uint32Array;
    /** The heap as 32-bit floats. */
    HEAPF32: Float32Array;
    /** The heap as 64-bit floats. */
    HEAPF64: Float64Array;
    /** The wasm memory, where the core exposes it (the threaded core's shared memory). */
    wasmMemory?: { readonly buffer: ArrayBufferLike };
    /** Decodes the NUL-terminated UTF-8 string at a heap address. */
    UTF8ToString(ptr: number, maxBytesToRead?: number): string;
    /** Writes str as NUL-terminated UTF-8 into at most maxBytesToWrite bytes at ptr. */
    stringToUTF8(str: string, ptr: number, maxBytesToWrite: number): number;
    /** The UTF-8 length of str in bytes, without the NUL. */
    lengthBytesUTF8(str: string): number;
    /** Adds a JS function to the wasm table under a signature such as 'iid'; returns its index. */
    addFunction(fn: (...args: number[]) => number | void, signature: string): number;
    /** Removes a function added by addFunction. */
    removeFunction(index: number): void;
    /** malloc of the wasm heap. */
    _malloc(bytes: number): number;
    /** free of the wasm heap. */
    _free(ptr: number): void;
    /** mallinfo of dlmalloc, returning the struct through a hidden pointer. */
    _mallinfo(out: number): void;
    /** Any smap_* function of include/smap.h (most return an smap_status). */
    [name: `_smap_${string}`]: (...args: number[]) => number;
}

/** Typed-array views of the whole heap, current (re-created when the memory has grown). */
export type HeapViews = HeapLike;

/** The allocations of one call; everything is released together by SmapRuntime.frame. */
export interface SmapFrame {
    /** Allocates bytes (at least 8) in the wasm heap; throws SmapError on out-of-memory. */
    alloc(bytes: number): number;
    /** Copies an array-like of numbers into the heap as Ctor's element type; returns the address. */
    inArray(Ctor: HeapArrayConstructor, values: ArrayLike<number>): number;
    /** Copies numbers into the heap as doubles; returns the address. */
    inF64(values: ArrayLike<number>): number;
    /** Copies numbers into the heap as floats; returns the address. */
    inF32(values: ArrayLike<number>): number;
    /** Copies numbers into the heap as int32; returns the address. */
    inI32(values: ArrayLike<number>): number;
    /** Copies numbers into the heap as bytes; returns the address. */
    inU8(values: ArrayLike<number>): number;
    /** A NUL-terminated UTF-8 copy of str; returns the address. */
    inString(str: string): number;
    /** A zeroed struct, optionally filled from values (an object with the struct's field names). */
    inStruct<Name extends string>(struct: StructLayout<Name>,
        values?: Partial<Record<Name, number | bigint | ArrayLike<number>>>): number;
    /** A zeroed out-pointer of the given type, read back with readOut. */
    out(type: ScalarType): number;
    /** A zeroed size_t out-pointer. */
    outSize(): number;
    /** A zeroed pointer out-pointer. */
    outPtr(): number;
    /** A zeroed struct to receive a C result. */
    outStruct(struct: StructLayout): number;
    /** The options struct cName of smap.h as the library's defaults (cName + '_default'), then the fields values names. */
    inOptions(cName: `smap_${string}_options`, values?: Record<string, unknown>): number;
    /** Reads a scalar of the given type at ptr. */
    readOut(type: ScalarType, ptr: number): number;
    /** An smap_progress_fn calling onProgress(fraction) (truthy return cancels); 0 (NULL) without one. */
    progress(onProgress?: ProgressCallback | null): number;
    /** Frees everything the frame allocated (done by SmapRuntime.frame). */
    release(): void;
}

/** The call helpers shared by every API family (smap.runtime): for extensions and tests. */
export interface SmapRuntime {
    /** The handle classes bound to this runtime, by name ('Mesh', 'SurfaceMap', ...). */
    readonly classes: Record<string, new (handle: number) => Handle>;
    /** The raw Emscripten module. */
    readonly core: SmapCore;
    /** Typed-array views of the whole heap, current. */
    readonly heap: HeapViews;
    /** Calls the C function `name` (e.g. 'smap_disk_map') and throws SmapError unless it returns SMAP_OK. */
    call(name: `smap_${string}`, ...args: number[]): void;
    /** Runs body(frame) and frees everything the frame allocated, whatever happens. */
    frame<T>(body: (f: SmapFrame) => T): T;
    /** Copies `length` elements of type Ctor at byte address ptr into a fresh array. */
    read<C extends HeapArrayConstructor>(Ctor: C, ptr: number, length: number): HeapArrayOf<C>;
    /** Reads a scalar of the given C type at ptr (an i64 as a Number). */
    readScalar(type: ScalarType, ptr: number): number;
    /** Writes a scalar of the given C type at ptr. */
    writeScalar(type: ScalarType, ptr: number, value: number | bigint): void;
    /** Reads every field of a struct at ptr into an object. */
    readStruct<Name extends string>(struct: StructLayout<Name>, ptr: number): Record<Name, any>;
    /** Decodes the NUL-terminated UTF-8 string at ptr. */
    readString(ptr: number): string;
    /** Count-then-copy: countFn(handle, size_t*) gives a count, copyFn fills count * perItem elements of Ctor. */
    copyOut<C extends HeapArrayConstructor>(handle: number, countFn: `smap_${string}`, perItem: number,
        copyFn: `smap_${string}`, Ctor: C): HeapArrayOf<C>;
    /** The size_t result of fn(handle, size_t*). */
    count(fn: `smap_${string}`, handle: number): number;
    /** length elements of Ctor that fill(frame, dst, length) writes at the heap address dst. */
    output<C extends HeapArrayConstructor>(Ctor: C, length: number,
        fill: (f: SmapFrame, dst: number, length: number) => void): HeapArrayOf<C>;
    /** A vertex path or cycle: fn(mesh, ...args, dst, capacity, size_t* count) called once with the vertex count as capacity. */
    vertexList(mesh: { readonly handle: number; readonly vertexCount: number }, fn: `smap_${string}`,
        ...args: number[]): Int32Array<ArrayBuffer>;
    /** The size-query pattern: query(frame, dst, capacity, outSize) with dst 0, then with a buffer; the bytes. */
    sized(query: (f: SmapFrame, dst: number, capacity: number, outSize: number) => void): Uint8Array<ArrayBuffer>;
    /** The same, the result read by read(dst, size). */
    sized<T>(query: (f: SmapFrame, dst: number, capacity: number, outSize: number) => void,
        read: (dst: number, size: number) => T): T;
    /** The struct cName of smap.h that fill(frame, out) writes at out, read into an object. */
    structResult(cName: `smap_${string}`, fill: (f: SmapFrame, out: number) => void): Record<string, any>;
    /** call() of a function that also writes its best result with SMAP_ERROR_NOT_CONVERGED: read() then goes to error.result. */
    callKeepingBest<T>(read: () => T, name: `smap_${string}`, ...args: number[]): T;
}


// --- objects owning a C handle -------------------------------------------------------------------

/** The base of Mesh, SurfaceMap, VolumeMap, Loops and Layout: the owner of one C object. */
export declare class Handle {
    #private;
    /** Wraps a handle the caller owns (from a C function's out-pointer). */
    constructor(handle: number);
    /** The C handle, for functions that take the C object. */
    get handle(): number;
    /** Whether dispose() has been called. */
    get disposed(): boolean;
    /** Frees the C object's wasm memory; later calls on it throw SMAP_ERROR_INVALID_HANDLE. */
    dispose(): void;
}
