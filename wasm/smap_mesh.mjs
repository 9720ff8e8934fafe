// Meshes (smap.h section "Meshes" and "Primitives"): smap.Mesh.
//
//   const mesh = smap.Mesh.primitive('torus', 48, 2, 0.5);
//   try { console.log(mesh.topology().genus); } finally { mesh.dispose(); }
import { enums } from './smap_constants.mjs';
import { enumValue, Handle, invalidArgument, RUNTIME } from './smap_runtime.mjs';

// glTF sampler wrap codes (smap_mesh_texture_wrap).
const WRAP_NAMES = { 10497: 'repeat', 33071: 'clamp-to-edge', 33648: 'mirrored-repeat' };

// { repair: 'weld_duplicates' | ['orient', ...] | number, weldTolerance, areaEpsilon } on top
// of the library's defaults; no options: NULL (strict).
function meshOptions(f, options) {
    if (!options) return 0;
    let repair = options.repair;
    if (typeof repair === 'string') repair = [repair];
    if (Array.isArray(repair)) repair = repair.reduce((m, r) => m | enumValue('SMAP_REPAIR_', r, 'repair'), 0);
    return f.inOptions('smap_mesh_options', { ...options, repair });
}

export class Mesh extends Handle {
    static destroyFunction = 'smap_mesh_destroy';

    // positions: 3 * V numbers (Float64Array, Float32Array or Array); triangles: 3 * F
    // vertex indices (Uint32Array, Int32Array or Array). options: see meshOptions.
    static fromArrays(positions, triangles, options) {
        if (positions.length % 3 !== 0 || triangles.length % 3 !== 0) {
            throw invalidArgument(`positions (${positions.length}) and triangles (${triangles.length}) must hold ` +
                'multiples of 3 values', 'smap_mesh_create');
        }
        const rt = this[RUNTIME];
        return rt.create('Mesh', (f, out) => rt.call('smap_mesh_create', f.inF64(positions), positions.length / 3,
            f.inI32(triangles), triangles.length / 3, meshOptions(f, options), out));
    }

    // bytes: Uint8Array of a .obj .off .ply .gltf (self-contained) or .glb file; formatHint:
    // 'glb', '.obj', 'model.ply', or '' to detect from the content.
    static fromBytes(bytes, formatHint = '', options) {
        const rt = this[RUNTIME];
        return rt.create('Mesh', (f, out) => rt.call('smap_mesh_load_memory', f.inU8(bytes), bytes.length,
            f.inString(formatHint), meshOptions(f, options), out));
    }

    // kind: 'uv_sphere', 'icosphere', 'disk', 'annulus', 'cylinder', 'ellipsoid', 'torus',
    // 'genus_g', 'rectangle' (or an SMAP_PRIMITIVE_* number); params as in smap.h.
    static primitive(kind, resolution, p0 = 0, p1 = 0, p2 = 0) {
        const k = enumValue('SMAP_PRIMITIVE_', kind, 'primitive kind', enums.smap_primitive_kind);
        const rt = this[RUNTIME];
        return rt.create('Mesh', (f, out) => rt.call('smap_mesh_primitive', k, resolution, p0, p1, p2, out));
    }

    get vertexCount() { return this[RUNTIME].count('smap_mesh_vertex_count', this.handle); }
    get triangleCount() { return this[RUNTIME].count('smap_mesh_triangle_count', this.handle); }
    get edgeCount() { return this[RUNTIME].count('smap_mesh_edge_count', this.handle); }

    positions() {
        return this[RUNTIME].copyOut(this.handle, 'smap_mesh_vertex_count', 3, 'smap_mesh_copy_positions', Float64Array);
    }

    triangles() {
        const t = this[RUNTIME].copyOut(this.handle, 'smap_mesh_triangle_count', 3, 'smap_mesh_copy_triangles', Int32Array);
        return new Uint32Array(t.buffer);  // indices are never negative
    }

    // Per-corner texture coordinates (u, v for each corner of each triangle), or null.
    uvs() {
        const rt = this[RUNTIME];
        const has = rt.frame((f) => {
            const out = f.out('i32');
            rt.call('smap_mesh_has_uvs', this.handle, out);
            return f.readOut('i32', out) !== 0;
        });
        if (!has) return null;
        return rt.copyOut(this.handle, 'smap_mesh_triangle_count', 6, 'smap_mesh_copy_uvs', Float32Array);
    }

    // The base-color texture as encoded bytes (PNG or JPEG), or null.
    texture() {
        const rt = this[RUNTIME];
        const size = rt.count('smap_mesh_texture_size', this.handle);
        if (size === 0) return null;
        return rt.output(Uint8Array, size, (f, dst) => rt.call('smap_mesh_copy_texture', this.handle, dst, size));
    }

    // How the texture wraps along u and v: { s, t }, each 'repeat', 'clamp-to-edge' or
    // 'mirrored-repeat' (glTF's sampler; 'repeat' without a texture).
    textureWrap() {
        const rt = this[RUNTIME];
        return rt.frame((f) => {
            const s = f.out('i32'), t = f.out('i32');
            rt.call('smap_mesh_texture_wrap', this.handle, s, t);
            return { s: WRAP_NAMES[f.readOut('i32', s)], t: WRAP_NAMES[f.readOut('i32', t)] };
        });
    }

    // { vertices, edges, faces, components, boundaryLoops, euler, genus, orientable }
    topology() {
        const rt = this[RUNTIME];
        const t = rt.structResult('smap_topology_info', (f, out) => rt.call('smap_mesh_topology', this.handle, out));
        return {
            vertices: t.vertexCount, edges: t.edgeCount, faces: t.triangleCount, components: t.componentCount,
            boundaryLoops: t.boundaryLoopCount, euler: t.eulerCharacteristic, genus: t.genus,
            orientable: t.orientable !== 0,
        };
    }

    // A string the mesh owns, from fn(mesh, const char**).
    #text(fn) {
        const rt = this[RUNTIME];
        return rt.frame((f) => {
            const out = f.outPtr();
            rt.call(fn, this.handle, out);
            return rt.readString(f.readOut('ptr', out));
        });
    }

    // Text of the repairs applied when the mesh was built ('' if none).
    repairReport() { return this.#text('smap_mesh_repair_report'); }

    // What loading did besides the mesh, one line each ('' if nothing): for glTF the primitives
    // and nodes merged into one surface, what was skipped or left out, what was welded.
    loadReport() { return this.#text('smap_mesh_load_report'); }

    setPositions(positions) {
        const rt = this[RUNTIME];
        rt.frame((f) => rt.call('smap_mesh_set_positions', this.handle, f.inF64(positions), positions.length));
    }

    setUVs(uvs) {
        const rt = this[RUNTIME];
        rt.frame((f) => rt.call('smap_mesh_set_uvs', this.handle, f.inF32(uvs), uvs.length));
    }

    setTexture(bytes) {
        const rt = this[RUNTIME];
        rt.frame((f) => rt.call('smap_mesh_set_texture', this.handle, f.inU8(bytes), bytes.length));
    }

    clone() {
        const rt = this[RUNTIME];
        return rt.create('Mesh', (f, out) => rt.call('smap_mesh_clone', this.handle, out));
    }

    // Encodes the mesh: format 'glb', 'gltf', 'obj', 'off' or 'ply'. Returns a Uint8Array.
    save(format) {
        const rt = this[RUNTIME];
        return rt.sized((f, dst, capacity, size) =>
            rt.call('smap_mesh_save_memory', this.handle, f.inString(format), dst, capacity, size));
    }
}
