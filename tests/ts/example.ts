// A typed program over smap.mjs, the way the README's JavaScript section uses it. It is only
// type-checked (`tsc -p tests/ts`, in the wasm-test stage of scripts/test.sh), never run: the
// lines marked @ts-expect-error misuse the API and must each be rejected by wasm/smap.d.mts.
import { createSmap, defineStruct, headerStruct, SmapError, statusName } from '../../wasm/smap.mjs';
import type {
    ConformalReport, Layout, LoopRole, Mesh, Smap, SurfaceMap, TopologyInfo, UniformizationInfo, VolumeMap,
} from '../../wasm/smap.mjs';

// The bytes of smap_core.wasm and of two .glb files (in Node: readFile; in a browser: fetch).
declare const wasmBytes: Uint8Array;
declare const sourceGlbBytes: Uint8Array;
declare const targetGlbBytes: Uint8Array;

const smap: Smap = await createSmap({ wasmBinary: wasmBytes });
console.log(smap.versionString, smap.version, smap.heapStats().inUseBytes);

const source: Mesh = smap.Mesh.fromBytes(sourceGlbBytes, 'glb');
const target: Mesh = smap.Mesh.fromBytes(targetGlbBytes, 'glb', { repair: ['weld_duplicates', 'orient'] });
const topology: TopologyInfo = target.topology();
const genus: number = topology.genus;
const orientable: boolean = topology.orientable;
console.log(genus, orientable, target.vertexCount, target.triangleCount);

// Conformal maps: per-vertex buffers, and with refined: true the surface they are certified on.
const { positions, report } = smap.sphereMap(source);
const spherePoints: Float64Array = positions;
const sphereReport: ConformalReport = report;
console.log(spherePoints.length, sphereReport.distortion.bijective);

const disk = smap.Mesh.primitive('disk', 24, 1.0);
const plain = smap.diskMap(disk, { method: 'double-cover', tangent: [1, 0, 0] }, (fraction) => fraction > 0.99);
const uv: Float64Array = plain.uv;
const refined = smap.diskMap(disk, { refined: true });
const surface: Mesh = refined.surface;             // present: refined is true
console.log(uv.length, smap.imageDistortion(surface, refined.uv, 2).meanDilatation);
surface.dispose();
const refinedSphere = smap.sphereMap(source, { method: 'heat-flow', refined: true });
refinedSphere.surface.dispose();

// Surface maps between the two meshes.
const map: SurfaceMap = smap.SurfaceMap.create(source, target, { landmarks: [[0, 12]] }, (fraction) => {
    console.log(fraction);
    return false;                                   // true cancels
});
const textured = map.transferTexture();
const glb: Uint8Array = textured.save('glb');
const quality = map.quality();
console.log(glb.byteLength, quality.meanDilatation, quality.bijective ? 'bijective' : 'folded');
const images = map.forward();
const triangles: Int32Array = images.triangles;
console.log(triangles.length, map.evaluate(images).barycentric.length, textured.uvs()?.length ?? 0);

// A volumetric map of the solid bounded by the source.
const volume: VolumeMap = smap.VolumeMap.create(source, { offsetRatio: 0.1, method: 'regularized_qr' }, (fraction) => fraction < 0);
volume.solve(map.imagePositions());
const evaluated = volume.evaluate([0, 0, 0], { jacobians: true });
const jacobians: Float64Array = evaluated.jacobians;  // not null: jacobians were asked for
const png: Uint8Array = volume.slicePng({ axis: 2, quantity: 'harmonic_density' });
console.log(jacobians.length, png.length, volume.info().rank);

// Topology and uniformization of a torus.
const torus = smap.Mesh.primitive('torus', 32, 1.0, 0.4);
const loops = smap.Loops.compute(torus, 'system', { baseVertex: -1 });
const roles: (LoopRole | number)[] = loops.list().map((l) => l.role);
const disk4g: Mesh = loops.cutToDisk();
const partners: Int32Array = loops.cut('side_partner');
console.log(roles, loops.genus, partners.length, smap.intersectionNumber(torus, loops.loop(0), loops.loop(1)));
const layout: Layout = smap.Layout.uniformize(torus, { flips: 'auto', maxIterations: 50 });
const layoutInfo: UniformizationInfo = layout.info();
console.log(layoutInfo.geometry === 'flat', layout.sides().deck.length, layout.locate(0, [1, 0, 0])[0]);
const { u, info } = smap.uniformizationMetric(torus, { solver: 'newton' });
console.log(u.length, info.converged);

// The runtime helpers, for a C function the wrapper does not wrap.
const PAIR = defineStruct([['count', 'size'], ['scale', 'f64']]);
const pair = smap.runtime.frame((f) => {
    const out = f.outStruct(PAIR);
    const values: Float64Array = smap.runtime.read(Float64Array, f.inF64([1, 2, 3]), 3);
    console.log(values[0]);
    return smap.runtime.readStruct(PAIR, out);
});
console.log(pair.count + pair.scale);
// The header's structs come laid out, options filled from the library's defaults.
const diskOptions = headerStruct('smap_disk_map_options');
smap.runtime.frame((f) => {
    const options = f.inOptions('smap_disk_map_options', { marker: 3 });
    return smap.runtime.readStruct(diskOptions, options).tolerance;
});

try {
    smap.Mesh.fromArrays([0, 0, 0], [0, 0, 0]);
} catch (e) {
    if (e instanceof SmapError) console.log(e.status, e.statusName === statusName(e.status), e.functionName);
}

// Misuse the declarations must reject.
// @ts-expect-error 'double_cover' is not a disk map method ('double-cover' is)
smap.diskMap(disk, { method: 'double_cover' });
// @ts-expect-error sphereMap needs the mesh to map
smap.sphereMap();
// @ts-expect-error 'fbx' is not a format Mesh.save writes
textured.save('fbx');
// @ts-expect-error 'sphere' is not a primitive kind ('uv_sphere' and 'icosphere' are)
smap.Mesh.primitive('sphere', 16);
// @ts-expect-error without refined: true the result has no surface
smap.diskMap(disk).surface.dispose();
// @ts-expect-error a progress callback receives a number, not an object
smap.SurfaceMap.create(source, target, {}, (progress: { fraction: number }) => false);
// @ts-expect-error a sphere method is one of the named methods or its code
smap.SurfaceMap.create(source, target, { sphereMethod: 'slow' });
// @ts-expect-error Mesh is exported as a type only: each smap instance has its own class
import('../../wasm/smap.mjs').then((m) => m.Mesh);
// @ts-expect-error 'tree' is not a kind of loop set
smap.Loops.compute(torus, 'tree');
// @ts-expect-error the free functions of the old shape are gone: maps are methods of the instance
import('../../wasm/smap.mjs').then((m) => m.diskMap(smap, disk));

const ring = smap.Signature.compute(torus, [0, 1, 2], { samples: 64 });
const fit: number = smap.signatureDistance(ring, ring).distance;
const matched: Int32Array = smap.matchCurves([ring], [ring]).assignment;
const shapes: number = smap.shapeDistance(disk, disk, { beta: 0 }).distance;
const waist: Int32Array = smap.planeSection(source, 0);
const joined: Int32Array = smap.shortestPath(source, waist[0], waist[1]);
const pairing: number[] = [2, -1];
smap.SurfaceMap.create(source, target, { pairing }).loops(true).forEach((loop: Int32Array) => loop.length);
smap.SurfaceMap.create(source, target, {
    sourceCurves: [[0, { vertex: 1 }, { edge: [2, 3], t: 0.5 }]],
    targetCurves: [[4, 5, 6]],
}).dispose();
// @ts-expect-error an edge point needs its parameter t
smap.SurfaceMap.create(source, target, { sourceCurves: [[{ edge: [2, 3] }]] });
// @ts-expect-error a curve is vertex indices, not points
smap.Signature.compute(torus, [[0, 0, 0]]);
ring.dispose();

for (const m of [textured, map, volume, disk, source, target, loops, disk4g, layout, torus]) m.dispose();
