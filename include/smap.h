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
 *  - Indices are 0-based; indices, enum values and flags are int32_t, sizes and counts of
 *    elements size_t; coordinates are doubles.
 *  - Options structs (smap_*_options) start with struct_size, which their *_options_default
 *    call sets to the struct's size in the header the caller was compiled with. Always fill one
 *    with that call before setting fields. Later releases add fields only at the end and accept
 *    the sizes of earlier headers (the fields such a caller lacks take their defaults); a size
 *    the library does not know gives SMAP_ERROR_INVALID_ARGUMENT. A NULL options pointer means
 *    the defaults. smap_*_options_default is a macro passing sizeof(*options) to
 *    smap_*_options_default_sized, which writes that many bytes and no more, so a program built
 *    with this header stays safe with later libraries; bindings that cannot use the macro call
 *    the _sized function with their struct's size. The plain functions (for programs built
 *    with headers before 0.3) write the struct as smap 0.2 has it (a struct added later: as its
 *    first header has it). Output structs (*_info, *_report, *_fit, *_measures) never change: new
 *    figures come with new calls.
 *  - Text is returned as a NUL-terminated UTF-8 string owned by the library (const char**
 *    out-pointers): it stays valid until the next call on the same handle, or for
 *    smap_last_error until the next smap_* call on the thread; smap_status_string's text is
 *    static. Binary products (GLB, PNG, PLY files) are copied into caller buffers with a size
 *    query first, like arrays.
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
#define SMAP_VERSION_MINOR 4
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
    SMAP_ERROR_NOT_BIJECTIVE = 46,       /* a map failed its certificate (flips, degree); counts in the message */
    SMAP_ERROR_INTERNAL = 99,
    SMAP_STATUS_MAX_ENUM = 2147483647  /* not a value: makes every int a valid enum value for FFI */
} smap_status;

/* Run-time version, to compare with SMAP_VERSION_NUMBER at compile time. */
SMAP_API int32_t smap_version(void);
/* Static text for a status code; never NULL. */
SMAP_API const char* smap_status_string(smap_status status);
/* Message of the last failed call on this thread ("" if none). Owned by the library. */
SMAP_API const char* smap_last_error(void);

/* Progress callback: fraction in [0, 1]; return non-zero to cancel. */
typedef int32_t (*smap_progress_fn)(void* user, double fraction);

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
    size_t struct_size;       /* sizeof(smap_mesh_options); set by smap_mesh_options_default */
    uint32_t repair;          /* SMAP_REPAIR_* flags; 0 = strict validation */
    double weld_tolerance;    /* absolute distance for SMAP_REPAIR_WELD_DUPLICATES; 0 = exact */
    double area_epsilon;      /* faces with area <= area_epsilon * bbox_diagonal^2 are degenerate;
                                 0 selects the default 1e-14 */
} smap_mesh_options;

/* Fills options with the defaults (strict validation, no repair). */
SMAP_API smap_status smap_mesh_options_default(smap_mesh_options* options);
SMAP_API smap_status smap_mesh_options_default_sized(smap_mesh_options* options, size_t struct_size);
#ifndef SMAP_BUILDING_LIBRARY
#define smap_mesh_options_default(options) smap_mesh_options_default_sized((options), sizeof(*(options)))
#endif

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

/* What loading found besides the mesh (smap_mesh_load and smap_mesh_load_memory; all zero for
 * meshes made otherwise). glTF splits vertices at texture seams, and the loader welds vertices
 * at equal positions except where that would make the surface non-manifold (sheets of the file
 * that touch at a point or along an edge keep their own vertices). */
typedef struct smap_load_info {
    size_t warning_count;             /* problems that did not stop loading (an OBJ's missing
                                         material library); text by smap_mesh_load_warning */
    size_t file_vertex_count;         /* glTF: vertices as the file lists them (0: other formats) */
    size_t welded_vertex_count;       /* glTF: file vertices welded into another at their position */
    size_t kept_apart_position_count; /* glTF: positions whose vertices were kept apart */
    size_t kept_apart_vertex_count;   /* glTF: the loaded mesh's vertices at those positions */
} smap_load_info;
SMAP_API smap_status smap_mesh_load_info(const smap_mesh* mesh, smap_load_info* out_info);
/* Warning index (< warning_count); the string is owned by the mesh, valid until it is destroyed. */
SMAP_API smap_status smap_mesh_load_warning(const smap_mesh* mesh, size_t index, const char** out_text);
/* The load report for people, one line each: warnings, what was welded, the vertices kept apart
 * (indices of the mesh as loaded, before repairs); "" if nothing. Owned by the mesh. */
SMAP_API smap_status smap_mesh_load_report(const smap_mesh* mesh, const char** out_text);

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
    int32_t orientable;            /* 1 if orientable */
} smap_topology_info;

SMAP_API smap_status smap_mesh_topology(const smap_mesh* mesh, smap_topology_info* out_info);

/* Per-corner texture coordinates (TEXCOORD_0): 6 floats per triangle (u, v for each corner).
 * smap_mesh_has_uvs sets *out_has to 0 or 1. */
SMAP_API smap_status smap_mesh_has_uvs(const smap_mesh* mesh, int32_t* out_has);
SMAP_API smap_status smap_mesh_copy_uvs(const smap_mesh* mesh, float* dst, size_t capacity);
SMAP_API smap_status smap_mesh_set_uvs(smap_mesh* mesh, const float* uvs, size_t count);

/* Base-color texture, as the encoded image bytes (PNG or JPEG) that came with the mesh.
 * *out_size is 0 if the mesh has no texture. */
SMAP_API smap_status smap_mesh_texture_size(const smap_mesh* mesh, size_t* out_size);
SMAP_API smap_status smap_mesh_copy_texture(const smap_mesh* mesh, uint8_t* dst, size_t capacity);
/* Attach an encoded PNG or JPEG image (it is decoded to check it; the bytes are copied). */
SMAP_API smap_status smap_mesh_set_texture(smap_mesh* mesh, const uint8_t* data, size_t size);
/* smap 0.5: how texture coordinates outside [0, 1] read the texture, as glTF's sampler codes:
 * 10497 REPEAT (also for meshes without a texture, and for textures set or read from OBJ),
 * 33071 CLAMP_TO_EDGE, 33648 MIRRORED_REPEAT; along u (s) and v (t). glTF files keep them. */
SMAP_API smap_status smap_mesh_texture_wrap(const smap_mesh* mesh, int32_t* out_wrap_s, int32_t* out_wrap_t);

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
    SMAP_PRIMITIVE_RECTANGLE = 8,  /* p0 = width, p1 = height; planar grid */
    SMAP_PRIMITIVE_KIND_MAX_ENUM = 2147483647  /* not a value: makes every int a valid enum value for FFI */
} smap_primitive_kind;

SMAP_API smap_status smap_mesh_primitive(int32_t kind, int32_t resolution, double p0,
                                         double p1, double p2, smap_mesh** out_mesh);

/* ---------------------------------------------------------------------------------------------
 * Conformal maps of genus-0 surfaces and the distortion of a map
 *
 * Each map writes one parameter point per vertex, in the mesh's vertex order: 2 doubles (u, v)
 * per vertex for the disk, annulus and harmonic maps, 3 doubles (x, y, z) for the sphere map;
 * capacity counts doubles. The report (may be NULL) receives the map's distortion and how it was
 * computed. A mesh of the wrong topology gives SMAP_ERROR_WRONG_TOPOLOGY with a message naming
 * the genus, boundary loops and components found.
 *
 * Non-convergence: an iterative method (sphere heat flow, double-cover disk map) that does not
 * reach its tolerance within max_iterations returns SMAP_ERROR_NOT_CONVERGED; unlike other
 * failures, it still writes its best result to the buffer and the report (converged = 0, with
 * the residual reached).
 * ------------------------------------------------------------------------------------------- */

/* Distortion of a piecewise-linear map from a mesh onto the plane or into space (per face:
 * the Jacobian's singular values Gamma >= gamma). Means are weighted by the source face areas
 * and taken over non-degenerate faces. */
typedef struct smap_distortion {
    double mean_dilatation;      /* D' = Gamma / gamma; 1 for a conformal map */
    double max_dilatation;
    double mean_angle_error;     /* per face: the largest change of a corner angle, radians */
    double max_angle_error;
    double mean_area_distortion; /* per face: max(r, 1/r), r = image / source area, each normalized by its total */
    double max_area_distortion;
    double harmonic_energy;      /* 1/2 sum over faces of area |J|_F^2 (pi for a conformal map onto the unit disk) */
    size_t flipped_count;        /* image triangles turned over */
    size_t degenerate_count;     /* image triangles collapsed (gamma <= 1e-12 Gamma) */
    int32_t boundary_injective;  /* 1 if no two boundary edges of the image meet except at shared vertices */
    int32_t bijective;           /* 1 if no flipped or degenerate face and the boundary is injective (plane),
                                    or the image covers the unit sphere exactly once (closed mesh) */
} smap_distortion;

typedef enum smap_conformal_method {
    SMAP_DISK_FAST = 0,          /* Green's function, harmonic measure of the boundary, harmonic extension */
    SMAP_DISK_DOUBLE_COVER = 1,  /* dissertation: double cover, spherical heat flow, stereographic projection */
    SMAP_SPHERE_FAST = 10,       /* puncture a face, conformal map to the plane, inverse stereographic, balance */
    SMAP_SPHERE_HEAT_FLOW = 11,  /* dissertation: Gauss map, tangential Laplacian flow, centring */
    SMAP_SPHERE_AUTO = 12,       /* option only: heat flow (at most 100 steps), or the fast route where
                                    the heat flow does not converge or flips a triangle, or the
                                    punctured route where both flip */
    SMAP_SPHERE_PUNCTURED = 13,  /* remove a vertex star, harmonic disk map, inverse stereographic,
                                    balancing that keeps every triangle oriented: bijective by construction */
    SMAP_ANNULUS_CONJUGATE = 20, /* harmonic function, conjugate through the period across a cut, exp */
    SMAP_HARMONIC_COTANGENT = 30,  /* fixed-boundary harmonic map, cotangent weights */
    SMAP_HARMONIC_MEAN_VALUE = 31, /* fixed-boundary harmonic map, mean-value weights */
    SMAP_HARMONIC_AUTOMATIC = 32,  /* option only: cotangent, or mean-value if cotangent folds */
    SMAP_CONFORMAL_METHOD_MAX_ENUM = 2147483647  /* not a value: makes every int a valid enum value for FFI */
} smap_conformal_method;

typedef struct smap_conformal_report {
    smap_distortion distortion;
    int32_t method;          /* smap_conformal_method actually used */
    int32_t iterations;      /* heat-flow steps, or Moebius balancing steps of the fast sphere map */
    double residual;         /* heat flow: tangential Laplacian residual; annulus: conjugate misfit */
    int32_t converged;       /* 0 only with SMAP_ERROR_NOT_CONVERGED */
    int32_t marker;          /* the vertex the normalization used (disk, annulus), else -1 */
    double modulus;          /* annulus: outer radius R of {1 <= |z| <= R}; else 0 */
    int32_t cotangent_flips; /* harmonic map: folded triangles of the cotangent solution */
} smap_conformal_report;

/* Disk map onto the unit disk: marker to the origin, direction to the positive x axis. */
typedef struct smap_disk_map_options {
    size_t struct_size;        /* sizeof(smap_disk_map_options); set by smap_disk_map_options_default */
    int32_t method;            /* SMAP_DISK_FAST or SMAP_DISK_DOUBLE_COVER */
    int32_t marker;            /* interior vertex to the origin; -1: the one farthest from the boundary */
    int32_t direction_vertex;  /* vertex whose image goes on the positive x axis; -1: use tangent */
    double tangent[3];         /* tangent vector at the marker to the positive x axis; all zero:
                                  the direction of the marker's first neighbour */
    double tolerance;          /* double cover heat flow (default 1e-6) */
    int32_t max_iterations;    /* double cover heat flow (default 1000) */
} smap_disk_map_options;

/* Sphere map onto the unit sphere, balanced (area-weighted centre of mass at the origin) or,
 * when markers[0] >= 0, with markers[k] sent to targets[3k .. 3k+2] (unit vectors). */
typedef struct smap_sphere_map_options {
    size_t struct_size;        /* sizeof(smap_sphere_map_options); set by smap_sphere_map_options_default */
    int32_t method;            /* SMAP_SPHERE_AUTO (default), SMAP_SPHERE_FAST or SMAP_SPHERE_HEAT_FLOW */
    double tolerance;          /* heat flow residual (default 1e-6) */
    int32_t max_iterations;    /* heat flow (default 1000) */
    double time_step;          /* heat flow implicit step, areas scaled to 4 pi; 0: default (10) */
    int32_t puncture_face;     /* fast: the face removed; -1: the best-shaped face */
    int32_t markers[3];        /* -1: balance instead */
    double targets[9];
} smap_sphere_map_options;

/* Annulus map onto {1 <= |z| <= R}; R is reported as modulus. */
typedef struct smap_annulus_map_options {
    size_t struct_size;        /* sizeof(smap_annulus_map_options); set by smap_annulus_map_options_default */
    int32_t inner_vertex;      /* a vertex of the loop that goes to |z| = 1; -1: the shorter loop */
    int32_t marker;            /* boundary vertex to the positive real axis; -1: the outer loop's lowest index */
} smap_annulus_map_options;

/* Fixed-boundary harmonic map of a disk onto the unit circle (by arc length) or, with corners,
 * onto a strictly convex counter-clockwise polygon (arc length between corners). */
typedef struct smap_harmonic_map_options {
    size_t struct_size;              /* sizeof(smap_harmonic_map_options); set by smap_harmonic_map_options_default */
    int32_t weights;                 /* SMAP_HARMONIC_AUTOMATIC, _COTANGENT or _MEAN_VALUE */
    const int32_t* corners;          /* boundary vertices in the boundary loop's order, or NULL */
    const double* corner_positions;  /* 2 doubles per corner */
    size_t corner_count;             /* 0: the unit circle */
    int32_t start_vertex;            /* circle: the boundary vertex at (1, 0); -1: any */
} smap_harmonic_map_options;

SMAP_API smap_status smap_disk_map_options_default(smap_disk_map_options* options);
SMAP_API smap_status smap_disk_map_options_default_sized(smap_disk_map_options* options, size_t struct_size);
#ifndef SMAP_BUILDING_LIBRARY
#define smap_disk_map_options_default(options) smap_disk_map_options_default_sized((options), sizeof(*(options)))
#endif
SMAP_API smap_status smap_sphere_map_options_default(smap_sphere_map_options* options);
SMAP_API smap_status smap_sphere_map_options_default_sized(smap_sphere_map_options* options, size_t struct_size);
#ifndef SMAP_BUILDING_LIBRARY
#define smap_sphere_map_options_default(options) smap_sphere_map_options_default_sized((options), sizeof(*(options)))
#endif
SMAP_API smap_status smap_annulus_map_options_default(smap_annulus_map_options* options);
SMAP_API smap_status smap_annulus_map_options_default_sized(smap_annulus_map_options* options, size_t struct_size);
#ifndef SMAP_BUILDING_LIBRARY
#define smap_annulus_map_options_default(options) smap_annulus_map_options_default_sized((options), sizeof(*(options)))
#endif
SMAP_API smap_status smap_harmonic_map_options_default(smap_harmonic_map_options* options);
SMAP_API smap_status smap_harmonic_map_options_default_sized(smap_harmonic_map_options* options, size_t struct_size);
#ifndef SMAP_BUILDING_LIBRARY
#define smap_harmonic_map_options_default(options) \
    smap_harmonic_map_options_default_sized((options), sizeof(*(options)))
#endif

/* options may be NULL (defaults); uv_out holds 2 doubles per vertex, xyz_out 3. */
SMAP_API smap_status smap_disk_map(const smap_mesh* mesh, const smap_disk_map_options* options,
                                   smap_progress_fn progress, void* user, double* uv_out, size_t capacity,
                                   smap_conformal_report* report);
SMAP_API smap_status smap_sphere_map(const smap_mesh* mesh, const smap_sphere_map_options* options,
                                     smap_progress_fn progress, void* user, double* xyz_out, size_t capacity,
                                     smap_conformal_report* report);
SMAP_API smap_status smap_annulus_map(const smap_mesh* mesh, const smap_annulus_map_options* options,
                                      smap_progress_fn progress, void* user, double* uv_out, size_t capacity,
                                      smap_conformal_report* report);
/* The same maps where the mesh's own triangles cannot carry them. A map is certified bijective
 * before it is returned: where its values at the vertices fold the mesh's triangles although
 * they embed the intrinsic Delaunay triangulation's, it is drawn exactly on the common
 * subdivision of the two, and the calls above then fail with SMAP_ERROR_NOT_BIJECTIVE (a
 * per-vertex buffer cannot hold it). These return the surface the map is certified on, the
 * mesh itself or that refinement (the mesh's vertices first and in order, then the added ones;
 * every face lies in one face of the mesh), and the map's image on the same triangles: (u, v, 0)
 * per vertex for the disk and annulus, the point on the unit sphere for the sphere. Both are new
 * handles the caller destroys; smap_mesh_vertex_count of the surface minus that of the mesh is
 * the number of vertices added, and the report's distortion is measured on the surface. On
 * SMAP_ERROR_NOT_CONVERGED both handles hold the best result; on any other error both
 * out-pointers are left as they were. */
SMAP_API smap_status smap_disk_map_refined(const smap_mesh* mesh, const smap_disk_map_options* options,
                                           smap_progress_fn progress, void* user, smap_mesh** surface_out,
                                           smap_mesh** image_out, smap_conformal_report* report);
SMAP_API smap_status smap_sphere_map_refined(const smap_mesh* mesh, const smap_sphere_map_options* options,
                                             smap_progress_fn progress, void* user, smap_mesh** surface_out,
                                             smap_mesh** image_out, smap_conformal_report* report);
SMAP_API smap_status smap_annulus_map_refined(const smap_mesh* mesh, const smap_annulus_map_options* options,
                                              smap_progress_fn progress, void* user, smap_mesh** surface_out,
                                              smap_mesh** image_out, smap_conformal_report* report);
SMAP_API smap_status smap_harmonic_map(const smap_mesh* mesh, const smap_harmonic_map_options* options,
                                       smap_progress_fn progress, void* user, double* uv_out, size_t capacity,
                                       smap_conformal_report* report);

/* Distortion of the map that sends the mesh's vertex i to image[dimension * i ...]; dimension is 2 (plane) or
 * 3 (space; faces turned against the radial direction count as flipped). count is in doubles
 * and must equal dimension * vertex count. */
SMAP_API smap_status smap_mesh_image_distortion(const smap_mesh* mesh, const double* image, int32_t dimension,
                                                size_t count, smap_distortion* out);

/* ---------------------------------------------------------------------------------------------
 * Topology: homology bases, systems of loops, cutting to a disk, handle and tunnel loops
 *
 * A loop is a closed vertex path: its vertex indices in order with the first one repeated at the
 * end. Loops index into the loop set's own mesh (smap_loops_mesh): the input mesh itself, except
 * for SMAP_LOOPS_SYSTEM, where the loops are pushed apart by edge splits; that mesh keeps the
 * input's vertices first and in order, appends the split vertices, and keeps the input's faces
 * first (split faces' other pieces appended). A sphere or disk gives an empty loop set, not an
 * error; non-manifold or non-orientable input gives the validation status. On a surface with
 * holes the system of loops is that of the surface with its holes capped, traced off the
 * boundary; handle and tunnel loops need a closed surface (else SMAP_ERROR_WRONG_TOPOLOGY).
 * ------------------------------------------------------------------------------------------- */

typedef struct smap_loops smap_loops;

typedef enum smap_loops_kind {
    SMAP_LOOPS_HOMOLOGY = 0,       /* tree-cotree basis: 2g cycles, then b - 1 boundary generators */
    SMAP_LOOPS_SYSTEM = 1,         /* greedy system of 2g loops meeting only at the base vertex */
    SMAP_LOOPS_HANDLE_TUNNEL = 2,  /* g handle loops, then the g tunnel loops paired with them */
    SMAP_LOOPS_KIND_MAX_ENUM = 2147483647
} smap_loops_kind;

/* What one loop of a set is. */
typedef enum smap_loop_role {
    SMAP_LOOP_HOMOLOGY = 0,            /* a handle generator of a tree-cotree basis */
    SMAP_LOOP_BOUNDARY_GENERATOR = 1,  /* tree-cotree cycle homologous to boundary loops */
    SMAP_LOOP_SYSTEM = 2,
    SMAP_LOOP_HANDLE = 3,              /* bounds a disk inside the enclosed solid */
    SMAP_LOOP_TUNNEL = 4,              /* bounds a disk outside */
    SMAP_LOOP_ROLE_MAX_ENUM = 2147483647
} smap_loop_role;

/* base_vertex: root of the tree-cotree basis or base point of the system of loops (interior);
 * -1 chooses (the first corner of face 0, resp. the interior vertex of highest valence).
 * Ignored for handle and tunnel loops. */
SMAP_API smap_status smap_loops_compute(const smap_mesh* mesh, int32_t kind, int32_t base_vertex,
                                        smap_progress_fn progress, void* user, smap_loops** out_loops);
SMAP_API void smap_loops_destroy(smap_loops* loops);

SMAP_API smap_status smap_loops_count(const smap_loops* loops, size_t* out_count);
SMAP_API smap_status smap_loops_genus(const smap_loops* loops, int32_t* out_genus);
/* The base vertex (system, homology), or -1. */
SMAP_API smap_status smap_loops_base_vertex(const smap_loops* loops, int32_t* out_vertex);
/* Vertex count of loop `index`, the repeated first vertex included. */
SMAP_API smap_status smap_loops_vertex_count(const smap_loops* loops, size_t index, size_t* out_count);
SMAP_API smap_status smap_loops_copy_loop(const smap_loops* loops, size_t index, int32_t* dst, size_t capacity);
/* Euclidean length of loop `index` on the loop set's mesh. */
SMAP_API smap_status smap_loops_length(const smap_loops* loops, size_t index, double* out_length);
SMAP_API smap_status smap_loops_role(const smap_loops* loops, size_t index, int32_t* out_role);
/* The mesh the loops index into, as a new caller-owned handle. */
SMAP_API smap_status smap_loops_mesh(const smap_loops* loops, smap_mesh** out_mesh);
/* Algebraic intersection number of loops i and j (+1 when j crosses i from right to left). */
SMAP_API smap_status smap_loops_intersection(const smap_loops* loops, size_t i, size_t j, int32_t* out_number);

/* Algebraic intersection number of two closed vertex paths on a mesh (first vertex repeated at
 * the end; consecutive vertices joined by edges). */
SMAP_API smap_status smap_intersection_number(const smap_mesh* mesh, const int32_t* a, size_t a_count,
                                              const int32_t* b, size_t b_count, int32_t* out_number);

/* A shortest vertex path along the mesh's edges (Euclidean edge lengths, Dijkstra) from vertex
 * `from` to vertex `to`, both included (from == to: that one vertex). *out_count gets its vertex
 * count; dst NULL asks for the count only, and a capacity of the mesh's vertex count always
 * suffices. A vertex outside the mesh gives SMAP_ERROR_INDEX_OUT_OF_RANGE, `to` in another
 * component SMAP_ERROR_INVALID_ARGUMENT. */
SMAP_API smap_status smap_shortest_path(const smap_mesh* mesh, int32_t from, int32_t to, int32_t* dst, size_t capacity,
                                        size_t* out_count);

/* Cuts the loop set's mesh along a system of loops (SMAP_LOOPS_SYSTEM only, else
 * SMAP_ERROR_INVALID_ARGUMENT) into one topological 4g-gon (holding the surface's holes, if
 * any; SMAP_CUT_BOUNDARY is the polygon's loop). The disk is returned as a new mesh
 * handle (its face f is face f of the loop set's mesh, same corner order); the maps and the
 * polygon structure stay with the loop set, read with smap_loops_cut_count / _copy_cut. */
SMAP_API smap_status smap_loops_cut_to_disk(smap_loops* loops, smap_progress_fn progress, void* user,
                                            smap_mesh** out_disk);

typedef enum smap_cut_array {
    SMAP_CUT_DISK_TO_SURFACE = 0,  /* per disk vertex: vertex of the loop set's mesh */
    SMAP_CUT_BOUNDARY = 1,         /* disk boundary vertices in order, interior on the left, [0] a base copy */
    SMAP_CUT_CORNERS = 2,          /* the 4g indices into the boundary that are base copies, increasing */
    SMAP_CUT_SIDE_PARTNER = 3,     /* per side s (corners[s] -> corners[s+1]): the side glued to it, reversed */
    SMAP_CUT_SIDE_LOOP = 4,        /* per side: the loop it runs along */
    SMAP_CUT_SIDE_SIGN = 5,        /* per side: +1 along the loop's vertex order, -1 against */
    SMAP_CUT_ARRAY_MAX_ENUM = 2147483647
} smap_cut_array;

/* After smap_loops_cut_to_disk (else SMAP_ERROR_INVALID_ARGUMENT). */
SMAP_API smap_status smap_loops_cut_count(const smap_loops* loops, int32_t array, size_t* out_count);
SMAP_API smap_status smap_loops_copy_cut(const smap_loops* loops, int32_t array, int32_t* dst, size_t capacity);


/* ---------------------------------------------------------------------------------------------
 * Uniformization of closed surfaces of genus >= 1 (flat for genus 1, hyperbolic for genus >= 2)
 *
 * The metric is discrete conformal vertex scaling solved by Newton's method: per vertex a log
 * scale factor u_i, per face corner k the length of the edge from corner k to corner k + 1
 * (3 doubles per face) in the new metric, every vertex angle sum 2 pi within the tolerance.
 * smap_uniformize also cuts the surface along a system of loops into a 4g-gon and lays it out in
 * the plane (flat) or the Poincare disk (hyperbolic), with one deck transformation per side.
 * The cut may split edges: the layout's surface has the input's vertices first, in order, then
 * the added ones, and the input's faces first, then the split halves.
 *
 * Deck transformations are Moebius maps z -> (a z + b) / (c z + d) with ad - bc = 1, written as
 * 8 doubles (re a, im a, re b, im b, re c, im c, re d, im d); T_s takes the partner side of side s
 * onto side s (translations in the plane, disk isometries in the Poincare disk).
 *
 * smap_uniformization_metric also takes surfaces with boundary of Euler characteristic chi <= 0
 * (annuli, pants, bounded surfaces): the boundary becomes geodesic (angle sum pi at boundary
 * vertices); flat for chi = 0, hyperbolic of area -2 pi chi for chi < 0. smap_uniformize needs a
 * closed surface.
 *
 * Genus 0 gives SMAP_ERROR_WRONG_TOPOLOGY (use smap_sphere_map), a disk the same (use
 * smap_disk_map); so does more than one component. Not converged: SMAP_ERROR_NOT_CONVERGED; smap_uniformization_metric
 * still writes the best metric and the info; smap_uniformize returns no layout unless
 * accept_unconverged is set.
 * ------------------------------------------------------------------------------------------- */

typedef struct smap_layout smap_layout;

typedef enum smap_metric_solver {
    SMAP_METRIC_NEWTON = 0,        /* Newton's method on the convex energy, line search */
    SMAP_METRIC_GRADIENT_FLOW = 1,  /* the dissertation's du/dt = -K, explicit steps (slow; comparison) */
    SMAP_METRIC_SOLVER_MAX_ENUM = 2147483647  /* not a value: makes every int a valid enum value for FFI */
} smap_metric_solver;

typedef enum smap_geometry {
    SMAP_GEOMETRY_FLAT = 0,        /* layout in the plane */
    SMAP_GEOMETRY_HYPERBOLIC = 1,  /* layout in the Poincare disk, curvature -1 */
    SMAP_GEOMETRY_MAX_ENUM = 2147483647  /* not a value: makes every int a valid enum value for FFI */
} smap_geometry;

/* The triangulation the metric is solved on. The classical vertex scaling of the mesh's own
 * triangulation has no solution on some meshes with angles near 180 degrees; keeping the
 * triangulation intrinsically Delaunay with Ptolemy flips always has one, and the result is
 * carried back to the mesh (its edges become geodesics of the new metric). */
typedef enum smap_flip_policy {
    SMAP_FLIPS_AUTO = 0,    /* the mesh's triangulation; if that does not converge, with flips */
    SMAP_FLIPS_NEVER = 1,   /* the mesh's triangulation only */
    SMAP_FLIPS_ALWAYS = 2,  /* intrinsic Delaunay triangulation */
    SMAP_FLIP_POLICY_MAX_ENUM = 2147483647  /* not a value: makes every int a valid enum value for FFI */
} smap_flip_policy;

typedef struct smap_uniformization_options {
    size_t struct_size;          /* sizeof(smap_uniformization_options); set by smap_uniformization_options_default */
    int32_t solver;              /* smap_metric_solver (default Newton) */
    double tolerance;            /* max |K_i| in radians (default 1e-10) */
    int32_t max_iterations;      /* default 100 (Newton steps, or gradient steps) */
    double gradient_step;        /* gradient flow time step (default 0.1) */
    int32_t base_vertex;         /* base point of the loops; -1: automatic */
    int32_t accept_unconverged;  /* smap_uniformize: lay out an unconverged metric anyway */
    int32_t flips;               /* smap_flip_policy (default auto) */
    int32_t max_refinements;     /* smap_uniformize: edge-split rounds where the metric cannot straighten
                                    a mesh edge (default 0; the surface's shape is unchanged); what
                                    remains is laid out on the common subdivision of the mesh and the
                                    metric's Delaunay triangulation, which adds vertices */
} smap_uniformization_options;

typedef struct smap_uniformization_info {
    int32_t genus;
    int32_t boundary_loops;
    int32_t geometry;            /* smap_geometry */
    int32_t iterations;
    int32_t converged;
    double residual;             /* max |K_i| reached, radians */
    int32_t degenerate_faces;    /* faces violating the triangle inequality (0 when converged) */
    int32_t flips;               /* flips between the mesh's triangulation and the Delaunay one used (0: none) */
    int32_t inexact_edges;       /* mesh edges with no straight realization in the metric (0 when converged) */
    int32_t refined_edges;       /* smap_uniformize: edges split for that reason */
    double total_area;           /* of the metric: preserved (flat), 4 pi (g - 1) (hyperbolic) */
    double seconds;
    size_t vertex_count;         /* of the layout's surface */
    size_t face_count;
    size_t side_count;           /* 4g; 0 from smap_uniformization_metric */
    double max_gluing_error;     /* max over sides of |T_s(partner vertex) - vertex| */
    double relation_error;       /* |product of the T_s around the base point - identity| */
    double edge_length_error;    /* max |layout edge length - metric length| */
} smap_uniformization_info;

SMAP_API smap_status smap_uniformization_options_default(smap_uniformization_options* options);
SMAP_API smap_status smap_uniformization_options_default_sized(smap_uniformization_options* options,
                                                               size_t struct_size);
#ifndef SMAP_BUILDING_LIBRARY
#define smap_uniformization_options_default(options) \
    smap_uniformization_options_default_sized((options), sizeof(*(options)))
#endif

/* The metric of the mesh itself (no cut). u_out: vertex count doubles; lengths_out (may be
 * NULL): 3 doubles per face. info may be NULL. */
SMAP_API smap_status smap_uniformization_metric(const smap_mesh* mesh, const smap_uniformization_options* options,
                                                smap_progress_fn progress, void* user, double* u_out,
                                                size_t u_capacity, double* lengths_out, size_t lengths_capacity,
                                                smap_uniformization_info* info);

/* Metric, cut and layout. *out receives a new layout handle owned by the caller. */
SMAP_API smap_status smap_uniformize(const smap_mesh* mesh, const smap_uniformization_options* options,
                                     smap_progress_fn progress, void* user, smap_layout** out);
SMAP_API void smap_layout_destroy(smap_layout* layout);
SMAP_API smap_status smap_layout_info(const smap_layout* layout, smap_uniformization_info* out);
/* The surface the layout refers to: 3 doubles per vertex, 3 int32 per face. */
SMAP_API smap_status smap_layout_copy_surface(const smap_layout* layout, double* positions, size_t position_capacity,
                                              int32_t* faces, size_t face_capacity);
/* Per surface vertex u, per face corner the metric length (3 per face). Either may be NULL. */
SMAP_API smap_status smap_layout_copy_metric(const smap_layout* layout, double* u, size_t u_capacity,
                                             double* lengths, size_t lengths_capacity);
/* Per face corner (3 per face) the layout position, 2 doubles: cut edges are seams. */
SMAP_API smap_status smap_layout_copy_corner_positions(const smap_layout* layout, double* uv, size_t capacity);
/* Per side (side_count): the polygon corner where it starts (2 doubles), its partner side, and
 * its deck transformation (8 doubles). Any output may be NULL. */
SMAP_API smap_status smap_layout_copy_sides(const smap_layout* layout, double* corner_positions, size_t corner_capacity,
                                            int32_t* partners, size_t partner_capacity, double* deck,
                                            size_t deck_capacity);
/* Per face corner k (3 per face): the polygon side that the edge from corner k to corner k + 1
 * lies on, or -1 inside the domain. Walking across an edge on side s into the neighbouring
 * face moves from a copy M(P) of the domain to the copy M T_s(P): compose with deck[s]. */
SMAP_API smap_status smap_layout_copy_edge_sides(const smap_layout* layout, int32_t* sides, size_t capacity);
/* Position in the layout of the point with barycentric coordinates w[3] in face `face`
 * (hyperbolic: barycentric on the hyperboloid model, so the same in every copy). */
SMAP_API smap_status smap_layout_locate(const smap_layout* layout, int32_t face, const double* w, double* position);

/* ---------------------------------------------------------------------------------------------
 * Surface maps f: S1 -> S2 between two meshes, and what they are for: texture transfer,
 * baking, attribute transfer, morphing. A map stores for each source vertex its image on the
 * target (a target triangle and barycentric coordinates there) and for each target vertex its
 * preimage on the source, and evaluates f and its inverse at any point. It keeps its own copies
 * of both meshes (later changes to the mesh handles do not affect it).
 *
 * Points on a mesh are (triangle, b0, b1, b2): weights of the triangle's corners 0, 1, 2,
 * >= 0 and summing to 1. Arrays of points are an int32 array of triangles and a double array of
 * 3 coordinates per point.
 * ------------------------------------------------------------------------------------------- */

typedef struct smap_map smap_map;

typedef enum smap_map_method {
    SMAP_MAP_AUTO = 0,                    /* by genus: sphere (0), flat torus (1), hyperbolic (>= 2) */
    SMAP_MAP_SPHERE = 1,                  /* conformal sphere maps, aligned (genus 0) */
    SMAP_MAP_FLAT_TORUS = 2,              /* affine map between flat tori (genus 1) */
    SMAP_MAP_HYPERBOLIC = 3,              /* harmonic map under the target's hyperbolic metric (genus >= 2) */
    SMAP_MAP_CURVES = 4,                  /* smap 0.5: piecewise map by feature curves (genus 0) */
    SMAP_MAP_PANTS = 5,                   /* smap 0.5: piecewise map through consistent pants decompositions,
                                             the landmarks punched as markers (genus 0) */
    SMAP_MAP_METHOD_MAX_ENUM = 2147483647 /* not a value: makes every int a valid enum value for FFI */
} smap_map_method;

typedef enum smap_initial_map {
    SMAP_INITIAL_AUTO = 0,                 /* closest points where continuous, else the 4g-gon */
    SMAP_INITIAL_CLOSEST_POINT = 1,        /* the source laid over the target in space, closest points */
    SMAP_INITIAL_POLYGON = 2,              /* canonical 4g-gon onto the target's canonical polygon (5.3.2) */
    SMAP_INITIAL_MAP_MAX_ENUM = 2147483647 /* not a value: makes every int a valid enum value for FFI */
} smap_initial_map;

struct smap_decomposition_options; /* section "Pants decompositions" */

typedef struct smap_map_options {
    size_t struct_size;        /* sizeof(smap_map_options); set by smap_map_options_default */
    int32_t sphere_method;     /* SMAP_SPHERE_AUTO (or 0, the default), SMAP_SPHERE_FAST,
                                  SMAP_SPHERE_HEAT_FLOW or SMAP_SPHERE_PUNCTURED: the conformal
                                  sphere maps the genus-0 construction uses */
    double sphere_tolerance;   /* stopping tolerance of iterative sphere maps; 0 = default */
    int32_t sphere_max_iterations; /* 0 = default */
    const int32_t* landmarks;  /* landmark_count pairs (source vertex, target vertex), or NULL */
    size_t landmark_count;     /* 0: default alignment; >= 3: Moebius fit; every pair lands
                                  exactly on its partner */
    int32_t method;            /* smap_map_method; SMAP_MAP_AUTO (0) by default */
    double relaxation_tolerance;       /* genus >= 2: the relaxation stops when its largest vertex move
                                        is below this fraction of the mean image edge; 0 = 1e-6 */
    int32_t relaxation_max_iterations; /* genus >= 2: 0 = 200 */
    int32_t initial_map;               /* genus >= 2: smap_initial_map; SMAP_INITIAL_AUTO (0) by default */
    int32_t handle_shift;              /* genus >= 2, 4g-gon: source handle i onto target handle (i + shift) mod g;
                                  -1 (the default): every shift relaxed, the least energy kept */
    /* smap 0.4: genus >= 2, the homotopy class by a pairing of handles: per source handle its
       target handle, 1-based, negative when the pair (handle and tunnel loop) is reversed, e.g.
       {2, -1}; the loops are the ones smap_map_copy_loop gives. NULL (the default): the closest
       points' class where they are continuous, else the handles paired by position. The pants
       map (SMAP_MAP_PANTS, genus >= 1) takes it too: which target handle patch each source
       handle's goes onto (NULL: by position). */
    const int32_t* pairing;
    size_t pairing_count; /* the genus, or 0 */
    /* smap 0.5: feature curves, closed vertex cycles (first vertex not repeated), all of one
       surface's curves one after another with their lengths: given on both surfaces, they make
       the piecewise map by curves (SMAP_MAP_CURVES, chosen by SMAP_MAP_AUTO). curve_pairing: per
       source curve its target curve (0-based), or NULL: paired by their signatures. */
    const int32_t* source_curves;
    const size_t* source_curve_lengths;
    size_t source_curve_count;
    const int32_t* target_curves;
    const size_t* target_curve_lengths;
    size_t target_curve_count;
    const int32_t* curve_pairing; /* source_curve_count entries, or NULL */
    /* smap 0.5: curve points on edges. NULL (the default), or per entry of source_curves the other
       end b of the edge its point lies on (-1: the point is the vertex itself) and, in
       source_curve_edge_t, its parameter t in (0, 1) from the vertex towards b: each curve is then
       a closed polyline of surface points, as smap_signature_create_polyline takes them, laid into
       the surface first; the map is between the split surfaces (their first vertices are the
       input's). The same for the target. */
    const int32_t* source_curve_edge_ends;
    const double* source_curve_edge_t;
    const int32_t* target_curve_edge_ends;
    const double* target_curve_edge_t;
    /* smap 0.5: surgery points (SMAP_MAP_PANTS, chosen by SMAP_MAP_AUTO when given): surgery_count
       pairs of source vertices (p, q), each standing for a handle of the target that the source
       lacks, so a genus-0 source maps onto a target whose genus is the number of pairs. Each pair's
       two points are punched and joined first, and that pants goes onto the partner handle's
       (pairing, 1-based, names which target handle each pair stands for; NULL: by position). The
       map's source is then the source without the points' one-rings (smap_map_source): the
       two holes of a pair go onto the two sides of its handle cycle, so the map is bijective away
       from those cycles. The report's "surgery" lists the pairs and their handles. */
    const int32_t* surgery;
    size_t surgery_count;
    /* smap 0.5: the pants map's relaxation (SMAP_MAP_PANTS): each source hexagon's layout moved,
       its boundary fixed, to lower the composed map's conformal distortion, at most this many
       steps. 0 (the default): the library's number; -1: none (the composition of the hexagons'
       harmonic maps). The report's "relaxation" gives the mean D' before and after. */
    int32_t pants_relaxation_iterations;
    /* smap 0.5: the pants map's decomposition of each surface takes its guiding curves (4.4.6,
       soft constraints) from these smap_decomposition_options, as smap_decomposition_create
       does; NULL: none. Their markers, order and handle order must be empty: the landmarks are
       the markers, and the map decides the order and the handles' pairing. */
    const struct smap_decomposition_options* source_decomposition;
    const struct smap_decomposition_options* target_decomposition;
} smap_map_options;

SMAP_API smap_status smap_map_options_default(smap_map_options* options);
SMAP_API smap_status smap_map_options_default_sized(smap_map_options* options, size_t struct_size);
#ifndef SMAP_BUILDING_LIBRARY
#define smap_map_options_default(options) smap_map_options_default_sized((options), sizeof(*(options)))
#endif

/* The map between two closed meshes of the same genus. The library chooses the construction
 * by genus (the report's "construction" says which, with its figures):
 *  - genus 0: through the conformal sphere maps, aligned by the landmarks or, without them, by
 *    the rotation that minimizes a shape distance among the principal-axes candidates. Where
 *    the straight image triangles of source faces fold, those faces are cut into the cells of
 *    the two meshes' overlay: the map's source (and its vertex and triangle counts) is then
 *    that refinement, whose first vertices are the given mesh's, in order. The target is kept
 *    as given.
 *  - genus 1: the globally optimal map. Both meshes are uniformized to flat tori and the map is
 *    the affine (harmonic) map between them in the homotopy class of least conformal
 *    distortion, which is then the same at every point (the ratio of the tori's moduli, 1 for
 *    conformally equivalent tori). Landmarks fix only the translation (their circular mean);
 *    without them source vertex 0 goes to target vertex 0. The sphere fields are ignored.
 *  - genus >= 2: the globally optimal map. The target is uniformized in the Poincare disk and
 *    the map is the harmonic map from the source under the target's hyperbolic metric, relaxed
 *    from a closest-point initial map after laying the source over the target in space (its
 *    homotopy class: a deformed, remeshed or moved copy of the target), or, where the closest
 *    points are not continuous (shapes too different), from the canonical 4g-gon onto the
 *    target's canonical polygon, in the handle shift of least energy (initial_map and
 *    handle_shift choose). Landmarks are held at their target vertices. The map is certified (no flipped image triangle, image area equal
 *    to the target's 4 pi (g - 1), every vertex wound once) or refused with
 *    SMAP_ERROR_NOT_BIJECTIVE; shapes too far apart for a closest-point initial map are refused
 *    with SMAP_ERROR_NOT_CONVERGED. The report's "history" holds the energy and D' of every
 *    iteration.
 *  - feature curves on both surfaces (genus 0): the piecewise map by curves. Each surface is cut
 *    by its curves into disks and annuli; corresponding patches (through the curve pairing) are
 *    laid out on the unit disk or the flat cylinder with the curves fixed by arc length from
 *    their first vertices, so the map is continuous across every curve, and composed by point
 *    location. Edges joining two vertices of one curve off it are split first: the map's source
 *    is then that refinement, the given vertices first. The report's "patches" lists each patch,
 *    "pairing" and "reversed" how the curves were matched; smap_map_copy_loop gives the curves
 *    (the target's in the source's order and matched direction).
 *  - SMAP_MAP_PANTS (genus 0, asked for only): the map through consistent pants decompositions
 *    (section "Pants decompositions"), the landmarks' source and target vertices punched as the
 *    markers, in landmark order (which is the decomposition's queue order after the surfaces'
 *    boundaries: reorder the pairs to choose it). Both the source and the target of the map are
 *    the decomposition meshes (each refined where cycles needed room, its first vertices the
 *    given mesh's). Surfaces with boundaries are accepted with the same number of boundaries, paired
 *    in the order of their boundary loops. The report's "decompositions", "hexagons" and "seams"
 *    describe it; smap_map_copy_loop gives every cycle. Not fold-refined: where the two
 *    decompositions' cuts hug different groups of markers the quality report says not bijective.
 * method other than SMAP_MAP_AUTO forces a construction, whose checks then refuse a surface of
 * another genus. SMAP_ERROR_WRONG_TOPOLOGY for surfaces of different genus, naming both
 * genera, and for anything but one closed component ("source: ..." or "target: ...").
 * options may be NULL. */
SMAP_API smap_status smap_map_create(const smap_mesh* source, const smap_mesh* target, const smap_map_options* options,
                                     smap_progress_fn progress, void* user, smap_map** out_map);
SMAP_API void smap_map_destroy(smap_map* map);
/* f^-1: S2 -> S1. */
SMAP_API smap_status smap_map_invert(const smap_map* map, smap_map** out_map);
/* second after first (S1 -> S2 -> S3); first's target must be second's source
 * (SMAP_ERROR_SIZE_MISMATCH otherwise). */
SMAP_API smap_status smap_map_compose(const smap_map* first, const smap_map* second, smap_map** out_map);

/* Copies of the map's meshes as new caller-owned handles. */
SMAP_API smap_status smap_map_source(const smap_map* map, smap_mesh** out_mesh);
SMAP_API smap_status smap_map_target(const smap_map* map, smap_mesh** out_mesh);
SMAP_API smap_status smap_map_source_vertex_count(const smap_map* map, size_t* out_count);
SMAP_API smap_status smap_map_target_vertex_count(const smap_map* map, size_t* out_count);
SMAP_API smap_status smap_map_source_triangle_count(const smap_map* map, size_t* out_count);
SMAP_API smap_status smap_map_target_triangle_count(const smap_map* map, size_t* out_count);

/* Per source vertex, its image on the target: triangles (capacity >= source vertex count) and
 * barycentric (capacity >= 3 * source vertex count). */
SMAP_API smap_status smap_map_copy_forward(const smap_map* map, int32_t* triangles, size_t triangles_capacity,
                                           double* barycentric, size_t barycentric_capacity);
/* Per target vertex, its preimage on the source. */
SMAP_API smap_status smap_map_copy_inverse(const smap_map* map, int32_t* triangles, size_t triangles_capacity,
                                           double* barycentric, size_t barycentric_capacity);
/* 3D positions of the source vertices' images: 3 * source vertex count doubles. */
SMAP_API smap_status smap_map_copy_image_positions(const smap_map* map, double* dst, size_t capacity);

/* Evaluates f (smap_map_evaluate: points on the source) or f^-1 (smap_map_evaluate_inverse:
 * points on the target) at count points; outputs hold count triangles and 3 * count
 * coordinates. */
SMAP_API smap_status smap_map_evaluate(const smap_map* map, const int32_t* triangles, const double* barycentric,
                                       size_t count, int32_t* out_triangles, double* out_barycentric);
SMAP_API smap_status smap_map_evaluate_inverse(const smap_map* map, const int32_t* triangles,
                                               const double* barycentric, size_t count, int32_t* out_triangles,
                                               double* out_barycentric);

typedef struct smap_map_quality_info {
    double mean_dilatation;        /* D' = ratio of the Jacobian's singular values, area-weighted */
    double max_dilatation;
    double area_ratio;             /* image area / target area */
    double mean_area_distortion;   /* max(r, 1/r) of normalized per-face area ratios r */
    double max_area_distortion;
    double harmonic_energy;        /* Dirichlet energy of the piecewise-linear image */
    double conformal_energy_ratio; /* harmonic energy / image area: >= 1, 1 for conformal maps */
    double round_trip_error;       /* max |f^-1(f(v)) - v| / source bounding-box diagonal */
    int32_t flipped_triangles;     /* image triangles oriented against the target surface */
    int32_t degenerate_triangles;
    int32_t point_location_misses; /* table entries located outside every domain triangle */
    int32_t domain_flipped_triangles;
    int32_t bijective;             /* 1 if every check above passed */
} smap_map_quality_info;

SMAP_API smap_status smap_map_quality(const smap_map* map, smap_map_quality_info* out_quality);
/* Per-triangle D' of the map on the source's triangles (of_target 0) or of the inverse map on
 * the target's triangles (of_target 1); capacity >= that triangle count. */
SMAP_API smap_status smap_map_triangle_dilatation(const smap_map* map, int32_t of_target, double* dst, size_t capacity);

/* JSON text owned by the map, valid until the next call on it: smap_map_tables_json gives the
 * MAP.json document (vertex tables); smap_map_report_json the construction (alignment and
 * sphere maps, or the flat tori) and the quality figures. */
/* Genus >= 2 maps made by smap_map_create (0 records and 0 loops for other maps): the
 * relaxation's history, 4 doubles per record (harmonic energy, mean and max dilatation D', the
 * accepted step; record 0 is the initial map), and the two surfaces' homology basis loops that
 * the pairing refers to (of_target 0: the source's; handles 1..g, then their tunnels), each a
 * closed vertex path whose first vertex is repeated at its end. */
SMAP_API smap_status smap_map_history_count(const smap_map* map, size_t* out_count);
SMAP_API smap_status smap_map_copy_history(const smap_map* map, double* dst, size_t capacity);
SMAP_API smap_status smap_map_loop_count(const smap_map* map, int32_t of_target, size_t* out_count);
SMAP_API smap_status smap_map_loop_length(const smap_map* map, int32_t of_target, size_t index, size_t* out_length);
SMAP_API smap_status smap_map_copy_loop(const smap_map* map, int32_t of_target, size_t index, int32_t* dst,
                                        size_t capacity);
/* smap 0.5, maps by pants: per triangle of the map's source (of_target 0) or target (1), the
 * pants it lies in, numbered as the target's decomposition (so corresponding pants share an
 * index on both), or -1 - k in marker k's cap; capacity >= the triangle count
 * (smap_map_source_triangle_count). SMAP_ERROR_INVALID_ARGUMENT for a map made otherwise. */
SMAP_API smap_status smap_map_copy_face_pants(const smap_map* map, int32_t of_target, int32_t* dst, size_t capacity);

/* Connectivity refinement of the map's image (dissertation 5.6.5, smap 0.4): the source's
 * connectivity with each vertex at its image on the target (the mapped mesh a morph ends on),
 * source edges split where the image of their midpoint strays from the chord of their ends'
 * images by more than `tolerance` (> 0) of the target's bounding-box diagonal, for at most
 * max_rounds (>= 0) rounds and max_growth (>= 0) times the source's vertex count added. The new
 * mesh (source vertices first) is the caller's to destroy; out_info (may be NULL) says how far it
 * got. Works for maps of every construction. */
typedef struct smap_refined_image_info {
    int32_t added_vertices;
    int32_t rounds;
    double initial_deviation; /* largest edge deviation before and after, over the diagonal */
    double final_deviation;
    int32_t reached; /* 1 if final_deviation <= tolerance */
} smap_refined_image_info;
SMAP_API smap_status smap_map_refined_image(const smap_map* map, double tolerance, int32_t max_rounds,
                                            double max_growth, smap_mesh** out_mesh, smap_refined_image_info* out_info);

SMAP_API smap_status smap_map_tables_json(const smap_map* map, const char** out_json);
SMAP_API smap_status smap_map_report_json(const smap_map* map, const char** out_json);

/* Texture transfer: a copy of the target with the source's texture coordinates pulled back
 * through the map (seams split) and the source's base-color texture. Where a target triangle's
 * texture coordinates would flip against the source triangle under it (it straddles a crease of
 * the source's coordinates), the target is cut there into the overlay cells of the two meshes,
 * so the copy can have more vertices than the target, its first ones the target's, in order. The
 * source needs texture coordinates (SMAP_ERROR_INVALID_ARGUMENT otherwise). */
SMAP_API smap_status smap_map_transfer_texture(const smap_map* map, smap_mesh** out_mesh);
/* Baking: a copy of the target, keeping its own texture coordinates, with a new size x size
 * texture painted from the source's through the map (8 <= size <= 8192). */
SMAP_API smap_status smap_map_bake_texture(const smap_map* map, int32_t size, smap_progress_fn progress, void* user,
                                           smap_mesh** out_mesh);
/* Attribute transfer: values is source vertex count * dimension doubles; dst receives target
 * vertex count * dimension, interpolated at the preimages. */
SMAP_API smap_status smap_map_transfer_vertex_values(const smap_map* map, const double* values, size_t count,
                                                     size_t dimension, double* dst, size_t capacity);
/* Labels: per source vertex (or triangle), to per target vertex (nearest source vertex of the
 * preimage) or triangle (source triangle under the preimage of its centre). */
SMAP_API smap_status smap_map_transfer_vertex_labels(const smap_map* map, const int32_t* labels, size_t count,
                                                     int32_t* dst, size_t capacity);
SMAP_API smap_status smap_map_transfer_triangle_labels(const smap_map* map, const int32_t* labels, size_t count,
                                                       int32_t* dst, size_t capacity);

/* Morph: source positions moved a fraction t of the way to their images,
 * (1 - t) x + t f(x) (3 * source vertex count doubles). */
SMAP_API smap_status smap_map_morph_positions(const smap_map* map, double t, double* dst, size_t capacity);
/* The morph as a glTF binary: the source with its image as a morph target and an animation of
 * it. Size query (dst NULL) then copy: the size query builds the file and keeps it on the handle
 * until the copy (or another size query) takes it, so the work is done once. */
SMAP_API smap_status smap_map_morph_glb(const smap_map* map, void* dst, size_t capacity, size_t* out_size);

/* ---------------------------------------------------------------------------------------------
 * Volumetric maps: harmonic maps of solids by the method of fundamental solutions.
 *
 * An smap_volmap is built from the closed boundary surface of a solid M1 (any genus; several
 * components for a hollow solid, inner ones oriented towards the cavity). Building places source
 * points outside M1 (on an offset surface, or a bounding sphere) and collocation points on its
 * boundary, and factorizes the dense coefficient matrix of the kernel 1 / (4 pi |x - y|) once:
 * progress is reported and cancellation honoured during that step. Every boundary condition
 * (target positions of the boundary vertices, or any per-vertex values such as texture
 * coordinates) then costs one multiplication with the stored factorization. The map is
 * evaluated anywhere with its Jacobian; measures, cross-sections and tetrahedral remeshing work
 * on the last boundary condition solved.
 * Bad input: an open boundary gives SMAP_ERROR_WRONG_TOPOLOGY; a component oriented against the
 * solid (or a face flipped) SMAP_ERROR_INCONSISTENT_ORIENTATION; a source point inside M1
 * SMAP_ERROR_BAD_GEOMETRY; with the QR, COD and SVD methods a numerically rank-deficient system
 * SMAP_ERROR_RANK_DEFICIENT with the rank in the message (unless allow_rank_deficient); a
 * system that misses the identity map at held-out boundary points (face centroids) by more
 * than 1e-3 of the model size SMAP_ERROR_NUMERICAL with the figure in the message; a boundary
 * condition whose size does not match the boundary SMAP_ERROR_SIZE_MISMATCH. Ratio-derived
 * point counts stop at 3000 sources (and collocation points in proportion).
 * ------------------------------------------------------------------------------------------- */

typedef struct smap_volmap smap_volmap;

typedef enum smap_volmap_placement {
    SMAP_VOLMAP_OFFSET_SURFACE = 0,  /* uniformly on the offset surface at offset_ratio */
    SMAP_VOLMAP_BOUNDING_SPHERE = 1, /* uniformly on a sphere around the solid */
    /* the offset surface, plus a fifth of the sources nearer to thin parts (legs, ears, fingers):
     * at three times their inner medial radius, with denser collocation points there (default) */
    SMAP_VOLMAP_FEATURE_ADAPTIVE = 2,
    SMAP_VOLMAP_PLACEMENT_MAX_ENUM = 2147483647 /* not a value: makes every int a valid enum value for FFI */
} smap_volmap_placement;

typedef enum smap_volmap_method {
    SMAP_VOLMAP_QR = 0,                   /* blocked Householder QR, multithreaded */
    SMAP_VOLMAP_COMPLETE_ORTHOGONAL = 1,  /* column-pivoted complete orthogonal decomposition */
    SMAP_VOLMAP_TRUNCATED_SVD = 2,  /* singular value decomposition (slowest) */
    /* Tikhonov-regularized least squares by the blocked QR of [A; lambda I] (default): always
     * the well-conditioned solution, lambda = rank_tolerance * largest singular value */
    SMAP_VOLMAP_REGULARIZED_QR = 3,
    SMAP_VOLMAP_METHOD_MAX_ENUM = 2147483647  /* not a value: makes every int a valid enum value for FFI */
} smap_volmap_method;

typedef struct smap_volmap_options {
    size_t struct_size;            /* sizeof(smap_volmap_options); set by smap_volmap_options_default */
    int32_t placement;             /* smap_volmap_placement */
    double offset_ratio;           /* offset distance / model size (bounding-box diagonal); 0.1 */
    double sphere_radius_ratio;    /* sphere radius / model size; 0 = bounding radius + offset */
    double source_ratio;           /* source points per boundary vertex; 0.6 */
    double collocation_ratio;      /* collocation points per boundary vertex; 0.8 */
    int32_t source_count;          /* > 0 overrides source_ratio */
    int32_t collocation_count;     /* > 0 overrides collocation_ratio */
    int32_t method;                /* smap_volmap_method */
    double rank_tolerance;         /* relative; 0 = max(rows, cols) * DBL_EPSILON; for
                                      SMAP_VOLMAP_REGULARIZED_QR lambda / sigma_max, 0 = 1e-8 */
    int32_t allow_rank_deficient;  /* 1: use the minimum-norm solution on the numerical rank */
    int32_t threads;               /* 0 = all cores (1 in WebAssembly unless built with threads) */
    uint64_t seed;                 /* for the random candidates of the point sampling */
} smap_volmap_options;

SMAP_API smap_status smap_volmap_options_default(smap_volmap_options* options);
SMAP_API smap_status smap_volmap_options_default_sized(smap_volmap_options* options, size_t struct_size);
#ifndef SMAP_BUILDING_LIBRARY
#define smap_volmap_options_default(options) smap_volmap_options_default_sized((options), sizeof(*(options)))
#endif

/* Builds the map's source solid from a closed boundary mesh. options may be NULL (defaults). */
SMAP_API smap_status smap_volmap_create(const smap_mesh* boundary, const smap_volmap_options* options,
                                        smap_progress_fn progress, void* user, smap_volmap** out_map);
/* The same with the caller's source points (3 * source_count doubles) instead of a placement;
 * every one must lie outside the solid. */
SMAP_API smap_status smap_volmap_create_with_sources(const smap_mesh* boundary, const double* sources,
                                                     size_t source_count, const smap_volmap_options* options,
                                                     smap_progress_fn progress, void* user,
                                                     smap_volmap** out_map);
SMAP_API void smap_volmap_destroy(smap_volmap* map);

typedef struct smap_volmap_info {
    size_t boundary_vertex_count;
    size_t source_count;
    size_t collocation_count;
    size_t rank;                   /* numerical rank used by the solves */
    size_t dimension;              /* components of the last boundary condition (0 if none) */
    int32_t method;                /* smap_volmap_method */
    int32_t condition_is_estimate; /* 1 for the QR and COD methods (1-norm estimate) */
    double condition_number;
    double rank_tolerance;
    double model_size;             /* bounding-box diagonal of the boundary */
    double offset_distance;        /* 0 for other placements */
    double sphere_radius;          /* 0 for other placements */
    double min_source_distance;    /* of a source point to the boundary */
    double placement_seconds;
    double factorization_seconds;
} smap_volmap_info;

SMAP_API smap_status smap_volmap_get_info(const smap_volmap* map, smap_volmap_info* out_info);

/* How well the factorized system fits: the identity map solved at construction. */
typedef struct smap_volmap_fit {
    double effective_rank;           /* sum s^2 / (s^2 + lambda^2) (regularized) or the rank */
    double regularization;           /* lambda / largest singular value; 0 for other methods */
    double collocation_error;        /* identity map: max error at collocation points / model size */
    double held_out_error;           /* the same at the held-out boundary points */
    double held_out_tolerance;       /* construction refuses above it */
} smap_volmap_fit;

SMAP_API smap_status smap_volmap_get_fit(const smap_volmap* map, smap_volmap_fit* out_fit);
/* 3 doubles per point; capacity in doubles. */
SMAP_API smap_status smap_volmap_copy_sources(const smap_volmap* map, double* dst, size_t capacity);
SMAP_API smap_status smap_volmap_copy_collocation_points(const smap_volmap* map, double* dst, size_t capacity);

/* Boundary condition: target positions of the boundary vertices (3 * vertex count doubles). */
SMAP_API smap_status smap_volmap_solve(smap_volmap* map, const double* targets, size_t count);
/* Boundary condition from a target mesh with the boundary's connectivity (same vertex count,
 * SMAP_ERROR_SIZE_MISMATCH otherwise; same triangles, SMAP_ERROR_INVALID_ARGUMENT otherwise). */
SMAP_API smap_status smap_volmap_solve_mesh(smap_volmap* map, const smap_mesh* target);
/* Boundary condition from a surface map whose source is the boundary (same vertices and
 * triangles, SMAP_ERROR_SIZE_MISMATCH / SMAP_ERROR_INVALID_ARGUMENT otherwise): each boundary
 * vertex goes to its image on the map's target. */
SMAP_API smap_status smap_volmap_solve_surface_map(smap_volmap* map, const smap_map* surface_map);
/* Any per-vertex values: vertex_count * dimension doubles, vertex-major. */
SMAP_API smap_status smap_volmap_solve_values(smap_volmap* map, const double* values, size_t vertex_count,
                                              size_t dimension);

/* Evaluates the last solution at point_count points (3 doubles each). values receives dimension
 * doubles per point (capacity in doubles). jacobians may be NULL; otherwise it receives
 * 3 * dimension doubles per point, row-major per point: d f_c / d x_j at [3 * c + j]. */
SMAP_API smap_status smap_volmap_evaluate(const smap_volmap* map, const double* points, size_t point_count,
                                          double* values, size_t values_capacity, double* jacobians,
                                          size_t jacobians_capacity);

typedef struct smap_volmap_measure_options {
    size_t struct_size;       /* sizeof(smap_volmap_measure_options); set by smap_volmap_measure_options_default */
    int32_t grid_resolution;  /* grid cells along the longest side of the solid's box; 32 */
    double lambda;            /* Lame constants of the linear isotropic stress; 0.0335 */
    double mu;                /* 0.0224 (rubber) */
} smap_volmap_measure_options;

SMAP_API smap_status smap_volmap_measure_options_default(smap_volmap_measure_options* options);
SMAP_API smap_status smap_volmap_measure_options_default_sized(smap_volmap_measure_options* options,
                                                               size_t struct_size);
#ifndef SMAP_BUILDING_LIBRARY
#define smap_volmap_measure_options_default(options) \
    smap_volmap_measure_options_default_sized((options), sizeof(*(options)))
#endif

typedef struct smap_volmap_measures {
    double c_error;                     /* sum over collocation points of |f' - f|^2 */
    double c_error_rms;
    double c_error_max;
    double held_out_rms;                /* at face centroids */
    double held_out_max;
    double harmonic_energy;             /* sum |J|^2 h^3 over the grid inside M1 */
    double normalized_harmonic_energy;  /* both solids scaled to unit volume (identity: 3) */
    double deformation_energy;          /* sum eta h^3, eta the elastic potential density */
    double max_strain;                  /* max |J^T J - I|_F */
    double min_jacobian_determinant;
    double fold_fraction;               /* fraction of grid samples with det J <= 0 */
    double grid_volume;
    double source_volume;
    double target_volume;
    size_t grid_sample_count;
    size_t folded_count;
} smap_volmap_measures;

/* Measures of the last solution, which must be a map (dimension 3). options may be NULL. */
SMAP_API smap_status smap_volmap_measure(const smap_volmap* map, const smap_volmap_measure_options* options,
                                         smap_volmap_measures* out_measures);

/* Deformation sequence: frame_count boundary conditions (each 3 * vertex count doubles, frames
 * one after another; count is the total) solved with the one factorization. Writes the
 * deformation energy of each frame, and if normalized_harmonic is not NULL its normalized
 * harmonic energy; capacity in doubles for each. Does not change the map's last solution. */
SMAP_API smap_status smap_volmap_sequence_energies(const smap_volmap* map, const double* frames, size_t count,
                                                   size_t frame_count, const smap_volmap_measure_options* options,
                                                   smap_progress_fn progress, void* user,
                                                   double* deformation_energies, double* normalized_harmonic,
                                                   size_t capacity);

typedef enum smap_volmap_quantity {
    SMAP_VOLMAP_HARMONIC_DENSITY = 0,      /* |J|_F^2 */
    SMAP_VOLMAP_ELASTIC_DENSITY = 1,       /* eta */
    SMAP_VOLMAP_JACOBIAN_DETERMINANT = 2,
    SMAP_VOLMAP_STRAIN_NORM = 3,           /* |J^T J - I|_F */
    SMAP_VOLMAP_DISPLACEMENT = 4,  /* |f(p) - p| */
    SMAP_VOLMAP_QUANTITY_MAX_ENUM = 2147483647  /* not a value: makes every int a valid enum value for FFI */
} smap_volmap_quantity;

/* PNG of a quantity of the last map over the plane x_axis = coordinate (axis 0, 1 or 2), width
 * pixels along the longer side, outside pixels transparent; colour map blue (minimum) - cyan -
 * green - yellow - red (maximum). Call with dst NULL for *out_size, then with a buffer: as for
 * smap_map_morph_glb, the product of the size query waits on the handle for the copy with the
 * same arguments (these three calls share one such slot per handle). options (material) may be
 * NULL. */
SMAP_API smap_status smap_volmap_slice_png(const smap_volmap* map, int32_t axis, double coordinate,
                                           int32_t quantity, int32_t width,
                                           const smap_volmap_measure_options* options, void* dst,
                                           size_t capacity, size_t* out_size);
/* PNG of the solid texture synthesized from a textured mesh with the boundary's vertices (its
 * texture coordinates are the boundary condition; the map's last solution is unchanged). */
SMAP_API smap_status smap_volmap_texture_slice_png(const smap_volmap* map, const smap_mesh* textured,
                                                   int32_t axis, double coordinate, int32_t width, void* dst,
                                                   size_t capacity, size_t* out_size);
/* Binary PLY point cloud of the grid samples inside M1 with properties harmonic, deformation,
 * jacobian and strain (per-point densities of the last map). */
SMAP_API smap_status smap_volmap_samples_ply(const smap_volmap* map, const smap_volmap_measure_options* options,
                                             void* dst, size_t capacity, size_t* out_size);

/* Tetrahedral remeshing: reads a tetrahedral mesh of M1 (.mesh MEDIT, .node/.ele TetGen),
 * moves every vertex by the last map and writes it (format by extension). *out_inverted (may be
 * NULL) receives the number of tetrahedra with non-positive volume after mapping. */
SMAP_API smap_status smap_volmap_remesh_file(const smap_volmap* map, const char* input_path,
                                             const char* output_path, size_t* out_inverted);

/* Information transfer: samples a scalar grid defined on M2 (values[i + nx * (j + ny * k)] at
 * origin + (i, j, k) * spacing, trilinear, NaN outside) at the images of point_count points. */
SMAP_API smap_status smap_volmap_transfer_grid(const smap_volmap* map, const double* points, size_t point_count,
                                               const double* grid_values, const int32_t dims[3],
                                               const double origin[3], const double spacing[3], double* out,
                                               size_t capacity);

/* ---------------------------------------------------------------------------------------------
 * Curve signatures, curve matching and conformal shape comparison (dissertation chapter 3,
 * sections 3.1 to 3.3, and section 7.4)
 *
 * The signature of a simple closed curve on a genus-0 surface (closed, or with one boundary
 * loop): the surface is cut along the curve, each side mapped conformally (two disks, or a disk
 * and an annulus when one side holds the boundary), and the two maps' images of the curve give a
 * diffeomorphism Psi of the unit circle, from the normalized (+) side to the free (-) side. The
 * + side is the one holding the marker vertex (sent to the origin, the direction vertex onto the
 * positive x axis), or on an open surface the annulus (the boundary marker on its outer radius
 * R). Psi is sampled at N angles 2 pi k / N, lifted to an increasing function with
 * Psi(t + 2 pi) = Psi(t) + 2 pi and samples[0] in [0, 2 pi); the density is Psi'. A curve is
 * its vertex indices in order, consecutive ones joined by an edge, the first one not repeated,
 * or a closed polyline of points on vertices and edges (smap_signature_create_polyline).
 * Bad curves give SMAP_ERROR_INDEX_OUT_OF_RANGE (a vertex outside the mesh) or
 * SMAP_ERROR_INVALID_ARGUMENT (fewer than 3 vertices, a repeated vertex, consecutive vertices
 * not joined by an edge, a vertex on the boundary), naming the curve position and vertex; a
 * surface of another topology SMAP_ERROR_WRONG_TOPOLOGY naming its genus.
 *
 * The signature distance is the RMS chordal distance between e^{i tau(Psi1)} and e^{i Psi2}
 * minimized over the disk automorphisms tau (the Moebius equivalence of the dissertation's
 * equation (3)); about the RMS angle in radians for close signatures. Curve matching fills the
 * cost matrix of A's curves (rows) against B's and solves the one-to-one assignment of least
 * total cost (Hungarian algorithm).
 *
 * The Weil-Petersson-type distance (options.metric = SMAP_SIGNATURE_METRIC_WEIL_PETERSSON) is the
 * first-order (tangent-space) approximation of Sharon and Mumford's right-invariant metric on
 * the circle diffeomorphisms modulo Moebius: with phi = tau^-1 o Psi2 o Psi1^-1 (tau the L2
 * fit's) and v = phi - id, sqrt(sum_{n >= 2} (n^3 - n) |v_n|^2), v_n the Fourier coefficients
 * (1 / 2 pi) int v e^{-i n theta}, summed up to n < N / 2; the Moebius modes n = 0, +-1 do not
 * count. For phi = id + eps sin(k theta) it is eps sqrt((k^3 - k) / 4). It weighs fine wiggles
 * by n^{3/2}; it is symmetric only to first order (the two orders differ by O(d^2)), and on
 * signatures of meshes it also sees the kinks at the curve's vertices, so compare values at one
 * sample count. The fit's other fields are the L2 fit's.
 *
 * The shape distance of two closed genus-0 meshes: both are scaled to area 4 pi and mapped
 * conformally onto the unit sphere (centred); the conformal factor lambda (one-ring area ratio,
 * compared as log lambda by default) and mean curvature H are resampled on a latitude-longitude
 * grid, and E = min over rotations R of the integral over the sphere of |f1 - f2 o R|^2 +
 * beta |H1 - H2 o R|^2, f = log lambda or lambda; distance = sqrt(E). Invariant to rigid motion and uniform scale,
 * symmetric. Genus >= 1 or a boundary gives SMAP_ERROR_WRONG_TOPOLOGY naming the genus.
 * ------------------------------------------------------------------------------------------- */

typedef struct smap_signature smap_signature;

typedef struct smap_signature_options {
    size_t struct_size;       /* sizeof(smap_signature_options); set by smap_signature_options_default */
    int32_t samples;          /* N >= 8 (default 512) */
    int32_t marker;           /* closed surface: + side marker, a vertex off the curve; -1: the vertex
                                  of the curve's left side farthest from it */
    int32_t direction_vertex; /* closed surface: vertex whose image goes on the positive x axis; -1:
                                  the marker's first neighbour */
    int32_t boundary_marker;  /* open surface: boundary vertex sent to R; -1: the lowest-numbered */
} smap_signature_options;

typedef struct smap_signature_info {
    size_t sample_count;
    int32_t closed_surface;  /* 1: two disks; 0: annulus (+) and disk (-); -1: made from samples */
    int32_t plus_side_left;  /* 1 if the + side is left of the curve's direction */
    int32_t marker;          /* closed: the + marker used; else -1 */
    int32_t minus_marker;    /* the - side's marker used (its normalization is divided out); -1 */
    int32_t boundary_marker; /* open: the boundary vertex on R; else -1 */
    double modulus;          /* open: R; else 0 */
    size_t plus_vertices;    /* vertices of the two sides, the curve's included */
    size_t minus_vertices;
} smap_signature_info;

/* What smap_signature_distance measures. */
typedef enum smap_signature_metric {
    SMAP_SIGNATURE_METRIC_L2 = 0,            /* RMS chordal distance modulo Moebius (the default) */
    SMAP_SIGNATURE_METRIC_WEIL_PETERSSON = 1 /* the Weil-Petersson norm of phi - id, phi = Psi2 o Psi1^{-1}
                                                 after the L2 fit: sqrt(sum_{n >= 2} (n^3 - n) |v_n|^2),
                                                 first order (see above) */
} smap_signature_metric;

typedef struct smap_signature_distance_options {
    size_t struct_size;     /* sizeof(...); set by smap_signature_distance_options_default */
    int32_t starts;         /* rotations the fit starts from besides the algebraic fit (default 8) */
    int32_t max_iterations; /* Levenberg-Marquardt steps per start (default 100) */
    double tolerance;       /* relative cost change that stops a run (default 1e-12) */
    int32_t fit_rotation;   /* 1: also minimize over a rotation of the first signature's domain */
    int32_t symmetric;      /* 1: the mean of both orders */
    int32_t metric;         /* smap 0.4: smap_signature_metric, SMAP_SIGNATURE_METRIC_L2 by default */
} smap_signature_distance_options;

typedef struct smap_signature_fit {
    double distance;
    double centre[2]; /* tau(z) = e^{i rotation} (z - a) / (1 - conj(a) z), a = centre */
    double rotation;
    double domain_shift; /* with fit_rotation: the domain rotation, else 0 */
    int32_t iterations;
    int32_t converged; /* 0: the best run stopped at max_iterations */
} smap_signature_fit;

typedef struct smap_shape_distance_options {
    size_t struct_size;           /* sizeof(...); set by smap_shape_distance_options_default */
    double beta;                  /* weight of the mean-curvature term (default 1) */
    int32_t latitudes;            /* grid rows, a multiple of 4 >= 8 (default 64); columns twice as many */
    int32_t spread_rotations;     /* candidate rotations spread over SO(3) (default 300) */
    int32_t refined;              /* candidates refined by pattern search (default 3) */
    int32_t sphere_method;        /* SMAP_SPHERE_AUTO (default), _FAST, _HEAT_FLOW or _PUNCTURED */
    int32_t log_conformal_factor; /* 1 (default): compare log lambda; 0: lambda itself (the dissertation's) */
} smap_shape_distance_options;

typedef struct smap_shape_distance_report {
    double distance;         /* sqrt(energy) */
    double energy;           /* E at the chosen rotation */
    double lambda_energy;    /* the conformal-factor part of E */
    double curvature_energy; /* the mean-curvature part, before beta */
    double rotation[9];      /* row-major: the first shape's sphere to the second's (genus 0) */
    int32_t converged;       /* 0 if a domain map missed its tolerance (the distance is still computed) */
} smap_shape_distance_report;

SMAP_API smap_status smap_signature_options_default(smap_signature_options* options);
SMAP_API smap_status smap_signature_options_default_sized(smap_signature_options* options, size_t struct_size);
#ifndef SMAP_BUILDING_LIBRARY
#define smap_signature_options_default(options) smap_signature_options_default_sized((options), sizeof(*(options)))
#endif
SMAP_API smap_status smap_signature_distance_options_default(smap_signature_distance_options* options);
SMAP_API smap_status smap_signature_distance_options_default_sized(smap_signature_distance_options* options,
                                                                   size_t struct_size);
#ifndef SMAP_BUILDING_LIBRARY
#define smap_signature_distance_options_default(options) \
    smap_signature_distance_options_default_sized((options), sizeof(*(options)))
#endif
SMAP_API smap_status smap_shape_distance_options_default(smap_shape_distance_options* options);
SMAP_API smap_status smap_shape_distance_options_default_sized(smap_shape_distance_options* options,
                                                               size_t struct_size);
#ifndef SMAP_BUILDING_LIBRARY
#define smap_shape_distance_options_default(options) \
    smap_shape_distance_options_default_sized((options), sizeof(*(options)))
#endif

/* The signature of the curve curve[0 .. curve_count - 1] on the mesh; options may be NULL. */
SMAP_API smap_status smap_signature_compute(const smap_mesh* mesh, const int32_t* curve, size_t curve_count,
                                            const smap_signature_options* options, smap_progress_fn progress,
                                            void* user, smap_signature** out_signature);
/* The signature of a curve given as a closed polyline of point_count surface points: point i is
 * vertex point_a[i] where point_b[i] == -1 (point_b and point_t may be NULL when every point is
 * a vertex), else the point (1 - t) a + t b of the edge joining a = point_a[i] and
 * b = point_b[i], t = point_t[i] in (0, 1); consecutive points, and the last and the first, lie
 * in a common face (the polyline is straight inside each face). The library splits a copy of
 * the mesh along the polyline (each point on an edge becomes a vertex, each face a segment
 * crosses is re-triangulated), computes the signature there and reports it on the input: the
 * info's markers are input vertices (-1 for a vertex the split added), its plus_vertices and
 * minus_vertices count the split sides, and smap_signature_curve_angles gives one angle per
 * polyline point. The mesh is not modified; a polyline of vertices only gives the signature
 * smap_signature_compute gives for that vertex cycle. Errors name the point, as "point 3
 * (vertex 7)" or "point 3 (edge (4, 9) at t = 0.25)": SMAP_ERROR_INDEX_OUT_OF_RANGE (a vertex
 * outside the mesh), SMAP_ERROR_INVALID_ARGUMENT (a point on no edge, t outside (0, 1),
 * consecutive points sharing no face, a polyline that repeats a point or crosses itself, a
 * point on the surface's boundary, fewer than 3 points). */
SMAP_API smap_status smap_signature_create_polyline(const smap_mesh* mesh, const int32_t* point_a,
                                                    const int32_t* point_b, const double* point_t, size_t point_count,
                                                    const smap_signature_options* options, smap_progress_fn progress,
                                                    void* user, smap_signature** out_signature);
/* The curve's points (its vertices, or its polyline points; 0 for a signature from samples) and
 * their angles on the + and - circles, in the curve's order, lifted and increasing: capacity
 * doubles each (the point count); either output may be NULL. */
SMAP_API smap_status smap_signature_curve_point_count(const smap_signature* signature, size_t* out_count);
SMAP_API smap_status smap_signature_curve_angles(const smap_signature* signature, double* plus_out, double* minus_out,
                                                 size_t capacity);
/* A signature from samples (at least 8, finite, increasing, spanning less than 2 pi), e.g. one
 * read back from a file. */
SMAP_API smap_status smap_signature_from_samples(const double* samples, size_t count, smap_signature** out_signature);
SMAP_API void smap_signature_destroy(smap_signature* signature);
SMAP_API smap_status smap_signature_get_info(const smap_signature* signature, smap_signature_info* out);
/* count doubles each (info.sample_count). */
SMAP_API smap_status smap_signature_samples(const smap_signature* signature, double* out, size_t capacity);
SMAP_API smap_status smap_signature_density(const smap_signature* signature, double* out, size_t capacity);

/* Distance of two signatures (handles), or of two sample arrays of `count` doubles each;
 * options may be NULL. Different sample counts: SMAP_ERROR_SIZE_MISMATCH. */
SMAP_API smap_status smap_signature_distance(const smap_signature* first, const smap_signature* second,
                                             const smap_signature_distance_options* options, smap_signature_fit* out);
SMAP_API smap_status smap_signature_distance_samples(const double* first, const double* second, size_t count,
                                                     const smap_signature_distance_options* options,
                                                     smap_signature_fit* out);

/* Curve matching: cost_out gets a_count * b_count doubles (row-major, rows A's curves; capacity
 * in doubles), assignment_out a_count entries (B's curve of each of A's curves, -1 where B has
 * fewer curves); out_total_cost (may be NULL) the assignment's total. */
SMAP_API smap_status smap_match_curves(const smap_signature* const* a, size_t a_count, const smap_signature* const* b,
                                       size_t b_count, const smap_signature_distance_options* options, double* cost_out,
                                       size_t cost_capacity, int32_t* assignment_out, size_t assignment_capacity,
                                       double* out_total_cost);
/* The assignment alone, for any rows x columns cost matrix (row-major, finite). */
SMAP_API smap_status smap_assignment_solve(const double* cost, size_t rows, size_t columns, int32_t* assignment_out,
                                           size_t capacity, double* out_total_cost);

/* A ready-made curve: the section of the mesh by the plane through its area centroid normal to
 * principal axis `axis` of its area moments (0: of the largest moment, the longest direction;
 * 2: of the smallest; the axes the genus-0 alignment uses), snapped to a simple closed vertex
 * cycle (the boundary of the faces wholly on the positive side, a vertex it would pass twice
 * moved to the negative side, the surface's boundary avoided; of several cycles the longest),
 * as smap_signature_compute takes it: the first vertex not repeated. *out_count gets its vertex
 * count; dst NULL asks for the count only, a capacity of the vertex count always suffices.
 * SMAP_ERROR_INVALID_ARGUMENT for an axis outside 0..2 or a plane that leaves no cycle. */
SMAP_API smap_status smap_plane_section(const smap_mesh* mesh, int32_t axis, int32_t* dst, size_t capacity,
                                        size_t* out_count);

/* A shape's conformal representation on the canonical domain of its genus (the sphere, the flat
 * torus, a canonical genus-g surface), computed once: n shapes compared pairwise cost n
 * representations and n (n - 1) / 2 cheap comparisons, not n^2 maps. The options' latitudes,
 * sphere_method and log_conformal_factor are read here; beta, spread_rotations and refined by
 * smap_representation_distance. A mesh with a boundary or several components:
 * SMAP_ERROR_WRONG_TOPOLOGY naming them. */
typedef struct smap_representation smap_representation;
SMAP_API smap_status smap_representation_create(const smap_mesh* mesh, const smap_shape_distance_options* options,
                                                smap_progress_fn progress, void* user,
                                                smap_representation** out_representation);
SMAP_API void smap_representation_destroy(smap_representation* representation);
/* The genus of the represented shape (its canonical domain). */
SMAP_API smap_status smap_representation_genus(const smap_representation* representation, int32_t* out_genus);
/* The distance of two representations of one genus, made with the same latitudes and conformal
 * factor (else SMAP_ERROR_WRONG_TOPOLOGY or SMAP_ERROR_SIZE_MISMATCH naming both); the same
 * figures as smap_shape_distance of their meshes. */
SMAP_API smap_status smap_representation_distance(const smap_representation* first, const smap_representation* second,
                                                  const smap_shape_distance_options* options,
                                                  smap_shape_distance_report* out);

/* The shape distance of two closed meshes of one genus, on the canonical domain of that genus
 * (the sphere, the flat torus, a canonical genus-g surface reached by the genus >= 2 map); options
 * may be NULL. Meshes of different genus, or with a boundary: SMAP_ERROR_WRONG_TOPOLOGY naming
 * them. The report's rotation is the genus-0 alignment (the identity for genus >= 1). */
SMAP_API smap_status smap_shape_distance(const smap_mesh* first, const smap_mesh* second,
                                         const smap_shape_distance_options* options, smap_progress_fn progress,
                                         void* user, smap_shape_distance_report* out);

/* ---------------------------------------------------------------------------------------------
 * Pants decompositions (smap 0.5; dissertation 4.3 and 4.4.1 to 4.4.3)
 *
 * A surface cut into pairs of pants. Markers (feature points) are punched, each as the one-ring
 * of its vertex (its cap), so that chi = 2 - 2G - B - markers is negative: 3 markers for a closed
 * sphere, 2 for a disk, 1 for an annulus or a closed torus. On a closed genus-G surface each
 * handle is cut off by its waist (the shortest cycle around a disjoint pair of its handle and
 * tunnel loops) and its patch cut into a pants by its handle cycle (the shortest cycle homotopic
 * to its handle loop there), whose two legs that cycle is. The boundaries (the surface's B loops
 * in order, then the punches in marker order, then the waists in handle order; the caller's order
 * if given) form a queue: the first two are joined by the shortest cycle homotopic to their
 * product, which cuts off one pants and joins the queue, until three are left. The same markers
 * and order on two surfaces give the same indexed structure on both; a map through it is
 * smap_map_create's SMAP_MAP_PANTS (its handles paired by smap_map_options.pairing or by
 * position).
 *
 * Cycles: the B boundaries, then the punches, then the waists, then the cuts in the order they
 * were made, then the handle cycles; each a closed vertex cycle (first vertex not repeated) on the
 * decomposition's mesh, which is the input refined where cycles needed room (its first vertices
 * are the input's). Pants: 2G + B + markers - 2: the base patch's, then one per handle (its waist,
 * then its handle cycle twice). A surface of genus >= 1 with boundaries is traced with each
 * boundary closed by a cone (for its handle and tunnel loops), which is taken off again. A chi that
 * stays >= 0 is SMAP_ERROR_WRONG_TOPOLOGY (the message says how many markers more).
 * Markers out of range: SMAP_ERROR_INDEX_OUT_OF_RANGE; repeated, on the boundary, or with one-rings
 * touching the boundary or each other: SMAP_ERROR_INVALID_ARGUMENT naming both; an order that is
 * not a permutation of the boundaries: SMAP_ERROR_INVALID_ARGUMENT naming the entry; a surface
 * where no cycle can be traced: SMAP_ERROR_BAD_GEOMETRY.
 * ------------------------------------------------------------------------------------------- */

typedef struct smap_decomposition smap_decomposition;

typedef enum smap_cycle_kind {
    SMAP_CYCLE_BOUNDARY = 0,              /* a boundary loop of the surface */
    SMAP_CYCLE_PUNCH = 1,                 /* the link of a marker, its cap on the right */
    SMAP_CYCLE_CUT = 2,                   /* a cut, the pants it cut off on its left */
    SMAP_CYCLE_WAIST = 3,                 /* a handle's waist, its handle's pants on its left */
    SMAP_CYCLE_HANDLE = 4,                /* a handle cycle, its handle's pants on both sides */
    SMAP_CYCLE_KIND_MAX_ENUM = 2147483647 /* not a value: makes every int a valid enum value for FFI */
} smap_cycle_kind;

typedef struct smap_decomposition_options {
    size_t struct_size;     /* sizeof(smap_decomposition_options); set by smap_decomposition_options_default */
    const int32_t* markers; /* marker_count vertices to punch, or NULL */
    size_t marker_count;
    const int32_t* order; /* the queue: boundary b is b, marker k is B + k, waist i B + K + i;
                             NULL: that order */
    size_t order_count;
    /* Added after the first pants release (fill with smap_decomposition_options_default_sized):
       genus >= 1, handle i is pair handle_order[i] of the handle and tunnel loops (dissertation
       4.4.7: which handle corresponds to which); NULL: their order. */
    const int32_t* handle_order;
    size_t handle_order_count;
    /* Added after the handle order: guiding curves (4.4.6), soft constraints. Guide g steers cycle
       guide_cycles[g] (its index in the result: the boundaries, punches, waists, cuts and handle
       cycles are counted from the topology, so the index is known beforehand; boundaries and
       punches are not traced) towards guide_point_counts[g] points of the sketch (x, y, z each; all
       guides' points one after another in guide_points): that cycle's edges are up to
       guide_strengths[g] cheaper near the sketch, fading out at guide_radii[g] (NULL, or 0 in an
       entry: 0.8 and four mean edge lengths), and it stays in its homotopy class. */
    const int32_t* guide_cycles;
    const size_t* guide_point_counts;
    const double* guide_points;
    const double* guide_strengths;
    const double* guide_radii;
    size_t guide_count;
} smap_decomposition_options;

typedef struct smap_cycle_info {
    int32_t kind;   /* smap_cycle_kind */
    int32_t origin; /* the boundary loop's index, the marker's number, or the cut's */
    int32_t left;   /* the pants on the cycle's left */
    int32_t right;  /* and on its right: -1 outside a boundary, -1 - k in marker k's cap (kind
                       tells a boundary from marker 0's punch) */
    double length;  /* Euclidean */
    size_t vertex_count;
} smap_cycle_info;

SMAP_API smap_status smap_decomposition_options_default(smap_decomposition_options* options);
SMAP_API smap_status smap_decomposition_options_default_sized(smap_decomposition_options* options, size_t struct_size);
#ifndef SMAP_BUILDING_LIBRARY
#define smap_decomposition_options_default(options) \
    smap_decomposition_options_default_sized((options), sizeof(*(options)))
#endif
SMAP_API smap_status smap_decomposition_create(const smap_mesh* mesh, const smap_decomposition_options* options,
                                               smap_progress_fn progress, void* user,
                                               smap_decomposition** out_decomposition);
SMAP_API void smap_decomposition_destroy(smap_decomposition* decomposition);
SMAP_API smap_status smap_decomposition_pants_count(const smap_decomposition* decomposition, size_t* out_count);
SMAP_API smap_status smap_decomposition_cycle_count(const smap_decomposition* decomposition, size_t* out_count);
SMAP_API smap_status smap_decomposition_cycle_info(const smap_decomposition* decomposition, size_t index,
                                                   smap_cycle_info* out_info);
/* The vertices of cycle `index` (its info's vertex_count of them) into dst. */
SMAP_API smap_status smap_decomposition_copy_cycle(const smap_decomposition* decomposition, size_t index, int32_t* dst,
                                                   size_t capacity);
/* The three cycles bounding pants `index`, in the order they were joined. */
SMAP_API smap_status smap_decomposition_pants_cycles(const smap_decomposition* decomposition, size_t index,
                                                     int32_t out_cycles[3]);
/* Per face of the decomposition's mesh its pants, or -1 - k inside marker k's cap. */
SMAP_API smap_status smap_decomposition_copy_face_pants(const smap_decomposition* decomposition, int32_t* dst,
                                                        size_t capacity);
/* The decomposition's mesh, as a new caller-owned handle. */
SMAP_API smap_status smap_decomposition_mesh(const smap_decomposition* decomposition, smap_mesh** out_mesh);
/* The report (counts, cycles, pants, splits, time) as JSON, owned by the handle until the next
 * call on it or its destruction. */
SMAP_API smap_status smap_decomposition_report_json(const smap_decomposition* decomposition, const char** out_json);

#ifdef __cplusplus
}
#endif

#endif /* SMAP_H */
