// smap for JavaScript: a thin wrapper over the C ABI compiled to WebAssembly (smap_core.mjs).
//
//   import { createSmap } from './smap.mjs';
//   const smap = await createSmap();            // in Node the .wasm beside this file is read
//   const disk = smap.Mesh.primitive('disk', 24, 1.0);
//   try { console.log(disk.topology().genus, smap.diskMap(disk).uv); } finally { disk.dispose(); }
//
// One shape for the whole API, on the object createSmap returns: what owns wasm memory is an
// object of a class there (smap.Mesh, SurfaceMap, VolumeMap, Loops, Layout, Signature), made by that
// class's static methods or by methods of other such objects, and freed by dispose(); what
// returns plain data is a method of smap itself (smap.diskMap(mesh, options), ...). Each
// instance has its own classes, so objects of two instances never mix. The modules, one per
// section of smap.h:
//
//   smap_runtime.mjs         calls, allocations, errors, the handle base class
//   smap_structs.mjs         struct layouts (generated from smap.h: smap_layouts.mjs)
//   smap_mesh.mjs            Mesh
//   smap_conformal.mjs       diskMap, sphereMap, annulusMap, harmonicMap, imageDistortion
//   smap_topology.mjs        Loops, intersectionNumber
//   smap_uniformization.mjs  Layout, uniformizationMetric
//   smap_maps.mjs            SurfaceMap
//   smap_signature.mjs       Signature, Representation, signatureDistance, matchCurves, shapeDistance
//   smap_pants.mjs           Decomposition
//   smap_volume.mjs          VolumeMap
//
// A non-zero status becomes a thrown SmapError carrying the status code, its C name and the
// library's message.
//
// Threads: a build configured with -DSMAP_WASM_THREADS=ON has smap_core_mt.mjs (+ .wasm and
// .worker.js) in place of smap_core.mjs, and createSmap({ threads: true }) loads it: the
// volumetric maps then factor and evaluate on Web Workers. Browsers only, and only on a cross-origin
// isolated page (COOP same-origin + COEP require-corp), which SharedArrayBuffer needs; Node
// cannot load it (Emscripten 3.1.6's ES module output has no Node path that starts workers).
import { conformalApi } from './smap_conformal.mjs';
import { SurfaceMap } from './smap_maps.mjs';
import { Mesh } from './smap_mesh.mjs';
import { bindHandleClass, constants, Runtime, SmapError, statusName } from './smap_runtime.mjs';
import { defineStruct, headerStruct } from './smap_structs.mjs';
import { Decomposition } from './smap_pants.mjs';
import { Representation, Signature, signatureApi } from './smap_signature.mjs';
import { Loops, topologyApi } from './smap_topology.mjs';
import { Layout, uniformizationApi } from './smap_uniformization.mjs';
import { VolumeMap } from './smap_volume.mjs';

export { constants, defineStruct, headerStruct, SmapError, statusName };

const isNode = typeof process === 'object' && typeof process.versions?.node === 'string';

// Creates an instance of the library. options.wasmBinary: the bytes of smap_core.wasm (read from
// beside this file in Node if omitted); options.locateFile: Emscripten's hook to find the .wasm
// (and the threaded core's worker script) in a browser when they are not served next to the
// core; options.threads: load the threaded core smap_core_mt.mjs (see the top of this file).
export async function createSmap(options = {}) {
    if (options.threads) return makeApi(new Runtime(await createThreadedCore(options)));
    const { default: createSmapCore } = await import('./smap_core.mjs');
    const moduleArgs = {};
    let wasmBinary = options.wasmBinary;
    if (!wasmBinary && isNode) {
        // Emscripten 3.1.6 cannot load the .wasm itself under Node 20 (its fetch path breaks),
        // so hand it the bytes.
        const { readFile } = await import('node:fs/promises');
        wasmBinary = await readFile(new URL('./smap_core.wasm', import.meta.url));
    }
    if (wasmBinary) moduleArgs.wasmBinary = wasmBinary;
    if (options.locateFile) moduleArgs.locateFile = options.locateFile;
    const core = await createSmapCore(moduleArgs);
    return makeApi(new Runtime(core));
}

async function createThreadedCore(options) {
    if (isNode) {
        throw new Error('createSmap({ threads: true }) needs a browser: Emscripten 3.1.6 cannot start ' +
            'the threaded core\'s workers from an ES module under Node');
    }
    if (typeof SharedArrayBuffer === 'undefined' || globalThis.crossOriginIsolated === false) {
        throw new Error('createSmap({ threads: true }) needs SharedArrayBuffer: serve the page with ' +
            'Cross-Origin-Opener-Policy: same-origin and Cross-Origin-Embedder-Policy: require-corp');
    }
    const { default: createSmapCore } = await import('./smap_core_mt.mjs');
    const moduleArgs = {};
    if (options.wasmBinary) moduleArgs.wasmBinary = options.wasmBinary;
    if (options.locateFile) moduleArgs.locateFile = options.locateFile;
    return createSmapCore(moduleArgs);
}

// struct mallinfo of Emscripten's dlmalloc (not smap.h's, so described by hand): ten 32-bit
// fields, uordblks (bytes in use) is the 8th.
const MALLINFO = defineStruct([
    ['arena', 'size'], ['ordblks', 'size'], ['smblks', 'size'], ['hblks', 'size'], ['hblkhd', 'size'],
    ['usmblks', 'size'], ['fsmblks', 'size'], ['uordblks', 'size'], ['fordblks', 'size'], ['keepcost', 'size'],
]);

function makeApi(rt) {
    const versionNumber = rt.core._smap_version();
    // wasm memory (heapBytes) never shrinks; inUseBytes is what malloc has handed out and not
    // had back (including the few bytes of this call's own out-struct).
    const heapStats = () => rt.frame((f) => {
        const info = f.outStruct(MALLINFO);
        rt.core._mallinfo(info);  // returns the struct through a hidden pointer (wasm32 C ABI)
        return { heapBytes: rt.heap.buffer.byteLength, inUseBytes: rt.readStruct(MALLINFO, info).uordblks };
    });
    return Object.freeze({
        Mesh: bindHandleClass(Mesh, rt),
        SurfaceMap: bindHandleClass(SurfaceMap, rt),
        VolumeMap: bindHandleClass(VolumeMap, rt),
        Loops: bindHandleClass(Loops, rt),
        Layout: bindHandleClass(Layout, rt),
        Signature: bindHandleClass(Signature, rt),
        Representation: bindHandleClass(Representation, rt),
        Decomposition: bindHandleClass(Decomposition, rt),
        ...conformalApi(rt),
        ...topologyApi(rt),
        ...uniformizationApi(rt),
        ...signatureApi(rt),
        SmapError,
        constants,
        statusName,
        // Run-time version number, major * 10000 + minor * 100 + patch.
        version: versionNumber,
        versionString: `${Math.floor(versionNumber / 10000)}.${Math.floor(versionNumber / 100) % 100}.${versionNumber % 100}`,
        heapStats,
        // For extensions and tests: the raw Emscripten module and the call helpers.
        core: rt.core,
        runtime: rt,
    });
}
