// Pants decompositions (src/pants; smap.h section "Pants decompositions"): smap.Decomposition.
//
//   const d = smap.Decomposition.create(sphere, { markers: [12, 80, 301] });
//   try {
//       for (const { kind, vertices, left, right } of d.cycles()) console.log(kind, left, right, vertices);
//       const labels = d.facePants();   // per face of d.mesh(): its pants, or -1 - k in marker k's cap
//   } finally { d.dispose(); }
//
// The map through decompositions of two surfaces is SurfaceMap.create(a, b, { method: 'pants',
// landmarks }), the landmarks punched as markers on both.
import { enums } from './smap_constants.mjs';
import { enumName, Handle, RUNTIME } from './smap_runtime.mjs';

// The guide fields of smap_decomposition_options, in the call frame f, from guides [{ cycle,
// points: [[x, y, z], ...] or a flat array, strength?, radius? }, ...].
export function guideFields(f, guideList) {
    const guides = Array.from(guideList ?? []);
    const guidePoints = guides.map((g) => Array.from(g.points ?? [], (p) => (typeof p === 'number' ? [p] : Array.from(p, Number))).flat());
    const flatPoints = guidePoints.flat();
    return {
        guideCycles: guides.length ? f.inI32(guides.map((g) => Number(g.cycle))) : 0,
        guidePointCounts: guides.length ? f.inArray(Uint32Array, guidePoints.map((p) => p.length / 3)) : 0,
        guidePoints: flatPoints.length ? f.inF64(flatPoints) : 0,
        guideStrengths: guides.length ? f.inF64(guides.map((g) => g.strength ?? 0)) : 0,  // 0: the default
        guideRadii: guides.length ? f.inF64(guides.map((g) => g.radius ?? 0)) : 0,
        guideCount: guides.length,
    };
}

export class Decomposition extends Handle {
    static destroyFunction = 'smap_decomposition_destroy';

    // options: markers [v, ...] (vertices punched as their one-rings), order [...] (the queue of
    // boundaries: boundary b is b, marker k is B + k, waist i is B + K + i; default that order),
    // handleOrder [...] (genus >= 1: handle i is pair handleOrder[i] of the handle and tunnel
    // loops; default their order), guides [{ cycle, points: [[x, y, z], ...] or a flat array,
    // strength?, radius? }, ...] (guiding curves: each steers cycle `cycle` of the result towards
    // its sketch, a soft constraint).
    static create(mesh, options = {}, onProgress) {
        const rt = this[RUNTIME];
        const markers = Array.from(options.markers ?? [], Number), order = Array.from(options.order ?? [], Number);
        const handleOrder = Array.from(options.handleOrder ?? [], Number);
        return rt.create('Decomposition', (f, out) => {
            const o = f.inOptions('smap_decomposition_options', {
                markers: markers.length ? f.inI32(markers) : 0, markerCount: markers.length,
                order: order.length ? f.inI32(order) : 0, orderCount: order.length,
                handleOrder: handleOrder.length ? f.inI32(handleOrder) : 0, handleOrderCount: handleOrder.length,
                ...guideFields(f, options.guides),
            });
            rt.call('smap_decomposition_create', mesh.handle, o, f.progress(onProgress), 0, out);
        });
    }

    #size(fn) {
        const rt = this[RUNTIME];
        return rt.frame((f) => {
            const out = f.outSize();
            rt.call(fn, this.handle, out);
            return f.readOut('size', out);
        });
    }
    get pantsCount() { return this.#size('smap_decomposition_pants_count'); }
    get cycleCount() { return this.#size('smap_decomposition_cycle_count'); }

    // Cycle `index`: { kind ('boundary' | 'punch' | 'cut' | 'waist' | 'handle'), origin, left, right, length, vertices }.
    cycle(index) {
        const rt = this[RUNTIME];
        const info = rt.structResult('smap_cycle_info', (f, out) => rt.call('smap_decomposition_cycle_info', this.handle, index, out));
        const vertices = rt.output(Int32Array, info.vertexCount,
            (f, dst) => rt.call('smap_decomposition_copy_cycle', this.handle, index, dst, info.vertexCount));
        return { kind: enumName('SMAP_CYCLE_', info.kind, enums.smap_cycle_kind), origin: info.origin, left: info.left,
            right: info.right, length: info.length, vertices };
    }
    cycles() { return Array.from({ length: this.cycleCount }, (_, i) => this.cycle(i)); }
    // The three cycles bounding pants `index`.
    pantsCycles(index) {
        const rt = this[RUNTIME];
        return Array.from(rt.output(Int32Array, 3, (f, dst) => rt.call('smap_decomposition_pants_cycles', this.handle, index, dst)));
    }
    // Per face of mesh() its pants, or -1 - k inside marker k's cap.
    facePants() {
        const rt = this[RUNTIME];
        const n = JSON.parse(this.#text()).faces;
        return rt.output(Int32Array, n, (f, dst) => rt.call('smap_decomposition_copy_face_pants', this.handle, dst, n));
    }
    // The surface the cycles index into (the input refined where cycles needed room), a new smap.Mesh.
    mesh() {
        const rt = this[RUNTIME];
        return rt.create('Mesh', (f, out) => rt.call('smap_decomposition_mesh', this.handle, out));
    }
    #text() {
        const rt = this[RUNTIME];
        return rt.frame((f) => {
            const out = f.outPtr();
            rt.call('smap_decomposition_report_json', this.handle, out);
            return rt.readString(f.readOut('ptr', out));
        });
    }
    report() { return JSON.parse(this.#text()); }
}
