// Curve signatures and shape comparison from JavaScript (smap.Signature, signatureDistance,
// matchCurves, shapeDistance): two circles on a round sphere have Moebius-equivalent signatures,
// a signature read back from its samples is itself, and a re-triangulated sphere is nearer to
// the sphere than an ellipsoid is.
import assert from 'node:assert/strict';
import { test } from 'node:test';

import { loadSmap, planeSection } from './support.mjs';

const smap = await loadSmap();

// The ring of a UV sphere nearest to height z, in order around the axis.
function latitudeRing(mesh, z) {
    const p = mesh.positions();
    let nearest = Infinity;
    for (let v = 0; v < p.length / 3; ++v) nearest = Math.min(nearest, Math.abs(p[3 * v + 2] - z));
    const ring = [];
    for (let v = 0; v < p.length / 3; ++v) if (Math.abs(Math.abs(p[3 * v + 2] - z) - nearest) < 1e-9) ring.push(v);
    return ring.sort((a, b) => Math.atan2(p[3 * a + 1], p[3 * a]) - Math.atan2(p[3 * b + 1], p[3 * b]));
}

test('two circles on a round sphere have signatures equal modulo Moebius; samples round-trip', () => {
    const sphere = smap.Mesh.primitive('uv_sphere', 32, 1.0);
    const equator = smap.Signature.compute(sphere, latitudeRing(sphere, 0.0), { samples: 256 });
    const north = smap.Signature.compute(sphere, latitudeRing(sphere, 0.5), { samples: 256 });
    try {
        const info = equator.info();
        assert.equal(info.sampleCount, 256);
        assert.equal(info.closedSurface, 1);
        const psi = equator.samples();
        for (let k = 1; k < psi.length; ++k) assert.ok(psi[k] > psi[k - 1], 'Psi increases');
        assert.ok(psi[psi.length - 1] - psi[0] < 2 * Math.PI);
        assert.equal(equator.density().length, 256);
        const fit = smap.signatureDistance(equator, north);
        assert.ok(fit.distance < 1e-2, `circles differ by ${fit.distance}`);
        // The Weil-Petersson-type metric: a smooth wiggle eps sin(3 theta) after Psi has the
        // norm eps sqrt((27 - 3) / 4).
        const wiggled = smap.Signature.fromSamples(Array.from(psi, (x) => x + 0.01 * Math.sin(3 * x)));
        try {
            const wp = smap.signatureDistance(equator, wiggled,
                { metric: smap.constants.SMAP_SIGNATURE_METRIC_WEIL_PETERSSON }).distance;
            assert.ok(Math.abs(wp - 0.01 * Math.sqrt(6)) < 1e-3 * 0.01 * Math.sqrt(6), `WP distance ${wp}`);
        } finally {
            wiggled.dispose();
        }
        const copy = smap.Signature.fromSamples(psi);
        try {
            assert.ok(smap.signatureDistance(equator, copy).distance < 1e-9);
            const matching = smap.matchCurves([equator, north], [copy]);
            assert.equal(matching.cost.length, 2);
            assert.deepEqual(Array.from(matching.assignment), [0, -1]);
        } finally {
            copy.dispose();
        }
        assert.throws(() => smap.Signature.compute(sphere, [0, 1]), /3/);
    } finally {
        equator.dispose();
        north.dispose();
        sphere.dispose();
    }
});

test('a polyline across the edges of a round sphere has a Moebius signature; a point on no edge is named', () => {
    const sphere = smap.Mesh.primitive('icosphere', 3, 1.0);
    const norm = Math.hypot(0.3, 0.2, 1.0);
    const points = planeSection(sphere, [0.3 / norm, 0.2 / norm, 1.0 / norm], 0.3);
    const section = smap.Signature.computePolyline(sphere, points);
    const identity = smap.Signature.fromSamples(Array.from({ length: 512 }, (_, k) => 2 * Math.PI * k / 512));
    try {
        // Every plane section of a round sphere is a circle: a Moebius map of the circle (the C++
        // suite measures 4.7e-4 at these 642 vertices, falling under refinement).
        const fit = smap.signatureDistance(identity, section);
        assert.ok(fit.distance < 2e-3, `distance modulo Moebius ${fit.distance}`);
        const { plus, minus } = section.curveAngles();
        assert.equal(plus.length, points.length);
        assert.equal(minus.length, points.length);
        for (let i = 1; i < plus.length; ++i) assert.ok(plus[i] > plus[i - 1]);
        assert.ok(section.info().marker < 642);
        const bad = points.slice();
        bad[2] = { edge: [points[2].edge[0], points[40].edge[1] === points[2].edge[0] ? points[40].edge[0] : points[40].edge[1]], t: 0.5 };
        assert.throws(() => smap.Signature.computePolyline(sphere, bad), /point 2 \(edge/);
        assert.equal(identity.curveAngles().plus.length, 0);
    } finally {
        section.dispose();
        identity.dispose();
        sphere.dispose();
    }
});

test('shape distance: a re-triangulated sphere is nearer than an ellipsoid, and a sphere and a torus are refused', () => {
    const uv = smap.Mesh.primitive('uv_sphere', 32, 1.0);
    const ico = smap.Mesh.primitive('icosphere', 3, 2.0);
    const ellipsoid = smap.Mesh.primitive('ellipsoid', 32, 1.6, 1.0, 0.7);
    const torus = smap.Mesh.primitive('torus', 24, 1.0, 0.4);
    const handles = [];
    try {
        const near = smap.shapeDistance(uv, ico).distance;
        const far = smap.shapeDistance(uv, ellipsoid).distance;
        assert.ok(near < 0.5 * far, `sphere copy ${near}, ellipsoid ${far}`);
        assert.throws(() => smap.shapeDistance(uv, torus), (e) => e.statusName === 'SMAP_ERROR_WRONG_TOPOLOGY');
        // Representations computed once compare as the meshes do.
        const [a, b, t] = [uv, ico, torus].map((m) => smap.Representation.create(m));
        handles.push(a, b, t);
        assert.equal(t.genus(), 1);
        assert.equal(a.distance(b).distance, near);
        assert.throws(() => a.distance(t), (e) => e.statusName === 'SMAP_ERROR_WRONG_TOPOLOGY');
    } finally {
        for (const h of [...handles, uv, ico, ellipsoid, torus]) h.dispose();
    }
});

test('a plane section of an ellipsoid is a simple cycle the signature takes; shortest paths join its vertices', () => {
    // Semi-axes 2, 1, 0.7: principal axis 0 is x, so the section lies on x = 0, within an edge.
    const ellipsoid = smap.Mesh.primitive('ellipsoid', 32, 2.0, 1.0, 0.7);
    try {
        const cycle = smap.planeSection(ellipsoid, 0);
        const p = ellipsoid.positions();
        assert.ok(cycle.length >= 16, `${cycle.length} vertices`);
        assert.equal(new Set(cycle).size, cycle.length, 'no vertex twice');
        const xs = Array.from(cycle, (v) => p[3 * v]);
        assert.ok(Math.max(...xs) - Math.min(...xs) < 0.3, `x within an edge of the plane: ${Math.min(...xs)}..${Math.max(...xs)}`);
        // Consecutive vertices are neighbours: the shortest path between them is that edge.
        for (let k = 0; k < cycle.length; ++k)
            assert.deepEqual(Array.from(smap.shortestPath(ellipsoid, cycle[k], cycle[(k + 1) % cycle.length])),
                [cycle[k], cycle[(k + 1) % cycle.length]]);
        const path = smap.shortestPath(ellipsoid, cycle[0], cycle[cycle.length >> 1]);
        assert.equal(path[0], cycle[0]);
        assert.equal(path[path.length - 1], cycle[cycle.length >> 1]);
        const signature = smap.Signature.compute(ellipsoid, cycle);
        try {
            assert.equal(signature.samples().length, 512);
        } finally {
            signature.dispose();
        }
        assert.throws(() => smap.planeSection(ellipsoid, 3), (e) => e.statusName === 'SMAP_ERROR_INVALID_ARGUMENT' && /axis 3/.test(e.message));
        assert.throws(() => smap.shortestPath(ellipsoid, 0, ellipsoid.vertexCount), (e) => e.statusName === 'SMAP_ERROR_INDEX_OUT_OF_RANGE');
    } finally {
        ellipsoid.dispose();
    }
});
