#include "uniformization/penner_flips.h"

#include "core/error.h"
#include "mesh/connectivity.h"

#include <string>

namespace smap::uniformization {

PennerTriangulation penner_triangulation(const Mesh& mesh) {
    const Connectivity connectivity(mesh);
    PennerTriangulation t;
    t.faces = mesh.faces;
    t.twin.resize(3 * mesh.faces.size());
    t.length.resize(3 * mesh.faces.size());
    for (size_t f = 0; f < mesh.faces.size(); ++f)
        for (int k = 0; k < 3; ++k) {
            const size_t h = 3 * f + size_t(k);
            t.twin[h] = connectivity.opposite(int(h));
            const Vec3& p = mesh.positions[size_t(mesh.faces[f][size_t(k)])];
            const Vec3& q = mesh.positions[size_t(mesh.faces[f][size_t((k + 1) % 3)])];
            t.length[h] = (q - p).norm();
            if (!(t.length[h] > 0.0)) fail(SMAP_ERROR_DEGENERATE_FACE, "face " + std::to_string(f) + " has an edge of zero length");
        }
    return t;
}

namespace {

// Re-links twins after faces f and g were rewritten: outer[q] is the outside half-edge across
// the edge that now sits at slot[q]. (Flips of quads glued to themselves are refused, so no
// outside half-edge is one of the quad's own.)
void link_twins(PennerTriangulation& t, const std::array<int, 4>& slot, const std::array<int, 4>& outer) {
    for (int q = 0; q < 4; ++q) {
        t.twin[size_t(slot[size_t(q)])] = outer[size_t(q)];
        if (outer[size_t(q)] >= 0) t.twin[size_t(outer[size_t(q)])] = slot[size_t(q)];
    }
}

}  // namespace

bool ptolemy_flip(PennerTriangulation& t, int h, FlipRecord& record) {
    const int th = t.twin[size_t(h)];
    if (th < 0) return false;
    const int f = h / 3, c = h % 3, g = th / 3, m = th % 3;
    if (f == g) return false;
    const int h_jk = 3 * f + (c + 1) % 3, h_ki = 3 * f + (c + 2) % 3;
    const int t_il = 3 * g + (m + 1) % 3, t_lj = 3 * g + (m + 2) % 3;
    for (int o : {t.twin[size_t(h_jk)], t.twin[size_t(h_ki)], t.twin[size_t(t_il)], t.twin[size_t(t_lj)]})
        if (o >= 0 && (o / 3 == f || o / 3 == g)) return false;
    const int i = t.faces[size_t(f)][size_t(c)], j = t.faces[size_t(f)][size_t((c + 1) % 3)];
    const int k = t.faces[size_t(f)][size_t((c + 2) % 3)], l = t.faces[size_t(g)][size_t((m + 2) % 3)];
    const double L_ij = t.length[size_t(h)], L_jk = t.length[size_t(h_jk)], L_ki = t.length[size_t(h_ki)];
    const double L_il = t.length[size_t(t_il)], L_lj = t.length[size_t(t_lj)];
    const std::array<int, 4> outer = {t.twin[size_t(t_lj)], t.twin[size_t(h_jk)], t.twin[size_t(h_ki)], t.twin[size_t(t_il)]};
    t.faces[size_t(f)] = {l, j, k};
    t.faces[size_t(g)] = {k, i, l};
    const double L_kl = (L_ki * L_lj + L_jk * L_il) / L_ij;
    t.length[size_t(3 * f)] = L_lj, t.length[size_t(3 * f + 1)] = L_jk, t.length[size_t(3 * f + 2)] = L_kl;
    t.length[size_t(3 * g)] = L_ki, t.length[size_t(3 * g + 1)] = L_il, t.length[size_t(3 * g + 2)] = L_kl;
    t.twin[size_t(3 * f + 2)] = 3 * g + 2;
    t.twin[size_t(3 * g + 2)] = 3 * f + 2;
    link_twins(t, {3 * f, 3 * f + 1, 3 * g, 3 * g + 1}, outer);
    record = {f, c, g, m};
    return true;
}

void undo_flip(PennerTriangulation& t, const FlipRecord& r, double diagonal) {
    const int f = r.f, g = r.g, c = r.c, m = r.m;
    const int l = t.faces[size_t(f)][0], j = t.faces[size_t(f)][1], k = t.faces[size_t(f)][2];
    const int i = t.faces[size_t(g)][1];
    const double L_lj = t.length[size_t(3 * f)], L_jk = t.length[size_t(3 * f + 1)];
    const double L_ki = t.length[size_t(3 * g)], L_il = t.length[size_t(3 * g + 1)];
    const std::array<int, 4> outer = {t.twin[size_t(3 * f + 1)], t.twin[size_t(3 * g)], t.twin[size_t(3 * g + 1)],
                                      t.twin[size_t(3 * f)]};
    const int h_ij = 3 * f + c, h_jk = 3 * f + (c + 1) % 3, h_ki = 3 * f + (c + 2) % 3;
    const int t_ji = 3 * g + m, t_il = 3 * g + (m + 1) % 3, t_lj = 3 * g + (m + 2) % 3;
    Face& F = t.faces[size_t(f)];
    F[size_t(c)] = i, F[size_t((c + 1) % 3)] = j, F[size_t((c + 2) % 3)] = k;
    Face& G = t.faces[size_t(g)];
    G[size_t(m)] = j, G[size_t((m + 1) % 3)] = i, G[size_t((m + 2) % 3)] = l;
    t.length[size_t(h_ij)] = t.length[size_t(t_ji)] = diagonal;
    t.length[size_t(h_jk)] = L_jk, t.length[size_t(h_ki)] = L_ki, t.length[size_t(t_il)] = L_il, t.length[size_t(t_lj)] = L_lj;
    t.twin[size_t(h_ij)] = t_ji;
    t.twin[size_t(t_ji)] = h_ij;
    link_twins(t, {h_jk, h_ki, t_il, t_lj}, outer);
}

}  // namespace smap::uniformization
