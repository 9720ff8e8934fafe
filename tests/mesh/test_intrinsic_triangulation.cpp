// The intrinsic Delaunay triangulation and the common subdivision, checked against the mesh's
// own geometry: same cone angles and area (the same metric), Delaunay edges, traced edges whose
// 3D polylines have the intrinsic lengths, and a refined mesh that is the input surface.
#include "mesh/geometry.h"
#include "core/numbers.h"
#include "mesh/intrinsic_triangulation.h"
#include "mesh/primitives.h"
#include "test_support.h"

#include <doctest.h>

#include <cmath>
#include <random>

using namespace smap;

namespace {


// A planar disk whose interior points are jittered: many obtuse triangles, far from Delaunay.
Mesh jittered_disk(int resolution, double jitter, unsigned seed) {
    Mesh m = make_disk(1.0, resolution);
    const Connectivity c(m);
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> offset(-jitter, jitter);
    const double h = 1.0 / resolution;
    for (int v = 0; v < m.vertex_count(); ++v)
        if (!c.is_boundary_vertex(v)) m.positions[size_t(v)] += Vec3{offset(random) * h, offset(random) * h, 0.0};
    return m;
}

double law_of_cosines_angle(double a, double b, double opposite) {
    return std::acos(std::clamp((a * a + b * b - opposite * opposite) / (2 * a * b), -1.0, 1.0));
}

double heron(double a, double b, double c) {
    const double s = 0.5 * (a + b + c);
    return std::sqrt(std::max(0.0, s * (s - a) * (s - b) * (s - c)));
}

void check_same_metric_and_delaunay(const Mesh& m) {
    const Connectivity c(m);
    IntrinsicTriangulation t(m, c);
    const int flips = t.flip_to_delaunay();
    CHECK(flips > 0);
    // Cone angles from the mesh's positions against those of the intrinsic lengths.
    std::vector<double> mesh_sum(size_t(m.vertex_count()), 0.0), intrinsic_sum(size_t(m.vertex_count()), 0.0);
    const auto angles = corner_angles(m);
    for (int f = 0; f < m.face_count(); ++f)
        for (int k = 0; k < 3; ++k) mesh_sum[size_t(m.faces[size_t(f)][size_t(k)])] += angles[size_t(f)][size_t(k)];
    double area = 0.0;
    for (int f = 0; f < t.face_count(); ++f) {
        const double a = t.length(3 * f), b = t.length(3 * f + 1), cc = t.length(3 * f + 2);
        area += heron(a, b, cc);
        intrinsic_sum[size_t(t.faces()[size_t(f)][0])] += law_of_cosines_angle(a, cc, b);
        intrinsic_sum[size_t(t.faces()[size_t(f)][1])] += law_of_cosines_angle(a, b, cc);
        intrinsic_sum[size_t(t.faces()[size_t(f)][2])] += law_of_cosines_angle(b, cc, a);
    }
    double worst_angle = 0.0;
    for (int v = 0; v < m.vertex_count(); ++v) worst_angle = std::max(worst_angle, std::abs(mesh_sum[size_t(v)] - intrinsic_sum[size_t(v)]));
    CAPTURE(worst_angle);
    CHECK(worst_angle < 1e-9);
    const double relative_area = std::abs(area - total_area(m)) / total_area(m);
    CAPTURE(relative_area);
    CHECK(relative_area < 1e-12);
    // Delaunay: opposite angles of every interior edge sum to at most pi (flips refused at
    // vertices of degree 3 aside, which these meshes do not have).
    double worst_excess = -1.0;
    for (int h = 0; h < 3 * t.face_count(); ++h) {
        const int o = t.twin(h);
        if (o < 0) continue;
        auto opposite_angle = [&](int x) {
            const int f = x / 3, k = x % 3;
            return law_of_cosines_angle(t.length(3 * f + (k + 1) % 3), t.length(3 * f + (k + 2) % 3), t.length(x));
        };
        worst_excess = std::max(worst_excess, opposite_angle(h) + opposite_angle(o) - kPi);
    }
    CAPTURE(worst_excess);
    CHECK(worst_excess < 1e-9);
    // Each traced edge is a straight line across flat faces: its 3D polyline has its length.
    double worst_length = 0.0;
    int traced = 0;
    for (int h = 0; h < 3 * t.face_count(); ++h) {
        if (t.mesh_halfedge(h) >= 0) continue;
        const auto crossings = t.trace(h);
        REQUIRE(!crossings.empty());
        Vec3 previous = m.positions[size_t(t.from(h))];
        double length = 0.0;
        for (const auto& x : crossings) {
            const Vec3 p = (1.0 - x.t) * m.positions[size_t(c.from(x.mesh_halfedge))] + x.t * m.positions[size_t(c.to(x.mesh_halfedge))];
            length += (p - previous).norm();
            previous = p;
        }
        length += (m.positions[size_t(t.to(h))] - previous).norm();
        worst_length = std::max(worst_length, std::abs(length - t.length(h)) / t.length(h));
        ++traced;
    }
    CAPTURE(traced);
    CAPTURE(worst_length);
    CHECK(traced > 0);
    CHECK(worst_length < 1e-9);
}

}  // namespace

TEST_SUITE("mesh") {

TEST_CASE("intrinsic_delaunay_flips_keep_the_metric_and_make_every_edge_delaunay") {
    SUBCASE("jittered planar disk") { check_same_metric_and_delaunay(jittered_disk(24, 0.45, 7)); }
    SUBCASE("jittered torus") { check_same_metric_and_delaunay(test::jittered_torus(2.0, 0.7, 24, 12, 0.45, 3)); }
}

TEST_CASE("common_subdivision_is_the_input_surface_and_carries_linear_functions_exactly") {
    const Mesh m = jittered_disk(20, 0.45, 11);
    const Connectivity c(m);
    IntrinsicTriangulation t(m, c);
    REQUIRE(t.flip_to_delaunay() > 0);
    const CommonSubdivision s = common_subdivision(m, t);
    // Input vertices first and unchanged; every added vertex on an input edge or in a face.
    REQUIRE(s.input_vertices == m.vertex_count());
    for (int v = 0; v < m.vertex_count(); ++v) CHECK(s.mesh.positions[size_t(v)] == m.positions[size_t(v)]);
    CHECK(s.added_vertices() > 0);
    // A manifold disk again (Euler characteristic 1), of the same area, each face inside its parent.
    const Connectivity rc(s.mesh);
    CHECK(rc.boundary_loops().size() == 1);
    CHECK(s.mesh.vertex_count() - rc.edge_count() + s.mesh.face_count() == 1);
    double area = 0.0;
    for (int f = 0; f < s.mesh.face_count(); ++f) {
        const Face& r = s.mesh.faces[size_t(f)];
        const Vec3 n = (s.mesh.positions[size_t(r[1])] - s.mesh.positions[size_t(r[0])])
                           .cross(s.mesh.positions[size_t(r[2])] - s.mesh.positions[size_t(r[0])]);
        CHECK(n.z() > 0.0);  // oriented as the input (the plane z = 0, counter-clockwise)
        area += 0.5 * n.norm();
    }
    CHECK(std::abs(area - total_area(m)) < 1e-12 * total_area(m));
    // In the plane the intrinsic triangles are planar triangles: an affine function of the
    // position, carried by the intrinsic weights, is exact at every refined vertex.
    std::vector<double> affine;
    for (const Vec3& p : m.positions) affine.push_back(0.3 + 2.0 * p.x() - 1.5 * p.y());
    const std::vector<double> carried = s.interpolate(affine);
    double worst = 0.0;
    for (size_t v = 0; v < carried.size(); ++v) {
        const Vec3& p = s.mesh.positions[v];
        worst = std::max(worst, std::abs(carried[v] - (0.3 + 2.0 * p.x() - 1.5 * p.y())));
    }
    CAPTURE(worst);
    CHECK(worst < 1e-12);
}

TEST_CASE("split_faces_is_a_conforming_refinement_that_carries_channels") {
    Mesh m = make_icosphere(1.0, 2);
    // A corner channel that is an affine function of the position: carried exactly (to float).
    auto affine_uv = [](const Vec3& p) { return Vec2(0.2 + p.x() + 2.0 * p.y(), p.z() - 0.5 * p.y()); };
    Channel& uv = m.corner_attributes.add(kChannelUV, 2, 3 * m.faces.size());
    for (size_t f = 0; f < m.faces.size(); ++f)
        for (int k = 0; k < 3; ++k) {
            const Vec2 t = affine_uv(m.positions[size_t(m.faces[f][size_t(k)])]);
            uv.at(3 * f + size_t(k))[0] = float(t.x());
            uv.at(3 * f + size_t(k))[1] = float(t.y());
        }
    CommonSubdivision r = identity_refinement(m);
    for (int round = 0; round < 3; ++round) {
        std::vector<int> marked;
        for (int f = round; f < r.mesh.face_count(); f += 3) marked.push_back(f);
        r = split_faces(m, r, marked);
    }
    const Mesh& fine = r.mesh;
    CHECK(fine.vertex_count() > 2 * m.vertex_count());
    for (int v = 0; v < m.vertex_count(); ++v) CHECK(fine.positions[size_t(v)] == m.positions[size_t(v)]);
    // Conforming: no vertex hangs on an edge, so the refinement is a closed manifold of genus 0.
    const Connectivity fc(fine);
    CHECK(fc.boundary_loops().empty());
    CHECK(fine.vertex_count() - fc.edge_count() + fine.face_count() == 2);
    CHECK(std::abs(total_area(fine) - total_area(m)) < 1e-12 * total_area(m));
    const std::vector<Vec3> parent_normals = face_normals(m);
    int against_parent = 0;
    double worst_uv = 0.0;
    const Channel* carried = fine.corner_attributes.find(kChannelUV);
    REQUIRE(carried != nullptr);
    for (size_t g = 0; g < fine.faces.size(); ++g) {
        const Face& t = fine.faces[g];
        const Vec3 n = (fine.positions[size_t(t[1])] - fine.positions[size_t(t[0])])
                           .cross(fine.positions[size_t(t[2])] - fine.positions[size_t(t[0])]);
        if (!(n.dot(parent_normals[size_t(r.parent_face[g])]) > 0.0)) ++against_parent;
        for (int k = 0; k < 3; ++k) {
            const Vec2 expected = affine_uv(fine.positions[size_t(t[size_t(k)])]);
            const float* got = carried->at(3 * g + size_t(k));
            worst_uv = std::max(worst_uv, std::max(std::abs(got[0] - expected.x()), std::abs(got[1] - expected.y())));
        }
    }
    CHECK(against_parent == 0);
    CHECK(worst_uv < 1e-6);  // float channels
}

}  // TEST_SUITE
