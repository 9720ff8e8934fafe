#include "mesh/geometry.h"

#include "core/error.h"
#include "core/numbers.h"

#include <cmath>

namespace smap {

namespace {


struct Corners {
    const Vec3& a;
    const Vec3& b;
    const Vec3& c;
};

Corners corners_of(const Mesh& mesh, int f) {
    const Face& t = mesh.faces[size_t(f)];
    return {mesh.positions[size_t(t[0])], mesh.positions[size_t(t[1])], mesh.positions[size_t(t[2])]};
}

// Twice the vector area of a face: its direction is the normal, its length twice the area.
Vec3 doubled_vector_area(const Mesh& mesh, int f) {
    const Corners p = corners_of(mesh, f);
    return (p.b - p.a).cross(p.c - p.a);
}

}  // namespace

double face_area(const Mesh& mesh, int face) { return 0.5 * doubled_vector_area(mesh, face).norm(); }

std::vector<double> face_areas(const Mesh& mesh) {
    std::vector<double> areas(mesh.faces.size());
    for (int f = 0; f < mesh.face_count(); ++f) areas[size_t(f)] = face_area(mesh, f);
    return areas;
}

double mean_edge_length(const Mesh& mesh) {
    double sum = 0.0;
    for (const Face& f : mesh.faces)
        for (size_t k = 0; k < 3; ++k)
            sum += (mesh.positions[size_t(f[k])] - mesh.positions[size_t(f[(k + 1) % 3])]).norm();
    return mesh.faces.empty() ? 0.0 : sum / double(3 * mesh.faces.size());
}

double total_area(const Mesh& mesh) {
    double sum = 0.0;
    for (int f = 0; f < mesh.face_count(); ++f) sum += face_area(mesh, f);
    return sum;
}

std::vector<Vec3> face_normals(const Mesh& mesh) {
    std::vector<Vec3> normals(mesh.faces.size(), Vec3::Zero());
    for (int f = 0; f < mesh.face_count(); ++f) {
        const Vec3 n = doubled_vector_area(mesh, f);
        const double length = n.norm();
        if (length > 0.0) normals[size_t(f)] = n / length;
    }
    return normals;
}

std::vector<Vec3> vertex_normals(const Mesh& mesh) {
    // Summing the unnormalized cross products weights each face by its area.
    std::vector<Vec3> normals(mesh.positions.size(), Vec3::Zero());
    for (int f = 0; f < mesh.face_count(); ++f) {
        const Vec3 n = doubled_vector_area(mesh, f);
        for (int v : mesh.faces[size_t(f)]) normals[size_t(v)] += n;
    }
    for (Vec3& n : normals) {
        const double length = n.norm();
        if (length > 0.0) n /= length;
    }
    return normals;
}

namespace {

// Calls fn(face, corner, u, w) with the two edge vectors leaving each corner, towards the next
// and the previous corner of its face.
template <class F>
void for_each_corner(const Mesh& mesh, F&& fn) {
    for (int f = 0; f < mesh.face_count(); ++f) {
        const Face& t = mesh.faces[size_t(f)];
        for (int k = 0; k < 3; ++k) {
            const Vec3& p = mesh.positions[size_t(t[size_t(k)])];
            fn(f, k, Vec3(mesh.positions[size_t(t[size_t((k + 1) % 3)])] - p),
               Vec3(mesh.positions[size_t(t[size_t((k + 2) % 3)])] - p));
        }
    }
}

}  // namespace

std::vector<std::array<double, 3>> corner_angles(const Mesh& mesh) {
    // atan2 of |cross| and dot stays accurate for angles near 0 and pi, where acos does not.
    std::vector<std::array<double, 3>> angles(mesh.faces.size());
    for_each_corner(mesh, [&](int f, int k, const Vec3& u, const Vec3& w) {
        angles[size_t(f)][size_t(k)] = std::atan2(u.cross(w).norm(), u.dot(w));
    });
    return angles;
}

std::vector<std::array<double, 3>> corner_cotangents(const Mesh& mesh) {
    // cot = cos / sin = dot / |cross|: no trigonometry, exact for right angles. A face of zero
    // area has no meaningful angles; its cotangents are set to zero so that it contributes
    // nothing instead of infinities (validated meshes have no such faces).
    std::vector<std::array<double, 3>> cot(mesh.faces.size());
    for_each_corner(mesh, [&](int f, int k, const Vec3& u, const Vec3& w) {
        const double sine_term = u.cross(w).norm();
        cot[size_t(f)][size_t(k)] = sine_term > 0.0 ? u.dot(w) / sine_term : 0.0;
    });
    return cot;
}

SparseMatrix cotan_laplacian(const Mesh& mesh) {
    const auto cot = corner_cotangents(mesh);
    // The diagonal is accumulated from the same weights as the off-diagonal entries, so each
    // row sums to zero up to the rounding of one addition per neighbour.
    return assemble_laplacian(mesh.vertex_count(), [&](auto&& emit) {
        for (int f = 0; f < mesh.face_count(); ++f) {
            const Face& t = mesh.faces[size_t(f)];
            // The angle at corner k faces the edge between the other two corners.
            for (int k = 0; k < 3; ++k)
                emit(t[size_t((k + 1) % 3)], t[size_t((k + 2) % 3)], 0.5 * cot[size_t(f)][size_t(k)]);
        }
    });
}

std::vector<double> vertex_areas(const Mesh& mesh) {
    std::vector<double> areas(mesh.positions.size(), 0.0);
    for (int f = 0; f < mesh.face_count(); ++f) {
        const double third = face_area(mesh, f) / 3.0;
        for (int v : mesh.faces[size_t(f)]) areas[size_t(v)] += third;
    }
    return areas;
}

std::vector<double> voronoi_areas(const Mesh& mesh) {
    std::vector<double> areas(mesh.positions.size(), 0.0);
    const auto cot = corner_cotangents(mesh);
    for (int f = 0; f < mesh.face_count(); ++f) {
        const Face& t = mesh.faces[size_t(f)];
        const double area = face_area(mesh, f);
        // A negative cotangent marks the obtuse corner: the circumcentre lies outside the
        // triangle, so the Voronoi split would give negative pieces.
        int obtuse = -1;
        for (int k = 0; k < 3; ++k)
            if (cot[size_t(f)][size_t(k)] < 0.0) obtuse = k;
        for (int k = 0; k < 3; ++k) {
            double& a = areas[size_t(t[size_t(k)])];
            if (obtuse >= 0) {
                a += obtuse == k ? area / 2 : area / 4;
                continue;
            }
            const Vec3& p = mesh.positions[size_t(t[size_t(k)])];
            const int next = (k + 1) % 3, prev = (k + 2) % 3;
            // The edge to the next corner is opposite the previous corner's angle, and vice versa.
            a += ((mesh.positions[size_t(t[size_t(next)])] - p).squaredNorm() * cot[size_t(f)][size_t(prev)] +
                  (mesh.positions[size_t(t[size_t(prev)])] - p).squaredNorm() * cot[size_t(f)][size_t(next)]) /
                 8.0;
        }
    }
    return areas;
}

SparseMatrix lumped_mass(const Mesh& mesh) {
    const auto areas = vertex_areas(mesh);
    const int nv = mesh.vertex_count();
    SparseMatrix M(nv, nv);
    M.reserve(Eigen::VectorXi::Constant(nv, 1));
    for (int v = 0; v < nv; ++v) M.insert(v, v) = areas[size_t(v)];
    M.makeCompressed();
    return M;
}

std::vector<double> angle_defects(const Mesh& mesh, const Connectivity& connectivity) {
    if (connectivity.vertex_count() != mesh.vertex_count() || connectivity.face_count() != mesh.face_count())
        fail(SMAP_ERROR_SIZE_MISMATCH, "angle_defects: the connectivity (" + std::to_string(connectivity.vertex_count()) +
                                           " vertices, " + std::to_string(connectivity.face_count()) +
                                           " faces) was not built from this mesh (" +
                                           std::to_string(mesh.vertex_count()) + " vertices, " +
                                           std::to_string(mesh.face_count()) + " faces)");
    const auto angles = corner_angles(mesh);
    std::vector<double> angle_sum(mesh.positions.size(), 0.0);
    for (int f = 0; f < mesh.face_count(); ++f)
        for (int k = 0; k < 3; ++k) angle_sum[size_t(mesh.faces[size_t(f)][size_t(k)])] += angles[size_t(f)][size_t(k)];
    std::vector<double> defects(mesh.positions.size(), 0.0);
    for (int v = 0; v < mesh.vertex_count(); ++v) {
        if (connectivity.is_isolated(v)) continue;  // no surface around it, no curvature
        const double full = connectivity.is_boundary_vertex(v) ? kPi : 2.0 * kPi;
        defects[size_t(v)] = full - angle_sum[size_t(v)];
    }
    return defects;
}

std::vector<double> mean_curvature(const Mesh& mesh) {
    const SparseMatrix L = cotan_laplacian(mesh);
    const int nv = mesh.vertex_count();
    Eigen::MatrixXd x(nv, 3);
    for (int v = 0; v < nv; ++v) x.row(v) = mesh.positions[size_t(v)].transpose();
    // (L x)_i = 2 A_i H_i n_i for the positive semidefinite L; it points along the outward
    // normal where the surface bends away from it (a sphere with outward normals has H > 0).
    const Eigen::MatrixXd Lx = L * x;
    const auto areas = voronoi_areas(mesh);
    const auto normals = vertex_normals(mesh);
    std::vector<double> H(size_t(nv), 0.0);
    for (int v = 0; v < nv; ++v) {
        const double area = areas[size_t(v)];
        if (!(area > 0.0)) continue;
        const Vec3 lx = Lx.row(v).transpose();
        const double magnitude = lx.norm() / (2.0 * area);
        H[size_t(v)] = lx.dot(normals[size_t(v)]) < 0.0 ? -magnitude : magnitude;
    }
    return H;
}

BoundingBox bounding_box(const Mesh& mesh) {
    BoundingBox box;
    if (mesh.positions.empty()) return box;
    box.min = box.max = mesh.positions[0];
    for (const Vec3& p : mesh.positions) {
        box.min = box.min.cwiseMin(p);
        box.max = box.max.cwiseMax(p);
    }
    return box;
}

double normalize_unit_area(Mesh& mesh) {
    double area = 0.0;
    Vec3 weighted_centroid = Vec3::Zero();
    for (int f = 0; f < mesh.face_count(); ++f) {
        const Corners p = corners_of(mesh, f);
        const double a = 0.5 * (p.b - p.a).cross(p.c - p.a).norm();
        area += a;
        weighted_centroid += a * (p.a + p.b + p.c) / 3.0;
    }
    if (!(area > 0.0) || !std::isfinite(area))
        fail(SMAP_ERROR_BAD_GEOMETRY, "normalize_unit_area: the mesh has total area " + std::to_string(area));
    const Vec3 centroid = weighted_centroid / area;
    const double scale = 1.0 / std::sqrt(area);
    for (Vec3& p : mesh.positions) p = centroid + scale * (p - centroid);
    return scale;
}

double normalize_unit_box(Mesh& mesh) {
    const BoundingBox box = bounding_box(mesh);
    const double extent = (box.max - box.min).maxCoeff();
    if (!(extent > 0.0) || !std::isfinite(extent))
        fail(SMAP_ERROR_BAD_GEOMETRY, "normalize_unit_box: the bounding box has largest side " + std::to_string(extent));
    const Vec3 center = box.center();
    const double scale = 1.0 / extent;
    for (Vec3& p : mesh.positions) p = scale * (p - center);
    return scale;
}

}  // namespace smap
