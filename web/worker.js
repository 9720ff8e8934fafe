// smap demo worker: loads the wasm module and does all the mapping off the main thread, so the
// page stays responsive. Protocol (postMessage):
//   in  {type: 'init', wasmBase}                         -> out {type: 'ready', version}
//   in  {type: 'run', source: {name, bytes}, target: {name, bytes}}
//       -> out {type: 'progress', stage, fraction} ... then {type: 'result', ...} (see run)
//   any failure -> out {type: 'error', message, status, statusName}
// The glTF reading, the mapping and the loops are smap's own; nothing here parses files.

let smap = null;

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

function run({ source, target }) {
    const owned = [];
    try {
        post({ type: 'progress', stage: 'reading the meshes', fraction: 0 });
        const s = load(source, 'source');
        owned.push(s);
        const t = load(target, 'target');
        owned.push(t);
        const started = performance.now();
        const map = smap.SurfaceMap.create(s, t, {}, (fraction) => {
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
        const sourceData = renderData(s);
        const targetData = renderData(result);
        const image = map.imagePositions();
        const dilatation = map.triangleDilatation(true);
        // Genus 0 has no loops; genus 1 draws each surface's own, genus >= 2 the map's pairs.
        const loops = report.construction === 'sphere' ? { source: [], target: [] }
            : report.construction === 'hyperbolic' && report.homotopy_class
                ? pairedLoops(map, s, t, report.homotopy_class.pairing)
                : { source: systemLoops(s), target: systemLoops(t) };
        const loopBuffers = [...loops.source, ...loops.target].map((l) => l.points.buffer);
        post({
            type: 'result', source: sourceData, target: targetData, image, dilatation, glb, report, loops,
            sourceName: source.name, targetName: target.name,
        }, [...buffersOf(sourceData), ...buffersOf(targetData), image.buffer, dilatation.buffer, glb.buffer, ...loopBuffers]);
    } finally {
        for (const o of owned.reverse()) o.dispose();
    }
}

self.onmessage = async (event) => {
    const message = event.data;
    try {
        if (message.type === 'init') post({ type: 'ready', version: await init(message.wasmBase) });
        else if (message.type === 'run') run(message);
    } catch (e) {
        post({
            type: 'error',
            message: e?.message ?? String(e),
            status: e?.status ?? null,
            statusName: e?.statusName ?? (e?.name || 'Error'),
        });
    }
};
