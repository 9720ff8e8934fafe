// smap demo page: picks the inputs, talks to the worker (worker.js) and draws with three.js
// (rendering.js); the landmarks clicked on the views are landmarks.js, the feature curves of the
// map by curves are feature_curves.js, the curve-signature view under the views is
// signature_view.js.
//
// The page's state is mirrored in document.body.dataset.state ('loading', 'ready', 'running',
// 'done', 'error') and in window.smapDemo, so automated tests can wait for a result and check it.
import * as THREE from 'three';
import { boundingRadius, buildGeometry, canvasPixels, colourCount, cornerArrays, drawnBox, isBackground, tubeMesh, View } from './rendering.js';
import { setupFeatureCurves } from './feature_curves.js';
import { parseLandmarksJson, setupLandmarks } from './landmarks.js';
import { saveFile } from './save_file.js';
import { setupSignatureView } from './signature_view.js';

const $ = (id) => document.getElementById(id);
const params = new URLSearchParams(location.search);
const wasmBase = new URL(params.get('wasm') ?? '../build-wasm/', location.href).href;
const dataBase = new URL(params.get('data') ?? '../data/', location.href).href;

const demo = {
    state: 'loading', error: null, report: null, targetTextured: false, runs: 0,
    loops: { source: 0, target: 0 },  // loops drawn per view
    convergence: null,                // { iterations, curves } when a curve is drawn
    forward: null,                    // the last map's forward table: { triangles, barycentric }
    image: null,                      // and its image positions (3 per source vertex)
    sourceVertices: 0,                // of the source shown (the map's own across a surgery)
    targetPositions: null,            // the given target's positions and triangles (what the
    targetTriangles: null,            // landmarks and the forward table index)
};
window.smapDemo = demo;
const signatureView = setupSignatureView({ wasmBase, dataBase });
let featureCurves = null;  // feature_curves.js, set up once the views and the worker exist
let landmarks = null;      // landmarks.js, likewise
const clickMode = () => document.querySelector('input[name="click-mode"]:checked').value;

function setState(state) {
    demo.state = state;
    document.body.dataset.state = state;
    const busy = state === 'running' || state === 'loading';
    $('run-sample').disabled = busy;
    $('run-files').disabled = busy || !(files.source && files.target);
    $('cancel').disabled = state !== 'running';
    featureCurves?.update();
    landmarks?.update();
}

function setStatus(text, fraction) {
    $('status').textContent = text;
    if (fraction !== undefined) $('progress').value = fraction;
}

// Readable text for a failure, with what to do about it.
function explain(error) {
    const m = error.message;
    if (error.curves) return explainCurves(error);
    switch (error.statusName) {
        case 'SMAP_ERROR_WRONG_TOPOLOGY':
            return `This pair cannot be mapped. ${m}\n\nThe map needs two closed surfaces of the same genus, ` +
                'each a single piece without holes (boundaries).';
        case 'SMAP_ERROR_NON_MANIFOLD_EDGE':
        case 'SMAP_ERROR_NON_MANIFOLD_VERTEX':
        case 'SMAP_ERROR_INCONSISTENT_ORIENTATION':
        case 'SMAP_ERROR_NON_ORIENTABLE':
        case 'SMAP_ERROR_DEGENERATE_FACE':
        case 'SMAP_ERROR_DUPLICATE_FACE':
        case 'SMAP_ERROR_EMPTY_MESH':
            return `The mesh is not a clean manifold surface: ${m}\n\nRepair it (for example with \`smap convert IN OUT --repair\`) and try again.`;
        case 'SMAP_ERROR_PARSE':
        case 'SMAP_ERROR_TRUNCATED':
        case 'SMAP_ERROR_UNSUPPORTED_FORMAT':
            return `The file could not be read: ${m}\n\nUse a .glb file or a self-contained .gltf (buffers and images embedded).`;
        default:
            return error.statusName && error.statusName !== 'Error' ? `${m} (${error.statusName})` : m;
    }
}

// A failure of the map by feature curves: the library's words, and what the curves need.
function explainCurves(error) {
    const m = error.message;
    switch (error.statusName) {
        case 'SMAP_ERROR_WRONG_TOPOLOGY':
            return `The map by feature curves cannot be made: ${m}\n\nIt needs two closed genus-0 surfaces whose ` +
                'curves cut each into disks and annuli: every patch bounded by one or two curves.';
        case 'SMAP_ERROR_INVALID_ARGUMENT':
        case 'SMAP_ERROR_INDEX_OUT_OF_RANGE':
            return `These curves cannot be used: ${m}\n\nPut as many curves on the target as on the source, each a simple ` +
                'closed curve apart from the others.';
        default:
            return `The map by feature curves failed: ${m}` + (error.statusName && error.statusName !== 'Error' ? ` (${error.statusName})` : '');
    }
}

function showError(error) {
    demo.error = error.message;
    $('error').textContent = explain(error);
    $('error').hidden = false;
    setStatus('failed', 0);
    setState('error');
}

function clearError() {
    demo.error = null;
    $('error').hidden = true;
}

window.addEventListener('error', (e) => showError({ message: e.message || String(e.error) }));
window.addEventListener('unhandledrejection', (e) => showError({ message: e.reason?.message ?? String(e.reason) }));

// --- rendering ------------------------------------------------------------------------------

async function textureOf(data) {
    if (!data.texture || !data.uvs) return null;
    const bitmap = await createImageBitmap(new Blob([data.texture], { type: data.textureType || 'image/png' }));
    const texture = new THREE.Texture(bitmap);
    texture.flipY = false;  // glTF texture coordinates: origin at the top-left
    texture.colorSpace = THREE.SRGBColorSpace;
    const wrap = { repeat: THREE.RepeatWrapping, 'clamp-to-edge': THREE.ClampToEdgeWrapping,
                   'mirrored-repeat': THREE.MirroredRepeatWrapping };
    texture.wrapS = wrap[data.textureWrap?.s] ?? THREE.RepeatWrapping;  // the glTF sampler's, as the library read it
    texture.wrapT = wrap[data.textureWrap?.t] ?? THREE.RepeatWrapping;
    texture.anisotropy = 4;
    texture.needsUpdate = true;
    return texture;
}

// D' to colour: 1 blue, 1.26 cyan, 1.59 yellow, 2 and more red (log scale).
function heatColour(d) {
    const x = Math.min(Math.max(Math.log2(Number.isFinite(d) ? d : 4), 0), 1) * 3;
    const stops = [[0.19, 0.31, 0.82], [0.19, 0.75, 0.75], [0.88, 0.88, 0.25], [0.88, 0.25, 0.13]];
    const i = Math.min(Math.floor(x), 2), t = x - i;
    return stops[i].map((s, k) => s + (stops[i + 1][k] - s) * t);
}

function heatColours(dilatation) {
    const colours = new Float32Array(9 * dilatation.length);
    dilatation.forEach((d, f) => {
        const c = heatColour(d);
        for (let k = 0; k < 3; ++k) colours.set(c, 9 * f + 3 * k);
    });
    return colours;
}

// The loops of one handle pair share a hue (on the source and, through the map's pairing, on the
// target), the second of the two darker. Pure colours under MeshBasicMaterial (no shading), so a
// test can find them.
const LOOP_HUES = [[255, 0, 200], [0, 200, 255], [255, 140, 0], [120, 0, 255], [0, 220, 90], [255, 40, 40]];

function loopColours(loops) {
    return loops.map(({ hue, dark }) => {
        const colour = LOOP_HUES[hue % LOOP_HUES.length];
        return dark ? colour.map((c) => Math.round(0.55 * c)) : colour;
    });
}

// Tubes along the loops, thick enough to see at any zoom the page starts with.
function loopGroup(loops, radius) {
    const group = new THREE.Group();
    const colours = loopColours(loops);
    loops.forEach((loop, i) => {
        const points = [];
        for (let k = 0; k + 3 <= loop.points.length - 3; k += 3) points.push(new THREE.Vector3().fromArray(loop.points, k));
        if (points.length >= 3) group.add(tubeMesh(points, true, radius, colours[i]));
    });
    return group;
}

const sourceView = new View($('source-view'));
const targetView = new View($('target-view'));
let current = null;  // the last result

function morphTo(t) {
    if (!current) return;
    // The loops lie on the source as it is; while it moves they would float off it.
    if (sourceView.overlay) sourceView.overlay.visible = t === 0 && $('loops').checked;
    if (sourceView.curves) sourceView.curves.visible = t === 0;
    const { source, image } = current;
    const p = new Float64Array(source.positions.length);
    for (let i = 0; i < p.length; ++i) p[i] = (1 - t) * source.positions[i] + t * image[i];
    const { cornerPositions, cornerNormals } = cornerArrays(p, source.triangles);
    const g = sourceView.mesh.geometry;
    g.attributes.position.array.set(cornerPositions);
    g.attributes.normal.array.set(cornerNormals);
    g.attributes.position.needsUpdate = true;
    g.attributes.normal.needsUpdate = true;
    g.computeBoundingSphere();
    landmarks.onMorph(t === 0 ? null : p);
}

// Overlay: the source's mesh (the same geometry, so the morph slider moves it) drawn as a
// wireframe in the target's view, and the source's own view hidden.
// The ghost shares the source view's geometry (freed by that view), so it is kept out of the
// views' overlay slots, which free their geometries; one material serves every result.
const ghost = new THREE.Mesh(undefined, new THREE.MeshBasicMaterial({ color: 0x263238, wireframe: true, transparent: true,
                                                                      opacity: 0.35 }));
function applyLayout(layout) {
    document.querySelector('.views').classList.toggle('overlay', layout === 'overlay');
    targetView.scene.remove(ghost);
    if (!current || layout !== 'overlay') return;
    ghost.geometry = sourceView.mesh.geometry;
    targetView.scene.add(ghost);
    if (Number($('morph').value) === 0) {
        $('morph').value = 1;
        morphTo(1);
    }
}

function applyHeatmap(on) {
    if (!current) return;
    targetView.mesh.material = on ? current.heatMaterial : current.targetMaterial;
}

// Pants maps: each surface's triangles in the colour of their pants (the library numbers the
// source's pants as the target's, so partners match), a marker's cap grey. Unshaded flat
// colours, distinct from the loops' hues, so a test can count them.
const PANTS_COLOURS = [[230, 159, 0], [86, 180, 233], [0, 158, 115], [240, 228, 66], [0, 114, 178], [204, 121, 167],
                       [150, 90, 40], [120, 120, 200]];
const CAP_COLOUR = [170, 170, 170];

function pantsGeometry(pants) {
    const geometry = buildGeometry(pants);
    const colours = new Float32Array(9 * pants.labels.length);
    const linear = (rgb) => {
        const c = new THREE.Color().setRGB(rgb[0] / 255, rgb[1] / 255, rgb[2] / 255, THREE.SRGBColorSpace);
        return [c.r, c.g, c.b];
    };
    const palette = PANTS_COLOURS.map(linear), cap = linear(CAP_COLOUR);
    pants.labels.forEach((k, f) => {
        const c = k >= 0 ? palette[k % palette.length] : cap;
        for (let j = 0; j < 3; ++j) colours.set(c, 9 * f + 3 * j);
    });
    geometry.setAttribute('color', new THREE.BufferAttribute(colours, 3));
    return geometry;
}

const pantsMaterial = new THREE.MeshBasicMaterial({ vertexColors: true });

// The pants view takes both views' meshes (the map's own source and target, which the cycles lie
// on); the morph and the heat map need the textured ones, so they wait while it is on.
function applyPants(on) {
    if (!current?.pants) return;
    if (on) {
        $('morph').value = 0;
        morphTo(0);
    }
    sourceView.mesh.geometry = on ? current.pants.source : current.sourceGeometry;
    sourceView.mesh.material = on ? pantsMaterial : current.sourceMaterial;
    targetView.mesh.geometry = on ? current.pants.target : current.targetGeometry;
    targetView.mesh.material = on ? pantsMaterial : $('heatmap').checked ? current.heatMaterial : current.targetMaterial;
    $('morph').disabled = on;
    $('heatmap').disabled = on;
    $('source-title').textContent = `source: ${current.sourceName}${on ? ', its pants' : ''}`;
    $('target-title').textContent = `target: ${current.targetName}, ` +
        (on ? 'its pants, each in the colour of its partner' : 'with the transferred texture');
    applyLayout($('layout').value);
}

// --- the convergence curve -----------------------------------------------------------------

const SVG = 'http://www.w3.org/2000/svg';
function svg(name, attributes, text) {
    const e = document.createElementNS(SVG, name);
    for (const [k, v] of Object.entries(attributes)) e.setAttribute(k, String(v));
    if (text !== undefined) e.textContent = text;
    return e;
}

// About `count` ticks at 1, 2 or 5 times a power of ten.
function niceTicks(lo, hi, count) {
    const raw = (hi - lo) / count;
    const power = 10 ** Math.floor(Math.log10(raw));
    const step = [1, 2, 5, 10].map((m) => m * power).find((s) => s >= raw);
    const ticks = [];
    for (let t = Math.ceil(lo / step - 1e-9) * step; t <= hi + 1e-9 * step; t += step) ticks.push(Math.abs(t) < 1e-12 * step ? 0 : t);
    return ticks;
}

const tickLabel = (v) => Number(v.toPrecision(6)).toString();

// One panel of the figure: series [{ name, colour, values }] against the iteration.
function curvePanel(x0, width, height, series, yLabel) {
    const g = svg('g', { class: 'panel', transform: `translate(${x0},0)` });
    const left = 62, right = width - 10, top = 24, bottom = height - 40;
    const values = series.flatMap((s) => s.values).filter(Number.isFinite);
    let lo = Math.min(...values), hi = Math.max(...values);
    const pad = hi > lo ? 0.05 * (hi - lo) : Math.max(Math.abs(lo) * 0.01, 1e-9);
    lo -= pad;
    hi += pad;
    const last = Math.max(1, Math.max(...series.map((s) => s.values.length)) - 1);
    const px = (i) => left + (right - left) * i / last;
    const py = (v) => bottom - (bottom - top) * (v - lo) / (hi - lo);
    for (const t of niceTicks(lo, hi, 4)) {
        g.append(svg('line', { x1: left, x2: right, y1: py(t), y2: py(t), stroke: '#e4e4e4' }));
        g.append(svg('line', { x1: left - 5, x2: left, y1: py(t), y2: py(t), stroke: '#333' }));
        g.append(svg('text', { x: left - 8, y: py(t) + 4, 'text-anchor': 'end' }, tickLabel(t)));
    }
    for (const t of niceTicks(0, last, 6).filter(Number.isInteger)) {
        g.append(svg('line', { x1: px(t), x2: px(t), y1: bottom, y2: bottom + 5, stroke: '#333' }));
        g.append(svg('text', { x: px(t), y: bottom + 17, 'text-anchor': 'middle' }, tickLabel(t)));
    }
    g.append(svg('path', { d: `M${left},${top}V${bottom}H${right}`, fill: 'none', stroke: '#333', class: 'axes' }));
    g.append(svg('text', { x: (left + right) / 2, y: height - 8, 'text-anchor': 'middle', class: 'axis-label' }, 'iteration'));
    g.append(svg('text', { x: 0, y: 0, 'text-anchor': 'middle', class: 'axis-label',
                           transform: `translate(12,${(top + bottom) / 2}) rotate(-90)` }, yLabel));
    let legendX = right;
    for (const s of [...series].reverse()) {
        legendX -= 8 * s.name.length + 30;
        g.append(svg('line', { x1: legendX, x2: legendX + 18, y1: 12, y2: 12, stroke: s.colour, 'stroke-width': 3 }));
        g.append(svg('text', { x: legendX + 22, y: 16, fill: s.colour }, s.name));
    }
    for (const s of series) {
        const points = s.values.map((v, i) => (Number.isFinite(v) ? `${px(i).toFixed(1)},${py(v).toFixed(1)}` : null)).filter(Boolean);
        g.append(svg('polyline', { points: points.join(' '), fill: 'none', stroke: s.colour, 'stroke-width': 2, class: 'curve',
                                   'data-series': s.name }));
    }
    return g;
}

// The report's history (genus >= 2: the initial map, then one entry per iteration); other
// constructions are not iterative and get a note instead of a figure.
function showConvergence(report) {
    const history = report.history;
    const figure = $('convergence');
    const plot = $('convergence-plot');
    if (!Array.isArray(history) || history.length === 0) {
        figure.hidden = true;
        plot.replaceChildren();
        demo.convergence = null;
        return;
    }
    const energy = { name: 'energy', colour: '#1e5ac8', values: history.map((h) => h.energy ?? NaN) };
    const mean = { name: "mean D'", colour: '#14963c', values: history.map((h) => h.mean_dilatation ?? NaN) };
    const max = { name: "max D'", colour: '#d2321e', values: history.map((h) => h.max_dilatation ?? NaN) };
    plot.replaceChildren(curvePanel(0, 380, 260, [energy], 'harmonic energy'), curvePanel(380, 380, 260, [mean, max], "D'"));
    figure.hidden = false;
    demo.convergence = { iterations: history.length - 1, curves: 3 };
}

const percent = (x) => `${(100 * x).toFixed(x < 0.1 ? 1 : 0)}%`;

// The quality report in words a non-specialist can act on.
function verdictWords(report, landmarkErrors) {
    const q = report.quality;
    const sentences = [];
    if (q.bijective)
        sentences.push('The map is one-to-one: every point of the target is covered exactly once and no triangle is turned ' +
                       'over, so the transferred texture has no folds, tears or gaps.');
    else
        sentences.push(`The map is not one-to-one (${q.verdict}): ` +
                       (q.flipped_triangles > 0 ? `${q.flipped_triangles} triangles are turned over, and the texture folds there. `
                                                : 'parts of the target are covered twice or not at all. ') +
                       'Pinning a few corresponding points with landmarks usually helps.');
    // D' is how much longer than wide a small circle's image is.
    const stretch = (d) => (d < 2 ? `by ${percent(d - 1)}` : `${d.toFixed(d < 10 ? 1 : 0)}-fold`);
    sentences.push(`Small circles become ellipses stretched ${stretch(q.mean_dilatation)} on average and ` +
                   `${stretch(q.max_dilatation)} at worst (D' 1 would keep them round; the distortion heat map shows where).`);
    if (landmarkErrors.length) {
        // Within 1% of the target's size a pinned point is on its partner, as far as the eye can tell.
        const worst = Math.max(...landmarkErrors);
        sentences.push(worst < 0.01
            ? `All ${landmarkErrors.length} pinned points land on their partners, the farthest ${(100 * worst).toFixed(2)}% ` +
              "of the target's size away."
            : `The pinned points land up to ${(100 * worst).toFixed(1)}% of the target's size from their partners ` +
              '(the list under the views gives each).');
    }
    return sentences.join(' ');
}

// What loading merged, skipped or welded (the library's load reports), where it did anything.
function loadNoteWords(notes, names) {
    const parts = ['source', 'target'].filter((r) => notes[r].trim())
        .map((r) => `${r} ${names[r]}:\n  ${notes[r].trim().split('\n').join('\n  ')}`);
    return parts.length ? `Reading the files: ${parts.join('\n')}` : '';
}

function formatReport(report) {
    const q = report.quality;
    const rows = [
        ['source', `${report.source.vertices} vertices, ${report.source.faces} triangles`],
        ['target', `${report.target.vertices} vertices, ${report.target.faces} triangles`],
        ['construction', report.construction ?? ''],
        ...(report.construction === 'sphere' ? [['alignment', report.alignment?.method ?? '']] : []),
        ...(report.construction === 'curves'
            ? [['patches', report.patches.map((p) => p.kind).join(', ')], ['curves paired by', report.pairing_origin]] : []),
        ...(Array.isArray(report.history)
            ? [['iterations', `${report.iterations}${report.converged ? ' (converged)' : ' (not converged)'}`]] : []),
        ["D' (mean / max)", `${q.mean_dilatation.toFixed(3)} / ${q.max_dilatation.toFixed(3)}`],
        ['area ratio', q.area_ratio.toFixed(4)],
        ['flipped triangles', String(q.flipped_triangles)],
        ['bijectivity', q.verdict],
        ['mapping time', `${report.mapSeconds.toFixed(2)} s`],
    ];
    const table = document.createElement('table');
    for (const [k, v] of rows) {
        const tr = table.insertRow();
        tr.insertCell().textContent = k;
        tr.insertCell().textContent = v;
    }
    $('report').replaceChildren(table);
}

async function showResult(message) {
    const sourceTexture = await textureOf(message.source);
    const targetTexture = await textureOf(message.target);
    const sourceMaterial = new THREE.MeshStandardMaterial({ map: sourceTexture, color: sourceTexture ? 0xffffff : 0xc8c8d0, roughness: 0.7 });
    const targetMaterial = new THREE.MeshStandardMaterial({ map: targetTexture, color: targetTexture ? 0xffffff : 0xc8c8d0, roughness: 0.7 });
    const heatMaterial = new THREE.MeshStandardMaterial({ vertexColors: true, roughness: 0.8 });
    const targetGeometry = buildGeometry(message.target);
    targetGeometry.setAttribute('color', new THREE.BufferAttribute(heatColours(message.dilatation), 3));
    const sourceGeometry = buildGeometry(message.source);
    if (current?.pants) {
        // The views free only the geometry they show: give them the textured ones back first.
        if (sourceView.mesh) sourceView.mesh.geometry = current.sourceGeometry;
        if (targetView.mesh) targetView.mesh.geometry = current.targetGeometry;
        current.pants.source.dispose();
        current.pants.target.dispose();
    }
    const pants = message.pants ? { source: pantsGeometry(message.pants.source), target: pantsGeometry(message.pants.target) }
        : null;
    current = { ...message, pants, sourceGeometry, targetGeometry, sourceMaterial, targetMaterial, heatMaterial };
    sourceView.show(sourceGeometry, sourceMaterial);
    targetView.show(targetGeometry, $('heatmap').checked ? heatMaterial : targetMaterial);
    $('source-title').textContent = `source: ${message.sourceName}`;
    $('target-title').textContent = `target: ${message.targetName}, with the transferred texture`;
    $('morph').value = 0;
    for (const id of ['morph', 'heatmap', 'download', 'loops']) $(id).disabled = false;
    $('pants').disabled = !pants;
    if (!pants) $('pants').checked = false;
    applyPants($('pants').checked);
    const radius = 0.009 * Math.max(boundingRadius(message.source.positions), boundingRadius(message.target.positions));
    sourceView.setOverlay(message.loops.source.length ? loopGroup(message.loops.source, radius) : null);
    targetView.setOverlay(message.loops.target.length ? loopGroup(message.loops.target, radius) : null);
    for (const view of [sourceView, targetView]) if (view.overlay) view.overlay.visible = $('loops').checked;
    demo.loops = { source: message.loops.source.length, target: message.loops.target.length };
    $('loops-note').hidden = demo.loops.source === 0;
    const homotopy = message.report.homotopy_class;
    $('loops-note').textContent = homotopy
        ? `Loops: each handle's handle loop (bright) and tunnel loop (dark) on both surfaces; the map sends each ` +
          `source handle onto the target handle of the same hue (pairing ${homotopy.pairing ?? 'with twists'}, ` +
          `from the ${homotopy.origin}).`
        : `Loops: each surface's own system of ${demo.loops.source} loops through one base point ` +
          "(smap.Loops 'system'), a loop and the one it crosses in one hue; the flat-torus map states no loops.";
    if (message.report.construction === 'curves')
        $('loops-note').textContent = 'Loops: the feature curves, a source curve and the target curve it is paired with in one hue.';
    formatReport(message.report);
    showConvergence(message.report);
    featureCurves.onResult(message);
    landmarks.onResult(message);
    $('verdict').textContent = verdictWords(message.report, landmarks.state.errors);
    const notes = loadNoteWords(message.loadNotes, { source: message.sourceName, target: message.targetName });
    $('load-notes').textContent = notes;
    $('load-notes').hidden = !notes;
    applyLayout($('layout').value);
    lastPair = runningPair;
    demo.report = message.report;
    demo.forward = message.forward;
    demo.image = message.image;
    demo.sourceVertices = message.source.positions.length / 3;
    demo.targetPositions = message.surfaces.target.positions;
    demo.targetTriangles = message.surfaces.target.triangles;
    demo.targetTextured = Boolean(targetTexture && message.target.uvs);
    demo.runs += 1;
    setStatus(`done: ${message.sourceName} -> ${message.targetName}`, 1);
    setState('done');
}

// --- the worker -------------------------------------------------------------------------------

// The worker: started at load and again after Cancel, which ends it (inside the library it cannot
// read messages) and loads the last pair into the new one, for its feature curves.
let worker = null;
let lastPair = null;     // { source, target }: the names and bytes of the pair shown
let runningPair = null;  // and of the pair being mapped
function startWorker(reload = null) {
    worker = new Worker(new URL('./worker.js', import.meta.url), { type: 'module' });
    worker.onerror = (e) => showError({ message: `the worker failed: ${e.message || 'could not start (see the browser console)'}` });
    worker.onmessage = (event) => {
        const m = event.data;
        if (m.type === 'ready') {
            // The pair goes to the worker once it is ready (it handles nothing before).
            if (reload) worker.postMessage({ type: 'pair', source: copyOf(reload.source), target: copyOf(reload.target) });
            else setStatus(`smap ${m.version} ready: pick a sample or two files`, 0);
            setState(current ? 'done' : 'ready');
        } else if (m.type === 'progress') {
            setStatus(`${m.stage}: ${Math.round(100 * m.fraction)}%`, m.fraction);
        } else if (m.type === 'result') {
            showResult(m).catch(showError);
        } else if (m.type === 'curve' || m.type === 'curve-points') {
            featureCurves.onMessage(m);
        } else if (m.type === 'error') {
            if (m.role) featureCurves.onFailure();
            showError(m);
        }
    };
    worker.postMessage({ type: 'init', wasmBase });
}

const copyOf = ({ name, bytes }) => ({ name, bytes: bytes.slice(0) });

// curves: the map by feature curves; otherwise landmarks ([[s, t], ...]), surgery pairs of source
// vertices ([[p, q], ...]) and the method chosen.
function run(source, target, curves = null, pairs = [], surgery = []) {
    clearError();
    runningPair = { source: copyOf(source), target: copyOf(target) };
    signatureView.setSource(source.name, source.bytes.slice(0));  // the bytes go to the worker
    setState('running');
    setStatus(curves ? 'mapping by feature curves' : pairs.length ? `mapping with ${pairs.length} landmark pairs` : 'starting', 0);
    worker.postMessage({ type: 'run', source, target, curves, landmarks: pairs, surgery, method: $('method').value },
                       [source.bytes, target.bytes]);
}

function cancel() {
    worker.terminate();
    featureCurves.state.waiting = 0;
    startWorker(lastPair);
    setStatus('cancelled; the last result stays shown', 0);
    setState('loading');
}

const busy = () => demo.state === 'running' || demo.state === 'loading';
landmarks = setupLandmarks({
    views: { source: sourceView, target: targetView },
    enabled: () => clickMode() === 'landmarks' && !busy(),
    remap: (pairs) => {
        if (lastPair) run(copyOf(lastPair.source), copyOf(lastPair.target), null, pairs);
    },
    onError: showError,
});
featureCurves = setupFeatureCurves({
    views: { source: sourceView, target: targetView },
    request: (message) => worker.postMessage(message),
    busy,
    clicksPick: () => clickMode() === 'curves',
    mapByCurves: (curves) => {
        if (!lastPair) return;
        run(copyOf(lastPair.source), copyOf(lastPair.target), curves);
    },
    onError: showError,
});
startWorker();

async function fetchSample(name) {
    const response = await fetch(new URL(name, dataBase));
    if (!response.ok) throw new Error(`could not fetch the bundled sample ${name}: HTTP ${response.status}`);
    return { name, bytes: await response.arrayBuffer() };
}

// A sample is 'SOURCE TARGET [landmarks=FILE] [surgery=FILE] [method=NAME]' (a surgery file holds
// pairs of source vertices, as the CLI's --surgery S.json).
$('run-sample').addEventListener('click', async () => {
    try {
        const [sourceName, targetName, ...extras] = $('sample-pair').value.split(' ');
        const extra = Object.fromEntries(extras.map((e) => e.split('=')));
        const [source, target] = await Promise.all([fetchSample(sourceName), fetchSample(targetName)]);
        let pairs = [];
        if (extra.landmarks) {
            const file = await fetchSample(extra.landmarks);
            pairs = parseLandmarksJson(new TextDecoder().decode(file.bytes)).map((p) => [p.source, p.target]);
        }
        let surgery = [];
        if (extra.surgery) {
            const file = await fetchSample(extra.surgery);
            surgery = parseLandmarksJson(new TextDecoder().decode(file.bytes)).map((p) => [p.source, p.target]);
        }
        $('method').value = extra.method ?? 'auto';
        run(source, target, null, pairs, surgery);
    } catch (e) {
        showError(e);
    }
});

const files = { source: null, target: null };
async function readFile(file) { return { name: file.name, bytes: await file.arrayBuffer() }; }

// The views keep showing the last result (and its names) until a new one arrives.
function pick(role, file) {
    files[role] = file;
    setStatus(`${role}: ${file.name}` + (files.source && files.target ? ' (press Map)' : ''));
    setState(demo.state);
}

$('source-file').addEventListener('change', (e) => e.target.files[0] && pick('source', e.target.files[0]));
$('target-file').addEventListener('change', (e) => e.target.files[0] && pick('target', e.target.files[0]));
$('run-files').addEventListener('click', async () => {
    try {
        run(await readFile(files.source), await readFile(files.target));
    } catch (e) {
        showError(e);
    }
});

for (const role of ['source', 'target']) {
    const panel = $(`${role}-panel`);
    panel.addEventListener('dragover', (e) => { e.preventDefault(); panel.classList.add('dragover'); });
    panel.addEventListener('dragleave', () => panel.classList.remove('dragover'));
    panel.addEventListener('drop', (e) => {
        e.preventDefault();
        panel.classList.remove('dragover');
        const dropped = [...e.dataTransfer.files];
        if (dropped.length >= 2) {
            pick('source', dropped[0]);
            pick('target', dropped[1]);
        } else if (dropped.length === 1) {
            pick(role, dropped[0]);
        }
        if (files.source && files.target && demo.state !== 'running') $('run-files').click();
    });
}

$('cancel').addEventListener('click', cancel);
$('morph').addEventListener('input', (e) => morphTo(Number(e.target.value)));
$('heatmap').addEventListener('change', (e) => applyHeatmap(e.target.checked));
$('pants').addEventListener('change', (e) => applyPants(e.target.checked));
$('layout').addEventListener('change', (e) => applyLayout(e.target.value));
$('loops').addEventListener('change', (e) => {
    if (sourceView.overlay) sourceView.overlay.visible = e.target.checked && Number($('morph').value) === 0;
    if (targetView.overlay) targetView.overlay.visible = e.target.checked;
});
$('download').addEventListener('click', () => {
    if (!current) return;
    saveFile(current.glb, current.targetName.replace(/\.(glb|gltf)$/i, '') + '-textured.glb', 'model/gltf-binary');
});

// Test hook: where a vertex of the given source or target is drawn, CSS pixels inside its canvas.
demo.screenOf = (role, vertex) => landmarks.screenOf(role, vertex);

const viewPixels = (which) => canvasPixels($(which === 'source' ? 'source-view' : 'target-view'));

// Test hook: pixel statistics of a view's canvas (how much is not background, how many colours).
demo.canvasStats = (which) => {
    const data = viewPixels(which);
    let covered = 0;
    const colours = new Set();
    for (let i = 0; i < data.length; i += 4) {
        if (isBackground(data, i)) continue;
        ++covered;
        colours.add(((data[i] >> 5) << 6) | ((data[i + 1] >> 5) << 3) | (data[i + 2] >> 5));
    }
    return { pixels: data.length / 4, covered, colours: colours.size };
};

// Test hook: points where a view draws the surface, in CSS pixels inside its canvas: per
// fraction (fx, fy) of the bounding box of the pixels that are not background, the drawn pixel
// nearest that spot along the rows and columns through it.
demo.drawnPoints = (which, fractions) => {
    const canvas = $(which === 'source' ? 'source-view' : 'target-view');
    const { box, data, scale } = drawnBox(canvas);
    if (!box) return [];
    const w = canvas.width, h = canvas.height;
    const drawn = (x, y) => x >= 0 && y >= 0 && x < w && y < h && !isBackground(data, 4 * (y * w + x));
    return fractions.map(([fx, fy]) => {
        const px = Math.round(box.x0 + fx * (box.x1 - box.x0)), py = Math.round(box.y0 + fy * (box.y1 - box.y0));
        for (let d = 0; d < 40; ++d)
            for (const [dx, dy] of [[d, 0], [-d, 0], [0, d], [0, -d]])
                if (drawn(px + dx, py + dy)) return { x: (px + dx) * scale, y: (py + dy) * scale };
        return { x: px * scale, y: py * scale };
    });
};

// Test hook: pixels of a view drawn in a loop colour (exact, since the loops are unshaded).
demo.loopPixels = (which) => {
    const data = viewPixels(which);
    const wanted = LOOP_HUES.flatMap((h) => [h, h.map((c) => Math.round(0.55 * c))]);
    let count = 0;
    for (let i = 0; i < data.length; i += 4)
        if (wanted.some(([r, g, b]) => Math.abs(data[i] - r) <= 3 && Math.abs(data[i + 1] - g) <= 3 && Math.abs(data[i + 2] - b) <= 3)) ++count;
    return count;
};

// Test hook: the pants colours drawn in a view (an index counts with more than 200 pixels).
demo.pantsColours = (which) => {
    const data = viewPixels(which);
    return PANTS_COLOURS.flatMap((c, k) => (colourCount(data, c) > 200 ? [k] : []));
};

// Test hook: the loop hues drawn in a view (a hue counts with more than 20 pixels, bright or dark).
demo.loopHues = (which) => {
    const data = viewPixels(which);
    const counts = LOOP_HUES.map((h) => colourCount(data, h) + colourCount(data, h.map((c) => Math.round(0.55 * c))));
    return counts.flatMap((n, k) => (n > 20 ? [k] : []));
};

setState('loading');
