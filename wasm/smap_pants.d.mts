// TypeScript declarations of smap_pants.mjs: smap.Decomposition.
import type { Mesh } from './smap_mesh.mjs';
import { Handle } from './smap_runtime.mjs';
import type { ProgressCallback } from './smap_runtime.mjs';

export interface DecompositionOptions {
    /** Vertices punched as their one-rings (feature points; 3 for a closed sphere). */
    markers?: ArrayLike<number>;
    /** The queue of boundaries: boundary b is b, marker k is B + k (default that order). */
    order?: ArrayLike<number>;
    /** Genus >= 1: handle i is pair handleOrder[i] of the handle and tunnel loops (4.4.7). */
    handleOrder?: ArrayLike<number>;
    /** Guiding curves (4.4.6), soft constraints: each steers cycle `cycle` of the result (its index
     * among the boundaries, punches, waists, cuts and handle cycles) towards the sketch's points
     * ([[x, y, z], ...] or flat), its edges up to `strength` (default 0.8) cheaper near them,
     * fading out at `radius` (default 0: four mean edge lengths). */
    guides?: ArrayLike<DecompositionGuide>;
}

export interface DecompositionGuide {
    cycle: number;
    points: ArrayLike<number> | ArrayLike<ArrayLike<number>>;
    strength?: number;
    radius?: number;
}

export type CycleKind = 'boundary' | 'punch' | 'cut' | 'waist' | 'handle';

export interface PantsCycle {
    kind: CycleKind;
    /** The boundary loop's index, the marker's number, or the cut's. */
    origin: number;
    /** Pants on the left and right; -1 outside a boundary, -1 - k in marker k's cap. */
    left: number;
    right: number;
    length: number;
    /** Closed vertex cycle on mesh(), the first vertex not repeated. */
    vertices: Int32Array<ArrayBuffer>;
}

/** A surface cut into pairs of pants (smap_decomposition). */
export declare class Decomposition extends Handle {
    static create(mesh: Mesh, options?: DecompositionOptions, onProgress?: ProgressCallback): Decomposition;
    readonly pantsCount: number;
    readonly cycleCount: number;
    cycle(index: number): PantsCycle;
    cycles(): PantsCycle[];
    pantsCycles(index: number): [number, number, number];
    /** Per face of mesh(): its pants, or -1 - k inside marker k's cap. */
    facePants(): Int32Array<ArrayBuffer>;
    mesh(): Mesh;
    report(): Record<string, unknown>;
}
