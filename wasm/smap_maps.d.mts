// TypeScript declarations of smap_maps.mjs: smap.SurfaceMap.
import type { SphereMethod } from './smap_conformal.mjs';
import type { Mesh } from './smap_mesh.mjs';
import type { DecompositionGuide } from './smap_pants.mjs';
import { Handle } from './smap_runtime.mjs';
import type { CurvePoint, ProgressCallback, Vec2 } from './smap_runtime.mjs';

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

/** The construction of SurfaceMap.create ('auto': by genus). */
export type MapMethod = 'auto' | 'sphere' | 'flat-torus' | 'hyperbolic' | 'curves' | 'pants';

/** Options of SurfaceMap.create. */
export interface MapOptions {
    /** The construction (default 'auto': sphere maps for genus 0, flat tori for genus 1, the
     * hyperbolic harmonic map for genus >= 2). */
    method?: MapMethod | number;
    /** Genus >= 2: the relaxation stops when its largest vertex move is below this fraction of
     * the mean image edge (default 0 = 1e-6). */
    relaxationTolerance?: number;
    /** Genus >= 2: iteration cap (default 0 = 200). */
    relaxationMaxIterations?: number;
    /** Genus >= 2: where the relaxation starts (default 'auto': closest points where they are
     * continuous, else the canonical 4g-gon). */
    initialMap?: 'auto' | 'closest-point' | 'polygon' | number;
    /** Genus >= 2, 4g-gon: source handle i onto target handle (i + shift) mod g (default -1:
     * the shift of least energy). */
    handleShift?: number;
    /** Genus >= 2: the homotopy class, per source handle its target handle (1-based, negative when
     * the handle and its tunnel are reversed), e.g. [2, -1]; the loops are loops()'s (default:
     * the closest points' class, else the handles paired by position). */
    pairing?: ArrayLike<number>;
    /** Feature curves, closed vertex cycles (first vertex not repeated) or polylines with points
     * on edges (the surfaces are split along them first; the map is between the split surfaces),
     * on the source and on the target: the piecewise map by curves (genus 0; patches between the
     * curves onto the disk or the flat cylinder, continuous across every curve). */
    sourceCurves?: ArrayLike<ArrayLike<CurvePoint>>;
    targetCurves?: ArrayLike<ArrayLike<CurvePoint>>;
    /** Per source curve its target curve (0-based; default: paired by their signatures). */
    curvePairing?: ArrayLike<number>;
    /** Surgery points: pairs [[p, q], ...] of source vertices, each standing for a target handle
     * the genus-0 source lacks (the pants map, whose source is then the source without the
     * points' one-rings; their two holes go onto the two sides of the handle cycle). */
    surgery?: ArrayLike<readonly [number, number]>;
    /** The pants map: each source hexagon relaxed, its boundary fixed, to lower the conformal
     * distortion, at most this many steps (default 0 = the library's number; -1 = none). The
     * report's relaxation gives the mean D' before and after. */
    pantsRelaxationIterations?: number;
    /** The pants map: guiding curves of the source's and the target's decompositions (as
     * Decomposition.create's guides), soft constraints on where corresponding cycles run. */
    sourceGuides?: ArrayLike<DecompositionGuide>;
    targetGuides?: ArrayLike<DecompositionGuide>;
    /** Landmark pairs [[s, t], ...]. Genus 0: they land exactly on their partners (none: default
     * alignment); genus 1: they fix only the map's translation. */
    landmarks?: LandmarkPairs;
    /** The conformal sphere maps the construction uses (default 'auto'). */
    sphereMethod?: SphereMethod | number;
    /** Stopping tolerance of iterative sphere maps (default 0 = the library's). */
    sphereTolerance?: number;
    /** Iteration cap of iterative sphere maps (default 0 = the library's). */
    sphereMaxIterations?: number;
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

/** A map between two surfaces (smap.SurfaceMap, of smap_map); call dispose() when done. */
export declare class SurfaceMap extends Handle {
    /** Map between two closed meshes of the same genus; the library chooses the construction
     * (genus 0: sphere maps, genus 1: flat tori; report().construction says which). */
    static create(source: Mesh, target: Mesh, options?: MapOptions, onProgress?: ProgressCallback): SurfaceMap;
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
    /** The source's connectivity at the images, edges split where the image strays from the
     * target by more than tolerance (default 1e-3) of its diagonal (5.6.5); the mesh is the
     * caller's to dispose. */
    refinedImage(options?: { tolerance?: number; maxRounds?: number; maxGrowth?: number }): {
        mesh: Mesh;
        info: { addedVertices: number; rounds: number; initialDeviation: number; finalDeviation: number; reached: boolean };
    };
    /** Genus >= 2 (empty otherwise): 4 numbers per relaxation record, the first the initial map:
     * harmonic energy, mean D', max D', accepted step. */
    history(): Float64Array<ArrayBuffer>;
    /** Genus >= 2 (empty otherwise): the homology basis loops the pairing refers to (handles, then
     * tunnels), closed vertex paths of the source or (ofTarget) the target. */
    loops(ofTarget?: boolean): Int32Array<ArrayBuffer>[];
    /** Maps by pants: per triangle of the source or (ofTarget) the target, the pants it lies in,
     * numbered as the target's decomposition on both (corresponding pants share an index), or
     * -1 - k in marker k's cap. Throws for maps made otherwise. */
    facePants(ofTarget?: boolean): Int32Array<ArrayBuffer>;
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
}
