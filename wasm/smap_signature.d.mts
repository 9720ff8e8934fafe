// TypeScript declarations of smap_signature.mjs: smap.Signature, signatureDistance, matchCurves,
// planeSection and shapeDistance.
import type { Mesh } from './smap_mesh.mjs';
import { Handle } from './smap_runtime.mjs';
import type { PolylinePoint, ProgressCallback } from './smap_runtime.mjs';

export interface SignatureOptions {
    /** N >= 8 samples of Psi (default 512). */
    samples?: number;
    /** Closed surface: the + side's marker vertex, off the curve (-1: chosen). */
    marker?: number;
    /** Closed surface: the vertex whose image goes on the positive x axis (-1: chosen). */
    directionVertex?: number;
    /** Open surface: the boundary vertex sent to the outer radius (-1: the lowest-numbered). */
    boundaryMarker?: number;
}

export interface SignatureInfo {
    sampleCount: number;
    /** 1: two disks; 0: annulus (+) and disk (-); -1: made from samples. */
    closedSurface: number;
    plusSideLeft: number;
    marker: number;
    minusMarker: number;
    boundaryMarker: number;
    /** Open surface: the annulus's outer radius R; else 0. */
    modulus: number;
    plusVertices: number;
    minusVertices: number;
}

export interface CurveAngles {
    plus: Float64Array<ArrayBuffer>;
    minus: Float64Array<ArrayBuffer>;
}

export declare class Signature extends Handle {
    static compute(mesh: Mesh, curve: ArrayLike<number>, options?: SignatureOptions,
        onProgress?: ProgressCallback): Signature;
    static computePolyline(mesh: Mesh, points: ArrayLike<PolylinePoint>, options?: SignatureOptions,
        onProgress?: ProgressCallback): Signature;
    static fromSamples(samples: ArrayLike<number>): Signature;
    info(): SignatureInfo;
    samples(): Float64Array<ArrayBuffer>;
    density(): Float64Array<ArrayBuffer>;
    curveAngles(): CurveAngles;
}

export interface SignatureDistanceOptions {
    starts?: number;
    maxIterations?: number;
    tolerance?: number;
    fitRotation?: number;
    symmetric?: number;
    /** 0 (smap.constants.SMAP_SIGNATURE_METRIC_L2, the default) or 1 (SMAP_SIGNATURE_METRIC_WEIL_PETERSSON). */
    metric?: number;
}

export interface SignatureFit {
    distance: number;
    centre: number[];
    rotation: number;
    domainShift: number;
    iterations: number;
    converged: number;
}

export interface CurveMatching {
    cost: Float64Array<ArrayBuffer>;
    assignment: Int32Array<ArrayBuffer>;
    totalCost: number;
}

export interface ShapeDistanceOptions {
    beta?: number;
    latitudes?: number;
    spreadRotations?: number;
    refined?: number;
    sphereMethod?: number;
    logConformalFactor?: number;
}

export interface ShapeDistanceReport {
    distance: number;
    energy: number;
    lambdaEnergy: number;
    curvatureEnergy: number;
    rotation: number[];
    converged: number;
}

/** A shape's conformal representation on the canonical domain of its genus, computed once. */
export declare class Representation extends Handle {
    static create(mesh: Mesh, options?: ShapeDistanceOptions, onProgress?: ProgressCallback): Representation;
    genus(): number;
    distance(other: Representation, options?: ShapeDistanceOptions): ShapeDistanceReport;
}

export interface SignatureApi {
    signatureDistance(first: Signature, second: Signature, options?: SignatureDistanceOptions): SignatureFit;
    matchCurves(a: Signature[], b: Signature[], options?: SignatureDistanceOptions): CurveMatching;
    /** The section by the plane through the centroid normal to principal axis 0, 1 or 2, as a simple closed vertex cycle. */
    planeSection(mesh: Mesh, axis: number): Int32Array<ArrayBuffer>;
    shapeDistance(first: Mesh, second: Mesh, options?: ShapeDistanceOptions,
        onProgress?: ProgressCallback): ShapeDistanceReport;
}
