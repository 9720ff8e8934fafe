// Uniformization of surfaces of genus >= 1 (src/uniformization; smap.h section
// "Uniformization"): smap.uniformizationMetric (the metric of the mesh itself) and smap.Layout
// (metric, cut to a 4g-gon and its layout in the plane or the Poincare disk).
//
//   const layout = smap.Layout.uniformize(torus);
//   try {
//       const { geometry, sideCount } = layout.info();  // 'flat', 4
//       const uv = layout.cornerPositions();            // 2 numbers per face corner
//   } finally { layout.dispose(); }
//
// options: { solver: 'newton' | 'gradient_flow', tolerance, maxIterations, gradientStep,
// baseVertex, acceptUnconverged, flips: 'auto' | 'never' | 'always', maxRefinements }; what is
// not given keeps the library's defaults. Deck transformations are Moebius maps, 8 numbers each
// (re a, im a, re b, im b, re c, im c, re d, im d), T_s taking the partner side of s onto s.
import { enums } from './smap_constants.mjs';
import { enumName, enumValue, Handle, RUNTIME } from './smap_runtime.mjs';
import { headerStruct } from './smap_structs.mjs';

function uniformizationOptions(f, options = {}) {
    const flag = (value) => (value === undefined ? undefined : (value ? 1 : 0));
    return f.inOptions('smap_uniformization_options', {
        ...options,
        solver: options.solver === undefined ? undefined
            : enumValue('SMAP_METRIC_', options.solver, 'metric solver', enums.smap_metric_solver),
        flips: options.flips === undefined ? undefined
            : enumValue('SMAP_FLIPS_', options.flips, 'flip policy', enums.smap_flip_policy),
        acceptUnconverged: flag(options.acceptUnconverged),
    });
}

function uniformizationInfo(raw) {
    return {
        ...raw, geometry: enumName('SMAP_GEOMETRY_', raw.geometry, enums.smap_geometry), converged: raw.converged !== 0,
    };
}

export class Layout extends Handle {
    static destroyFunction = 'smap_layout_destroy';

    // A closed mesh of genus >= 1: metric, cut and layout (smap_uniformize). Unconverged:
    // SMAP_ERROR_NOT_CONVERGED, unless options.acceptUnconverged.
    static uniformize(mesh, options, onProgress) {
        const rt = this[RUNTIME];
        return rt.create('Layout', (f, out) => rt.call('smap_uniformize', mesh.handle, uniformizationOptions(f, options),
            f.progress(onProgress), 0, out));
    }

    // { genus, boundaryLoops, geometry: 'flat' | 'hyperbolic', iterations, converged, residual,
    // ..., vertexCount, faceCount, sideCount, maxGluingError, relationError, edgeLengthError }
    info() {
        const rt = this[RUNTIME];
        return uniformizationInfo(rt.structResult('smap_uniformization_info', (f, out) =>
            rt.call('smap_layout_info', this.handle, out)));
    }

    // The surface the layout refers to (the input's vertices and faces first, then those the
    // cut added): { positions (3 per vertex), triangles (3 per face) }.
    surface() {
        const rt = this[RUNTIME];
        const { vertexCount, faceCount } = this.info();
        return rt.frame((f) => {
            const positions = f.alloc(24 * vertexCount), faces = f.alloc(12 * faceCount);
            rt.call('smap_layout_copy_surface', this.handle, positions, 3 * vertexCount, faces, 3 * faceCount);
            return {
                positions: rt.read(Float64Array, positions, 3 * vertexCount),
                triangles: new Uint32Array(rt.read(Int32Array, faces, 3 * faceCount).buffer),
            };
        });
    }

    // { u: per surface vertex the log scale factor, lengths: per face corner k the metric length
    // of the edge from corner k to k + 1 }
    metric() {
        const rt = this[RUNTIME];
        const { vertexCount, faceCount } = this.info();
        return rt.frame((f) => {
            const u = f.alloc(8 * vertexCount), lengths = f.alloc(24 * faceCount);
            rt.call('smap_layout_copy_metric', this.handle, u, vertexCount, lengths, 3 * faceCount);
            return { u: rt.read(Float64Array, u, vertexCount), lengths: rt.read(Float64Array, lengths, 3 * faceCount) };
        });
    }

    // Per face corner the layout position, 2 numbers: cut edges are seams.
    cornerPositions() {
        const rt = this[RUNTIME];
        const n = 6 * this.info().faceCount;
        return rt.output(Float64Array, n, (f, dst) => rt.call('smap_layout_copy_corner_positions', this.handle, dst, n));
    }

    // Per polygon side: corners (where it starts, 2 numbers), partners, deck (8 numbers).
    sides() {
        const rt = this[RUNTIME];
        const n = this.info().sideCount;
        return rt.frame((f) => {
            const corners = f.alloc(16 * n), partners = f.alloc(4 * n), deck = f.alloc(64 * n);
            rt.call('smap_layout_copy_sides', this.handle, corners, 2 * n, partners, n, deck, 8 * n);
            return {
                corners: rt.read(Float64Array, corners, 2 * n), partners: rt.read(Int32Array, partners, n),
                deck: rt.read(Float64Array, deck, 8 * n),
            };
        });
    }

    // Per face corner k: the polygon side the edge from corner k to k + 1 lies on, or -1.
    edgeSides() {
        const rt = this[RUNTIME];
        const n = 3 * this.info().faceCount;
        return rt.output(Int32Array, n, (f, dst) => rt.call('smap_layout_copy_edge_sides', this.handle, dst, n));
    }

    // The layout position [x, y] of the point with barycentric coordinates w [3] in face `face`.
    locate(face, w) {
        const rt = this[RUNTIME];
        return rt.output(Float64Array, 2, (f, dst) => rt.call('smap_layout_locate', this.handle, face, f.inF64(w), dst));
    }
}

// The functions of smap the instance, on the runtime rt.
export function uniformizationApi(rt) {
    return {
        // The metric of the mesh itself, no cut (also surfaces with boundary of Euler
        // characteristic <= 0): { u (per vertex), lengths (3 per face), info }. Not converged:
        // SmapError SMAP_ERROR_NOT_CONVERGED with that best result as error.result.
        uniformizationMetric(mesh, options, onProgress) {
            const n = mesh.vertexCount, corners = 3 * mesh.triangleCount;
            const struct = headerStruct('smap_uniformization_info');
            return rt.frame((f) => {
                const u = f.alloc(8 * n), lengths = f.alloc(8 * corners), info = f.outStruct(struct);
                const read = () => ({
                    u: rt.read(Float64Array, u, n), lengths: rt.read(Float64Array, lengths, corners),
                    info: uniformizationInfo(rt.readStruct(struct, info)),
                });
                return rt.callKeepingBest(read, 'smap_uniformization_metric', mesh.handle,
                    uniformizationOptions(f, options), f.progress(onProgress), 0, u, n, lengths, corners, info);
            });
        },
    };
}
