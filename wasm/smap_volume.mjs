// Volumetric maps (src/volume; smap.h section "Volumetric maps"): smap.VolumeMap.
//
//   const map = smap.VolumeMap.create(boundary, { offsetRatio: 0.1 }, (fraction) => false);
//   try {
//       map.solve(targetPositions);                     // Float64Array, 3 per boundary vertex
//       const { values, jacobians } = map.evaluate(points, { jacobians: true });
//       const png = map.slicePng({ axis: 2, quantity: 'harmonic_density' });
//   } finally { map.dispose(); }
//
// A boundary condition costs one multiplication with the factorization computed by create(), so
// solve() can be called for every frame of a sequence. Options and results use the C field
// names in camelCase; quantities are 'harmonic_density', 'elastic_density',
// 'jacobian_determinant', 'strain_norm', 'displacement' (or SMAP_VOLMAP_* numbers).
import { enums } from './smap_constants.mjs';
import { enumValue, Handle, RUNTIME } from './smap_runtime.mjs';

const optionalEnum = (value, what, values) =>
    (value === undefined ? undefined : enumValue('SMAP_VOLMAP_', value, what, values));

function volumeOptions(f, options = {}) {
    return f.inOptions('smap_volmap_options', {
        ...options,
        placement: optionalEnum(options.placement, 'placement', enums.smap_volmap_placement),
        method: optionalEnum(options.method, 'method', enums.smap_volmap_method),
        allowRankDeficient: options.allowRankDeficient === undefined ? undefined : (options.allowRankDeficient ? 1 : 0),
    });
}

// The material of the measures, or NULL for the library's.
const measureOptions = (f, options) => (options ? f.inOptions('smap_volmap_measure_options', options) : 0);

export class VolumeMap extends Handle {
    static destroyFunction = 'smap_volmap_destroy';

    // boundary: a closed smap.Mesh (the solid's surface). options: { placement:
    // 'offset_surface' | 'bounding_sphere', offsetRatio, sphereRadiusRatio, sourceRatio,
    // collocationRatio, sourceCount, collocationCount, method: 'regularized_qr' (default) |
    // 'qr' | 'complete_orthogonal' | 'truncated_svd', rankTolerance (for 'regularized_qr' the
    // relative Tikhonov parameter), allowRankDeficient, threads, seed }.
    static create(boundary, options = {}, onProgress) {
        const rt = this[RUNTIME];
        return rt.create('VolumeMap', (f, out) => rt.call('smap_volmap_create', boundary.handle,
            volumeOptions(f, options), f.progress(onProgress), 0, out));
    }

    // The same with given source points (3 numbers each), all outside the solid.
    static createWithSources(boundary, sources, options = {}, onProgress) {
        const rt = this[RUNTIME];
        return rt.create('VolumeMap', (f, out) => rt.call('smap_volmap_create_with_sources', boundary.handle,
            f.inF64(sources), sources.length / 3, volumeOptions(f, options), f.progress(onProgress), 0, out));
    }

    #readStruct(cName, fn) {
        const rt = this[RUNTIME];
        return rt.structResult(cName, (f, out) => rt.call(fn, this.handle, out));
    }

    info() {
        const i = this.#readStruct('smap_volmap_info', 'smap_volmap_get_info');
        return { ...i, conditionIsEstimate: i.conditionIsEstimate !== 0 };
    }

    // The identity map's fit at construction: { effectiveRank, regularization,
    // collocationError, heldOutError, heldOutTolerance } (errors relative to the model size).
    fit() { return this.#readStruct('smap_volmap_fit', 'smap_volmap_get_fit'); }

    #points(fn, count) {
        const rt = this[RUNTIME];
        return rt.output(Float64Array, 3 * count, (f, dst, n) => rt.call(fn, this.handle, dst, n));
    }
    sources() { return this.#points('smap_volmap_copy_sources', this.info().sourceCount); }
    collocationPoints() { return this.#points('smap_volmap_copy_collocation_points', this.info().collocationCount); }

    // Target positions of the boundary vertices (3 per vertex).
    solve(targets) {
        const rt = this[RUNTIME];
        rt.frame((f) => rt.call('smap_volmap_solve', this.handle, f.inF64(targets), targets.length));
    }
    // A target smap.Mesh with the boundary's connectivity.
    solveMesh(target) { this[RUNTIME].call('smap_volmap_solve_mesh', this.handle, target.handle); }
    // A SurfaceMap whose source is the boundary: vertices go to their images.
    solveSurfaceMap(surfaceMap) { this[RUNTIME].call('smap_volmap_solve_surface_map', this.handle, surfaceMap.handle); }
    // Any per-vertex values, `dimension` per vertex (texture coordinates: 2).
    solveValues(values, dimension) {
        const rt = this[RUNTIME];
        rt.frame((f) => rt.call('smap_volmap_solve_values', this.handle, f.inF64(values),
            values.length / dimension, dimension));
    }

    // points: 3 numbers each. Returns { values (dimension per point), jacobians (3 * dimension
    // per point, row-major d f_c / d x_j) or null }.
    evaluate(points, { jacobians = false } = {}) {
        const rt = this[RUNTIME];
        const n = points.length / 3;
        const k = this.info().dimension;
        return rt.frame((f) => {
            const values = f.alloc(Math.max(1, n * k) * 8);
            const jac = jacobians ? f.alloc(Math.max(1, 3 * n * k) * 8) : 0;
            rt.call('smap_volmap_evaluate', this.handle, f.inF64(points), n, values, n * k, jac, jacobians ? 3 * n * k : 0);
            return {
                values: rt.read(Float64Array, values, n * k),
                jacobians: jacobians ? rt.read(Float64Array, jac, 3 * n * k) : null,
            };
        });
    }

    // { gridResolution, lambda, mu } -> C-Error, energies, fold-overs of the last map.
    measure(options) {
        const rt = this[RUNTIME];
        return rt.structResult('smap_volmap_measures', (f, out) =>
            rt.call('smap_volmap_measure', this.handle, measureOptions(f, options), out));
    }

    // frames: all frames' target positions one after another (3 per vertex per frame).
    sequenceEnergies(frames, frameCount, options, onProgress) {
        const rt = this[RUNTIME];
        return rt.frame((f) => {
            const deformation = f.alloc(Math.max(1, frameCount) * 8);
            const harmonic = f.alloc(Math.max(1, frameCount) * 8);
            rt.call('smap_volmap_sequence_energies', this.handle, f.inF64(frames), frames.length, frameCount,
                measureOptions(f, options), f.progress(onProgress), 0, deformation, harmonic, frameCount);
            return {
                deformation: rt.read(Float64Array, deformation, frameCount),
                normalizedHarmonic: rt.read(Float64Array, harmonic, frameCount),
            };
        });
    }

    // PNG bytes of a cross-section x_axis = coordinate, `width` pixels along its longer side.
    slicePng({ axis = 2, coordinate = 0, quantity = 'harmonic_density', width = 256, material } = {}) {
        const rt = this[RUNTIME];
        const q = enumValue('SMAP_VOLMAP_', quantity, 'quantity', enums.smap_volmap_quantity);
        return rt.sized((f, dst, capacity, size) => rt.call('smap_volmap_slice_png', this.handle, axis, coordinate, q,
            width, measureOptions(f, material), dst, capacity, size));
    }
    // PNG of the solid texture synthesized from a textured smap.Mesh with the boundary's vertices.
    textureSlicePng(textured, { axis = 2, coordinate = 0, width = 256 } = {}) {
        const rt = this[RUNTIME];
        return rt.sized((f, dst, capacity, size) => rt.call('smap_volmap_texture_slice_png', this.handle,
            textured.handle, axis, coordinate, width, dst, capacity, size));
    }
    // Binary PLY of the grid samples with harmonic, deformation, jacobian and strain fields.
    samplesPly(options) {
        const rt = this[RUNTIME];
        return rt.sized((f, dst, capacity, size) => rt.call('smap_volmap_samples_ply', this.handle,
            measureOptions(f, options), dst, capacity, size));
    }

    // A scalar field on M2 given on a grid (values[i + nx * (j + ny * k)]), sampled at the
    // images of `points`.
    transferGrid(points, gridValues, dims, origin, spacing) {
        const rt = this[RUNTIME];
        const n = points.length / 3;
        return rt.frame((f) => {
            const out = f.alloc(Math.max(1, n) * 8);
            rt.call('smap_volmap_transfer_grid', this.handle, f.inF64(points), n, f.inF64(gridValues),
                f.inI32(dims), f.inF64(origin), f.inF64(spacing), out, n);
            return rt.read(Float64Array, out, n);
        });
    }
}
