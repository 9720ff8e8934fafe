/* Links against an installed libsmap and uses it through the public header only. Exits 0 when the
 * run-time version matches the header and the library computes the right topology. */
#include <smap.h>

#include <stdio.h>

static int check(smap_status status, const char* what) {
    if (status != SMAP_OK) fprintf(stderr, "consumer: %s failed: %s\n", what, smap_last_error());
    return status == SMAP_OK;
}

int main(void) {
    static const double positions[] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
    static const int32_t triangles[] = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
    smap_mesh* tetrahedron = NULL;
    smap_mesh* torus = NULL;
    smap_topology_info tet_info, torus_info;
    int ok;

    if (smap_version() != SMAP_VERSION_NUMBER) {
        fprintf(stderr, "consumer: header says %d, library says %d\n", SMAP_VERSION_NUMBER, smap_version());
        return 1;
    }
    ok = check(smap_mesh_create(positions, 4, triangles, 4, NULL, &tetrahedron), "smap_mesh_create") &&
         check(smap_mesh_topology(tetrahedron, &tet_info), "smap_mesh_topology") &&
         check(smap_mesh_primitive(SMAP_PRIMITIVE_TORUS, 24, 2.0, 0.5, 0.0, &torus), "smap_mesh_primitive") &&
         check(smap_mesh_topology(torus, &torus_info), "smap_mesh_topology");
    smap_mesh_destroy(tetrahedron);
    smap_mesh_destroy(torus);
    if (!ok) return 1;
    printf("consumer: smap %d, tetrahedron chi %lld genus %lld, torus chi %lld genus %lld\n", smap_version(),
           (long long)tet_info.euler_characteristic, (long long)tet_info.genus,
           (long long)torus_info.euler_characteristic, (long long)torus_info.genus);
    return (tet_info.euler_characteristic == 2 && tet_info.genus == 0 && torus_info.euler_characteristic == 0 &&
            torus_info.genus == 1) ? 0 : 1;
}
