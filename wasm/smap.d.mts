// TypeScript declarations of smap.mjs, the JavaScript wrapper over the WebAssembly build: the
// entry that composes the modules, each declared beside it (smap_mesh.d.mts, ...).
//
// They describe the wrapper as written in wasm/*.mjs (checked by `tsc -p tests/ts` in the
// wasm-test stage of scripts/test.sh). The classes are exported as types only: each smap
// instance has its own (smap.Mesh, smap.SurfaceMap, ...).
import type { ConformalApi } from './smap_conformal.mjs';
import type { SurfaceMap } from './smap_maps.mjs';
import type { Mesh } from './smap_mesh.mjs';
import type { SmapConstants, SmapCore, SmapError, SmapRuntime, statusName } from './smap_runtime.mjs';
import type { Loops, TopologyApi } from './smap_topology.mjs';
import type { Decomposition } from './smap_pants.mjs';
import type { Representation, Signature, SignatureApi } from './smap_signature.mjs';
import type { Layout, UniformizationApi } from './smap_uniformization.mjs';
import type { VolumeMap } from './smap_volume.mjs';

export type * from './smap_conformal.mjs';
export type * from './smap_maps.mjs';
export type * from './smap_mesh.mjs';
export type * from './smap_pants.mjs';
export type * from './smap_runtime.mjs';
export type * from './smap_structs.mjs';
export type * from './smap_topology.mjs';
export type * from './smap_uniformization.mjs';
export type * from './smap_volume.mjs';
export { constants, SmapError, statusName } from './smap_runtime.mjs';
export { defineStruct, headerStruct } from './smap_structs.mjs';

/** Options of createSmap. */
export interface CreateSmapOptions {
    /** The bytes of smap_core.wasm (read from beside smap.mjs in Node if omitted). */
    wasmBinary?: ArrayBuffer | ArrayBufferView;
    /** Emscripten's hook to find the .wasm (and the threaded core's worker script) in a browser. */
    locateFile?: (path: string, scriptDirectory: string) => string;
    /** Load the threaded core smap_core_mt.mjs (browsers only, on a cross-origin isolated page). */
    threads?: boolean;
}

/** Memory use of the wasm heap. */
export interface HeapStats {
    /** Size of wasm memory in bytes (it never shrinks). */
    heapBytes: number;
    /** Bytes malloc has handed out and not had back. */
    inUseBytes: number;
}

/** An instance of the library (frozen), as createSmap resolves it: the classes of the objects
 * that own wasm memory, and the functions that return plain data. */
export interface Smap extends ConformalApi, TopologyApi, UniformizationApi, SignatureApi {
    /** The mesh class of this instance. */
    readonly Mesh: typeof Mesh;
    /** The surface map class of this instance. */
    readonly SurfaceMap: typeof SurfaceMap;
    /** The volumetric map class of this instance. */
    readonly VolumeMap: typeof VolumeMap;
    /** The loop set class of this instance. */
    readonly Loops: typeof Loops;
    /** The uniformization layout class of this instance. */
    readonly Layout: typeof Layout;
    /** The curve signature class of this instance. */
    readonly Signature: typeof Signature;
    /** The conformal representation class of this instance (shape comparison). */
    readonly Representation: typeof Representation;
    /** The pants decomposition class of this instance. */
    readonly Decomposition: typeof Decomposition;
    /** The error class thrown for non-zero statuses. */
    readonly SmapError: typeof SmapError;
    /** The SMAP_* constants by name. */
    readonly constants: SmapConstants;
    /** The C name of a status code. */
    readonly statusName: typeof statusName;
    /** Run-time version number, major * 10000 + minor * 100 + patch. */
    readonly version: number;
    /** The version as 'major.minor.patch'. */
    readonly versionString: string;
    /** Size of wasm memory and the bytes in use. */
    heapStats(): HeapStats;
    /** For extensions and tests: the raw Emscripten module. */
    readonly core: SmapCore;
    /** For extensions and tests: the call helpers. */
    readonly runtime: SmapRuntime;
}

/** Creates an instance of the library (loads and instantiates the wasm core). */
export declare function createSmap(options?: CreateSmapOptions): Promise<Smap>;
