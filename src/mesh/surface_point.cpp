#include "mesh/surface_point.h"

namespace smap {

std::vector<SurfacePoint> vertex_points(const Mesh& mesh) {
    std::vector<SurfacePoint> points(mesh.positions.size());
    for (int f = 0; f < mesh.face_count(); ++f)
        for (int k = 0; k < 3; ++k) {
            SurfacePoint& p = points[size_t(mesh.faces[size_t(f)][size_t(k)])];
            if (p.face >= 0) continue;
            p.face = f;
            p.bary = Vec3::Zero();
            p.bary[k] = 1.0;
        }
    return points;
}

Vec3 barycentric_in_plane(const Vec3& x, const Vec3& p0, const Vec3& p1, const Vec3& p2) {
    const Vec3 v0 = p1 - p0, v1 = p2 - p0, v2 = x - p0;
    const double d00 = v0.dot(v0), d01 = v0.dot(v1), d11 = v1.dot(v1), d20 = v2.dot(v0), d21 = v2.dot(v1);
    const double denominator = d00 * d11 - d01 * d01;
    if (!(denominator > 0.0)) return Vec3(1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0);
    const double b1 = (d11 * d20 - d01 * d21) / denominator, b2 = (d00 * d21 - d01 * d20) / denominator;
    return Vec3(1.0 - b1 - b2, b1, b2);
}

}  // namespace smap
