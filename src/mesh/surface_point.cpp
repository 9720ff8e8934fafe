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

}  // namespace smap
