#include "conformal/annulus_map.h"

#include "conformal/certificate.h"
#include "conformal/conjugate.h"
#include "conformal/moebius.h"
#include "conformal/solvers.h"
#include "conformal/topology_check.h"

#include <algorithm>
#include <cmath>

namespace smap::conformal {

static double loop_length(const Mesh& mesh, const std::vector<int>& loop) {
    double s = 0.0;
    for (size_t i = 0; i < loop.size(); ++i)
        s += (mesh.positions[size_t(loop[(i + 1) % loop.size()])] - mesh.positions[size_t(loop[i])]).norm();
    return s;
}

AnnulusMapResult annulus_map(const Mesh& mesh, const Connectivity& c, const AnnulusMapOptions& o, const Progress& progress) {
    require_topology(mesh, c, 0, 2, "annulus map needs a topological annulus (genus 0, two boundary loops)");
    const int n = mesh.vertex_count();
    auto loops = c.boundary_vertex_loops();
    int inner = loop_length(mesh, loops[0]) <= loop_length(mesh, loops[1]) ? 0 : 1;
    if (o.inner_vertex >= 0) {
        inner = -1;
        for (int l = 0; l < 2; ++l)
            if (std::find(loops[size_t(l)].begin(), loops[size_t(l)].end(), o.inner_vertex) != loops[size_t(l)].end())
                inner = l;
        if (inner < 0)
            fail(SMAP_ERROR_INVALID_ARGUMENT, "inner vertex " + std::to_string(o.inner_vertex) + " is not on the boundary");
    }
    AnnulusMapResult r;
    r.inner_loop = loops[size_t(inner)];
    r.outer_loop = loops[size_t(1 - inner)];
    std::vector<char> on_inner(size_t(n), 0), on_outer(size_t(n), 0), fixed(size_t(n), 0);
    Eigen::VectorXd values = Eigen::VectorXd::Zero(n);
    for (int v : r.inner_loop) on_inner[size_t(v)] = fixed[size_t(v)] = 1;
    for (int v : r.outer_loop) {
        on_outer[size_t(v)] = fixed[size_t(v)] = 1;
        values[v] = 1.0;
    }
    int marker = o.marker;
    if (marker < 0) marker = *std::min_element(r.outer_loop.begin(), r.outer_loop.end());
    if (marker >= n || !(on_inner[size_t(marker)] || on_outer[size_t(marker)]))
        fail(SMAP_ERROR_INVALID_ARGUMENT, "annulus marker " + std::to_string(marker) + " is not a boundary vertex");

    int attempt = 0;
    r = solve_certified(
        mesh, c, 1,
        [&](const LaplaceOperators& operators, int) {
            AnnulusMapResult s = r;
            const Progress part = attempt++ == 0 ? progress.sub(0.0, 0.6) : progress.sub(0.6, 0.95);
            const Eigen::VectorXd u = DirichletSystem(operators.laplacian, fixed, "annulus map").solve(values);
            part.report(0.4);
            const std::vector<int> cut = shortest_cut(operators.triangulation, on_inner, on_outer);
            const Conjugate conj = harmonic_conjugate(operators.triangulation, operators.laplacian, u, on_outer, cut);
            part.report(0.9);
            s.period = conj.period;
            s.conjugate_residual = conj.residual;
            s.modulus = std::exp(2.0 * kPi / conj.period);
            s.uv = exponential_map(u, conj.v, conj.period);
            rotate_to_positive_real(s.uv, marker);
#if defined(SMAP_MUTANT) && SMAP_MUTANT == 1  // scripts/mutants.sh only: a spiral twist
            for (Vec2& z : s.uv) {
                const double t = 0.05 * std::log(z.norm());
                z = Vec2(std::cos(t) * z.x() - std::sin(t) * z.y(), std::sin(t) * z.x() + std::cos(t) * z.y());
            }
#endif
            s.marker = marker;
            return s;
        },
        &AnnulusMapResult::uv, "annulus map");
    progress.report(1.0);
    return r;
}

}  // namespace smap::conformal
