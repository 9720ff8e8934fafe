// TypeScript declarations of smap_volume.mjs: smap.VolumeMap.
import type { SurfaceMap } from './smap_maps.mjs';
import type { Mesh } from './smap_mesh.mjs';
import { Handle } from './smap_runtime.mjs';
import type { ProgressCallback, Vec3 } from './smap_runtime.mjs';

/** Placement of the source points (an SMAP_VOLMAP_* name in lower case). */
export type VolumeMapPlacement = 'feature_adaptive' | 'offset_surface' | 'bounding_sphere';

/** Solver of a volumetric map (an SMAP_VOLMAP_* name in lower case). */
export type VolumeMapMethod = 'regularized_qr' | 'qr' | 'complete_orthogonal' | 'truncated_svd';

/** A quantity a slice shows (an SMAP_VOLMAP_* name in lower case). */
export type VolumeMapQuantity =
    | 'harmonic_density' | 'elastic_density' | 'jacobian_determinant' | 'strain_norm' | 'displacement';

/** Options of VolumeMap.create (smap_volmap_options; unset fields keep the C defaults). */
export interface VolumeMapOptions {
    /** Where the source points go: on an offset surface or a bounding sphere. */
    placement?: VolumeMapPlacement | number;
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
    method?: VolumeMapMethod | number;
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
export interface VolumeMapInfo {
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
export interface VolumeMapFit {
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
export interface VolumeMapMeasureOptions {
    /** Grid cells along the longest side of the solid's box; C default 32. */
    gridResolution?: number;
    /** Lame constant lambda of the linear isotropic stress; C default 0.0335. */
    lambda?: number;
    /** Lame constant mu; C default 0.0224 (rubber). */
    mu?: number;
}

/** C-Error, energies and fold-overs of the last map (smap_volmap_measures). */
export interface VolumeMapMeasures {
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

/** Options of VolumeMap.evaluate. */
export interface VolumeMapEvaluateOptions {
    /** Also return the Jacobians (default false). */
    jacobians?: boolean;
}

/** The result of VolumeMap.evaluate. */
export interface VolumeMapEvaluation {
    /** Values, dimension per point. */
    values: Float64Array<ArrayBuffer>;
    /** Jacobians, 3 * dimension per point (row-major d f_c / d x_j), or null unless asked for. */
    jacobians: Float64Array<ArrayBuffer> | null;
}

/** A coordinate axis: 0 (x), 1 (y) or 2 (z). */
export type Axis = 0 | 1 | 2;

/** Options of VolumeMap.slicePng. */
export interface SlicePngOptions {
    /** The axis of the plane x_axis = coordinate (default 2). */
    axis?: Axis;
    /** The plane's coordinate (default 0). */
    coordinate?: number;
    /** The quantity shown (default 'harmonic_density'). */
    quantity?: VolumeMapQuantity | number;
    /** Pixels along the longer side (default 256). */
    width?: number;
    /** Material (measure options) of the densities. */
    material?: VolumeMapMeasureOptions;
}

/** Options of VolumeMap.textureSlicePng. */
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

/** A volumetric map of a solid (smap.VolumeMap, of smap_volmap); call dispose() when done. */
export declare class VolumeMap extends Handle {
    /** Builds the map from the closed boundary smap.Mesh of a solid and factorizes its system once. */
    static create(boundary: Mesh, options?: VolumeMapOptions, onProgress?: ProgressCallback): VolumeMap;
    /** The same with given source points (3 numbers each), all outside the solid. */
    static createWithSources(boundary: Mesh, sources: ArrayLike<number>, options?: VolumeMapOptions,
        onProgress?: ProgressCallback): VolumeMap;
    /** Sizes, rank, conditioning and timings of the map. */
    info(): VolumeMapInfo;
    /** The identity map's fit at construction. */
    fit(): VolumeMapFit;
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
    evaluate(points: ArrayLike<number>, options: VolumeMapEvaluateOptions & { jacobians: true }):
        VolumeMapEvaluation & { jacobians: Float64Array<ArrayBuffer> };
    /** Values of the last map at points, 3 numbers each; jacobians is null unless asked for. */
    evaluate(points: ArrayLike<number>, options?: VolumeMapEvaluateOptions): VolumeMapEvaluation;
    /** C-Error, energies, fold-overs of the last map. */
    measure(options?: VolumeMapMeasureOptions): VolumeMapMeasures;
    /** Energies per frame; frames: all frames' target positions one after another (3 per vertex per frame). */
    sequenceEnergies(frames: ArrayLike<number>, frameCount: number, options?: VolumeMapMeasureOptions,
        onProgress?: ProgressCallback): SequenceEnergies;
    /** PNG bytes of a cross-section x_axis = coordinate, `width` pixels along its longer side. */
    slicePng(options?: SlicePngOptions): Uint8Array<ArrayBuffer>;
    /** PNG of the solid texture synthesized from a textured smap.Mesh with the boundary's vertices. */
    textureSlicePng(textured: Mesh, options?: TextureSlicePngOptions): Uint8Array<ArrayBuffer>;
    /** Binary PLY of the grid samples with harmonic, deformation, jacobian and strain fields. */
    samplesPly(options?: VolumeMapMeasureOptions): Uint8Array<ArrayBuffer>;
    /** A scalar grid on M2 (values[i + nx * (j + ny * k)]) sampled at the images of points. */
    transferGrid(points: ArrayLike<number>, gridValues: ArrayLike<number>, dims: Vec3, origin: Vec3,
        spacing: Vec3): Float64Array<ArrayBuffer>;
}
