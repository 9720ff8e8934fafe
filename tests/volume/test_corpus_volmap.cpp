// Volumetric maps on real solids with default settings: meshes of ../shared/meshes
// chosen for what breaks the MFS (a genus-0 scan, a genus-4 solid with thin handles, a
// 500-vertex decimated mesh whose vertices are too few for the ratios, a quad mesh with thin
// legs). The affine map is given per vertex (exact on every triangle), the harmonic polynomial
// x + 0.2 size (x^2 - y^2, x y, y z) in normalized coordinates exactly at the collocation
// points (its piecewise-linear interpolation alone would differ from it by 1e-2 of its
// displacement on the 500-vertex mesh); both must come back at random interior points, to
// 1e-5 of the model size and 1e-3 of the displacement. The whole corpus runs through
// tests/volume/corpus_volmap.sh.
#include <doctest.h>

#include "volume_fixtures.h"

#include "io/io.h"
#include "volume/mfs_domain.h"

#include <cstdio>
#include <string>
#include <sys/stat.h>

using namespace smap;
using namespace smap::volume;
using namespace smap::test::volume;

namespace {

bool exists(const std::string& path) {
    struct stat s;
    return stat(path.c_str(), &s) == 0;
}

}  // namespace

TEST_SUITE("volume") {

TEST_CASE("default volumetric maps reproduce affine and harmonic polynomial maps inside real solids") {
    const std::string folder = test::source_path("../shared/meshes/");
    if (!exists(folder)) {
        MESSAGE("skipped: ../shared/meshes is absent");
        return;
    }
    for (const char* name : {"spot.obj", "fertility.off", "decimated-knight.off", "horse_quad.obj"}) {
        CAPTURE(name);
        const Mesh mesh = io::load_mesh(folder + name);
        const MfsDomain domain(mesh);
        const MfsInfo& info = domain.info();
        const double size = domain.solid().size();
        const PointMatrix inside = interior_points(domain.solid(), 2000);

        const Affine f = test_affine();
        const HarmonicField affine = domain.solve(mapped_vertices(mesh, f));
        const double affine_error = (affine.map_points(inside) - mapped_points(inside, f)).rowwise().norm().maxCoeff();
        CHECK(affine_error < 1e-5 * size);

        const Vec3 center = domain.solid().box().center();
        auto polynomial = [&](const Vec3& p) {
            const Vec3 u = (p - center) / size;
            return Vec3(p + 0.2 * size * Vec3(u.x() * u.x() - u.y() * u.y(), u.x() * u.y(), u.y() * u.z()));
        };
        const HarmonicField harmonic = domain.solve_collocation_values(mapped_points(domain.collocation_points(), polynomial));
        const PointMatrix expected = mapped_points(inside, polynomial);
        const double displacement = (expected - inside).rowwise().norm().maxCoeff();
        const double polynomial_error = (harmonic.map_points(inside) - expected).rowwise().norm().maxCoeff();
        CHECK(polynomial_error < 1e-3 * displacement);

        // The report: the identity's held-out error bounds the affine one (maximum principle,
        // up to the held-out points being samples of the boundary), and the effective rank is
        // a count of kept directions.
        CHECK(info.probe.held_out_max <= info.held_out_tolerance);
        CHECK(info.factorization.effective_rank > 0.0);
        CHECK(info.factorization.effective_rank <= info.source_count);
        MESSAGE(std::string(name) << ": " << info.source_count << " sources, effective rank " << info.factorization.effective_rank
                     << ", affine error " << affine_error / size << ", polynomial error "
                     << polynomial_error / displacement << ", held-out " << info.probe.held_out_max);
    }
}

}  // TEST_SUITE
