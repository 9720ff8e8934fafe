// smap demo: picking closed vertex curves on a rendered surface, shared by the signature view
// (signature_view.js) and the feature curves of the main map view (feature_curves.js). A click
// (not a drag, which turns the view) picks the nearest corner of the triangle hit; the worker
// (worker.js) joins the picks by smap.shortestPath or takes a plane section (smap.planeSection).
// This file picks vertices, draws curves and reads and writes the CLI's CURVES.json; whether a
// curve is usable is the library's to say.
import * as THREE from 'three';
import { tubeMesh } from './rendering.js';

// Kept curves' hues (sRGB), the curve being picked, and the pick markers.
export const CURVE_HUES = [[216, 27, 96], [30, 136, 229], [67, 160, 71], [251, 140, 0], [142, 36, 170], [0, 137, 123]];
export const PICKING_HUE = [20, 20, 20];
export const AXIS_NAMES = ['longest', 'middle', 'shortest'];
export const css = ([r, g, b]) => `rgb(${r}, ${g}, ${b})`;

// Clicks on a View's canvas turned into vertices of the surface set by setSurface (its positions
// and triangles, which may differ from what the view draws, e.g. a textured copy): onPick(vertex)
// for each click that hits it while enabled() holds.
export class VertexPicker {
    constructor(view, { enabled = () => true, onPick }) {
        this.view = view;
        this.surface = null;
        this.raycaster = new THREE.Raycaster();
        let down = null;
        const canvas = view.canvas;
        canvas.addEventListener('pointerdown', (e) => { down = { x: e.clientX, y: e.clientY }; });
        canvas.addEventListener('pointerup', (e) => {
            const click = down && Math.hypot(e.clientX - down.x, e.clientY - down.y) <= 4;
            down = null;
            if (!click || !enabled()) return;
            const rect = canvas.getBoundingClientRect();
            const v = this.vertexAt(e.clientX - rect.left, e.clientY - rect.top);
            if (v >= 0) onPick(v);
        });
    }

    // positions (3 per vertex) and triangles (3 per face) of the surface the picks index.
    setSurface(positions, triangles) {
        this.surface?.geometry.dispose();
        this.surface = null;
        if (!positions) return;
        const geometry = new THREE.BufferGeometry();
        geometry.setAttribute('position', new THREE.BufferAttribute(Float32Array.from(positions), 3));
        geometry.setIndex(new THREE.BufferAttribute(Uint32Array.from(triangles), 1));
        this.surface = new THREE.Mesh(geometry);  // never drawn: only hit by the rays
        this.positions = positions;
        this.triangles = triangles;
    }

    // The vertex a click at (x, y), CSS pixels inside the canvas, picks; -1 when it misses.
    vertexAt(x, y) {
        if (!this.surface) return -1;
        const canvas = this.view.canvas;
        const ndc = new THREE.Vector2(2 * x / canvas.clientWidth - 1, 1 - 2 * y / canvas.clientHeight);
        this.raycaster.setFromCamera(ndc, this.view.camera);
        const hit = this.raycaster.intersectObject(this.surface)[0];
        if (!hit) return -1;
        let best = -1, bestDistance = Infinity;
        for (let k = 0; k < 3; ++k) {
            const v = this.triangles[3 * hit.faceIndex + k];
            const d = hit.point.distanceTo(new THREE.Vector3().fromArray(this.positions, 3 * v));
            if (d < bestDistance) [best, bestDistance] = [v, d];
        }
        return best;
    }

    // Where vertex v is drawn, in CSS pixels inside the canvas (for tests).
    screenOf(v) {
        const canvas = this.view.canvas;
        const p = new THREE.Vector3().fromArray(this.positions, 3 * v).project(this.view.camera);
        return { x: (p.x + 1) / 2 * canvas.clientWidth, y: (1 - p.y) / 2 * canvas.clientHeight };
    }
}

// Tubes along closed curves ({ points: 3 per vertex, hue }), the curve being picked (points, or
// null) in PICKING_HUE, and a marker on each picked vertex of positions.
export function curveOverlay({ curves = [], pending = null, picks = [], positions = null, radius }) {
    const group = new THREE.Group();
    const add = (points, hue) => {
        const list = [];
        for (let k = 0; k < points.length; k += 3) list.push(new THREE.Vector3().fromArray(points, k));
        if (list.length >= 3) group.add(tubeMesh(list, true, radius, hue));
    };
    for (const c of curves) add(c.points, c.hue);
    if (pending) add(pending, PICKING_HUE);
    for (const v of picks) {
        const marker = new THREE.Mesh(new THREE.SphereGeometry(2.5 * radius, 12, 8),
            new THREE.MeshBasicMaterial({ color: new THREE.Color().setRGB(1, 0.8, 0, THREE.SRGBColorSpace) }));
        marker.position.fromArray(positions, 3 * v);
        group.add(marker);
    }
    return group;
}

// The CLI's CURVES.json (`smap signature`, `smap transfer --source-curves`): closed vertex cycles,
// the first vertex not repeated.
export function curvesJson(cycles) {
    return JSON.stringify({ curves: cycles.map((c) => Array.from(c)) }) + '\n';
}

// A CURVES.json document's cycles; its shape only (the library checks the vertices).
export function parseCurvesJson(text) {
    let doc;
    try {
        doc = JSON.parse(text);
    } catch (e) {
        throw new Error(`not a CURVES.json document: ${e.message}`);
    }
    const curves = doc?.curves;
    if (!Array.isArray(curves) || !curves.every((c) => Array.isArray(c) && c.every(Number.isInteger)))
        throw new Error('not a CURVES.json document: it needs "curves", a list of lists of vertex indices');
    return curves;
}
