// smap demo worker: loads the wasm module and does all the mapping off the main thread, so the
// page stays responsive. Protocol (postMessage):
//   in  {type: 'init', wasmBase}                         -> out {type: 'ready', version}
//   in  {type: 'run', source: {name, bytes}, target: {name, bytes}, curves?: {source, target},
//        landmarks?: [[sourceVertex, targetVertex], ...], surgery?: [[p, q], ...], method?: 'auto' | 'pants'}
//       -> out {type: 'progress', stage, fraction} ... then {type: 'result', ...} (see run); with
//       curves ([[v0, v1, ...], ...] on each, as CURVES.json holds them) the map by feature curves,
//       with landmarks the map that holds them (the CLI's --landmarks), with surgery pairs (source
//       vertices standing for target handles) the pants map across the change of genus, whose
//       source (shown in place of the given one) has the pairs' one-rings taken off
//   in  {type: 'pair', source, target}     -> out {type: 'pair'}: only loads the two meshes
//   (after Cancel, into a new worker)
//   in  {type: 'curve-points', role, cycles} -> out {type: 'curve-points', role, cycles, points}
//   The pair of the last map shown stays in the worker for its feature curves: 'curve' and 'preset' below
//   with role 'source' or 'target' work on it (and their answers carry the role).
//   any failure -> out {type: 'error', request, message, status, statusName} (request: the
//   message type that failed)
// The signature view (signature_view.js) runs its own worker with this script, on one surface
// (role absent):
//   in  {type: 'surface', name, bytes}      -> out {type: 'surface', name, positions, triangles, topology}
//   in  {type: 'curve', picks}              -> out {type: 'curve', source: 'picks', picks, cycle, points}
//   in  {type: 'preset', axis}              -> out {type: 'curve', source: 'preset', axis, cycle, points}
//   in  {type: 'signature', id, cycle}      -> out {type: 'progress', stage, fraction} ... then
//                                              {type: 'signature', id, cycle, samples, density, info}
//   in  {type: 'distance', first, second}   -> out {type: 'distance', first, second, fit} (first and
//                                              second: {id, samples})
// The glTF reading, the mapping, the loops, the paths, the plane sections, the signatures and
// their distances are smap's own; nothing here parses files or computes geometry.

let smap = null;
let pair = null;  // the main view's source and target, kept for picking feature curves on them

function post(message, transfer = []) {
    self.postMessage(message, transfer);
}

async function init(wasmBase) {
    const url = (name) => new URL(name, wasmBase).href;
    let module;
    try {
        module = await import(url('smap.mjs'));
    } catch (e) {
        throw new Error(`could not load the smap module from ${url('smap.mjs')} (${e.message}). ` +
            'Build it first: scripts/test.sh wasm, or emcmake cmake -B build-wasm && cmake --build build-wasm.');
    }
    const response = await fetch(url('smap_core.wasm'));
    if (!response.ok) throw new Error(`could not fetch ${url('smap_core.wasm')}: HTTP ${response.status}`);
    const wasmBinary = new Uint8Array(await response.arrayBuffer());
    smap = await module.createSmap({ wasmBinary, locateFile: (name) => url(name) });
    return smap.versionString;
}

function mimeOf(bytes) {
    if (bytes.length > 3 && bytes[0] === 0x89 && bytes[1] === 0x50 && bytes[2] === 0x4e && bytes[3] === 0x47) return 'image/png';
    if (bytes.length > 2 && bytes[0] === 0xff && bytes[1] === 0xd8) return 'image/jpeg';
    return '';
}

// What the page needs to draw a mesh: positions, triangles, per-corner uvs, texture bytes.
function renderData(mesh) {
    const texture = mesh.texture();
    return {
        positions: mesh.positions(),
        triangles: mesh.triangles(),
        uvs: mesh.uvs(),
        texture,
        textureType: texture ? mimeOf(texture) : '',
        textureWrap: mesh.textureWrap(),
    };
}

function buffersOf(data) {
    return [data.positions.buffer, data.triangles.buffer, data.uvs?.buffer, data.texture?.buffer].filter(Boolean);
}

// Loops as polylines for the page: each with `hue`, the handle pair it belongs to (the page gives
// a pair one hue), and `dark` for the second loop of the pair.
function polylines(positions, loops) {
    return loops.map(({ vertices, hue, dark }) => {
        const points = new Float64Array(3 * vertices.length);
        vertices.forEach((v, k) => points.set(positions.subarray(3 * v, 3 * v + 3), 3 * k));
        return { points, hue, dark };
    });
}

// Genus >= 2: the loops the map's pairing refers to (map.loops: handles 1..g, then their
// tunnels). Source pair i and the target pair the pairing sends it to share a hue, so the page
// shows the map's correspondence of the handles; without a plain pairing (a class with twists),
// each surface's pairs are coloured by their own index.
function pairedLoops(map, source, target, pairing) {
    const signed = typeof pairing === 'string' ? pairing.split(',').map(Number) : null;
    const ofSource = map.loops(false), ofTarget = map.loops(true);
    const g = ofSource.length / 2;
    const hueOfTarget = new Array(g).fill(-1);
    if (signed) signed.forEach((t, i) => { hueOfTarget[Math.abs(t) - 1] = i; });
    const tag = (loops, hueOf) => loops.map((vertices, i) => ({ vertices, hue: hueOf(i % g), dark: i >= g }));
    return {
        source: polylines(source.positions(), tag(ofSource, (i) => i)),
        target: polylines(target.positions(), tag(ofTarget, (j) => (hueOfTarget[j] >= 0 ? hueOfTarget[j] : j))),
    };
}

// Genus 1 (the flat tori cut along no loops the map states): the surface's own system of loops
// (smap.Loops 'system'), a loop and the one it crosses in one hue.
function systemLoops(mesh) {
    const loops = smap.Loops.compute(mesh, 'system');
    try {
        if (loops.count === 0) return [];
        const loopMesh = loops.mesh();
        try {
            const list = loops.list();
            const hues = new Array(list.length).fill(-1);
            let next = 0;
            const tagged = list.map(({ vertices }, i) => {
                let dark = false;
                if (hues[i] < 0) {
                    hues[i] = next++;
                    for (let j = i + 1; j < list.length; ++j)
                        if (hues[j] < 0 && loops.intersection(i, j) !== 0) { hues[j] = hues[i]; break; }
                } else {
                    dark = true;
                }
                return { vertices, hue: hues[i], dark };
            });
            return polylines(loopMesh.positions(), tagged);
        } finally {
            loopMesh.dispose();
        }
    } finally {
        loops.dispose();
    }
}

function load(file, role) {
    try {
        return smap.Mesh.fromBytes(new Uint8Array(file.bytes), file.name);
    } catch (e) {
        e.message = `${role} ${file.name}: ${e.message}`;
        throw e;
    }
}

// Keeps the pair of the map the page shows (the previous one is freed).
function keepPair(source, target) {
    pair?.source.dispose();
    pair?.target.dispose();
    pair = { source, target };
}

function loadPair({ source, target }) {
    const s = load(source, 'source');
    try {
        keepPair(s, load(target, 'target'));
    } catch (e) {
        s.dispose();
        throw e;
    }
}

// The loops of a map by feature curves: the curves, the target's in the source's order
// (map.loops), so source loop i and target loop i are one pair and share a hue.
function curveLoops(map, s, t) {
    const tag = (loops) => loops.map((vertices, i) => ({ vertices, hue: i, dark: false }));
    return { source: polylines(s.positions(), tag(map.loops(false))), target: polylines(t.positions(), tag(map.loops(true))) };
}

// Pants maps: the decompositions' cycles (map.loops, on the map's own source and target), cycle i
// of the source in the hue of its partner, cycle i of the target: the page shows the two
// decompositions' correspondence. Boundaries and punches are drawn dark.
function pantsLoops(map, report) {
    const source = map.source(), target = map.target();
    try {
        const kinds = (side) => (report.decompositions?.[side]?.cycles ?? []).map((c) => c.kind);
        const tag = (loops, kind) => loops.map((vertices, i) => ({
            vertices, hue: i, dark: kind[i] === 'boundary' || kind[i] === 'punch',
        }));
        return {
            source: polylines(source.positions(), tag(map.loops(false), report.surgery ? [] : kinds('source'))),
            target: polylines(target.positions(), tag(map.loops(true), kinds('target'))),
        };
    } finally {
        source.dispose();
        target.dispose();
    }
}

// Pants maps: the map's own source and target with each triangle's pants (the target's numbering
// on both, so partners share an index; -1 - k in marker k's cap), for the page's pants view.
function pantsFaces(map) {
    const source = map.source(), target = map.target();
    try {
        return {
            source: { positions: source.positions(), triangles: source.triangles(), labels: map.facePants(false) },
            target: { positions: target.positions(), triangles: target.triangles(), labels: map.facePants(true) },
        };
    } finally {
        source.dispose();
        target.dispose();
    }
}

function surfaceOf(mesh) {
    return { positions: mesh.positions(), triangles: mesh.triangles() };
}

function run({ source, target, curves, landmarks, surgery, method }) {
    const owned = [];
    try {
        post({ type: 'progress', stage: 'reading the meshes', fraction: 0 });
        const s = load(source, 'source');
        owned.push(s);
        const t = load(target, 'target');
        owned.push(t);
        const started = performance.now();
        const options = curves ? { method: 'curves', sourceCurves: curves.source, targetCurves: curves.target }
            : { method: method ?? 'auto', landmarks: landmarks ?? [], surgery: surgery ?? [] };
        const map = smap.SurfaceMap.create(s, t, options, (fraction) => {
            post({ type: 'progress', stage: 'mapping', fraction });
            return false;
        });
        owned.push(map);
        const mapSeconds = (performance.now() - started) / 1000;
        post({ type: 'progress', stage: 'transferring the texture', fraction: 1 });
        const result = map.transferTexture();
        owned.push(result);
        const glb = result.save('glb');
        const report = map.report();
        report.mapSeconds = mapSeconds;
        // Across a surgery the map's source is the given one without the pairs' one-rings.
        let shown = s;
        if (report.surgery) {
            shown = map.source();
            owned.push(shown);
        }
        const sourceData = renderData(shown);
        const targetData = renderData(result);
        const image = map.imagePositions();
        const dilatation = map.triangleDilatation(true);
        // Genus 0 has no loops; genus 1 draws each surface's own, genus >= 2 the map's pairs.
        const loops = report.construction === 'sphere' ? { source: [], target: [] }
            : report.construction === 'curves' ? curveLoops(map, s, t)
                : report.construction === 'pants' ? pantsLoops(map, report)
                : report.construction === 'hyperbolic' && report.homotopy_class
                    ? pairedLoops(map, s, t, report.homotopy_class.pairing)
                    : { source: systemLoops(s), target: systemLoops(t) };
        const loopBuffers = [...loops.source, ...loops.target].map((l) => l.points.buffer);
        const pants = report.construction === 'pants' ? pantsFaces(map) : null;
        const pantsBuffers = pants ? [pants.source, pants.target].flatMap((x) => [x.positions.buffer, x.triangles.buffer,
                                                                                  x.labels.buffer]) : [];
        // The given pair, which the feature curves index (the map's source may be a refinement,
        // the result a textured copy), and the map's forward table.
        const surfaces = { source: surfaceOf(s), target: surfaceOf(t) };
        const forward = map.forward();
        // What loading merged, skipped or welded, in the library's words.
        const loadNotes = { source: s.loadReport(), target: t.loadReport() };
        post({
            type: 'result', source: sourceData, target: targetData, image, dilatation, glb, report, loops, pants, surfaces, forward,
            curves: curves ?? null, landmarks: curves ? null : landmarks ?? [], method: method ?? 'auto', loadNotes,
            sourceName: source.name, targetName: target.name,
        }, [...buffersOf(sourceData), ...buffersOf(targetData), image.buffer, dilatation.buffer, glb.buffer, ...loopBuffers,
            ...[surfaces.source, surfaces.target].flatMap((x) => [x.positions.buffer, x.triangles.buffer]),
            forward.triangles.buffer, forward.barycentric.buffer, ...pantsBuffers]);
        // The page shows this pair now: its curves are picked on these meshes.
        owned.splice(owned.indexOf(s), 1);
        owned.splice(owned.indexOf(t), 1);
        keepPair(s, t);
    } finally {
        for (const o of owned.reverse()) o.dispose();
    }
}

function pairOnly(message) {
    loadPair(message);
    post({ type: 'pair' });
}

// --- the signature view --------------------------------------------------------------------

let surface = null;  // the signature view's mesh, kept between its messages

// The mesh a curve request is about: the main view's source or target, or the signature view's.
function meshOf(role) {
    if (role) {
        if (!pair) throw new Error('map a pair first: its source and target are the surfaces curves are put on');
        return pair[role];
    }
    if (!surface) throw new Error('load a surface first');
    return surface;
}

function points(mesh, cycle) {
    const positions = mesh.positions();
    const p = new Float64Array(3 * cycle.length);
    cycle.forEach((v, k) => p.set(positions.subarray(3 * v, 3 * v + 3), 3 * k));
    return p;
}

function loadSurface({ name, bytes }) {
    surface?.dispose();
    surface = null;
    surface = load({ name, bytes }, 'surface');
    const positions = surface.positions(), triangles = surface.triangles();
    post({ type: 'surface', name, positions, triangles, topology: surface.topology() },
        [positions.buffer, triangles.buffer]);
}

// The closed curve through the picked vertices: each pick joined to the next, and the last to the
// first, by smap.shortestPath; the vertex cycle with its first vertex not repeated, as
// smap.Signature.compute takes it. Whether it is simple is the signature's to say.
function pickedCurve({ picks, role }) {
    const mesh = meshOf(role);
    const cycle = [];
    picks.forEach((from, i) => {
        const path = smap.shortestPath(mesh, from, picks[(i + 1) % picks.length]);
        for (let k = 0; k + 1 < path.length; ++k) cycle.push(path[k]);
    });
    const p = points(mesh, cycle);
    post({ type: 'curve', source: 'picks', role, picks, cycle: Int32Array.from(cycle), points: p }, [p.buffer]);
}

function presetCurve({ axis, role }) {
    const mesh = meshOf(role);
    const cycle = smap.planeSection(mesh, axis);
    const p = points(mesh, cycle);
    post({ type: 'curve', source: 'preset', role, axis, cycle, points: p }, [cycle.buffer, p.buffer]);
}

// Points of given cycles (loaded from a CURVES.json) on the main view's source or target.
function curvePoints({ role, cycles }) {
    const mesh = meshOf(role), n = mesh.vertexCount;
    const bad = cycles.flat().find((v) => v < 0 || v >= n);
    if (bad !== undefined) throw new Error(`vertex ${bad} is not a vertex of the ${role} (${n} vertices)`);
    const list = cycles.map((c) => points(mesh, c));
    post({ type: 'curve-points', role, cycles, points: list }, list.map((p) => p.buffer));
}

function signatureOf({ id, cycle }) {
    const s = smap.Signature.compute(meshOf(), cycle, {}, (fraction) => {
        post({ type: 'progress', stage: 'signature', fraction });
        return false;
    });
    try {
        const samples = s.samples(), density = s.density();
        post({ type: 'signature', id, cycle, samples, density, info: s.info() }, [samples.buffer, density.buffer]);
    } finally {
        s.dispose();
    }
}

// The library's signature distance of two kept curves, from their samples (what it depends on).
function distanceOf({ first, second }) {
    const a = smap.Signature.fromSamples(first.samples);
    try {
        const b = smap.Signature.fromSamples(second.samples);
        try {
            post({ type: 'distance', first: first.id, second: second.id, fit: smap.signatureDistance(a, b) });
        } finally {
            b.dispose();
        }
    } finally {
        a.dispose();
    }
}

const handlers = { run, pair: pairOnly, 'curve-points': curvePoints, surface: loadSurface, curve: pickedCurve, preset: presetCurve, signature: signatureOf,
                   distance: distanceOf };

self.onmessage = async (event) => {
    const message = event.data;
    try {
        if (message.type === 'init') post({ type: 'ready', version: await init(message.wasmBase) });
        else handlers[message.type](message);
    } catch (e) {
        post({
            type: 'error',
            request: message.type,
            role: message.role ?? null,
            curves: Boolean(message.curves),
            message: e?.message ?? String(e),
            status: e?.status ?? null,
            statusName: e?.statusName ?? (e?.name || 'Error'),
        });
    }
};
