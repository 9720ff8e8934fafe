// smap demo: landmarks, pairs of points that must correspond (a source vertex and the target
// vertex it goes to). Click a point on the source view, then its partner on the target view;
// each pair gets a number, drawn as a marker on both surfaces. Drag a marker to move it, delete
// a pair from the list, clear them all; every change maps the pair again (in the page's worker,
// cancellable, with progress) through SurfaceMap.create's `landmarks`, which the library holds
// exactly (genus 0: every pair lands on its partner). Landmarks are saved and loaded as the CLI's
// landmark JSON ([[source_vertex, target_vertex], ...], `smap transfer --landmarks`), so a
// session in the page can be repeated from the command line.
//
// This file keeps the list, picks and draws; what the landmarks do is the library's. Its state
// is mirrored in window.smapDemo.landmarks for the tests.
import * as THREE from 'three';
import { VertexPicker } from './curve_picking.js';
import { saveFile } from './save_file.js';

const $ = (id) => document.getElementById(id);
const ROLES = ['source', 'target'];
const CLICK_TOLERANCE = 4;  // CSS pixels between press and release for a click (more turns the view)

// The CLI's landmark file.
export function landmarksJson(pairs) {
    return JSON.stringify(pairs.map((p) => [p.source, p.target])) + '\n';
}

// A landmark file's pairs; its shape only (the library checks the vertices).
export function parseLandmarksJson(text) {
    let doc;
    try {
        doc = JSON.parse(text);
    } catch (e) {
        throw new Error(`not a landmark file: ${e.message}`);
    }
    if (!Array.isArray(doc) || !doc.every((p) => Array.isArray(p) && p.length === 2 && p.every((v) => Number.isInteger(v) && v >= 0)))
        throw new Error('not a landmark file: it needs a list of [source_vertex, target_vertex] pairs of vertex indices');
    return doc.map(([source, target]) => ({ source, target }));
}

// The look of a round numbered badge, drawn over the surface (no depth test, so a pin behind a
// bulge still shows where it is).
function badgeMaterial(number, pending) {
    const size = 64;
    const canvas = document.createElement('canvas');
    canvas.width = canvas.height = size;
    const ctx = canvas.getContext('2d');
    ctx.beginPath();
    ctx.arc(size / 2, size / 2, size / 2 - 3, 0, 2 * Math.PI);
    ctx.fillStyle = pending ? '#ffb300' : '#d81b60';
    ctx.fill();
    ctx.lineWidth = 4;
    ctx.strokeStyle = '#fff';
    ctx.stroke();
    ctx.fillStyle = '#fff';
    ctx.font = 'bold 34px system-ui, sans-serif';
    ctx.textAlign = 'center';
    ctx.textBaseline = 'middle';
    ctx.fillText(String(number), size / 2, size / 2 + 2);
    const texture = new THREE.CanvasTexture(canvas);
    texture.colorSpace = THREE.SRGBColorSpace;
    return new THREE.SpriteMaterial({ map: texture, depthTest: false, depthWrite: false });
}

// views: { source, target } (rendering.js Views); enabled(): whether clicks place landmarks now;
// remap(pairs): maps the pair again with these landmarks; onError(error): shows a failure.
export function setupLandmarks({ views, enabled, remap, onError }) {
    const state = { pairs: [], pending: null, errors: [], mapped: null };
    window.smapDemo.landmarks = state;
    const pickers = {};
    const markers = { source: [], target: [] };  // per role, the badge sprite of each pair
    // Badge sprites live in a group of each view's scene; the sprites share three.js's sprite
    // geometry and one material per number and colour, made once, so redrawing allocates no
    // textures (it happens on every step of a drag and of the morph slider).
    const groups = {};
    const materials = new Map();
    const materialOf = (number, pending) => {
        const key = `${number}:${pending}`;
        if (!materials.has(key)) materials.set(key, badgeMaterial(number, pending));
        return materials.get(key);
    };
    let morphed = null;  // source positions as the morph slider shows them
    let markerScale = 0.05;
    let dragging = null;  // { role, index, moved }

    for (const role of ROLES) {
        const view = views[role];
        groups[role] = new THREE.Group();
        view.scene.add(groups[role]);
        pickers[role] = new VertexPicker(view, { enabled: () => false, onPick() {} });
        const canvas = view.canvas;
        let down = null;
        // Capture phase on the canvas itself: runs before the orbit controls see the press, so
        // dragging a marker does not also turn the view.
        canvas.addEventListener('pointerdown', (e) => {
            down = null;
            if (!usable(role) || e.button !== 0) return;
            const index = markerAt(role, e);
            if (index >= 0) {
                dragging = { role, index, moved: false };
                canvas.setPointerCapture(e.pointerId);
                e.stopImmediatePropagation();
                return;
            }
            down = { x: e.clientX, y: e.clientY };
        }, { capture: true });
        canvas.addEventListener('pointermove', (e) => {
            if (!dragging || dragging.role !== role) return;
            const v = vertexUnder(role, e);
            if (v < 0) return;
            dragging.moved = true;
            const pair = dragging.index < state.pairs.length ? state.pairs[dragging.index] : state.pending;
            pair[role] = v;
            markers[role][dragging.index].position.copy(positionOf(role, v));
            list();
        });
        canvas.addEventListener('pointerup', (e) => {
            if (dragging && dragging.role === role) {
                const { index, moved } = dragging;
                dragging = null;
                canvas.releasePointerCapture(e.pointerId);
                if (moved && index < state.pairs.length) changed(`landmark ${index + 1} moved`);
                return;
            }
            const click = down && Math.hypot(e.clientX - down.x, e.clientY - down.y) <= CLICK_TOLERANCE;
            down = null;
            if (!click || !usable(role)) return;
            const v = vertexUnder(role, e);
            if (v >= 0) place(role, v);
        });
    }

    const usable = (role) => Boolean(pickers[role].surface) && enabled();

    function vertexUnder(role, e) {
        const rect = views[role].canvas.getBoundingClientRect();
        return pickers[role].vertexAt(e.clientX - rect.left, e.clientY - rect.top);
    }

    // The marker (pair index; the pending pair's is pairs.length) under a pointer event, or -1.
    function markerAt(role, e) {
        const canvas = views[role].canvas;
        const rect = canvas.getBoundingClientRect();
        const ndc = new THREE.Vector2(2 * (e.clientX - rect.left) / canvas.clientWidth - 1,
                                      1 - 2 * (e.clientY - rect.top) / canvas.clientHeight);
        const raycaster = new THREE.Raycaster();
        raycaster.setFromCamera(ndc, views[role].camera);
        const hit = raycaster.intersectObjects(markers[role].filter(Boolean), false)[0];
        return hit ? hit.object.userData.index : -1;
    }

    function place(role, v) {
        if (role === 'source') {
            state.pending = { source: v, target: null };
            redraw();
            setHint(`landmark ${state.pairs.length + 1}: source vertex ${v}; now click its partner on the target`);
            return;
        }
        if (!state.pending) {
            setHint('click the source point first, then its partner on the target');
            return;
        }
        state.pairs.push({ source: state.pending.source, target: v });
        state.pending = null;
        changed(`landmark ${state.pairs.length} placed`);
    }

    function setHint(text) { $('landmark-hint').textContent = text; }

    // --- drawing

    function positionOf(role, v) {
        const positions = role === 'source' && morphed ? morphed : pickers[role].positions;
        return new THREE.Vector3().fromArray(positions, 3 * v);
    }

    const allPairs = () => [...state.pairs, ...(state.pending ? [state.pending] : [])];

    function redraw() {
        for (const role of ROLES) {
            groups[role].clear();
            markers[role] = [];
            if (!pickers[role].surface) continue;
            allPairs().forEach((pair, index) => {
                const v = pair[role];
                if (v === null || v === undefined) return;
                const sprite = new THREE.Sprite(materialOf(index + 1, index >= state.pairs.length));
                sprite.renderOrder = 10;
                sprite.position.copy(positionOf(role, v));
                sprite.scale.setScalar(markerScale);
                sprite.userData.index = index;
                markers[role][index] = sprite;
                groups[role].add(sprite);
            });
        }
        list();
    }

    // The list under the views: each pair, how close the last map put it, and its delete button.
    function list() {
        const items = state.pairs.map((pair, i) => {
            const li = document.createElement('li');
            const error = state.mapped && i < state.errors.length ? state.errors[i] : null;
            li.append(`${i + 1}: source vertex ${pair.source} \u2192 target vertex ${pair.target}` +
                      (error === null ? '' : ` (lands ${(100 * error).toFixed(2)}% of the target's size from it)`) + ' ');
            const button = document.createElement('button');
            button.type = 'button';
            button.textContent = 'Delete';
            button.setAttribute('aria-label', `delete landmark ${i + 1}`);
            button.dataset.landmark = String(i);
            button.addEventListener('click', () => {
                state.pairs.splice(i, 1);
                changed(`landmark ${i + 1} deleted`);
            });
            li.append(button);
            return li;
        });
        if (state.pending) {
            const li = document.createElement('li');
            li.textContent = `${state.pairs.length + 1}: source vertex ${state.pending.source} \u2192 (click its partner on the target)`;
            items.push(li);
        }
        $('landmark-list').replaceChildren(...items);
        update();
    }

    function update() {
        const has = Boolean(pickers.source.surface);
        $('landmark-clear').disabled = !has || (state.pairs.length === 0 && !state.pending);
        $('landmark-save').disabled = state.pairs.length === 0;
        $('landmark-load').disabled = !has;
        $('landmark-map').disabled = !has || !enabled();
    }

    // The pairs changed: map again (or say why not yet).
    function changed(what) {
        state.mapped = null;
        state.errors = [];
        redraw();
        if ($('landmark-auto').checked) {
            setHint(`${what}; mapping again with ${state.pairs.length} landmark pair${state.pairs.length === 1 ? '' : 's'}`);
            remap(state.pairs.map((p) => [p.source, p.target]));
        } else {
            setHint(`${what}; press "Map with landmarks" to map with them`);
        }
    }

    $('landmark-clear').addEventListener('click', () => {
        const had = state.pairs.length > 0;
        state.pairs = [];
        state.pending = null;
        if (had) changed('landmarks cleared');
        else redraw();
    });
    $('landmark-map').addEventListener('click', () => remap(state.pairs.map((p) => [p.source, p.target])));
    $('landmark-save').addEventListener('click', () => {
        saveFile(landmarksJson(state.pairs), `${state.names?.source ?? 'source'}-to-${state.names?.target ?? 'target'}.landmarks.json`,
                 'application/json');
    });
    $('landmark-load').addEventListener('change', async (e) => {
        const file = e.target.files[0];
        e.target.value = '';
        if (!file) return;
        try {
            setPairs(parseLandmarksJson(await file.text()), `loaded ${file.name}`);
        } catch (error) {
            onError(error);
        }
    });

    function setPairs(pairs, what) {
        const counts = { source: pickers.source.positions.length / 3, target: pickers.target.positions.length / 3 };
        pairs.forEach((p, i) => {
            for (const role of ROLES)
                if (p[role] >= counts[role])
                    throw new Error(`landmark ${i + 1}: vertex ${p[role]} is not a vertex of the ${role} (${counts[role]} vertices)`);
        });
        state.pairs = pairs;
        state.pending = null;
        changed(what);
    }

    return {
        state,
        // A map was shown: its given pair (what the landmarks index), the landmarks it was made
        // with, and where it sends each source landmark (image: 3 per source vertex).
        onResult({ surfaces, landmarks, image, sourceName, targetName }) {
            for (const role of ROLES) pickers[role].setSurface(surfaces[role].positions, surfaces[role].triangles);
            const t = surfaces.target.positions;
            const box = new THREE.Box3().setFromArray(t);
            const diagonal = box.getSize(new THREE.Vector3()).length();
            const s = new THREE.Box3().setFromArray(surfaces.source.positions).getSize(new THREE.Vector3()).length();
            markerScale = 0.05 * Math.max(diagonal, s);
            state.names = { source: sourceName.replace(/\.[^.]*$/, ''), target: targetName.replace(/\.[^.]*$/, '') };
            morphed = null;
            state.pairs = (landmarks ?? []).map(([source, target]) => ({ source, target }));
            state.pending = null;
            state.errors = state.pairs.map(({ source, target }) =>
                Math.hypot(image[3 * source] - t[3 * target], image[3 * source + 1] - t[3 * target + 1],
                           image[3 * source + 2] - t[3 * target + 2]) / diagonal);
            state.mapped = state.pairs.length > 0;
            redraw();
            if (state.pairs.length) {
                const worst = Math.max(...state.errors);
                setHint(`${state.pairs.length} landmark pair${state.pairs.length === 1 ? '' : 's'}: the farthest lands ` +
                        `${(100 * worst).toFixed(2)}% of the target's size from its partner`);
            } else {
                setHint('click a point on the source, then its partner on the target, to pin them together');
            }
        },
        // The morph slider moved the source (positions: 3 per vertex of the given source, or null).
        onMorph(positions) {
            morphed = positions;
            allPairs().forEach((pair, index) => markers.source[index]?.position.copy(positionOf('source', pair.source)));
        },
        update,
        setPairs,
        // Where a vertex is drawn in a view, CSS pixels inside its canvas (for tests).
        screenOf(role, v) { return pickers[role].screenOf(v); },
    };
}
