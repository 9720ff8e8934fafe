// Curve signatures, curve matching and conformal shape comparison (src/signature; smap.h section
// "Curve signatures, curve matching and conformal shape comparison"):
//
//   const a = smap.Signature.compute(mesh, [v0, v1, ...]);   // a closed vertex cycle, not repeated
//   const p = smap.Signature.computePolyline(mesh, [{ vertex: 3 }, { edge: [4, 9], t: 0.25 }, ...]);
//   try {
//       const { sampleCount, closedSurface } = a.info();
//       const psi = a.samples();                               // Float64Array, Psi at 2 pi k / N
//       const { distance } = smap.signatureDistance(a, b);     // modulo the Moebius family
//   } finally { a.dispose(); }
//   const { cost, assignment } = smap.matchCurves([a1, a2], [b1, b2]);
//   const { distance } = smap.shapeDistance(meshA, meshB, { beta: 0 });
//   const waist = smap.planeSection(mesh, 0);                // a curve to start from
import { Handle, polylineArrays, RUNTIME } from './smap_runtime.mjs';

export class Signature extends Handle {
    static destroyFunction = 'smap_signature_destroy';

    // curve: vertex indices in order (consecutive ones joined by an edge, the first not repeated).
    // options: samples (default 512), marker, directionVertex, boundaryMarker (-1: chosen).
    static compute(mesh, curve, options = {}, onProgress) {
        const rt = this[RUNTIME];
        const vertices = Int32Array.from(curve, Number);
        return rt.create('Signature', (f, out) => {
            const o = f.inOptions('smap_signature_options', options);
            rt.call('smap_signature_compute', mesh.handle, f.inI32(vertices), vertices.length, o,
                f.progress(onProgress), 0, out);
        });
    }

    // points: a closed polyline, each point { vertex: v } or { edge: [a, b], t } (the point
    // (1 - t) a + t b, 0 < t < 1), consecutive points in a common face, the first not repeated
    // (the polyline form of CURVES.json). The mesh is split along it (not modified); info()'s
    // markers are its vertices and curveAngles() has one entry per point.
    static computePolyline(mesh, points, options = {}, onProgress) {
        const rt = this[RUNTIME];
        const { a, b, t } = polylineArrays(points);
        const n = a.length;
        return rt.create('Signature', (f, out) => {
            const o = f.inOptions('smap_signature_options', options);
            rt.call('smap_signature_create_polyline', mesh.handle, f.inI32(a), f.inI32(b), f.inF64(t), n, o,
                f.progress(onProgress), 0, out);
        });
    }

    // A signature from its samples (increasing, spanning less than 2 pi), e.g. read from SIG.json.
    static fromSamples(samples) {
        const rt = this[RUNTIME];
        const values = Float64Array.from(samples, Number);
        return rt.create('Signature', (f, out) =>
            rt.call('smap_signature_from_samples', f.inF64(values), values.length, out));
    }

    info() {
        const rt = this[RUNTIME];
        return rt.structResult('smap_signature_info', (f, out) => rt.call('smap_signature_get_info', this.handle, out));
    }

    #values(fn) {
        const rt = this[RUNTIME];
        const n = this.info().sampleCount;
        return rt.output(Float64Array, n, (f, dst) => rt.call(fn, this.handle, dst, n));
    }
    // Psi at the N angles 2 pi k / N, lifted to an increasing function.
    samples() { return this.#values('smap_signature_samples'); }
    // Psi', the fingerprint density.
    density() { return this.#values('smap_signature_density'); }

    // Per curve vertex or polyline point, in the curve's order: its angle on the + and on the
    // - circle ({ plus, minus }, Float64Arrays; empty for a signature from samples).
    curveAngles() {
        const rt = this[RUNTIME];
        return rt.frame((f) => {
            const count = f.out('size');
            rt.call('smap_signature_curve_point_count', this.handle, count);
            const n = f.readOut('size', count);
            const plus = f.alloc(8 * Math.max(n, 1)), minus = f.alloc(8 * Math.max(n, 1));
            rt.call('smap_signature_curve_angles', this.handle, plus, minus, n);
            return { plus: rt.read(Float64Array, plus, n), minus: rt.read(Float64Array, minus, n) };
        });
    }
}

// A shape's conformal representation on the canonical domain of its genus, computed once, so
// that n shapes compare with n representations and n (n - 1) / 2 distances.
export class Representation extends Handle {
    static destroyFunction = 'smap_representation_destroy';

    // options: latitudes, sphereMethod, logConformalFactor (as shapeDistance's).
    static create(mesh, options = {}, onProgress) {
        const rt = this[RUNTIME];
        return rt.create('Representation', (f, out) => rt.call('smap_representation_create', mesh.handle,
            f.inOptions('smap_shape_distance_options', options), f.progress(onProgress), 0, out));
    }

    genus() {
        const rt = this[RUNTIME];
        return rt.frame((f) => {
            const genus = f.out('i32');
            rt.call('smap_representation_genus', this.handle, genus);
            return f.readOut('i32', genus);
        });
    }

    // options: beta, spreadRotations, refined. The report of shapeDistance.
    distance(other, options = {}) {
        const rt = this[RUNTIME];
        return rt.structResult('smap_shape_distance_report', (f, out) => rt.call('smap_representation_distance',
            this.handle, other.handle, f.inOptions('smap_shape_distance_options', options), out));
    }
}

export function signatureApi(rt) {
    return {
        // options: starts, maxIterations, tolerance, fitRotation, symmetric, metric (0: L2 modulo
        // Moebius, the default; 1: Weil-Petersson, smap_signature_distance.h). Returns the fit:
        // { distance, centre, rotation, domainShift, iterations, converged }.
        signatureDistance(first, second, options = {}) {
            return rt.structResult('smap_signature_fit', (f, out) => rt.call('smap_signature_distance', first.handle,
                second.handle, f.inOptions('smap_signature_distance_options', options), out));
        },

        // Signatures a (rows) against b: { cost (a.length * b.length, row-major), assignment (per
        // curve of a its curve of b, -1 where b has fewer), totalCost }.
        matchCurves(a, b, options = {}) {
            return rt.frame((f) => {
                const handles = (list) => f.inArray(Uint32Array, list.map((s) => s.handle));
                const n = a.length * b.length;
                const cost = f.alloc(8 * n), assignment = f.alloc(4 * a.length), total = f.out('f64');
                rt.call('smap_match_curves', handles(a), a.length, handles(b), b.length,
                    f.inOptions('smap_signature_distance_options', options), cost, n, assignment, a.length, total);
                return {
                    cost: rt.read(Float64Array, cost, n),
                    assignment: rt.read(Int32Array, assignment, a.length),
                    totalCost: f.readOut('f64', total),
                };
            });
        },

        // A ready-made curve: the section by the plane through the area centroid normal to
        // principal axis `axis` (0: of the largest area moment ... 2: the smallest), as a simple
        // closed vertex cycle (Int32Array, the first vertex not repeated) that compute() takes.
        planeSection(mesh, axis) { return rt.vertexList(mesh, 'smap_plane_section', axis); },

        // Two closed meshes of one genus. options: beta (default 1), latitudes, spreadRotations, refined,
        // sphereMethod, logConformalFactor. Returns { distance, energy, lambdaEnergy,
        // curvatureEnergy, rotation (9, row-major), converged }.
        shapeDistance(first, second, options = {}, onProgress) {
            return rt.structResult('smap_shape_distance_report', (f, out) => rt.call('smap_shape_distance',
                first.handle, second.handle, f.inOptions('smap_shape_distance_options', options),
                f.progress(onProgress), 0, out));
        },
    };
}
