// TypeScript declarations of smap_conformal.mjs: smap.diskMap, sphereMap, annulusMap, harmonicMap,
// imageDistortion.
import type { Mesh } from './smap_mesh.mjs';
import type { ProgressCallback, Vec2, Vec3 } from './smap_runtime.mjs';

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

/** Options of annulusMap. */
export interface AnnulusMapOptions {
    /** A vertex of the loop that goes to |z| = 1 (default -1: the shorter loop). */
    innerVertex?: number;
    /** Boundary vertex to the positive real axis (default -1: the outer loop's lowest index). */
    marker?: number;
    /** Return the surface the map is certified on (as for diskMap). */
    refined?: boolean;
}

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

/** A map with a refined form: with refined: true its result also has the surface it is certified on. */
export interface RefinableMap<Options, Result> {
    /** With refined: true, also the surface (a new smap.Mesh to dispose). */
    (mesh: Mesh, options: Options & { refined: true }, onProgress?: ProgressCallback): Result & RefinedSurface;
    /** Without refined, the per-vertex result only. */
    (mesh: Mesh, options?: Options & { refined?: false }, onProgress?: ProgressCallback): Result;
    /** Otherwise surface is present when options.refined is true. */
    (mesh: Mesh, options?: Options, onProgress?: ProgressCallback): Result & Partial<RefinedSurface>;
}

/** The conformal maps on the smap instance: smap.diskMap(mesh, options), ... */
export interface ConformalApi {
    /** Disk map of a topological disk: uv (2 per vertex) and the report; with refined: true also its surface. */
    diskMap: RefinableMap<DiskMapOptions, PlanarMapResult>;
    /** Conformal map of a closed genus-0 mesh onto the unit sphere: positions (3 per vertex) and the report. */
    sphereMap: RefinableMap<SphereMapOptions, SphereMapResult>;
    /** Conformal map of an annulus: uv (2 per vertex) and the report, with report.modulus = R. */
    annulusMap: RefinableMap<AnnulusMapOptions, PlanarMapResult>;
    /** Fixed-boundary harmonic map of a disk onto the unit circle or a convex polygon: uv (2 per vertex) and the report. */
    harmonicMap(mesh: Mesh, options?: HarmonicMapOptions,
        onProgress?: ProgressCallback): PlanarMapResult;
    /** Distortion of the map sending vertex i to image[dimension * i ...] (dimension 2 or 3). */
    imageDistortion(mesh: Mesh, image: ArrayLike<number>, dimension: 2 | 3): Distortion;
}
