// A typed program over smap.mjs, the way the README's JavaScript section uses it. It is only
// type-checked (`tsc -p tests/ts`, in the wasm-test stage of scripts/test.sh), never run: the
// lines marked @ts-expect-error misuse the API and must each be rejected by wasm/smap.d.mts.
import {
    createMapApi, createSmap, createVolumeApi, defineStruct, diskMap, mapDistortion, sphereMap, SmapError,
    statusName,
} from '../../wasm/smap.mjs';
import type { ConformalReport, Mesh, Smap, SurfaceMap, TopologyInfo } from '../../wasm/smap.mjs';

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
const { positions, report } = sphereMap(smap, source);
const spherePoints: Float64Array = positions;
const sphereReport: ConformalReport = report;
console.log(spherePoints.length, sphereReport.distortion.bijective);

const disk = smap.Mesh.primitive('disk', 24, 1.0);
const plain = diskMap(smap, disk, { method: 'double-cover', tangent: [1, 0, 0] }, (fraction) => fraction > 0.99);
const uv: Float64Array = plain.uv;
const refined = diskMap(smap, disk, { refined: true });
const surface: Mesh = refined.surface;             // present: refined is true
console.log(uv.length, mapDistortion(smap, surface, refined.uv, 2).meanDilatation);
surface.dispose();
const refinedSphere = sphereMap(smap, source, { method: 'heat-flow', refined: true });
refinedSphere.surface.dispose();

// Surface maps between the two meshes.
const { SurfaceMap: SurfaceMapClass } = createMapApi(smap);
const map: SurfaceMap = SurfaceMapClass.genus0(source, target, { landmarks: [[0, 12]] }, (fraction) => {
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
const { VolMap } = createVolumeApi(smap);
const volume = VolMap.create(source, { offsetRatio: 0.1, method: 'regularized_qr' }, (fraction) => fraction < 0);
volume.solve(map.imagePositions());
const evaluated = volume.evaluate([0, 0, 0], { jacobians: true });
const jacobians: Float64Array = evaluated.jacobians;  // not null: jacobians were asked for
const png: Uint8Array = volume.slicePng({ axis: 2, quantity: 'harmonic_density' });
console.log(jacobians.length, png.length, volume.info().rank);

// The runtime helpers, for a C function the wrapper does not wrap.
const PAIR = defineStruct([['count', 'size'], ['scale', 'f64']]);
const pair = smap.runtime.frame((f) => {
    const out = f.outStruct(PAIR);
    const values: Float64Array = smap.runtime.read(Float64Array, f.inF64([1, 2, 3]), 3);
    console.log(values[0]);
    return smap.runtime.readStruct(PAIR, out);
});
console.log(pair.count + pair.scale);

try {
    smap.Mesh.fromArrays([0, 0, 0], [0, 0, 0]);
} catch (e) {
    if (e instanceof SmapError) console.log(e.status, e.statusName === statusName(e.status), e.functionName);
}

// Misuse the declarations must reject.
// @ts-expect-error 'double_cover' is not a disk map method ('double-cover' is)
diskMap(smap, disk, { method: 'double_cover' });
// @ts-expect-error sphereMap needs the mesh to map
sphereMap(smap);
// @ts-expect-error 'fbx' is not a format Mesh.save writes
textured.save('fbx');
// @ts-expect-error 'sphere' is not a primitive kind ('uv_sphere' and 'icosphere' are)
smap.Mesh.primitive('sphere', 16);
// @ts-expect-error without refined: true the result has no surface
diskMap(smap, disk).surface.dispose();
// @ts-expect-error a progress callback receives a number, not an object
SurfaceMapClass.genus0(source, target, {}, (progress: { fraction: number }) => false);
// @ts-expect-error the sphere options are genus0's: torus maps take landmarks only
SurfaceMapClass.torus(source, target, { sphereMethod: 'fast' });
// @ts-expect-error Mesh is exported as a type only: each smap instance has its own class
import('../../wasm/smap.mjs').then((m) => m.Mesh);

for (const m of [textured, map, volume, disk, source, target]) m.dispose();
