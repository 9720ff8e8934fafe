// TypeScript declarations of smap_topology.mjs: smap.Loops, smap.intersectionNumber and smap.shortestPath.
import type { Mesh } from './smap_mesh.mjs';
import { Handle } from './smap_runtime.mjs';
import type { ProgressCallback } from './smap_runtime.mjs';

/** What a loop set holds (an SMAP_LOOPS_* name in lower case). */
export type LoopsKind = 'homology' | 'system' | 'handle_tunnel';

/** What one loop of a set is (an SMAP_LOOP_* name in lower case). */
export type LoopRole = 'homology' | 'boundary_generator' | 'system' | 'handle' | 'tunnel';

/** An array of the cut to a disk (an SMAP_CUT_* name in lower case). */
export type CutArray = 'disk_to_surface' | 'boundary' | 'corners' | 'side_partner' | 'side_loop' | 'side_sign';

/** Options of Loops.compute. */
export interface LoopsOptions {
    /** Root of the tree-cotree basis or base point of the system (default -1: chosen). */
    baseVertex?: number;
}

/** One loop of a set, as Loops.list gives it. */
export interface LoopInfo {
    /** Its vertices in order, the first one repeated at the end. */
    vertices: Int32Array<ArrayBuffer>;
    /** What the loop is. */
    role: LoopRole | number;
    /** Its Euclidean length on the loop set's mesh. */
    length: number;
}

/** A set of loops on a mesh (smap.Loops, of smap_loops); call dispose() when done. */
export declare class Loops extends Handle {
    /** Homology basis, system of loops or handle and tunnel loops of a mesh (empty for a sphere or disk). */
    static compute(mesh: Mesh, kind?: LoopsKind | number, options?: LoopsOptions, onProgress?: ProgressCallback): Loops;
    /** Number of loops. */
    get count(): number;
    /** Genus of the surface. */
    get genus(): number;
    /** The base vertex ('system', 'homology'), or -1. */
    get baseVertex(): number;
    /** Loop index's vertices, the first one repeated at the end. */
    loop(index: number): Int32Array<ArrayBuffer>;
    /** Euclidean length of loop index on the loop set's mesh. */
    length(index: number): number;
    /** What loop index is. */
    role(index: number): LoopRole | number;
    /** Every loop with its role and length. */
    list(): LoopInfo[];
    /** Algebraic intersection number of loops i and j (+1 when j crosses i from right to left). */
    intersection(i: number, j: number): number;
    /** The mesh the loops index into (a new Mesh to dispose). */
    mesh(): Mesh;
    /** A system of loops only: its mesh cut into a 4g-gon (a new Mesh to dispose); read the polygon with cut(). */
    cutToDisk(onProgress?: ProgressCallback): Mesh;
    /** After cutToDisk: one array of the cut. */
    cut(array: CutArray | number): Int32Array<ArrayBuffer>;
}

/** The topology functions on the smap instance. */
export interface TopologyApi {
    /** Algebraic intersection number of two closed vertex paths on a mesh (first vertex repeated at the end). */
    intersectionNumber(mesh: Mesh, a: ArrayLike<number>, b: ArrayLike<number>): number;
    /** A shortest vertex path along the mesh's edges (Euclidean lengths) from `from` to `to`, both included. */
    shortestPath(mesh: Mesh, from: number, to: number): Int32Array<ArrayBuffer>;
}
