// Conformal maps of genus-0 surfaces and the distortion of a map (src/conformal; smap.h section
// "Conformal maps"): smap.diskMap, sphereMap, annulusMap, harmonicMap, imageDistortion.
//
//   const { uv, report } = smap.diskMap(mesh, { method: 'fast', marker: 12 });
//
// Each map returns the per-vertex parameter points (uv: 2 numbers per vertex, or positions: 3
// per vertex on the unit sphere) and the report of smap_conformal_report, with
// report.distortion as in smap_distortion. Options not given keep the library's defaults
// (smap_*_map_options_default). onProgress(fraction) may return true to cancel. A heat flow
// that stops at its iteration cap throws SmapError SMAP_ERROR_NOT_CONVERGED with the best
// result attached as error.result (the same object a success returns).
import { enums } from './smap_constants.mjs';
import { enumValue } from './smap_runtime.mjs';
import { headerStruct } from './smap_structs.mjs';

// Method names are the library's (conformal::sphere_method_name: 'heat-flow'), which are the
// header's enum names of smap_conformal_method without their family prefix. An option left out
// keeps the C default.
export function methodOption(family, value, what) {
    return value === undefined ? undefined : enumValue(`SMAP_${family}_`, value, what, enums.smap_conformal_method);
}

// The name of the method code a report carries (report.method).
function methodName(code) {
    const key = Object.keys(enums.smap_conformal_method).find((k) => enums.smap_conformal_method[k] === code);
    return key ? key.replace(/^SMAP_[A-Z]+_/, '').toLowerCase().replace(/_/g, '-') : code;
}

function distortionOf(d) {
    return { ...d, boundaryInjective: d.boundaryInjective !== 0, bijective: d.bijective !== 0 };
}

function conformalReport(raw) {
    return {
        distortion: distortionOf(raw.distortion), method: methodName(raw.method),
        iterations: raw.iterations, residual: raw.residual, converged: raw.converged !== 0, marker: raw.marker,
        modulus: raw.modulus, cotangentFlips: raw.cotangentFlips,
    };
}

// One map: fnName (smap_disk_map, ...) with its options struct (defaults, then the fields
// optionValues(f) gives) and the conformal report. `map` says where the points are.
// { fnName, optionsName, perVertex, pointsKey }
function runConformalMap(rt, mesh, map, optionValues, onProgress) {
    const n = map.perVertex * mesh.vertexCount;
    const struct = headerStruct('smap_conformal_report');
    return rt.frame((f) => {
        const options = f.inOptions(map.optionsName, optionValues(f));
        const out = f.alloc(n * 8);
        const report = f.outStruct(struct);
        const read = () => ({
            [map.pointsKey]: rt.read(Float64Array, out, n),
            report: conformalReport(rt.readStruct(struct, report)),
        });
        return rt.callKeepingBest(read, map.fnName, mesh.handle, options, f.progress(onProgress), 0, out, n, report);
    });
}

// The surface and image meshes of a *_map_refined call as its result; the image is released.
function readRefined(rt, map, surfaceHandle, imageHandle, report) {
    const surface = new rt.classes.Mesh(surfaceHandle);
    const image = new rt.classes.Mesh(imageHandle);
    try {
        const xyz = image.positions();
        const points = map.perVertex === 3 ? xyz : xyz.filter((_, i) => i % 3 !== 2);
        return { [map.pointsKey]: points, report, surface };
    } catch (e) {
        surface.dispose();
        throw e;
    } finally {
        image.dispose();
    }
}

// The *_map_refined call: the surface the map is certified on (the mesh, or its common
// subdivision with the intrinsic Delaunay triangulation: the mesh's vertices first) as a new
// smap.Mesh the caller disposes, and the points per vertex of that surface.
function runRefinedConformalMap(rt, mesh, map, optionValues, onProgress) {
    const struct = headerStruct('smap_conformal_report');
    return rt.frame((f) => {
        const options = f.inOptions(map.optionsName, optionValues(f));
        const surfaceOut = f.outPtr();
        const imageOut = f.outPtr();
        const report = f.outStruct(struct);
        const read = () => readRefined(rt, map, f.readOut('ptr', surfaceOut), f.readOut('ptr', imageOut),
            conformalReport(rt.readStruct(struct, report)));
        return rt.callKeepingBest(read, `${map.fnName}_refined`, mesh.handle, options, f.progress(onProgress), 0,
            surfaceOut, imageOut, report);
    });
}

const DISK = { fnName: 'smap_disk_map', optionsName: 'smap_disk_map_options', perVertex: 2, pointsKey: 'uv' };
const SPHERE = { fnName: 'smap_sphere_map', optionsName: 'smap_sphere_map_options', perVertex: 3, pointsKey: 'positions' };
const ANNULUS = { fnName: 'smap_annulus_map', optionsName: 'smap_annulus_map_options', perVertex: 2, pointsKey: 'uv' };
const HARMONIC = { fnName: 'smap_harmonic_map', optionsName: 'smap_harmonic_map_options', perVertex: 2, pointsKey: 'uv' };

// Both calls of one map: options.refined picks the one that returns its surface.
function conformalMap(rt, mesh, map, optionValues, options, onProgress) {
    const run = options.refined ? runRefinedConformalMap : runConformalMap;
    return run(rt, mesh, map, optionValues, onProgress);
}

// The functions of smap the instance, on the runtime rt.
export function conformalApi(rt) {
    return {
        // options: method 'fast' | 'double-cover', marker, directionVertex, tangent [x, y, z],
        // tolerance, maxIterations, refined. Returns { uv, report }; with refined: true, also
        // surface (an smap.Mesh to dispose), the surface the map is certified on, which uv then
        // indexes (the mesh's vertices first; more where the map had to be drawn on a refinement).
        diskMap(mesh, options = {}, onProgress) {
            return conformalMap(rt, mesh, DISK, () => ({
                ...options, method: methodOption('DISK', options.method, 'disk method'),
            }), options, onProgress);
        },

        // options: method 'auto' | 'fast' | 'heat-flow' | 'punctured', tolerance, maxIterations,
        // timeStep, punctureFace, markers [a, b, c] with targets [[x, y, z] x 3], refined (as for
        // diskMap). Returns { positions, report }.
        sphereMap(mesh, options = {}, onProgress) {
            return conformalMap(rt, mesh, SPHERE, () => ({
                ...options, method: methodOption('SPHERE', options.method, 'sphere method'),
                targets: options.targets?.flat(),
            }), options, onProgress);
        },

        // options: innerVertex, marker, refined (as for diskMap). Returns { uv, report } with
        // report.modulus = R.
        annulusMap(mesh, options = {}, onProgress) {
            return conformalMap(rt, mesh, ANNULUS, () => options, options, onProgress);
        },

        // options: weights 'automatic' | 'cotangent' | 'mean-value', corners [v...] with
        // cornerPositions [[u, v]...] (a convex counter-clockwise polygon), startVertex.
        harmonicMap(mesh, options = {}, onProgress) {
            const corners = options.corners ?? [];
            return runConformalMap(rt, mesh, HARMONIC, (f) => ({
                weights: methodOption('HARMONIC', options.weights, 'harmonic weights'),
                corners: corners.length ? f.inI32(corners) : 0,
                cornerPositions: corners.length ? f.inF64((options.cornerPositions ?? []).flat()) : 0,
                cornerCount: corners.length, startVertex: options.startVertex,
            }), onProgress);
        },

        // Distortion of the map sending vertex i to image[dimension * i ...] (dimension 2 or 3).
        imageDistortion(mesh, image, dimension) {
            return distortionOf(rt.structResult('smap_distortion', (f, out) =>
                rt.call('smap_mesh_image_distortion', mesh.handle, f.inF64(image), dimension, image.length, out)));
        },
    };
}
