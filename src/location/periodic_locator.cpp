#include "location/periodic_locator.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace smap::location {

namespace {

using Vector2 = Eigen::Vector2d;

double cross(const Vector2& a, const Vector2& b) { return a.x() * b.y() - a.y() * b.x(); }

Vec3 barycentric(const PeriodicLocator::Triangle& q, const Vector2& c) {
    const double area = cross(q[1] - q[0], q[2] - q[0]);
    if (!(std::abs(area) > 0.0)) return Vec3(-1.0, -1.0, -1.0);
    const double w1 = cross(q[2] - q[1], c - q[1]) / area;
    const double w2 = cross(q[0] - q[2], c - q[2]) / area;
    return Vec3(w1, w2, 1.0 - w1 - w2);
}

// Barycentric coordinates within rounding of the face's edges count as inside.
constexpr double kEdgeSlack = 1e-12;

}  // namespace

Vector2 PeriodicLocator::wrap(const Vector2& c) {
    return Vector2(c.x() - std::floor(c.x()), c.y() - std::floor(c.y()));
}

PeriodicLocator::PeriodicLocator(std::vector<Triangle> faces) : faces_(std::move(faces)) {
    grid_ = std::max(1, int(std::sqrt(double(faces_.size()) / 2.0)));
    std::vector<std::vector<Entry>> cells(size_t(grid_) * size_t(grid_));
    const auto cell_index = [&](double x) { return std::clamp(int(std::floor(x * grid_)), 0, grid_ - 1); };
    for (int f = 0; f < face_count(); ++f) {
        const Triangle& q = faces_[size_t(f)];
        const Vector2 low = q[0].cwiseMin(q[1]).cwiseMin(q[2]), high = q[0].cwiseMax(q[1]).cwiseMax(q[2]);
        for (int i = int(std::floor(low.x())); i <= int(std::floor(high.x())); ++i)
            for (int j = int(std::floor(low.y())); j <= int(std::floor(high.y())); ++j) {
                const Vector2 offset(-i, -j);
                const Vector2 a = low + offset, b = high + offset;
                for (int x = cell_index(a.x()); x <= cell_index(b.x()); ++x)
                    for (int y = cell_index(a.y()); y <= cell_index(b.y()); ++y)
                        cells[size_t(y) * size_t(grid_) + size_t(x)].push_back({f, offset});
            }
    }
    cell_start_.assign(cells.size() + 1, 0);
    for (size_t c = 0; c < cells.size(); ++c) cell_start_[c + 1] = cell_start_[c] + int(cells[c].size());
    entries_.reserve(size_t(cell_start_.back()));
    for (auto& cell : cells) entries_.insert(entries_.end(), cell.begin(), cell.end());
}

Location PeriodicLocator::locate(const Vector2& lattice_point) const {
    Location best;
    best.inside = false;
    if (faces_.empty()) return best;
    const Vector2 w = wrap(lattice_point);
    const int x = std::clamp(int(w.x() * grid_), 0, grid_ - 1), y = std::clamp(int(w.y() * grid_), 0, grid_ - 1);
    const size_t cell = size_t(y) * size_t(grid_) + size_t(x);
    double best_outside = -std::numeric_limits<double>::infinity();
    for (int e = cell_start_[cell]; e < cell_start_[cell + 1]; ++e) {
        const Entry& entry = entries_[size_t(e)];
        Triangle q = faces_[size_t(entry.face)];
        for (auto& corner : q) corner += entry.offset;
        const Vec3 b = barycentric(q, w);
        const double smallest = b.minCoeff();
        if (smallest >= -kEdgeSlack) {
            best.point = {entry.face, b.cwiseMax(0.0) / b.cwiseMax(0.0).sum()};
            best.inside = true;
            return best;
        }
        if (smallest > best_outside) {
            best_outside = smallest;
            best.point = {entry.face, b.cwiseMax(0.0) / std::max(b.cwiseMax(0.0).sum(), 1e-300)};
        }
    }
    if (best.point.face < 0) best.point = {0, Vec3(1.0 / 3, 1.0 / 3, 1.0 / 3)};
    return best;
}

Location PeriodicLocator::locate(const Vector2& lattice_point, int hint) const {
    if (hint >= 0 && hint < int(faces_.size())) {
        const Vector2 w = wrap(lattice_point);
        Triangle q = faces_[size_t(hint)];
        const Vector2 shift(std::floor(q[0].x()), std::floor(q[0].y()));
        for (auto& corner : q) corner -= shift;
        const Vec3 b = barycentric(q, w);
        if (b.minCoeff() >= -kEdgeSlack) {
            Location found;
            found.point = {hint, b.cwiseMax(0.0) / b.cwiseMax(0.0).sum()};
            found.inside = true;
            return found;
        }
    }
    return locate(lattice_point);
}

}  // namespace smap::location
