/*
 * smap: shape mapping library, plain C ABI.
 *
 * Conventions (they hold for every function declared here):
 *  - Every function returns an smap_status; SMAP_OK is 0. Outputs go through pointers.
 *  - On failure, smap_last_error() returns a message naming the problem. The message is
 *    thread-local, owned by the library, and valid until the next smap_* call on that thread.
 *  - Handles are opaque tokens. A NULL, destroyed or wrong-kind handle gives
 *    SMAP_ERROR_INVALID_HANDLE, never a crash. smap_*_destroy(NULL) is a harmless no-op.
 *  - Ownership: a handle returned through an out-pointer belongs to the caller, who destroys it
 *    with the matching smap_*_destroy. Arrays are copied into caller-owned buffers: first ask for
 *    the count, then pass a buffer and its capacity (in elements of the stated type).
 *    The library keeps no pointer to caller memory after a call returns.
 *  - On failure, nothing the caller owns is modified (out-pointers and buffers are untouched).
 *  - Threads: distinct handles may be used from distinct threads at the same time. Calls on the
 *    same handle must not overlap. The library has no global settings.
 *  - Long calls take a progress callback (may be NULL) and its user pointer. The callback gets a
 *    fraction in [0, 1]; returning non-zero cancels the call with SMAP_ERROR_CANCELLED.
 *  - Indices are 0-based and 32-bit; coordinates are doubles.
 */
#ifndef SMAP_H
#define SMAP_H

#include <stddef.h>
#include <stdint.h>

#if defined(_WIN32)
#  if defined(SMAP_BUILDING_LIBRARY)
#    define SMAP_API __declspec(dllexport)
#  elif defined(SMAP_SHARED)
#    define SMAP_API __declspec(dllimport)
#  else
#    define SMAP_API
#  endif
#else
#  define SMAP_API __attribute__((visibility("default")))
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* ---------------------------------------------------------------------------------------------
 * Version and status
 * ------------------------------------------------------------------------------------------- */

#define SMAP_VERSION_MAJOR 0
#define SMAP_VERSION_MINOR 1
#define SMAP_VERSION_PATCH 0
#define SMAP_VERSION_NUMBER (SMAP_VERSION_MAJOR * 10000 + SMAP_VERSION_MINOR * 100 + SMAP_VERSION_PATCH)

typedef enum smap_status {
    SMAP_OK = 0,
    /* caller errors */
    SMAP_ERROR_INVALID_ARGUMENT = 1,     /* NULL pointer, bad option value, bad size */
    SMAP_ERROR_INVALID_HANDLE = 2,       /* NULL, destroyed or wrong-kind handle */
    SMAP_ERROR_BUFFER_TOO_SMALL = 3,     /* capacity smaller than the count */
    SMAP_ERROR_CANCELLED = 4,            /* the progress callback asked to stop */
    SMAP_ERROR_OUT_OF_MEMORY = 5,
    /* files */
    SMAP_ERROR_IO = 10,                  /* file cannot be opened, read or written */
    SMAP_ERROR_UNSUPPORTED_FORMAT = 11,  /* unknown extension or magic, unsupported variant */
    SMAP_ERROR_PARSE = 12,               /* malformed content */
    SMAP_ERROR_TRUNCATED = 13,           /* file ends before its declared content */
    /* mesh validation, one code per kind of defect */
    SMAP_ERROR_EMPTY_MESH = 20,
    SMAP_ERROR_INDEX_OUT_OF_RANGE = 21,  /* negative or >= vertex count */
    SMAP_ERROR_NON_FINITE_COORDINATE = 22,
    SMAP_ERROR_DEGENERATE_FACE = 23,     /* repeated vertex or zero area */
    SMAP_ERROR_DUPLICATE_FACE = 24,
    SMAP_ERROR_NON_MANIFOLD_EDGE = 25,
    SMAP_ERROR_NON_MANIFOLD_VERTEX = 26,
    SMAP_ERROR_INCONSISTENT_ORIENTATION = 27,
    SMAP_ERROR_NON_ORIENTABLE = 28,
    /* algorithms */
    SMAP_ERROR_WRONG_TOPOLOGY = 40,      /* e.g. a disk map asked of a closed mesh */
    SMAP_ERROR_NOT_CONVERGED = 41,       /* best result returned, residual reported */
    SMAP_ERROR_NUMERICAL = 42,           /* factorization failed, singular system */
    SMAP_ERROR_RANK_DEFICIENT = 43,
    SMAP_ERROR_SIZE_MISMATCH = 44,       /* two inputs that must agree in size do not */
    SMAP_ERROR_BAD_GEOMETRY = 45,        /* input geometry that an algorithm cannot use */
    SMAP_ERROR_INTERNAL = 99
} smap_status;

/* Run-time version, to compare with SMAP_VERSION_NUMBER at compile time. */
SMAP_API int smap_version(void);
/* Static text for a status code; never NULL. */
SMAP_API const char* smap_status_string(smap_status status);
/* Message of the last failed call on this thread ("" if none). Owned by the library. */
SMAP_API const char* smap_last_error(void);

/* Progress callback: fraction in [0, 1]; return non-zero to cancel. */
typedef int (*smap_progress_fn)(void* user, double fraction);

/* ---------------------------------------------------------------------------------------------
 * Meshes
 * ------------------------------------------------------------------------------------------- */

typedef struct smap_mesh smap_mesh;

/* Repairs that validation may apply to input (bit flags). Each is safe: it never changes the
 * surface's shape. What was done is reported by smap_mesh_repair_report. */
enum {
    SMAP_REPAIR_NONE = 0,
    SMAP_REPAIR_REMOVE_UNREFERENCED = 1,   /* drop vertices no face uses */
    SMAP_REPAIR_WELD_DUPLICATES = 2,       /* merge vertices closer than weld_tolerance */
    SMAP_REPAIR_ORIENT = 4,                /* flip faces so an orientable mesh is consistent */
    SMAP_REPAIR_DROP_DEGENERATE = 8,       /* drop faces with a repeated vertex or zero area */
    SMAP_REPAIR_DROP_DUPLICATE_FACES = 16
};

typedef struct smap_mesh_options {
    uint32_t repair;          /* SMAP_REPAIR_* flags; 0 = strict validation */
    double weld_tolerance;    /* absolute distance for SMAP_REPAIR_WELD_DUPLICATES; 0 = exact */
    double area_epsilon;      /* faces with area <= area_epsilon * bbox_diagonal^2 are degenerate;
                                 0 selects the default 1e-14 */
} smap_mesh_options;

/* Fills options with the defaults (strict validation, no repair). */
SMAP_API smap_status smap_mesh_options_default(smap_mesh_options* options);

/* Build a mesh from arrays: positions is 3*vertex_count doubles, triangles 3*triangle_count
 * indices. The input is validated (see smap_status codes 20-28); the arrays are copied.
 * options may be NULL (strict). */
SMAP_API smap_status smap_mesh_create(const double* positions, size_t vertex_count,
                                      const int32_t* triangles, size_t triangle_count,
                                      const smap_mesh_options* options, smap_mesh** out_mesh);
SMAP_API smap_status smap_mesh_clone(const smap_mesh* mesh, smap_mesh** out_mesh);
SMAP_API void smap_mesh_destroy(smap_mesh* mesh);

/* Load from a file path; the format is chosen by extension (.obj .off .ply .gltf .glb). */
SMAP_API smap_status smap_mesh_load(const char* path, const smap_mesh_options* options,
                                    smap_mesh** out_mesh);
/* Load from bytes in memory. format_hint is an extension such as "glb" or "obj" (with or
 * without the dot); NULL or "" detects the format from the content. */
SMAP_API smap_status smap_mesh_load_memory(const void* data, size_t size, const char* format_hint,
                                           const smap_mesh_options* options, smap_mesh** out_mesh);
/* Save; the format is chosen by extension (.obj .off .ply .gltf .glb). */
SMAP_API smap_status smap_mesh_save(const smap_mesh* mesh, const char* path);
/* Encode to bytes: first call with dst NULL to get *out_size, then with a buffer of that size. */
SMAP_API smap_status smap_mesh_save_memory(const smap_mesh* mesh, const char* format,
                                           void* dst, size_t capacity, size_t* out_size);

/* Text describing what repairs were applied when the mesh was built ("" if none). The string is
 * owned by the mesh and valid until it is destroyed or modified. */
SMAP_API smap_status smap_mesh_repair_report(const smap_mesh* mesh, const char** out_text);

SMAP_API smap_status smap_mesh_vertex_count(const smap_mesh* mesh, size_t* out_count);
SMAP_API smap_status smap_mesh_triangle_count(const smap_mesh* mesh, size_t* out_count);
SMAP_API smap_status smap_mesh_edge_count(const smap_mesh* mesh, size_t* out_count);
/* capacity in doubles (>= 3 * vertex count) and indices (>= 3 * triangle count). */
SMAP_API smap_status smap_mesh_copy_positions(const smap_mesh* mesh, double* dst, size_t capacity);
SMAP_API smap_status smap_mesh_copy_triangles(const smap_mesh* mesh, int32_t* dst, size_t capacity);
/* Replace all positions (3 * vertex count doubles, finite). Connectivity is unchanged. */
SMAP_API smap_status smap_mesh_set_positions(smap_mesh* mesh, const double* positions, size_t count);

typedef struct smap_topology_info {
    size_t vertex_count;
    size_t edge_count;
    size_t triangle_count;
    size_t component_count;
    size_t boundary_loop_count;
    int64_t euler_characteristic;  /* V - E + F */
    int64_t genus;                 /* of a connected orientable mesh: (2 - chi - b) / 2; -1 if
                                      the mesh has several components */
    int orientable;                /* 1 if orientable */
} smap_topology_info;

SMAP_API smap_status smap_mesh_topology(const smap_mesh* mesh, smap_topology_info* out_info);

/* Per-corner texture coordinates (TEXCOORD_0): 6 floats per triangle (u, v for each corner).
 * smap_mesh_has_uvs sets *out_has to 0 or 1. */
SMAP_API smap_status smap_mesh_has_uvs(const smap_mesh* mesh, int* out_has);
SMAP_API smap_status smap_mesh_copy_uvs(const smap_mesh* mesh, float* dst, size_t capacity);
SMAP_API smap_status smap_mesh_set_uvs(smap_mesh* mesh, const float* uvs, size_t count);

/* Base-color texture, as the encoded image bytes (PNG or JPEG) that came with the mesh.
 * *out_size is 0 if the mesh has no texture. */
SMAP_API smap_status smap_mesh_texture_size(const smap_mesh* mesh, size_t* out_size);
SMAP_API smap_status smap_mesh_copy_texture(const smap_mesh* mesh, uint8_t* dst, size_t capacity);
/* Attach an encoded PNG or JPEG image (it is decoded to check it; the bytes are copied). */
SMAP_API smap_status smap_mesh_set_texture(smap_mesh* mesh, const uint8_t* data, size_t size);

/* ---------------------------------------------------------------------------------------------
 * Primitives. Every primitive is watertight or has the stated boundary, consistently oriented
 * with outward normals, and manifold. resolution is the number of segments along the main
 * direction (>= 3); finer meshes follow from larger values.
 * ------------------------------------------------------------------------------------------- */

typedef enum smap_primitive_kind {
    SMAP_PRIMITIVE_UV_SPHERE = 0,    /* p0 = radius */
    SMAP_PRIMITIVE_ICOSPHERE = 1,    /* p0 = radius; resolution = subdivision level (0..8) */
    SMAP_PRIMITIVE_DISK = 2,         /* p0 = radius; planar, z = 0 */
    SMAP_PRIMITIVE_ANNULUS = 3,      /* p0 = inner radius, p1 = outer radius; planar */
    SMAP_PRIMITIVE_CYLINDER = 4,     /* p0 = radius, p1 = height; open at both ends */
    SMAP_PRIMITIVE_ELLIPSOID = 5,    /* p0, p1, p2 = semi-axes */
    SMAP_PRIMITIVE_TORUS = 6,        /* p0 = major radius R, p1 = minor radius r < R */
    SMAP_PRIMITIVE_GENUS_G = 7,      /* p0 = genus g >= 1 (integer value); closed smooth surface */
    SMAP_PRIMITIVE_RECTANGLE = 8     /* p0 = width, p1 = height; planar grid */
} smap_primitive_kind;

SMAP_API smap_status smap_mesh_primitive(smap_primitive_kind kind, int resolution, double p0,
                                         double p1, double p2, smap_mesh** out_mesh);

/* ---------------------------------------------------------------------------------------------
 * Later modules add their sections below (conformal maps, topology, uniformization, surface
 * maps, volumetric maps). Keep one section per module.
 * ------------------------------------------------------------------------------------------- */

/* @@SECTION conformal */

/* @@SECTION topology */

/* @@SECTION surfacemap */

/* @@SECTION volume */

#ifdef __cplusplus
}
#endif

#endif /* SMAP_H */
