// TypeScript declarations of smap_mesh.mjs: smap.Mesh.
import { Handle } from './smap_runtime.mjs';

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
export type TextureWrap = 'repeat' | 'clamp-to-edge' | 'mirrored-repeat';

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

/** A triangle mesh in wasm memory (smap.Mesh: each createSmap() has its own class); call dispose() when done. */
export declare class Mesh extends Handle {
    /** Builds a mesh from 3 * V positions and 3 * F vertex indices. */
    static fromArrays(positions: ArrayLike<number>, triangles: ArrayLike<number>, options?: MeshOptions): Mesh;
    /** Loads a .obj .off .ply .gltf (self-contained) or .glb file; formatHint 'glb', '.obj', 'model.ply' or '' to detect. */
    static fromBytes(bytes: Uint8Array, formatHint?: string, options?: MeshOptions): Mesh;
    /** A primitive of the given kind (or SMAP_PRIMITIVE_* number); params as in smap.h. */
    static primitive(kind: PrimitiveKind | number, resolution: number, p0?: number, p1?: number, p2?: number): Mesh;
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
    /** How the texture wraps along u (s) and v (t), as its glTF sampler says ('repeat' without a texture). */
    textureWrap(): { s: TextureWrap; t: TextureWrap };
    /** Counts, Euler characteristic, genus and orientability. */
    topology(): TopologyInfo;
    /** Text of the repairs applied when the mesh was built ('' if none). */
    repairReport(): string;
    /** What loading did besides the mesh, one line each ('' if nothing): glTF primitives and nodes merged, skipped parts, welds. */
    loadReport(): string;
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
}
