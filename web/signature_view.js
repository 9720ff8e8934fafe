// smap demo: the curve-signature view. On a surface (the source of the last map, or a bundled
// sample) the user picks a closed curve, by clicking points (each joined to the next by a
// shortest edge path, the last back to the first) or by a plane-section preset; its signature is
// computed in a worker of the view's own (so Cancel can stop it by ending that worker) and
// plotted: Psi(theta) and the fingerprint density Psi'(theta) on [0, 2 pi]. Several curves are
// kept and overlaid in their hues, and the signature distance of two of them is shown.
//
// Every decision is the library's (worker.js calls smap.shortestPath, smap.planeSection,
// smap.Signature.compute and smap.signatureDistance); this file picks vertices, draws and plots.
// Its state is mirrored in window.smapDemo.signature for the tests.
import * as THREE from 'three';
import { AXIS_NAMES, CURVE_HUES as HUES, css, curveOverlay, VertexPicker } from './curve_picking.js';
import { boundingRadius, buildGeometry, canvasPixels, colourCount, drawnBox, View } from './rendering.js';

const $ = (id) => document.getElementById(id);


// Readable text for a failure of the view's worker, with what to do about it.
function explain(error) {
    const m = error.message;
    switch (error.statusName) {
        case 'SMAP_ERROR_WRONG_TOPOLOGY':
            return `This surface has no curve signatures: ${m}.`;
        case 'SMAP_ERROR_INVALID_ARGUMENT':
        case 'SMAP_ERROR_INDEX_OUT_OF_RANGE':
            return error.request === 'signature'
                ? `This curve cannot be used: ${m}.\n\nA curve must be simple: the paths between consecutive picks ` +
                  'may not cross or run back over each other. Pick the points around a loop, in order.'
                : m;
        case 'SMAP_ERROR_PARSE':
        case 'SMAP_ERROR_TRUNCATED':
        case 'SMAP_ERROR_UNSUPPORTED_FORMAT':
            return `The file could not be read: ${m}`;
        default:
            return error.statusName && error.statusName !== 'Error' ? `${m} (${error.statusName})` : m;
    }
}

// --- the plot -------------------------------------------------------------------------------

const TWO_PI = 2 * Math.PI;
// Multiples of pi / 2 as tick labels.
function piLabel(quarter) {
    return ['0', '\u03c0/2', '\u03c0', '3\u03c0/2', '2\u03c0', '5\u03c0/2', '3\u03c0', '7\u03c0/2', '4\u03c0'][quarter] ??
        `${quarter / 2}\u03c0`;
}

// About `count` ticks at 1, 2 or 5 times a power of ten.
function niceTicks(lo, hi, count) {
    const raw = (hi - lo) / count;
    const power = 10 ** Math.floor(Math.log10(raw));
    const step = [1, 2, 5, 10].map((m) => m * power).find((s) => s >= raw);
    const ticks = [];
    for (let t = Math.ceil(lo / step - 1e-9) * step; t <= hi + 1e-9 * step; t += step) ticks.push(Number(t.toPrecision(6)));
    return ticks;
}

// One panel: series [{ values, hue }] against theta = 2 pi k / N on [0, 2 pi], y on [lo, hi]
// with ticks yTicks ([value, label]); returns the panel's extent for the state.
function drawPanel(ctx, box, series, lo, hi, yTicks, yLabel) {
    const { left, top, width, height } = box;
    const px = (theta) => left + width * theta / TWO_PI;
    const py = (v) => top + height - height * (v - lo) / (hi - lo);
    ctx.strokeStyle = '#e4e4e4';
    ctx.lineWidth = 1;
    ctx.fillStyle = '#333';
    ctx.font = '11px system-ui, sans-serif';
    ctx.textAlign = 'right';
    ctx.textBaseline = 'middle';
    for (const [v, label] of yTicks) {
        ctx.beginPath();
        ctx.moveTo(left, py(v));
        ctx.lineTo(left + width, py(v));
        ctx.stroke();
        ctx.fillText(label, left - 6, py(v));
    }
    ctx.textAlign = 'center';
    ctx.textBaseline = 'top';
    for (let q = 0; q <= 4; ++q) {
        ctx.beginPath();
        ctx.strokeStyle = '#333';
        ctx.moveTo(px(q * Math.PI / 2), top + height);
        ctx.lineTo(px(q * Math.PI / 2), top + height + 4);
        ctx.stroke();
        ctx.fillText(piLabel(q), px(q * Math.PI / 2), top + height + 6);
    }
    ctx.strokeStyle = '#333';
    ctx.beginPath();
    ctx.moveTo(left, top);
    ctx.lineTo(left, top + height);
    ctx.lineTo(left + width, top + height);
    ctx.stroke();
    ctx.fillText('\u03b8', left + width / 2, top + height + 20);
    ctx.save();
    ctx.translate(left - 44, top + height / 2);
    ctx.rotate(-Math.PI / 2);
    ctx.textBaseline = 'middle';
    ctx.fillText(yLabel, 0, 0);
    ctx.restore();
    ctx.save();
    ctx.beginPath();
    ctx.rect(left, top, width, height);
    ctx.clip();
    ctx.lineWidth = 2;
    for (const { values, hue } of series) {
        ctx.strokeStyle = css(hue);
        ctx.beginPath();
        values.forEach((v, k) => (k ? ctx.lineTo : ctx.moveTo).call(ctx, px(TWO_PI * k / values.length), py(v)));
        ctx.stroke();
    }
    ctx.restore();
}

// Psi of every shown curve (upper panel, 0 to 4 pi: samples[0] is in [0, 2 pi) and Psi rises by
// less than 2 pi) and its density (lower panel, 0 to the largest value), with the names in their
// hues. Returns what was drawn.
function drawPlot(canvas, curves) {
    const ratio = Math.min(window.devicePixelRatio || 1, 2);
    const cssWidth = canvas.clientWidth || 600, cssHeight = canvas.clientHeight || 420;
    canvas.width = Math.round(cssWidth * ratio);
    canvas.height = Math.round(cssHeight * ratio);
    const ctx = canvas.getContext('2d');
    ctx.setTransform(ratio, 0, 0, ratio, 0, 0);
    ctx.fillStyle = '#fff';
    ctx.fillRect(0, 0, cssWidth, cssHeight);
    const left = 62, right = 12, legend = 20 + 16 * Math.ceil(curves.length / 3);
    const width = Math.max(cssWidth - left - right, 40);
    const panel = (cssHeight - legend - 2 * 40) / 2;
    const psi = curves.map((c) => ({ values: c.samples, hue: c.hue }));
    const density = curves.map((c) => ({ values: c.density, hue: c.hue }));
    const densityMax = Math.max(1, ...curves.flatMap((c) => Array.from(c.density))) * 1.05;
    const psiTicks = [0, 1, 2, 3, 4].map((h) => [h * Math.PI, piLabel(2 * h)]);
    drawPanel(ctx, { left, top: legend, width, height: panel }, psi, 0, 4 * Math.PI, psiTicks, '\u03a8(\u03b8)');
    const densityTicks = niceTicks(0, densityMax, 4).map((v) => [v, String(v)]);
    drawPanel(ctx, { left, top: legend + panel + 40, width, height: panel }, density, 0, densityMax, densityTicks,
        "\u03a8'(\u03b8) density");
    ctx.font = '12px system-ui, sans-serif';
    ctx.textAlign = 'left';
    ctx.textBaseline = 'middle';
    const column = width / 3;
    curves.forEach((c, i) => {
        const x = left + column * (i % 3), y = 10 + 16 * Math.floor(i / 3);
        ctx.fillStyle = css(c.hue);
        ctx.fillRect(x, y - 2, 16, 4);
        ctx.fillText(c.name, x + 22, y);
    });
    if (curves.length === 0) {
        const text = 'no signature yet: pick a curve and press Compute';
        const x = left + width / 2, y = legend + 0.375 * panel, w = ctx.measureText(text).width + 12;  // between 2 pi and 3 pi
        ctx.fillStyle = '#fff';
        ctx.fillRect(x - w / 2, y - 9, w, 18);
        ctx.fillStyle = '#777';
        ctx.textAlign = 'center';
        ctx.fillText(text, x, y);
    }
    return { curves: curves.length, thetaRange: [0, TWO_PI], psiRange: [0, 4 * Math.PI], densityRange: [0, densityMax],
             names: curves.map((c) => c.name) };
}

// --- the view -------------------------------------------------------------------------------

export function setupSignatureView({ wasmBase, dataBase }) {
    const view = new View($('sig-view'));
    const state = {
        state: 'loading', error: null, surface: null, picks: [], cycle: [], curveSource: null, curves: [],
        distance: null, plot: null, progress: 0,
    };
    window.smapDemo.signature = state;
    let worker = null, ready = null, surfaceBytes = null, radius = 0.01, nextId = 1, named = { picks: 0 };
    let lastSource = null, epoch = 0;
    const pending = [];  // resolvers of the request the worker answers next

    function setState(s) {
        state.state = s;
        $('signature-view').dataset.state = s;
        const busy = s === 'loading' || s === 'busy';
        const loaded = Boolean(state.surface);
        $('sig-load').disabled = busy;
        $('sig-preset-use').disabled = busy || !loaded;
        $('sig-undo').disabled = busy || state.picks.length === 0;
        $('sig-clear').disabled = busy || state.picks.length === 0;
        $('sig-compute').disabled = busy || !loaded || (state.cycle.length === 0 && state.picks.length === 0);
        $('sig-cancel').disabled = s !== 'busy';
        $('sig-distance').disabled = busy || state.curves.length < 1;
    }

    function setStatus(text, fraction) {
        $('sig-status').textContent = text;
        if (fraction !== undefined) $('sig-progress').value = fraction;
    }

    function showError(error) {
        state.error = error.message;
        $('sig-error').textContent = explain(error);
        $('sig-error').hidden = false;
        setStatus('failed', 0);
        setState('error');
    }

    function clearError() {
        state.error = null;
        $('sig-error').hidden = true;
    }

    // The view's worker: started on first use and again after Cancel (which ends it). Messages are
    // answered in order, so each request waits for the next answer that is not a progress report.
    function startWorker() {
        worker = new Worker(new URL('./worker.js', import.meta.url), { type: 'module' });
        worker.onerror = (e) => showError({ message: `the signature worker failed: ${e.message || 'could not start'}` });
        worker.onmessage = (event) => {
            const m = event.data;
            if (m.type === 'progress') {
                state.progress = m.fraction;
                setStatus(`computing the signature: ${Math.round(100 * m.fraction)}%`, m.fraction);
                return;
            }
            const next = pending.shift();
            if (next) (m.type === 'error' ? next.reject : next.resolve)(m);
        };
        ready = request({ type: 'init', wasmBase });
        return ready;
    }

    function request(message, transfer = []) {
        return new Promise((resolve, reject) => {
            pending.push({ resolve, reject });
            worker.postMessage(message, transfer);
        });
    }

    // A request to the current worker; one that Cancel overtook while it waited is dropped.
    async function call(message, transfer) {
        const generation = epoch;
        if (!worker) await startWorker();
        else await ready;
        if (generation !== epoch) throw { message: 'cancelled', cancelled: true };
        return request(message, transfer);
    }

    // --- drawing on the surface

    function curveGroup() {
        return curveOverlay({ curves: state.curves.filter((c) => c.shown), pending: state.cyclePoints, picks: state.picks,
                              positions: state.surface?.positions, radius });
    }

    function redraw() {
        view.setOverlay(curveGroup());
        state.plot = drawPlot($('sig-plot'), state.curves.filter((c) => c.shown));
        listCurves();
        $('sig-picks').textContent = state.curveSource === 'preset'
            ? `preset: ${state.cycle.length} vertices`
            : `${state.picks.length} point${state.picks.length === 1 ? '' : 's'} picked` +
              (state.cycle.length ? `, closed curve of ${state.cycle.length} vertices` : '');
    }

    function listCurves() {
        const rows = state.curves.map((c) => {
            const row = document.createElement('li');
            const shown = document.createElement('input');
            shown.type = 'checkbox';
            shown.checked = c.shown;
            shown.id = `sig-show-${c.id}`;
            shown.addEventListener('change', () => { c.shown = shown.checked; redraw(); });
            const label = document.createElement('label');
            label.htmlFor = shown.id;
            const swatch = document.createElement('span');
            swatch.className = 'swatch';
            swatch.style.background = css(c.hue);
            label.append(swatch, ` ${c.name} (${c.cycle.length} vertices)`);
            const remove = document.createElement('button');
            remove.textContent = 'Remove';
            remove.setAttribute('aria-label', `remove ${c.name}`);
            remove.addEventListener('click', () => {
                state.curves = state.curves.filter((k) => k !== c);
                if (state.distance && [state.distance.first, state.distance.second].includes(c.id)) state.distance = null;
                showDistance();
                redraw();
                setState(state.state);
            });
            row.append(shown, label, ' ', remove);
            return row;
        });
        $('sig-curves').replaceChildren(...rows);
        for (const id of ['sig-first', 'sig-second']) {
            const select = $(id), previous = select.value;
            select.replaceChildren(...state.curves.map((c) => new Option(c.name, String(c.id))));
            if (state.curves.some((c) => String(c.id) === previous)) select.value = previous;
        }
        if (state.curves.length > 1 && $('sig-first').value === $('sig-second').value)
            $('sig-second').value = String(state.curves[state.curves.length - 1].id);
    }

    function showDistance() {
        const d = state.distance;
        if (!d) {
            $('sig-distance-value').textContent = '';
            return;
        }
        const name = (id) => state.curves.find((c) => c.id === id)?.name ?? '?';
        $('sig-distance-value').textContent =
            `d(${name(d.first)}, ${name(d.second)}) = ${d.distance.toPrecision(4)} (RMS, radians, modulo Moebius)`;
    }

    // --- actions

    async function loadSurface(name, bytes) {
        clearError();
        setState('loading');
        setStatus(`loading ${name}`, 0);
        surfaceBytes = { name, bytes: bytes.slice(0) };
        const m = await call({ type: 'surface', name, bytes }, [bytes]);
        state.surface = { name: m.name, positions: m.positions, triangles: m.triangles, topology: m.topology,
                          vertices: m.topology.vertices, genus: m.topology.genus };
        state.picks = [];
        state.cycle = [];
        state.cyclePoints = null;
        state.curveSource = null;
        state.curves = [];
        state.distance = null;
        named = { picks: 0 };
        radius = 0.006 * boundingRadius(m.positions);
        view.show(buildGeometry(m), new THREE.MeshStandardMaterial({ color: 0xc8c8d0, roughness: 0.7 }));
        picker.setSurface(m.positions, m.triangles);
        $('sig-title').textContent = `${m.name}: ${m.topology.vertices} vertices, genus ${m.topology.genus}`;
        showDistance();
        redraw();
        setStatus(`${m.name} loaded: click points on it, or use a preset`, 0);
        setState('ready');
    }

    async function updateCurve() {
        if (state.picks.length === 0) {
            state.cycle = [];
            state.cyclePoints = null;
            state.curveSource = null;
            redraw();
            setState('ready');
            return;
        }
        const m = await call({ type: 'curve', picks: state.picks });
        state.cycle = Array.from(m.cycle);
        state.cyclePoints = m.points;
        state.curveSource = 'picks';
        redraw();
        setState('ready');
    }

    async function usePreset(axis) {
        clearError();
        setState('busy');
        const m = await call({ type: 'preset', axis });
        state.picks = [];
        state.cycle = Array.from(m.cycle);
        state.cyclePoints = m.points;
        state.curveSource = 'preset';
        state.presetAxis = axis;
        redraw();
        setStatus(`plane section across the ${AXIS_NAMES[axis]} axis: ${state.cycle.length} vertices; press Compute`, 0);
        setState('ready');
    }

    async function compute() {
        clearError();
        if (state.curveSource !== 'preset' && state.picks.length < 3) {
            showError({ message: `Too few points: ${state.picks.length} picked. A closed curve needs at least 3 ` +
                                 'points around it (or use a preset).' });
            return;
        }
        const id = nextId++;
        const name = state.curveSource === 'preset' ? `section ${AXIS_NAMES[state.presetAxis]} axis`
            : `picked ${++named.picks}`;
        setState('busy');
        setStatus('computing the signature', 0);
        const started = performance.now();
        const m = await call({ type: 'signature', id, cycle: Int32Array.from(state.cycle) });
        const hue = HUES[(id - 1) % HUES.length];
        state.curves.push({ id, name, hue, shown: true, cycle: Array.from(m.cycle), points: state.cyclePoints,
                            samples: m.samples, density: m.density, info: m.info,
                            seconds: (performance.now() - started) / 1000 });
        state.picks = [];
        state.cycle = [];
        state.cyclePoints = null;
        state.curveSource = null;
        redraw();
        setStatus(`signature of ${name}: ${m.samples.length} samples in ${((performance.now() - started) / 1000).toFixed(2)} s`, 1);
        setState('ready');
    }

    async function distance() {
        clearError();
        const first = state.curves.find((c) => String(c.id) === $('sig-first').value);
        const second = state.curves.find((c) => String(c.id) === $('sig-second').value);
        if (!first || !second) return;
        setState('busy');
        const m = await call({ type: 'distance', first: { id: first.id, samples: first.samples },
                                second: { id: second.id, samples: second.samples } });
        state.distance = { first: m.first, second: m.second, distance: m.fit.distance, fit: m.fit };
        showDistance();
        setStatus('signature distance computed', 1);
        setState('ready');
    }

    // Cancel: the worker is inside the library and cannot read messages, so it is ended and a
    // new one loads the surface again.
    async function cancel() {
        epoch += 1;
        worker?.terminate();
        worker = null;
        for (const p of pending.splice(0)) p.reject({ message: 'cancelled', cancelled: true });
        setStatus('cancelled', 0);
        const { name, bytes } = surfaceBytes;
        const keep = { curves: state.curves, picks: state.picks, cycle: state.cycle, cyclePoints: state.cyclePoints,
                       curveSource: state.curveSource, distance: state.distance };
        await loadSurface(name, bytes);
        Object.assign(state, keep);
        showDistance();
        redraw();
        setStatus('cancelled; the surface is loaded again', 0);
        setState('ready');
    }

    const guard = (fn) => (...args) => fn(...args).catch((e) => { if (!e?.cancelled) showError(e); });

    // --- picking: a click (not a drag) on the surface adds its nearest corner of the hit triangle

    const canvas = $('sig-view');
    const picker = new VertexPicker(view, {
        enabled: () => Boolean(view.mesh && state.surface) && state.state !== 'busy' && state.state !== 'loading',
        onPick(vertex) {
            clearError();
            if (state.curveSource === 'preset') state.curveSource = null;
            state.picks.push(vertex);
            setState('busy');
            guard(updateCurve)();
        },
    });

    async function fetchSample(name) {
        const response = await fetch(new URL(name, dataBase));
        if (!response.ok) throw new Error(`could not fetch the bundled sample ${name}: HTTP ${response.status}`);
        return response.arrayBuffer();
    }

    $('sig-load').addEventListener('click', guard(async () => {
        const choice = $('sig-surface').value;
        if (choice === 'source') {
            if (!lastSource) throw new Error('no map has run yet: its source is the surface this choice loads');
            await loadSurface(lastSource.name, lastSource.bytes.slice(0));
        } else {
            await loadSurface(choice, await fetchSample(choice));
        }
    }));
    $('sig-preset-use').addEventListener('click', guard(() => usePreset(Number($('sig-preset').value))));
    $('sig-undo').addEventListener('click', guard(async () => { state.picks.pop(); await updateCurve(); }));
    $('sig-clear').addEventListener('click', guard(async () => { state.picks = []; await updateCurve(); }));
    $('sig-compute').addEventListener('click', guard(compute));
    $('sig-cancel').addEventListener('click', guard(cancel));
    $('sig-distance').addEventListener('click', guard(distance));
    new ResizeObserver(() => { state.plot = drawPlot($('sig-plot'), state.curves.filter((c) => c.shown)); }).observe($('sig-plot'));

    // Test hook: the box (CSS pixels, relative to the canvas) of the pixels the surface covers.
    state.coverage = () => {
        const { box, scale } = drawnBox(canvas);
        return box && { left: box.x0 * scale, top: box.y0 * scale, right: box.x1 * scale, bottom: box.y1 * scale };
    };
    // Test hook: pixels of the surface view in a kept curve's hue.
    state.hueCount = (index) => colourCount(canvasPixels(canvas), HUES[index % HUES.length]);

    // Test hook: pixels of the plot in a kept curve's hue.
    state.plotHueCount = (index) => {
        const plot = $('sig-plot');
        return colourCount(plot.getContext('2d').getImageData(0, 0, plot.width, plot.height).data, HUES[index % HUES.length]);
    };

    state.plot = drawPlot($('sig-plot'), []);
    setState('idle');
    setStatus('choose a surface and press Load', 0);

    return {
        // The page's last map source, offered as the surface "the source of the last map".
        setSource(name, bytes) {
            lastSource = { name, bytes };
            $('sig-surface-source').disabled = false;
            $('sig-surface-source').textContent = `the source of the last map (${name})`;
        },
    };
}
