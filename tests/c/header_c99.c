/* Compiled as strict C99 by the build: the public header must stand alone in C. */
#include <smap.h>

int smap_header_compiles_as_c99(void) {
    smap_mesh* mesh = NULL;
    smap_topology_info info;
    smap_status status = smap_mesh_primitive(SMAP_PRIMITIVE_TORUS, 16, 2.0, 0.5, 0.0, &mesh);
    if (status == SMAP_OK) status = smap_mesh_topology(mesh, &info);
    smap_mesh_destroy(mesh);
    return status == SMAP_OK ? (int)info.genus : -1;
}
