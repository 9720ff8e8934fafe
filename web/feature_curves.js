// smap demo: feature curves on the main view's source and target, and the map by them
// (segmentation transfer, section 3.3 of the dissertation). Curves are picked as in the signature
// view (curve_picking.js: clicks joined by smap.shortestPath, or a plane-section preset), kept per
// surface in the order they were added, saved and loaded as the CLI's CURVES.json, and handed to
// the page's map (SurfaceMap.create with sourceCurves and targetCurves, in the worker). The
// pairing, the reversed curves and every refusal are the library's: this file keeps lists,
// draws and words the report.
//
// Its state is mirrored in window.smapDemo.featureCurves for the tests.
import { AXIS_NAMES, CURVE_HUES, curveOverlay, curvesJson, parseCurvesJson, VertexPicker } from './curve_picking.js';
import { boundingRadius } from './rendering.js';
import { saveFile } from './save_file.js';

const $ = (id) => document.getElementById(id);
const ROLES = ['source', 'target'];

// views: { source, target } (rendering.js Views); request(message): posts to the page's worker;
// busy(): whether the page is mapping; clicksPick(): whether clicks on the views pick curve
// points now (they may place landmarks instead); mapByCurves({ source, target }): runs the map
// with these cycles; onError(error): shows a failure.
export function setupFeatureCurves({ views, request, busy, clicksPick, mapByCurves, onError }) {
    const blank = () => ({ name: null, curves: [], picks: [], pending: null, radius: 0.01 });
    const state = { source: blank(), target: blank(), mapped: null, waiting: 0 };
    window.smapDemo.featureCurves = state;
    const role = () => $('curve-role').value;

    const pickers = {};
    for (const r of ROLES) {
        pickers[r] = new VertexPicker(views[r], {
            enabled: () => Boolean(pickers[r].surface) && !busy() && state.waiting === 0 && clicksPick(),
            onPick(vertex) {
                $('curve-role').value = r;
                state[r].picks.push(vertex);
                updatePicks(r);
            },
        });
    }

    // --- drawing: kept curves in their hues (after a map by them, the page's loops show them in
    // the pairs' hues instead), the curve being picked dark, the picks as markers

    function redraw() {
        for (const r of ROLES) {
            const s = state[r];
            const curves = state.mapped ? [] : s.curves.map((c, i) => ({ points: c.points, hue: CURVE_HUES[i % CURVE_HUES.length] }));
            views[r].setOverlay(curveOverlay({ curves, pending: s.pending?.points ?? null, picks: s.picks,
                                               positions: pickers[r].positions, radius: s.radius }), 'curves');
        }
        const line = (r) => {
            const s = state[r];
            const sizes = s.curves.map((c, i) => `${i + 1}: ${c.cycle.length}`).join(', ');
            return `${r}: ${s.curves.length} curve${s.curves.length === 1 ? '' : 's'}` + (sizes ? ` (vertices ${sizes})` : '') +
                   (s.picks.length ? `; ${s.picks.length} point${s.picks.length === 1 ? '' : 's'} picked` : '');
        };
        $('curve-summary').textContent = `${line('source')} \u00b7 ${line('target')}`;
        update();
    }

    // The curves changed: the shown map no longer is the map by them.
    function edited() {
        if (state.mapped) {
            state.mapped = null;
            for (const r of ROLES) views[r].setOverlay(null);
            $('curve-pairing').textContent = '';
        }
    }

    function update() {
        const ready = Boolean(pickers.source.surface) && !busy() && state.waiting === 0;
        const s = state[role()];
        $('curve-preset-add').disabled = !ready;
        $('curve-add-picked').disabled = !ready || !s.pending;
        $('curve-undo').disabled = !ready || s.picks.length === 0;
        $('curve-remove').disabled = !ready || s.curves.length === 0;
        $('curve-save').disabled = !ready || s.curves.length === 0;
        $('curve-load').disabled = !ready;
        $('map-curves').disabled = !ready;
    }

    // A request to the worker whose answer comes back through onMessage.
    function ask(message) {
        state.waiting += 1;
        update();
        request(message);
    }

    function updatePicks(r) {
        edited();
        const s = state[r];
        if (s.picks.length === 0) {
            s.pending = null;
            redraw();
            return;
        }
        ask({ type: 'curve', role: r, picks: s.picks.slice() });
    }

    // --- the worker's answers

    function onMessage(m) {
        state.waiting = Math.max(0, state.waiting - 1);
        const s = state[m.role];
        if (m.type === 'curve' && m.source === 'preset') {
            s.curves.push({ cycle: Array.from(m.cycle), points: m.points, how: `section across the ${AXIS_NAMES[m.axis]} axis` });
        } else if (m.type === 'curve') {
            if (m.picks.length === s.picks.length) s.pending = { cycle: Array.from(m.cycle), points: m.points };
        } else if (m.type === 'curve-points') {
            s.curves = m.cycles.map((cycle, i) => ({ cycle, points: m.points[i], how: 'loaded' }));
        }
        redraw();
    }

    function onFailure() {
        state.waiting = Math.max(0, state.waiting - 1);
        update();
    }

    // A map result: the pair curves are picked on (the given meshes) and, for a map by curves, the
    // library's pairing in words. Another pair starts without curves.
    function onResult(message) {
        for (const r of ROLES) {
            const s = state[r], name = r === 'source' ? message.sourceName : message.targetName;
            if (s.name !== name) Object.assign(s, blank(), { name });
            pickers[r].setSurface(message.surfaces[r].positions, message.surfaces[r].triangles);
            s.radius = 0.006 * boundingRadius(message.surfaces[r].positions);
        }
        const report = message.report;
        state.mapped = message.curves && report.construction === 'curves'
            ? { pairing: report.pairing, reversed: report.reversed, origin: report.pairing_origin, patches: report.patches.length }
            : null;
        $('curve-pairing').textContent = state.mapped ? pairingWords(state.mapped) : '';
        redraw();
    }

    // The report's pairing (per source curve its target curve) and reversals, numbered as listed.
    function pairingWords({ pairing, reversed, origin, patches }) {
        const pairs = pairing.map((t, i) => `source curve ${i + 1} onto target curve ${t + 1}` +
                                            (reversed[i] ? ' (reversed)' : ''));
        const flipped = reversed.filter(Boolean).length;
        return `Pairing (${origin}): ${pairs.join(', ')}; ${patches} patches. ` +
               (flipped ? `${flipped} target curve${flipped === 1 ? ' was' : 's were'} reversed to fit. `
                   : 'No target curve was reversed. ') + 'Curves of one hue are one pair.';
    }

    // --- controls

    $('curve-role').addEventListener('change', update);
    $('curve-preset-add').addEventListener('click', () => {
        edited();
        ask({ type: 'preset', role: role(), axis: Number($('curve-preset').value) });
    });
    $('curve-add-picked').addEventListener('click', () => {
        const s = state[role()];
        if (!s.pending) return;
        if (s.picks.length < 3) {
            onError({ message: `Too few points: ${s.picks.length} picked on the ${role()}. A closed curve needs at least 3 ` +
                               'points around it (or use a plane section).' });
            return;
        }
        s.curves.push({ cycle: s.pending.cycle, points: s.pending.points, how: `${s.picks.length} picked points` });
        s.picks = [];
        s.pending = null;
        redraw();
    });
    $('curve-undo').addEventListener('click', () => {
        state[role()].picks.pop();
        updatePicks(role());
    });
    $('curve-remove').addEventListener('click', () => {
        edited();
        state[role()].curves.pop();
        redraw();
    });
    $('curve-save').addEventListener('click', () => {
        const s = state[role()];
        saveFile(curvesJson(s.curves.map((c) => c.cycle)), `${(s.name ?? role()).replace(/\.(glb|gltf)$/i, '')}.curves.json`,
                 'application/json');
    });
    $('curve-load').addEventListener('change', async (e) => {
        const file = e.target.files[0];
        e.target.value = '';
        if (!file) return;
        try {
            const cycles = parseCurvesJson(await file.text());
            edited();
            ask({ type: 'curve-points', role: role(), cycles });
        } catch (error) {
            onError({ message: `${file.name}: ${error.message}` });
        }
    });
    $('map-curves').addEventListener('click', () => {
        state.source.picks = [];
        state.target.picks = [];
        state.source.pending = state.target.pending = null;
        redraw();
        mapByCurves({ source: state.source.curves.map((c) => c.cycle), target: state.target.curves.map((c) => c.cycle) });
    });

    // Test hooks: the vertex a click at (x, y) of a view picks, and where a vertex is drawn.
    state.vertexAt = (r, x, y) => pickers[r].vertexAt(x, y);
    state.screenOf = (r, v) => pickers[r].screenOf(v);

    redraw();
    return { onMessage, onFailure, onResult, update, state };
}
