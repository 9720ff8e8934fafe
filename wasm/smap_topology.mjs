// Topology (src/topology; smap.h section "Topology"): homology bases, systems of loops, the cut
// to a disk, handle and tunnel loops as smap.Loops, smap.intersectionNumber and
// smap.shortestPath.
//
//   const loops = smap.Loops.compute(torus, 'system');
//   try {
//       for (const { vertices, role, length } of loops.list()) console.log(role, length, vertices);
//       const disk = loops.cutToDisk();                 // a 4g-gon; sides by loops.cut('side_partner')
//   } finally { loops.dispose(); }
//
// A loop is a closed vertex path (Int32Array, the first vertex repeated at the end) on the loop
// set's own mesh (loops.mesh()): the input itself, except for 'system', whose loops are pushed
// apart by edge splits (the input's vertices first and in order).
import { enums } from './smap_constants.mjs';
import { enumName, enumValue, Handle, RUNTIME } from './smap_runtime.mjs';

export class Loops extends Handle {
    static destroyFunction = 'smap_loops_destroy';

    // kind: 'homology' (tree-cotree basis: 2g cycles, then b - 1 boundary generators), 'system'
    // (2g loops meeting only at the base vertex) or 'handle_tunnel' (g handle loops, then their
    // g tunnel loops), or an SMAP_LOOPS_* number. options: { baseVertex } (-1 chooses; ignored
    // for handle and tunnel loops). A sphere or disk gives an empty set.
    static compute(mesh, kind = 'homology', options = {}, onProgress) {
        const rt = this[RUNTIME];
        const k = enumValue('SMAP_LOOPS_', kind, 'loops kind', enums.smap_loops_kind);
        return rt.create('Loops', (f, out) => rt.call('smap_loops_compute', mesh.handle, k, options.baseVertex ?? -1,
            f.progress(onProgress), 0, out));
    }

    #scalar(type, fn, ...args) {
        const rt = this[RUNTIME];
        return rt.frame((f) => {
            const out = f.out(type);
            rt.call(fn, this.handle, ...args, out);
            return f.readOut(type, out);
        });
    }

    get count() { return this.#scalar('size', 'smap_loops_count'); }
    get genus() { return this.#scalar('i32', 'smap_loops_genus'); }
    // The base vertex ('system', 'homology'), or -1.
    get baseVertex() { return this.#scalar('i32', 'smap_loops_base_vertex'); }

    // Loop `index`: its vertices, the first one repeated at the end.
    loop(index) {
        const rt = this[RUNTIME];
        const n = this.#scalar('size', 'smap_loops_vertex_count', index);
        return rt.output(Int32Array, n, (f, dst) => rt.call('smap_loops_copy_loop', this.handle, index, dst, n));
    }
    // Euclidean length of loop `index` on the loop set's mesh.
    length(index) { return this.#scalar('f64', 'smap_loops_length', index); }
    // 'homology', 'boundary_generator', 'system', 'handle' or 'tunnel'.
    role(index) {
        return enumName('SMAP_LOOP_', this.#scalar('i32', 'smap_loops_role', index), enums.smap_loop_role);
    }
    // Every loop as { vertices, role, length }.
    list() {
        return Array.from({ length: this.count }, (_, i) => ({ vertices: this.loop(i), role: this.role(i), length: this.length(i) }));
    }
    // Algebraic intersection number of loops i and j (+1 when j crosses i from right to left).
    intersection(i, j) { return this.#scalar('i32', 'smap_loops_intersection', i, j); }

    // The mesh the loops index into, as a new smap.Mesh.
    mesh() {
        const rt = this[RUNTIME];
        return rt.create('Mesh', (f, out) => rt.call('smap_loops_mesh', this.handle, out));
    }

    // A system of loops only: the loop set's mesh cut into one topological 4g-gon, a new
    // smap.Mesh whose face f is face f of loops.mesh(). The polygon is read with cut().
    cutToDisk(onProgress) {
        const rt = this[RUNTIME];
        return rt.create('Mesh', (f, out) => rt.call('smap_loops_cut_to_disk', this.handle, f.progress(onProgress), 0, out));
    }

    // After cutToDisk: 'disk_to_surface' (per disk vertex, its vertex of loops.mesh()),
    // 'boundary' (the disk's boundary vertices in order), 'corners' (the 4g indices into the
    // boundary that are base copies), 'side_partner', 'side_loop', 'side_sign' (per side).
    cut(array) {
        const rt = this[RUNTIME];
        const a = enumValue('SMAP_CUT_', array, 'cut array', enums.smap_cut_array);
        const n = this.#scalar('size', 'smap_loops_cut_count', a);
        return rt.output(Int32Array, n, (f, dst) => rt.call('smap_loops_copy_cut', this.handle, a, dst, n));
    }
}

// The functions of smap the instance, on the runtime rt.
export function topologyApi(rt) {
    return {
        // Algebraic intersection number of two closed vertex paths on a mesh (each with its
        // first vertex repeated at the end, consecutive vertices joined by edges).
        intersectionNumber(mesh, a, b) {
            return rt.frame((f) => {
                const out = f.out('i32');
                rt.call('smap_intersection_number', mesh.handle, f.inI32(a), a.length, f.inI32(b), b.length, out);
                return f.readOut('i32', out);
            });
        },

        // A shortest vertex path along the mesh's edges (Euclidean lengths) from vertex `from` to
        // vertex `to`, both included (Int32Array).
        shortestPath(mesh, from, to) { return rt.vertexList(mesh, 'smap_shortest_path', from, to); },
    };
}
