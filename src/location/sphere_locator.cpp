#include "location/sphere_locator.h"

#include "core/error.h"
#include "mesh/predicates.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace smap::location {

namespace {

// A triangle wider than this (angular radius of its bounding cap) is kept off the grid: below it,
// a triangle with a vertex outside a cube face's open hemisphere cannot reach that cube face's
// region (which starts 35.26 degrees above the hemisphere's equator, more than twice 15).
const double kMaxGridRadiusCos = std::cos(15.0 * M_PI / 180.0);
// A vertex must be this far into a cube face's hemisphere to be projected onto it.
constexpr double kHemisphereMargin = 1e-3;
// Cell boxes are widened by this much (in projected units) so that rounding of a query on a cell
// border cannot miss a triangle listed only in the neighbouring cell.
constexpr double kCellSlack = 1e-9;
// Score ceiling of a triangle that does not contain the query, so that any containing one
// (score >= 0) wins even where rounding puts its smallest coordinate a hair below zero.
constexpr double kOutsideFloor = 1e-300;
// A query whose norm is within this of 1 is taken as a unit vector as it is (a few ulps).
constexpr double kUnitSlack = 1e-14;

}  // namespace

SphereLocator::SphereLocator(const std::vector<Vec3>& directions, const std::vector<Face>& faces)
    : directions_(directions), faces_(faces) {
    if (faces_.empty()) fail(SMAP_ERROR_EMPTY_MESH, "sphere locator: no faces");
    for (size_t f = 0; f < faces_.size(); ++f)
        for (int v : faces_[f])
            if (v < 0 || size_t(v) >= directions_.size())
                fail(SMAP_ERROR_INDEX_OUT_OF_RANGE, "sphere locator: face " + std::to_string(f) + " has vertex " +
                                                        std::to_string(v) + " outside the " +
                                                        std::to_string(directions_.size()) + " directions");

    const double cells_wanted = double(faces_.size()) / 12.0;
    k_ = std::clamp(int(std::ceil(std::sqrt(cells_wanted))), 1, 1024);
    const int cell_count = 6 * k_ * k_;

    std::vector<std::pair<int, int>> entries;  // (cell, face)
    entries.reserve(faces_.size() * 3);
    for (int f = 0; f < int(faces_.size()); ++f) {
        const Face& t = faces_[size_t(f)];
        const Vec3& a = directions_[size_t(t[0])];
        const Vec3& b = directions_[size_t(t[1])];
        const Vec3& c = directions_[size_t(t[2])];
        Vec3 centre = a + b + c;
        const double norm = centre.norm();
        if (!(norm > 1e-12)) {
            large_.push_back(f);
            continue;
        }
        centre /= norm;
        const double cos_radius = std::min({centre.dot(a), centre.dot(b), centre.dot(c)});
        if (!(cos_radius >= kMaxGridRadiusCos)) {
            large_.push_back(f);
            continue;
        }
        for (int axis = 0; axis < 3; ++axis) {
            const int ua = (axis + 1) % 3, wa = (axis + 2) % 3;
            for (int side = 0; side < 2; ++side) {
                const double s = side == 0 ? 1.0 : -1.0;
                if (!(s * a[axis] > kHemisphereMargin && s * b[axis] > kHemisphereMargin &&
                      s * c[axis] > kHemisphereMargin))
                    continue;
                double umin = std::numeric_limits<double>::infinity(), umax = -umin, wmin = umin, wmax = -umin;
                for (const Vec3* v : {&a, &b, &c}) {
                    const double h = s * (*v)[axis];
                    const double u = (*v)[ua] / h, w = (*v)[wa] / h;
                    umin = std::min(umin, u);
                    umax = std::max(umax, u);
                    wmin = std::min(wmin, w);
                    wmax = std::max(wmax, w);
                }
                umin -= kCellSlack;
                wmin -= kCellSlack;
                umax += kCellSlack;
                wmax += kCellSlack;
                if (umax < -1.0 || umin > 1.0 || wmax < -1.0 || wmin > 1.0) continue;
                auto cell_index = [&](double x) {
                    return std::clamp(int(std::floor((x + 1.0) * 0.5 * k_)), 0, k_ - 1);
                };
                const int i0 = cell_index(umin), i1 = cell_index(umax);
                const int j0 = cell_index(wmin), j1 = cell_index(wmax);
                const int cube_face = 2 * axis + side;
                for (int i = i0; i <= i1; ++i)
                    for (int j = j0; j <= j1; ++j) entries.emplace_back((cube_face * k_ + i) * k_ + j, f);
            }
        }
    }

    cell_start_.assign(size_t(cell_count) + 1, 0);
    for (const auto& e : entries) ++cell_start_[size_t(e.first) + 1];
    for (int c = 0; c < cell_count; ++c) cell_start_[size_t(c) + 1] += cell_start_[size_t(c)];
    cell_faces_.resize(entries.size());
    std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (const auto& e : entries) cell_faces_[size_t(fill[size_t(e.first)]++)] = e.second;
}

double SphereLocator::score(int f, const Vec3& d, Vec3* bary, bool* contains) const {
    const Face& t = faces_[size_t(f)];
    const Vec3& a = directions_[size_t(t[0])];
    const Vec3& b = directions_[size_t(t[1])];
    const Vec3& c = directions_[size_t(t[2])];
    // Central projection: d ~ B0 a + B1 b + B2 c, with B the volumes below; their signs are exact
    // (mesh/predicates.h), so containment does not depend on how small the triangle is.
    double b0, b1, b2;
    const int s0 = orientation(d, b, c, &b0);
    const int s1 = orientation(a, d, c, &b1);
    const int s2 = orientation(a, b, d, &b2);
    *contains = s0 >= 0 && s1 >= 0 && s2 >= 0 && (s0 | s1 | s2) != 0;
    const double sum = b0 + b1 + b2;
    // sum <= 0: d is on the far side of the triangle's plane through the origin (the antipodal
    // region, or an inverted triangle), where the projection does not reach the triangle.
    if (!(sum > 0.0)) {
        if (*contains) {  // on the great circle of a degenerate (zero-volume) triangle
            *bary = Vec3(s0 > 0, s1 > 0, s2 > 0);
            *bary /= bary->sum();
            return 0.0;
        }
        return -std::numeric_limits<double>::infinity();
    }
#if defined(SMAP_MUTANT) && SMAP_MUTANT == 4  // scripts/mutants.sh only: two coordinates transposed
    *bary = Vec3(b1, b0, b2) / sum;
#else
    *bary = Vec3(b0, b1, b2) / sum;
#endif
    return *contains ? std::max(bary->minCoeff(), 0.0) : std::min(bary->minCoeff(), -kOutsideFloor);
}

int SphereLocator::cell_of(const Vec3& d, int* cube_face, int* i, int* j) const {
    const Vec3 m = d.cwiseAbs();
    const int axis = m[0] >= m[1] && m[0] >= m[2] ? 0 : (m[1] >= m[2] ? 1 : 2);
    const int side = d[axis] >= 0.0 ? 0 : 1;
    const double h = m[axis];
    const double u = d[(axis + 1) % 3] / h, w = d[(axis + 2) % 3] / h;
    *cube_face = 2 * axis + side;
    *i = std::clamp(int(std::floor((u + 1.0) * 0.5 * k_)), 0, k_ - 1);
    *j = std::clamp(int(std::floor((w + 1.0) * 0.5 * k_)), 0, k_ - 1);
    return (*cube_face * k_ + *i) * k_ + *j;
}

bool SphereLocator::consider(int f, const Vec3& d, Candidate& best) const {
    Vec3 bary = Vec3::Zero();
    bool contains = false;
    const double s = score(f, d, &bary, &contains);
    if (s > best.score || contains) best = Candidate{s, f, bary, contains};
    return contains;
}

bool SphereLocator::scan_cell(int cell, const Vec3& d, Candidate& best) const {
    for (int k = cell_start_[size_t(cell)]; k < cell_start_[size_t(cell) + 1]; ++k)
        if (consider(cell_faces_[size_t(k)], d, best)) return true;
    return false;
}

Location SphereLocator::locate(const Vec3& direction) const {
    const double norm = direction.norm();
    if (!(norm > 0.0) || !std::isfinite(norm))
        fail(SMAP_ERROR_BAD_GEOMETRY, "sphere locator: query direction is zero or not finite");
    // The signs are invariant under scaling d, but the barycentric values are not: the query is
    // compared with the corners through differences, and a query off the sphere by more than a
    // small triangle's size (an interpolated point lies inside the sphere by its chord's sag) has
    // differences dominated by that radial offset, whose cross products cancel. So the query is
    // put on the sphere, except a unit vector within rounding of it: a vertex's own direction
    // then lies exactly on its triangles' edges.
    const Vec3 d = std::abs(norm - 1.0) <= kUnitSlack ? direction : Vec3(direction / norm);

    Candidate best{-std::numeric_limits<double>::infinity(), -1, Vec3(1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0), false};
    int cube_face = 0, ci = 0, cj = 0;
    bool found = scan_cell(cell_of(d, &cube_face, &ci, &cj), d, best);
    for (size_t k = 0; !found && k < large_.size(); ++k) found = consider(large_[k], d, best);
    if (!found) {
        // Not contained in any listed triangle: d falls in a gap of a folded map. Widen to the
        // neighbouring cells for the nearest candidate; as a last resort (only for sphere maps
        // with gaps wider than a cell) scan everything.
        for (int di = -1; di <= 1 && !found; ++di)
            for (int dj = -1; dj <= 1 && !found; ++dj) {
                const int i = ci + di, j = cj + dj;
                if ((di == 0 && dj == 0) || i < 0 || j < 0 || i >= k_ || j >= k_) continue;
                found = scan_cell((cube_face * k_ + i) * k_ + j, d, best);
            }
        if (best.face < 0)
            for (int f = 0; f < int(faces_.size()) && !found; ++f) found = consider(f, d, best);
    }
    if (best.face < 0)
        fail(SMAP_ERROR_BAD_GEOMETRY,
             "sphere locator: no triangle faces the query direction (the sphere map does "
             "not cover the sphere)");

    Location result;
    result.inside = best.contains;
    Vec3 b = best.bary.cwiseMax(0.0);
    const double sum = b.sum();
    result.point.face = best.face;
    result.point.bary = sum > 0.0 ? Vec3(b / sum) : Vec3(1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0);
    return result;
}

}  // namespace smap::location
