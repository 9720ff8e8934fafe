// TypeScript declarations of smap_uniformization.mjs: smap.Layout and smap.uniformizationMetric.
import type { Mesh } from './smap_mesh.mjs';
import { Handle } from './smap_runtime.mjs';
import type { ProgressCallback, Vec3 } from './smap_runtime.mjs';

/** Options of the uniformization (smap_uniformization_options; unset fields keep the C defaults). */
export interface UniformizationOptions {
    /** 'newton' (default) or 'gradient_flow' (or its SMAP_METRIC_* number). */
    solver?: 'newton' | 'gradient_flow' | number;
    /** Max |K_i| in radians (C default 1e-10). */
    tolerance?: number;
    /** Newton steps, or gradient steps (C default 100). */
    maxIterations?: number;
    /** Gradient flow time step (C default 0.1). */
    gradientStep?: number;
    /** Base point of the loops (default -1: automatic). */
    baseVertex?: number;
    /** Layout.uniformize: lay out an unconverged metric anyway. */
    acceptUnconverged?: boolean;
    /** The triangulation the metric is solved on: 'auto' (default), 'never' or 'always' flipped. */
    flips?: 'auto' | 'never' | 'always' | number;
    /** Layout.uniformize: edge-split rounds where the metric cannot straighten a mesh edge (C default 0). */
    maxRefinements?: number;
}

/** What a uniformization found (smap_uniformization_info). */
export interface UniformizationInfo {
    /** Genus of the surface. */
    genus: number;
    /** Number of boundary loops. */
    boundaryLoops: number;
    /** 'flat' (genus 1, chi = 0) or 'hyperbolic'. */
    geometry: 'flat' | 'hyperbolic' | number;
    /** Solver iterations. */
    iterations: number;
    /** Whether every angle sum was reached within the tolerance. */
    converged: boolean;
    /** max |K_i| reached, radians. */
    residual: number;
    /** Faces violating the triangle inequality (0 when converged). */
    degenerateFaces: number;
    /** Flips between the mesh's triangulation and the Delaunay one used (0: none). */
    flips: number;
    /** Mesh edges with no straight realization in the metric (0 when converged). */
    inexactEdges: number;
    /** Layout.uniformize: edges split for that reason. */
    refinedEdges: number;
    /** Area of the metric: preserved (flat), 4 pi (g - 1) (hyperbolic). */
    totalArea: number;
    /** Seconds taken. */
    seconds: number;
    /** Vertices of the layout's surface. */
    vertexCount: number;
    /** Faces of the layout's surface. */
    faceCount: number;
    /** Sides of the polygon, 4g (0 from uniformizationMetric). */
    sideCount: number;
    /** max over sides of |T_s(partner vertex) - vertex|. */
    maxGluingError: number;
    /** |product of the T_s around the base point - identity|. */
    relationError: number;
    /** max |layout edge length - metric length|. */
    edgeLengthError: number;
}

/** The result of uniformizationMetric. */
export interface UniformizationMetricResult {
    /** Per vertex the log scale factor. */
    u: Float64Array<ArrayBuffer>;
    /** Per face corner k the metric length of the edge from corner k to k + 1. */
    lengths: Float64Array<ArrayBuffer>;
    /** What the solver found. */
    info: UniformizationInfo;
}

/** The polygon sides of a layout. */
export interface LayoutSides {
    /** Per side the polygon corner where it starts, 2 numbers. */
    corners: Float64Array<ArrayBuffer>;
    /** Per side the side glued to it. */
    partners: Int32Array<ArrayBuffer>;
    /** Per side its deck transformation, 8 numbers (re a, im a, re b, im b, re c, im c, re d, im d). */
    deck: Float64Array<ArrayBuffer>;
}

/** A surface cut into a 4g-gon and laid out in the plane or the Poincare disk (smap.Layout); call dispose() when done. */
export declare class Layout extends Handle {
    /** Metric, cut and layout of a closed mesh of genus >= 1. */
    static uniformize(mesh: Mesh, options?: UniformizationOptions, onProgress?: ProgressCallback): Layout;
    /** Geometry, convergence, sizes and gluing errors. */
    info(): UniformizationInfo;
    /** The surface the layout refers to: the input's vertices and faces first. */
    surface(): { positions: Float64Array<ArrayBuffer>; triangles: Uint32Array<ArrayBuffer> };
    /** Per surface vertex u, per face corner the metric length. */
    metric(): { u: Float64Array<ArrayBuffer>; lengths: Float64Array<ArrayBuffer> };
    /** Per face corner the layout position, 2 numbers (cut edges are seams). */
    cornerPositions(): Float64Array<ArrayBuffer>;
    /** The polygon's sides, their partners and deck transformations. */
    sides(): LayoutSides;
    /** Per face corner k: the polygon side the edge from corner k to k + 1 lies on, or -1. */
    edgeSides(): Int32Array<ArrayBuffer>;
    /** The layout position [x, y] of barycentric coordinates w in face. */
    locate(face: number, w: Vec3): Float64Array<ArrayBuffer>;
}

/** The uniformization functions on the smap instance. */
export interface UniformizationApi {
    /** The metric of the mesh itself, no cut (also surfaces with boundary of Euler characteristic <= 0). */
    uniformizationMetric(mesh: Mesh, options?: UniformizationOptions, onProgress?: ProgressCallback):
        UniformizationMetricResult;
}
