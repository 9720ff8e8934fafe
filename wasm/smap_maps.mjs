// Surface maps and transfer (src/surfacemap, src/apps; smap.h section "Surface maps"):
// smap.SurfaceMap.
//
//   const map = smap.SurfaceMap.create(source, target, { landmarks: [[0, 12], ...] }, (f) => false);
//   try { const textured = map.transferTexture(); ... } finally { map.dispose(); }
//
// Points on a mesh are { triangles: Int32Array, barycentric: Float64Array (3 per point) }.
// Meshes returned (transferTexture, bakeTexture, source, target) are new smap.Mesh objects the
// caller disposes.
import { methodOption } from './smap_conformal.mjs';
import { enums } from './smap_constants.mjs';
import { guideFields } from './smap_pants.mjs';
import { enumValue, Handle, invalidArgument, polylineArrays, RUNTIME } from './smap_runtime.mjs';

function landmarkPairs(pairs) {
    const flat = (pairs ?? []).flat();
    if (flat.length % 2 !== 0) throw invalidArgument('landmarks must be [source_vertex, target_vertex] pairs');
    return flat;
}

// Curves as the C ABI takes them: all points one after another, each curve's length, and the
// edge ends and parameters when some point lies inside an edge.
function curveArrays(f, curves, what) {
    const list = Array.from(curves ?? [], (curve) => polylineArrays(curve, what));
    const join = (Ctor, key) => {
        const all = new Ctor(list.reduce((n, c) => n + c[key].length, 0));
        let at = 0;
        for (const c of list) {
            all.set(c[key], at);
            at += c[key].length;
        }
        return all;
    };
    const vertices = join(Int32Array, 'a');
    const onEdges = list.some((c) => c.b.some((end) => end >= 0));
    return {
        vertices: vertices.length ? f.inI32(vertices) : 0,
        lengths: list.length ? f.inArray(Uint32Array, list.map((c) => c.a.length)) : 0,
        count: list.length,
        edgeEnds: onEdges ? f.inI32(join(Int32Array, 'b')) : 0,
        edgeT: onEdges ? f.inF64(join(Float64Array, 't')) : 0,
    };
}

// Builds the map with fnName(source, target, options, progress, user, out).
function createMap(Class, fnName, source, target, values, landmarks, onProgress, pairing = [], curves = {},
                   surgery = [], guides = {}) {
    const rt = Class[RUNTIME];
    return rt.create('SurfaceMap', (f, out) => {
        const s = curveArrays(f, curves.source, 'sourceCurves'), t = curveArrays(f, curves.target, 'targetCurves');
        const curvePairing = Array.from(curves.pairing ?? [], Number);
        const options = f.inOptions('smap_map_options', {
            ...values, landmarks: landmarks.length ? f.inI32(landmarks) : 0, landmarkCount: landmarks.length / 2,
            pairing: pairing.length ? f.inI32(pairing) : 0, pairingCount: pairing.length,
            sourceCurves: s.vertices, sourceCurveLengths: s.lengths, sourceCurveCount: s.count,
            targetCurves: t.vertices, targetCurveLengths: t.lengths, targetCurveCount: t.count,
            sourceCurveEdgeEnds: s.edgeEnds, sourceCurveEdgeT: s.edgeT, targetCurveEdgeEnds: t.edgeEnds,
            targetCurveEdgeT: t.edgeT,
            curvePairing: curvePairing.length ? f.inI32(curvePairing) : 0,
            surgery: surgery.length ? f.inI32(surgery) : 0, surgeryCount: surgery.length / 2,
            sourceDecomposition: guides.source?.length
                ? f.inOptions('smap_decomposition_options', guideFields(f, guides.source)) : 0,
            targetDecomposition: guides.target?.length
                ? f.inOptions('smap_decomposition_options', guideFields(f, guides.target)) : 0,
        });
        rt.call(fnName, source.handle, target.handle, options, f.progress(onProgress), 0, out);
    });
}

export class SurfaceMap extends Handle {
    static destroyFunction = 'smap_map_destroy';

    // Two closed meshes (smap.Mesh) of the same genus; the library chooses the construction
    // (genus 0: sphere maps, genus 1: flat tori, genus >= 2: the hyperbolic harmonic map;
    // report().construction says which).
    // options: method 'auto' (default) | 'sphere' | 'flat-torus' | 'hyperbolic' | 'curves' | 'pants', landmarks
    // [[s, t], ...], sphereMethod 'auto' (default) | 'fast' | 'heat-flow' | 'punctured',
    // sphereTolerance, sphereMaxIterations (genus 0), relaxationTolerance,
    // relaxationMaxIterations, initialMap 'auto' | 'closest-point' | 'polygon', handleShift,
    // pairing [2, -1] (per source handle its signed, 1-based target handle; genus >= 2),
    // sourceCurves and targetCurves [[v0, v1, ...], ...] (closed vertex cycles, or polylines of
    // { vertex } and { edge: [a, b], t } points along which the surfaces are split first: the
    // piecewise map by feature curves, genus 0) and curvePairing [1, 0] (per source curve its target curve;
    // default: by their signatures), surgery [[p, q], ...] (pairs of source vertices, each standing
    // for a target handle a genus-0 source lacks: the pants map, whose source is then the source
    // without the points' one-rings), pantsRelaxationIterations (the pants map's relaxation: 0 =
    // the library's number of steps, -1 = none), sourceGuides and targetGuides (guiding curves of
    // the pants map's two decompositions, as Decomposition.create takes them). onProgress(fraction)
    // may return true to cancel.
    static create(source, target, options = {}, onProgress) {
        const landmarks = landmarkPairs(options.landmarks);
        const values = {
            sphereMethod: methodOption('SPHERE', options.sphereMethod, 'sphere method'),
            sphereTolerance: options.sphereTolerance, sphereMaxIterations: options.sphereMaxIterations,
            method: options.method === undefined ? undefined
                : enumValue('SMAP_MAP_', options.method, 'map method', enums.smap_map_method),
            relaxationTolerance: options.relaxationTolerance,
            relaxationMaxIterations: options.relaxationMaxIterations,
            initialMap: options.initialMap === undefined ? undefined
                : enumValue('SMAP_INITIAL_', options.initialMap, 'initial map', enums.smap_initial_map),
            handleShift: options.handleShift,
            pantsRelaxationIterations: options.pantsRelaxationIterations,
        };
        const pairing = Array.from(options.pairing ?? [], Number);
        const curves = { source: options.sourceCurves, target: options.targetCurves, pairing: options.curvePairing };
        const surgery = (options.surgery ?? []).flat().map(Number);
        if (surgery.length % 2 !== 0) throw invalidArgument('surgery must be [p, q] pairs of source vertices');
        return createMap(this, 'smap_map_create', source, target, values, landmarks, onProgress, pairing, curves,
                         surgery, { source: options.sourceGuides, target: options.targetGuides });
    }

    #count(fn) { return this[RUNTIME].count(fn, this.handle); }
    get sourceVertexCount() { return this.#count('smap_map_source_vertex_count'); }
    get targetVertexCount() { return this.#count('smap_map_target_vertex_count'); }
    get sourceTriangleCount() { return this.#count('smap_map_source_triangle_count'); }
    get targetTriangleCount() { return this.#count('smap_map_target_triangle_count'); }

    // A new object of class className from fn(this, ...args, out).
    #create(className, fn, ...args) {
        const rt = this[RUNTIME];
        return rt.create(className, (f, out) => rt.call(fn, this.handle, ...args, out));
    }
    invert() { return this.#create('SurfaceMap', 'smap_map_invert'); }
    // second after this.
    compose(second) { return this.#create('SurfaceMap', 'smap_map_compose', second.handle); }
    source() { return this.#create('Mesh', 'smap_map_source'); }
    target() { return this.#create('Mesh', 'smap_map_target'); }

    #points(fn, n) {
        const rt = this[RUNTIME];
        return rt.frame((f) => {
            const triangles = f.alloc(4 * n), bary = f.alloc(24 * n);
            rt.call(fn, this.handle, triangles, n, bary, 3 * n);
            return { triangles: rt.read(Int32Array, triangles, n), barycentric: rt.read(Float64Array, bary, 3 * n) };
        });
    }
    // Per source vertex, its image on the target.
    forward() { return this.#points('smap_map_copy_forward', this.sourceVertexCount); }
    // Per target vertex, its preimage on the source.
    inverse() { return this.#points('smap_map_copy_inverse', this.targetVertexCount); }

    // n numbers of Ctor that fn(this, ...args, dst, n) writes.
    #output(Ctor, n, fn, ...args) {
        const rt = this[RUNTIME];
        return rt.output(Ctor, n, (f, dst) => rt.call(fn, this.handle, ...args, dst, n));
    }
    imagePositions() { return this.#output(Float64Array, 3 * this.sourceVertexCount, 'smap_map_copy_image_positions'); }

    #evaluate(fn, points) {
        const rt = this[RUNTIME];
        const n = points.triangles.length;
        return rt.frame((f) => {
            const t = f.alloc(4 * n), b = f.alloc(24 * n);
            rt.call(fn, this.handle, f.inI32(points.triangles), f.inF64(points.barycentric), n, t, b);
            return { triangles: rt.read(Int32Array, t, n), barycentric: rt.read(Float64Array, b, 3 * n) };
        });
    }
    evaluate(points) { return this.#evaluate('smap_map_evaluate', points); }
    evaluateInverse(points) { return this.#evaluate('smap_map_evaluate_inverse', points); }

    quality() {
        const rt = this[RUNTIME];
        const q = rt.structResult('smap_map_quality_info', (f, out) => rt.call('smap_map_quality', this.handle, out));
        return { ...q, bijective: q.bijective !== 0 };
    }
    // D' per source triangle (ofTarget false) or, of the inverse map, per target triangle.
    triangleDilatation(ofTarget = false) {
        const n = ofTarget ? this.targetTriangleCount : this.sourceTriangleCount;
        return this.#output(Float64Array, n, 'smap_map_triangle_dilatation', ofTarget ? 1 : 0);
    }

    #json(fn) {
        const rt = this[RUNTIME];
        return JSON.parse(rt.frame((f) => {
            const out = f.outPtr();
            rt.call(fn, this.handle, out);
            return rt.readString(f.readOut('ptr', out));
        }));
    }
    // The source's connectivity at the images, edges split where the image strays from the target
    // by more than tolerance of its diagonal (5.6.5). Returns { mesh (an smap.Mesh to dispose),
    // info: { addedVertices, rounds, initialDeviation, finalDeviation, reached } }.
    refinedImage({ tolerance = 1e-3, maxRounds = 10, maxGrowth = 1.0 } = {}) {
        const rt = this[RUNTIME];
        let mesh = null;
        const info = rt.structResult('smap_refined_image_info', (f, out) => {
            mesh = rt.create('Mesh', (g, meshOut) => rt.call('smap_map_refined_image', this.handle, tolerance, maxRounds,
                maxGrowth, meshOut, out));
        });
        return { mesh, info: { ...info, reached: info.reached !== 0 } };
    }

    // Genus >= 2 (empty otherwise): 4 numbers per record, row 0 the initial map: harmonic energy,
    // mean and max D', accepted step.
    history() {
        const rt = this[RUNTIME];
        const n = 4 * rt.count('smap_map_history_count', this.handle);
        if (n === 0) return new Float64Array(0);
        return rt.output(Float64Array, n, (f, dst) => rt.call('smap_map_copy_history', this.handle, dst, n));
    }
    // Genus >= 2 (empty otherwise): the homology basis loops the pairing refers to, handles then
    // tunnels, each a closed vertex path (first vertex repeated) of the source or the target.
    loops(ofTarget = false) {
        const rt = this[RUNTIME];
        const which = ofTarget ? 1 : 0;
        const size = (fn, ...args) => rt.frame((f) => {
            const out = f.outSize();
            rt.call(fn, this.handle, which, ...args, out);
            return f.readOut('size', out);
        });
        const loops = [];
        for (let i = 0, count = size('smap_map_loop_count'); i < count; ++i) {
            const n = size('smap_map_loop_length', i);
            loops.push(rt.output(Int32Array, n, (f, dst) => rt.call('smap_map_copy_loop', this.handle, which, i, dst, n)));
        }
        return loops;
    }

    // Maps by pants: per triangle of the source or the target, its pants (the target's numbering
    // on both; -1 - k in marker k's cap).
    facePants(ofTarget = false) {
        const n = ofTarget ? this.targetTriangleCount : this.sourceTriangleCount;
        return this[RUNTIME].output(Int32Array, n, (f, dst) =>
            this[RUNTIME].call('smap_map_copy_face_pants', this.handle, ofTarget ? 1 : 0, dst, n));
    }

    // The MAP.json document and the report, parsed.
    tables() { return this.#json('smap_map_tables_json'); }
    report() { return this.#json('smap_map_report_json'); }

    transferTexture() { return this.#create('Mesh', 'smap_map_transfer_texture'); }
    bakeTexture(size, onProgress) {
        const rt = this[RUNTIME];
        return rt.create('Mesh', (f, out) =>
            rt.call('smap_map_bake_texture', this.handle, size, f.progress(onProgress), 0, out));
    }

    // values: source vertex count * dimension numbers; returns target vertex count * dimension.
    transferVertexValues(values, dimension = 1) {
        const rt = this[RUNTIME];
        const n = this.targetVertexCount * dimension;
        return rt.output(Float64Array, n, (f, dst) => rt.call('smap_map_transfer_vertex_values', this.handle,
            f.inF64(values), values.length / dimension, dimension, dst, n));
    }
    #labels(fn, labels, n) {
        const rt = this[RUNTIME];
        return rt.output(Int32Array, n, (f, dst) => rt.call(fn, this.handle, f.inI32(labels), labels.length, dst, n));
    }
    transferVertexLabels(labels) { return this.#labels('smap_map_transfer_vertex_labels', labels, this.targetVertexCount); }
    transferTriangleLabels(labels) {
        return this.#labels('smap_map_transfer_triangle_labels', labels, this.targetTriangleCount);
    }

    morphPositions(t) { return this.#output(Float64Array, 3 * this.sourceVertexCount, 'smap_map_morph_positions', t); }
    morphGlb() {
        const rt = this[RUNTIME];
        return rt.sized((f, dst, capacity, size) => rt.call('smap_map_morph_glb', this.handle, dst, capacity, size));
    }
}
