// TypeScript declarations for smap.mjs, the JavaScript wrapper over the WebAssembly build.
//
// They describe the wrapper as written in wasm/smap.mjs (checked by `tsc -p tests/ts` in the
// wasm-test stage of scripts/test.sh). Returned typed arrays are fresh copies, never views of
// wasm memory, hence their <ArrayBuffer> parameter (TypeScript 5.7 or later). Meshes, surface
// maps and volumetric maps own wasm memory: dispose() them.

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

/** The C name of a status code, e.g. 'SMAP_ERROR_NON_MANIFOLD_EDGE' ('SMAP_STATUS_<n>' if unknown). */
export declare function statusName(status: number): string;

/** The best result a conformal map had when it stopped with SMAP_ERROR_NOT_CONVERGED (attached
 * as error.result): the object the call returns on success. */
export type NotConvergedResult = (PlanarMapResult | SphereMapResult) & Partial<RefinedSurface>;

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
    /** Set by the conformal maps on SMAP_ERROR_NOT_CONVERGED: the best result. */
    result?: NotConvergedResult;
}

// --- structs and the runtime ---------------------------------------------------------------------

/** A C scalar type as laid out by wasm32 (size_t and pointers are 4 bytes). */
export type ScalarType = 'i32' | 'u32' | 'size' | 'ptr' | 'i64' | 'f32' | 'f64';

/** One field of a struct layout: its JS name, C type and byte offset. */
export interface StructField<Name extends string = string> {
    /** The JS name of the field. */
    name: Name;
    /** The field's C type. */
    type: ScalarType;
    /** Byte offset of the field within the struct. */
    offset: number;
}

/** A C struct layout made by defineStruct. */
export interface StructLayout<Name extends string = string> {
    /** The fields in declaration order, with their offsets. */
    fields: StructField<Name>[];
    /** sizeof the struct, padded to its alignment. */
    size: number;
    /** alignof the struct. */
    align: number;
}

/** Describes a C struct: [['name', 'type'], ...] in declaration order (C layout rules of wasm32). */
export declare function defineStruct<const Fields extends readonly (readonly [string, ScalarType])[]>(
    fields: Fields): StructLayout<Fields[number][0]>;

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
export interface HeapViews {
    /** The heap's buffer (a SharedArrayBuffer on the threaded core). */
    buffer: ArrayBufferLike;
    /** The heap as bytes. */
    u8: Uint8Array;
    /** The heap as 32-bit signed integers. */
    i32: Int32Array;
    /** The heap as 32-bit unsigned integers. */
    u32: Uint32Array;
    /** The heap as 32-bit floats. */
    f32: Float32Array;
    /** The heap as 64-bit floats. */
    f64: Float64Array;
}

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
    inStruct<Name extends string>(struct: StructLayout<Name>, values?: Partial<Record<Name, number | bigint>>): number;
    /** A zeroed out-pointer of the given type, read back with readOut. */
    out(type: ScalarType): number;
    /** A zeroed size_t out-pointer. */
    outSize(): number;
    /** A zeroed pointer out-pointer. */
    outPtr(): number;
    /** A zeroed struct to receive a C result. */
    outStruct(struct: StructLayout): number;
    /** Reads a scalar of the given type at ptr. */
    readOut(type: ScalarType, ptr: number): number;
    /** An smap_progress_fn calling onProgress(fraction) (truthy return cancels); 0 (NULL) without one. */
    progress(onProgress?: ProgressCallback | null): number;
    /** Frees everything the frame allocated (done by SmapRuntime.frame). */
    release(): void;
}

/** The call helpers shared by every API family (smap.runtime): for extensions and tests. */
export interface SmapRuntime {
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
    readStruct<Name extends string>(struct: StructLayout<Name>, ptr: number): Record<Name, number>;
    /** Decodes the NUL-terminated UTF-8 string at ptr. */
    readString(ptr: number): string;
    /** Count-then-copy: countFn(handle, size_t*) gives a count, copyFn fills count * perItem elements of Ctor. */
    copyOut<C extends HeapArrayConstructor>(handle: number, countFn: `smap_${string}`, perItem: number,
        copyFn: `smap_${string}`, Ctor: C): HeapArrayOf<C>;
}

// --- meshes ----------------------------------------------------------------------------------------

/** A repair applied when a mesh is built (an SMAP_REPAIR_* name in lower case). */
export type RepairName =
    | 'none' | 'remove_unreferenced' | 'weld_duplicates' | 'orient' | 'drop_degenerate' | 'drop_duplicate_faces';

/** Options of mesh construction (smap_mesh_options). */
export interface MeshOptions {
    /** Repairs: a name, a list of names, or SMAP_REPAIR_* flags (default 0 = strict validation). */
    repair?: RepairName | number | readonly (RepairName | number)[];
    /** Absolute distance for 'weld_duplicates' (default 0 = exact). */
    weldTolerance?: number;
    /** Faces with area <= areaEpsilon * bbox_diagonal^2 are degenerate (default 0 = 1e-14). */
    areaEpsilon?: number;
}

/** A primitive kind of smap_mesh_primitive (an SMAP_PRIMITIVE_* name in lower case). */
export type PrimitiveKind =
    | 'uv_sphere' | 'icosphere' | 'disk' | 'annulus' | 'cylinder' | 'ellipsoid' | 'torus' | 'genus_g' | 'rectangle';

/** A format Mesh.save encodes. */
export type MeshFormat = 'glb' | 'gltf' | 'obj' | 'off' | 'ply';

/** Counts and invariants of a mesh (smap_topology_info). */
export interface TopologyInfo {
    /** Number of vertices. */
    vertices: number;
    /** Number of edges. */
    edges: number;
    /** Number of faces. */
    faces: number;
    /** Number of connected components. */
    components: number;
    /** Number of boundary loops. */
    boundaryLoops: number;
    /** Euler characteristic V - E + F. */
    euler: number;
    /** Genus of a connected orientable mesh, (2 - chi - b) / 2; -1 with several components. */
    genus: number;
    /** Whether the mesh is orientable. */
    orientable: boolean;
}

/** A triangle mesh in wasm memory; call dispose() when done. */
declare class Mesh {
    #private;
    /** Wraps a handle the caller owns (from a C function returning smap_mesh**). */
    constructor(handle: number);
    /** Builds a mesh from 3 * V positions and 3 * F vertex indices. */
    static fromArrays(positions: ArrayLike<number>, triangles: ArrayLike<number>, options?: MeshOptions): Mesh;
    /** Loads a .obj .off .ply .gltf (self-contained) or .glb file; formatHint 'glb', '.obj', 'model.ply' or '' to detect. */
    static fromBytes(bytes: Uint8Array, formatHint?: string, options?: MeshOptions): Mesh;
    /** A primitive of the given kind (or SMAP_PRIMITIVE_* number); params as in smap.h. */
    static primitive(kind: PrimitiveKind | number, resolution: number, p0?: number, p1?: number, p2?: number): Mesh;
    /** The C handle, for functions that take an smap_mesh*. */
    get handle(): number;
    /** Whether dispose() has been called. */
    get disposed(): boolean;
    /** Number of vertices. */
    get vertexCount(): number;
    /** Number of triangles. */
    get triangleCount(): number;
    /** Number of edges. */
    get edgeCount(): number;
    /** The vertex positions, 3 per vertex. */
    positions(): Float64Array<ArrayBuffer>;
    /** The triangles' vertex indices, 3 per triangle. */
    triangles(): Uint32Array<ArrayBuffer>;
    /** Per-corner texture coordinates (u, v for each corner of each triangle), or null. */
    uvs(): Float32Array<ArrayBuffer> | null;
    /** The base-color texture as encoded bytes (PNG or JPEG), or null. */
    texture(): Uint8Array<ArrayBuffer> | null;
    /** Counts, Euler characteristic, genus and orientability. */
    topology(): TopologyInfo;
    /** Text of the repairs applied when the mesh was built ('' if none). */
    repairReport(): string;
    /** Replaces the vertex positions (3 per vertex). */
    setPositions(positions: ArrayLike<number>): void;
    /** Sets per-corner texture coordinates (6 per triangle). */
    setUVs(uvs: ArrayLike<number>): void;
    /** Sets the base-color texture from encoded bytes (PNG or JPEG). */
    setTexture(bytes: Uint8Array): void;
    /** A copy of the mesh (a new Mesh to dispose). */
    clone(): Mesh;
    /** Encodes the mesh as 'glb', 'gltf', 'obj', 'off' or 'ply'. */
    save(format: MeshFormat): Uint8Array<ArrayBuffer>;
    /** Frees the mesh's wasm memory; later calls on it throw SMAP_ERROR_INVALID_HANDLE. */
    dispose(): void;
}

/** The Mesh class of one smap instance (each createSmap() has its own). */
export type { Mesh };

// --- the library instance ------------------------------------------------------------------------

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

/** An instance of the library (frozen), as createSmap resolves it. */
export interface Smap {
    /** The mesh class of this instance. */
    readonly Mesh: typeof Mesh;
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

// --- conformal maps --------------------------------------------------------------------------------

/** Distortion of a map (smap_distortion). */
export interface Distortion {
    /** Area-weighted mean of D' = Gamma / gamma (1 for a conformal map). */
    meanDilatation: number;
    /** Maximum D'. */
    maxDilatation: number;
    /** Mean of the per-face largest change of a corner angle, radians. */
    meanAngleError: number;
    /** Maximum angle error, radians. */
    maxAngleError: number;
    /** Mean per-face max(r, 1/r), r = image / source area, each normalized by its total. */
    meanAreaDistortion: number;
    /** Maximum area distortion. */
    maxAreaDistortion: number;
    /** 1/2 sum over faces of area |J|_F^2 (pi for a conformal map onto the unit disk). */
    harmonicEnergy: number;
    /** Image triangles turned over. */
    flippedCount: number;
    /** Image triangles collapsed (gamma <= 1e-12 Gamma). */
    degenerateCount: number;
    /** Whether no two boundary edges of the image meet except at shared vertices. */
    boundaryInjective: boolean;
    /** No flipped or degenerate face and an injective boundary (plane), or the sphere covered once (closed mesh). */
    bijective: boolean;
}

/** A method name a conformal report gives (its number where the wrapper has no name for it). */
export type ConformalMethodName = 'fast' | 'double-cover' | 'heat-flow' | 'conjugate' | 'cotangent' | 'mean-value';

/** The report of a conformal map (smap_conformal_report). */
export interface ConformalReport {
    /** Distortion of the map, as in smap_distortion. */
    distortion: Distortion;
    /** The method actually used, by name where the wrapper has one. */
    method: ConformalMethodName | number;
    /** Heat-flow steps, or Moebius balancing steps of the fast sphere map. */
    iterations: number;
    /** Heat flow: tangential Laplacian residual; annulus: conjugate misfit. */
    residual: number;
    /** False only with SMAP_ERROR_NOT_CONVERGED. */
    converged: boolean;
    /** The vertex the normalization used (disk, annulus), else -1. */
    marker: number;
    /** Annulus: outer radius R of {1 <= |z| <= R}; else 0. */
    modulus: number;
    /** Harmonic map: folded triangles of the cotangent solution. */
    cotangentFlips: number;
}

/** A disk map method: 'fast' (default) or 'double-cover' (or its number). */
export type DiskMethod = 'fast' | 'double-cover';

/** Options of diskMap. */
export interface DiskMapOptions {
    /** The method (default 'fast'). */
    method?: DiskMethod | number;
    /** Interior vertex to the origin (default -1: the one farthest from the boundary). */
    marker?: number;
    /** Vertex whose image goes on the positive x axis (default -1: use tangent). */
    directionVertex?: number;
    /** Tangent at the marker to the positive x axis (default [0, 0, 0]: the marker's first neighbour). */
    tangent?: Vec3;
    /** Tolerance of the double cover heat flow (default 1e-6). */
    tolerance?: number;
    /** Iteration cap of the double cover heat flow (default 1000). */
    maxIterations?: number;
    /** Return the surface the map is certified on (an smap.Mesh to dispose), which uv then indexes. */
    refined?: boolean;
}

/** The result of diskMap and annulusMap. */
export interface PlanarMapResult {
    /** Parameter points, 2 per vertex (of the surface, with refined: true). */
    uv: Float64Array<ArrayBuffer>;
    /** The map's report. */
    report: ConformalReport;
}

/** The surface a refined map is certified on: the mesh's vertices first (a new smap.Mesh to dispose). */
export interface RefinedSurface {
    /** The mesh, or its common subdivision with the intrinsic Delaunay triangulation. */
    surface: Mesh;
}

/** Disk map of a topological disk, with refined: true also its surface. */
export declare function diskMap(smap: Smap, mesh: Mesh, options: DiskMapOptions & { refined: true },
    onProgress?: ProgressCallback): PlanarMapResult & RefinedSurface;
/** Disk map of a topological disk: uv (2 per vertex) and the report. */
export declare function diskMap(smap: Smap, mesh: Mesh, options?: DiskMapOptions & { refined?: false },
    onProgress?: ProgressCallback): PlanarMapResult;
/** Disk map of a topological disk; surface is present when options.refined is true. */
export declare function diskMap(smap: Smap, mesh: Mesh, options?: DiskMapOptions,
    onProgress?: ProgressCallback): PlanarMapResult & Partial<RefinedSurface>;

/** A sphere map method: 'auto' (default), 'fast', 'heat-flow' or 'punctured' (or its number). */
export type SphereMethod = 'auto' | 'fast' | 'heat-flow' | 'punctured';

/** Options of sphereMap. */
export interface SphereMapOptions {
    /** The method (default 'auto'). */
    method?: SphereMethod | number;
    /** Heat flow residual (default 1e-6). */
    tolerance?: number;
    /** Heat flow iteration cap (default 1000). */
    maxIterations?: number;
    /** Heat flow implicit step, areas scaled to 4 pi (default 0: the library's 10). */
    timeStep?: number;
    /** Fast method: the face removed (default -1: the best-shaped face). */
    punctureFace?: number;
    /** Three marker vertices [a, b, c] sent to targets (default [-1, -1, -1]: balance instead). */
    markers?: Vec3;
    /** Unit vectors the markers go to (default [[1, 0, 0], [0, 1, 0], [0, 0, 1]]). */
    targets?: readonly [Vec3, Vec3, Vec3];
    /** Return the surface the map is certified on (an smap.Mesh to dispose), which positions then index. */
    refined?: boolean;
}

/** The result of sphereMap. */
export interface SphereMapResult {
    /** Points on the unit sphere, 3 per vertex (of the surface, with refined: true). */
    positions: Float64Array<ArrayBuffer>;
    /** The map's report. */
    report: ConformalReport;
}

/** Conformal map of a closed genus-0 mesh onto the unit sphere, with refined: true also its surface. */
export declare function sphereMap(smap: Smap, mesh: Mesh, options: SphereMapOptions & { refined: true },
    onProgress?: ProgressCallback): SphereMapResult & RefinedSurface;
/** Conformal map of a closed genus-0 mesh onto the unit sphere: positions (3 per vertex) and the report. */
export declare function sphereMap(smap: Smap, mesh: Mesh, options?: SphereMapOptions & { refined?: false },
    onProgress?: ProgressCallback): SphereMapResult;
/** Conformal map of a closed genus-0 mesh onto the unit sphere; surface is present when options.refined is true. */
export declare function sphereMap(smap: Smap, mesh: Mesh, options?: SphereMapOptions,
    onProgress?: ProgressCallback): SphereMapResult & Partial<RefinedSurface>;

/** Options of annulusMap. */
export interface AnnulusMapOptions {
    /** A vertex of the loop that goes to |z| = 1 (default -1: the shorter loop). */
    innerVertex?: number;
    /** Boundary vertex to the positive real axis (default -1: the outer loop's lowest index). */
    marker?: number;
    /** Return the surface the map is certified on (as for diskMap). */
    refined?: boolean;
}

/** Conformal map of an annulus, with refined: true also its surface; report.modulus = R. */
export declare function annulusMap(smap: Smap, mesh: Mesh, options: AnnulusMapOptions & { refined: true },
    onProgress?: ProgressCallback): PlanarMapResult & RefinedSurface;
/** Conformal map of an annulus: uv (2 per vertex) and the report, with report.modulus = R. */
export declare function annulusMap(smap: Smap, mesh: Mesh, options?: AnnulusMapOptions & { refined?: false },
    onProgress?: ProgressCallback): PlanarMapResult;
/** Conformal map of an annulus; surface is present when options.refined is true. */
export declare function annulusMap(smap: Smap, mesh: Mesh, options?: AnnulusMapOptions,
    onProgress?: ProgressCallback): PlanarMapResult & Partial<RefinedSurface>;

/** Edge weights of harmonicMap: 'automatic' (default), 'cotangent' or 'mean-value' (or its number). */
export type HarmonicWeights = 'automatic' | 'cotangent' | 'mean-value';

/** Options of harmonicMap (it has no refined form). */
export interface HarmonicMapOptions {
    /** Edge weights (default 'automatic'). */
    weights?: HarmonicWeights | number;
    /** Boundary vertices in the boundary loop's order (default none: the unit circle). */
    corners?: ArrayLike<number>;
    /** The corners' positions [[u, v]...]: a convex counter-clockwise polygon. */
    cornerPositions?: readonly Vec2[];
    /** Circle: the boundary vertex at (1, 0) (default -1: any). */
    startVertex?: number;
}

/** Fixed-boundary harmonic map of a disk onto the unit circle or a convex polygon: uv (2 per vertex) and the report. */
export declare function harmonicMap(smap: Smap, mesh: Mesh, options?: HarmonicMapOptions,
    onProgress?: ProgressCallback): PlanarMapResult;

/** Distortion of the map sending vertex i to image[dimension * i ...] (dimension 2 or 3). */
export declare function mapDistortion(smap: Smap, mesh: Mesh, image: ArrayLike<number>, dimension: 2 | 3): Distortion;

// --- surface maps and transfer ---------------------------------------------------------------------

/** Points on a mesh: a triangle and barycentric coordinates (3 per point) each. */
export interface SurfacePoints {
    /** The triangle of each point. */
    triangles: Int32Array<ArrayBuffer>;
    /** Barycentric coordinates, 3 per point. */
    barycentric: Float64Array<ArrayBuffer>;
}

/** Points on a mesh as input: any array-likes of triangles and barycentric coordinates. */
export interface SurfacePointsInput {
    /** The triangle of each point. */
    triangles: ArrayLike<number>;
    /** Barycentric coordinates, 3 per point. */
    barycentric: ArrayLike<number>;
}

/** Landmark pairs [[sourceVertex, targetVertex], ...]. */
export type LandmarkPairs = readonly Vec2[];

/** Options of SurfaceMap.genus0. */
export interface Genus0MapOptions {
    /** Landmark pairs [[s, t], ...] that land exactly on their partners (none: default alignment). */
    landmarks?: LandmarkPairs;
    /** The conformal sphere maps the construction uses (default 'auto'). */
    sphereMethod?: SphereMethod | number;
    /** Stopping tolerance of iterative sphere maps (default 0 = the library's). */
    sphereTolerance?: number;
    /** Iteration cap of iterative sphere maps (default 0 = the library's). */
    sphereMaxIterations?: number;
}

/** Options of SurfaceMap.torus. */
export interface TorusMapOptions {
    /** Landmark pairs [[s, t], ...]: they fix only the map's translation. */
    landmarks?: LandmarkPairs;
}

/** Quality figures of a surface map (smap_map_quality). */
export interface MapQuality {
    /** D' = ratio of the Jacobian's singular values, area-weighted. */
    meanDilatation: number;
    /** Maximum D'. */
    maxDilatation: number;
    /** Image area / target area. */
    areaRatio: number;
    /** Mean max(r, 1/r) of normalized per-face area ratios r. */
    meanAreaDistortion: number;
    /** Maximum area distortion. */
    maxAreaDistortion: number;
    /** Dirichlet energy of the piecewise-linear image. */
    harmonicEnergy: number;
    /** Harmonic energy / image area: >= 1, 1 for conformal maps. */
    conformalEnergyRatio: number;
    /** max |f^-1(f(v)) - v| / source bounding-box diagonal. */
    roundTripError: number;
    /** Image triangles oriented against the target surface. */
    flippedTriangles: number;
    /** Degenerate image triangles. */
    degenerateTriangles: number;
    /** Table entries located outside every domain triangle. */
    pointLocationMisses: number;
    /** Flipped triangles of the domain. */
    domainFlippedTriangles: number;
    /** True if every check above passed. */
    bijective: boolean;
}

/** A map between two surfaces (smap_map); call dispose() when done. */
declare class SurfaceMap {
    #private;
    /** Wraps a handle the caller owns (from a C function returning smap_map**). */
    constructor(handle: number);
    /** Map between closed genus-0 source and target through their sphere maps. */
    static genus0(source: Mesh, target: Mesh, options?: Genus0MapOptions, onProgress?: ProgressCallback): SurfaceMap;
    /** Closed genus-1 source and target: the affine harmonic map between their flat tori. */
    static torus(source: Mesh, target: Mesh, options?: TorusMapOptions, onProgress?: ProgressCallback): SurfaceMap;
    /** The C handle, for functions that take an smap_map*. */
    get handle(): number;
    /** Number of source vertices. */
    get sourceVertexCount(): number;
    /** Number of target vertices. */
    get targetVertexCount(): number;
    /** Number of source triangles. */
    get sourceTriangleCount(): number;
    /** Number of target triangles. */
    get targetTriangleCount(): number;
    /** f^-1: target -> source (a new SurfaceMap to dispose). */
    invert(): SurfaceMap;
    /** second after this; this map's target must be second's source (a new SurfaceMap to dispose). */
    compose(second: SurfaceMap): SurfaceMap;
    /** A copy of the map's source mesh (a new Mesh to dispose). */
    source(): Mesh;
    /** A copy of the map's target mesh (a new Mesh to dispose). */
    target(): Mesh;
    /** Per source vertex, its image on the target. */
    forward(): SurfacePoints;
    /** Per target vertex, its preimage on the source. */
    inverse(): SurfacePoints;
    /** 3D positions of the source vertices' images, 3 per vertex. */
    imagePositions(): Float64Array<ArrayBuffer>;
    /** Images on the target of points on the source. */
    evaluate(points: SurfacePointsInput): SurfacePoints;
    /** Preimages on the source of points on the target. */
    evaluateInverse(points: SurfacePointsInput): SurfacePoints;
    /** D', area ratio, flips, bijectivity. */
    quality(): MapQuality;
    /** D' per source triangle (ofTarget false) or, of the inverse map, per target triangle. */
    triangleDilatation(ofTarget?: boolean): Float64Array<ArrayBuffer>;
    /** The MAP.json document (vertex tables), parsed. */
    tables(): Record<string, unknown>;
    /** The report (alignment, sphere maps and quality figures), parsed. */
    report(): Record<string, unknown>;
    /** The target with the source's UVs and texture (a new Mesh to dispose). */
    transferTexture(): Mesh;
    /** A copy of the target, keeping its UVs, with a new size x size texture painted from the source's. */
    bakeTexture(size: number, onProgress?: ProgressCallback): Mesh;
    /** values: source vertex count * dimension numbers; returns target vertex count * dimension. */
    transferVertexValues(values: ArrayLike<number>, dimension?: number): Float64Array<ArrayBuffer>;
    /** Labels per source vertex to per target vertex (nearest source vertex of the preimage). */
    transferVertexLabels(labels: ArrayLike<number>): Int32Array<ArrayBuffer>;
    /** Labels per source triangle to per target triangle (source triangle under its centre's preimage). */
    transferTriangleLabels(labels: ArrayLike<number>): Int32Array<ArrayBuffer>;
    /** Source positions moved a fraction t of the way to their images, (1 - t) x + t f(x). */
    morphPositions(t: number): Float64Array<ArrayBuffer>;
    /** The morph as a glTF binary: the source with its image as a morph target and an animation of it. */
    morphGlb(): Uint8Array<ArrayBuffer>;
    /** Frees the map's wasm memory. */
    dispose(): void;
}

/** The SurfaceMap class of one createMapApi() call. */
export type { SurfaceMap };

/** What createMapApi returns. */
export interface MapApi {
    /** The surface map class bound to the smap instance. */
    SurfaceMap: typeof SurfaceMap;
}

/** The surface-map API (smap.h section "surfacemap") bound to an smap instance. */
export declare function createMapApi(smap: Smap): MapApi;

// --- volumetric maps -------------------------------------------------------------------------------

/** Placement of the source points (an SMAP_VOLMAP_* name in lower case). */
export type VolMapPlacement = 'offset_surface' | 'bounding_sphere';

/** Solver of a volumetric map (an SMAP_VOLMAP_* name in lower case). */
export type VolMapMethod = 'regularized_qr' | 'qr' | 'complete_orthogonal' | 'truncated_svd';

/** A quantity a slice shows (an SMAP_VOLMAP_* name in lower case). */
export type VolMapQuantity =
    | 'harmonic_density' | 'elastic_density' | 'jacobian_determinant' | 'strain_norm' | 'displacement';

/** Options of VolMap.create (smap_volmap_options; unset fields keep the C defaults). */
export interface VolMapOptions {
    /** Where the source points go: on an offset surface or a bounding sphere. */
    placement?: VolMapPlacement | number;
    /** Offset distance / model size (bounding-box diagonal); C default 0.1. */
    offsetRatio?: number;
    /** Sphere radius / model size; 0 = bounding radius + offset. */
    sphereRadiusRatio?: number;
    /** Source points per boundary vertex; C default 0.6. */
    sourceRatio?: number;
    /** Collocation points per boundary vertex; C default 0.8. */
    collocationRatio?: number;
    /** > 0 overrides sourceRatio. */
    sourceCount?: number;
    /** > 0 overrides collocationRatio. */
    collocationCount?: number;
    /** The solver (default 'regularized_qr'). */
    method?: VolMapMethod | number;
    /** Relative rank tolerance (for 'regularized_qr' the relative Tikhonov parameter). */
    rankTolerance?: number;
    /** Use the minimum-norm solution on the numerical rank. */
    allowRankDeficient?: boolean;
    /** 0 = all cores (1 in WebAssembly unless built with threads). */
    threads?: number;
    /** Seed of the random candidates of the point sampling. */
    seed?: number | bigint;
}

/** Information about a volumetric map (smap_volmap_info). */
export interface VolMapInfo {
    /** Number of boundary vertices. */
    boundaryVertexCount: number;
    /** Number of source points. */
    sourceCount: number;
    /** Number of collocation points. */
    collocationCount: number;
    /** Numerical rank used by the solves. */
    rank: number;
    /** Components of the last boundary condition (0 if none). */
    dimension: number;
    /** The solver (its SMAP_VOLMAP_* number). */
    method: number;
    /** True for the QR and COD methods (1-norm estimate). */
    conditionIsEstimate: boolean;
    /** Condition number. */
    conditionNumber: number;
    /** Rank tolerance used. */
    rankTolerance: number;
    /** Bounding-box diagonal of the boundary. */
    modelSize: number;
    /** Offset distance (0 for other placements). */
    offsetDistance: number;
    /** Sphere radius (0 for other placements). */
    sphereRadius: number;
    /** Minimum distance of a source point to the boundary. */
    minSourceDistance: number;
    /** Seconds spent placing sources. */
    placementSeconds: number;
    /** Seconds spent factoring. */
    factorizationSeconds: number;
}

/** The identity map's fit at construction (errors relative to the model size). */
export interface VolMapFit {
    /** sum s^2 / (s^2 + lambda^2) (regularized) or the rank. */
    effectiveRank: number;
    /** lambda / largest singular value; 0 for other methods. */
    regularization: number;
    /** Identity map: max error at collocation points / model size. */
    collocationError: number;
    /** The same at the held-out boundary points. */
    heldOutError: number;
    /** Construction refuses above it. */
    heldOutTolerance: number;
}

/** Options of measures (smap_volmap_measure_options; unset fields keep the C defaults). */
export interface VolMapMeasureOptions {
    /** Grid cells along the longest side of the solid's box; C default 32. */
    gridResolution?: number;
    /** Lame constant lambda of the linear isotropic stress; C default 0.0335. */
    lambda?: number;
    /** Lame constant mu; C default 0.0224 (rubber). */
    mu?: number;
}

/** C-Error, energies and fold-overs of the last map (smap_volmap_measures). */
export interface VolMapMeasures {
    /** Sum over collocation points of |f' - f|^2. */
    cError: number;
    /** RMS C-Error. */
    cErrorRms: number;
    /** Maximum C-Error. */
    cErrorMax: number;
    /** RMS held-out error (at face centroids). */
    heldOutRms: number;
    /** Maximum held-out error. */
    heldOutMax: number;
    /** sum |J|^2 h^3 over the grid inside M1. */
    harmonicEnergy: number;
    /** Harmonic energy with both solids scaled to unit volume (identity: 3). */
    normalizedHarmonicEnergy: number;
    /** sum eta h^3, eta the elastic potential density. */
    deformationEnergy: number;
    /** max |J^T J - I|_F. */
    maxStrain: number;
    /** Minimum Jacobian determinant. */
    minJacobianDeterminant: number;
    /** Fraction of grid samples with det J <= 0. */
    foldFraction: number;
    /** Volume of the grid. */
    gridVolume: number;
    /** Volume of the source solid. */
    sourceVolume: number;
    /** Volume of the target solid. */
    targetVolume: number;
    /** Number of grid samples. */
    gridSampleCount: number;
    /** Number of folded samples. */
    foldedCount: number;
}

/** Options of VolMap.evaluate. */
export interface VolMapEvaluateOptions {
    /** Also return the Jacobians (default false). */
    jacobians?: boolean;
}

/** The result of VolMap.evaluate. */
export interface VolMapEvaluation {
    /** Values, dimension per point. */
    values: Float64Array<ArrayBuffer>;
    /** Jacobians, 3 * dimension per point (row-major d f_c / d x_j), or null unless asked for. */
    jacobians: Float64Array<ArrayBuffer> | null;
}

/** A coordinate axis: 0 (x), 1 (y) or 2 (z). */
export type Axis = 0 | 1 | 2;

/** Options of VolMap.slicePng. */
export interface SlicePngOptions {
    /** The axis of the plane x_axis = coordinate (default 2). */
    axis?: Axis;
    /** The plane's coordinate (default 0). */
    coordinate?: number;
    /** The quantity shown (default 'harmonic_density'). */
    quantity?: VolMapQuantity | number;
    /** Pixels along the longer side (default 256). */
    width?: number;
    /** Material (measure options) of the densities. */
    material?: VolMapMeasureOptions;
}

/** Options of VolMap.textureSlicePng. */
export interface TextureSlicePngOptions {
    /** The axis of the plane x_axis = coordinate (default 2). */
    axis?: Axis;
    /** The plane's coordinate (default 0). */
    coordinate?: number;
    /** Pixels along the longer side (default 256). */
    width?: number;
}

/** The energies of a sequence of frames. */
export interface SequenceEnergies {
    /** Deformation energy per frame. */
    deformation: Float64Array<ArrayBuffer>;
    /** Normalized harmonic energy per frame. */
    normalizedHarmonic: Float64Array<ArrayBuffer>;
}

/** A volumetric map of a solid (smap_volmap); call dispose() when done. */
declare class VolMap {
    #private;
    /** Wraps a handle the caller owns (from a C function returning smap_volmap**). */
    constructor(handle: number);
    /** Builds the map from the closed boundary smap.Mesh of a solid and factorizes its system once. */
    static create(boundary: Mesh, options?: VolMapOptions, onProgress?: ProgressCallback): VolMap;
    /** The same with given source points (3 numbers each), all outside the solid. */
    static createWithSources(boundary: Mesh, sources: ArrayLike<number>, options?: VolMapOptions,
        onProgress?: ProgressCallback): VolMap;
    /** The C handle, for functions that take an smap_volmap*. */
    get handle(): number;
    /** Sizes, rank, conditioning and timings of the map. */
    info(): VolMapInfo;
    /** The identity map's fit at construction. */
    fit(): VolMapFit;
    /** The source points, 3 numbers each. */
    sources(): Float64Array<ArrayBuffer>;
    /** The collocation points, 3 numbers each. */
    collocationPoints(): Float64Array<ArrayBuffer>;
    /** Solves for target positions of the boundary vertices (3 per vertex). */
    solve(targets: ArrayLike<number>): void;
    /** Solves for a target smap.Mesh with the boundary's connectivity. */
    solveMesh(target: Mesh): void;
    /** Solves for a SurfaceMap whose source is the boundary: vertices go to their images. */
    solveSurfaceMap(surfaceMap: SurfaceMap): void;
    /** Solves for any per-vertex values, `dimension` per vertex (texture coordinates: 2). */
    solveValues(values: ArrayLike<number>, dimension: number): void;
    /** Values (and, if asked for, Jacobians) of the last map at points, 3 numbers each. */
    evaluate(points: ArrayLike<number>, options: VolMapEvaluateOptions & { jacobians: true }):
        VolMapEvaluation & { jacobians: Float64Array<ArrayBuffer> };
    /** Values of the last map at points, 3 numbers each; jacobians is null unless asked for. */
    evaluate(points: ArrayLike<number>, options?: VolMapEvaluateOptions): VolMapEvaluation;
    /** C-Error, energies, fold-overs of the last map. */
    measure(options?: VolMapMeasureOptions): VolMapMeasures;
    /** Energies per frame; frames: all frames' target positions one after another (3 per vertex per frame). */
    sequenceEnergies(frames: ArrayLike<number>, frameCount: number, options?: VolMapMeasureOptions,
        onProgress?: ProgressCallback): SequenceEnergies;
    /** PNG bytes of a cross-section x_axis = coordinate, `width` pixels along its longer side. */
    slicePng(options?: SlicePngOptions): Uint8Array<ArrayBuffer>;
    /** PNG of the solid texture synthesized from a textured smap.Mesh with the boundary's vertices. */
    textureSlicePng(textured: Mesh, options?: TextureSlicePngOptions): Uint8Array<ArrayBuffer>;
    /** Binary PLY of the grid samples with harmonic, deformation, jacobian and strain fields. */
    samplesPly(options?: VolMapMeasureOptions): Uint8Array<ArrayBuffer>;
    /** A scalar grid on M2 (values[i + nx * (j + ny * k)]) sampled at the images of points. */
    transferGrid(points: ArrayLike<number>, gridValues: ArrayLike<number>, dims: Vec3, origin: Vec3,
        spacing: Vec3): Float64Array<ArrayBuffer>;
    /** Frees the map's wasm memory. */
    dispose(): void;
}

/** The VolMap class of one createVolumeApi() call. */
export type { VolMap };

/** What createVolumeApi returns. */
export interface VolumeApi {
    /** The volumetric map class bound to the smap instance. */
    VolMap: typeof VolMap;
}

/** The volumetric-map API (smap.h section "volume") bound to an smap instance. */
export declare function createVolumeApi(smap: Smap): VolumeApi;
