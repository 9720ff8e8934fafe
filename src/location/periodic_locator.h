// smap location: point location in a periodic triangulation of the plane (a flat torus).
//
// Input: per face its corners in lattice coordinates (s, t), unwrapped into one copy of the
// plane (the face's corners are neighbours there, not wrapped apart). The torus is R^2 / Z^2 in
// these coordinates, so a query (s, t) is located in any of its copies: it is wrapped into
// [0, 1)^2 and tested against the faces listed in its grid cell.
//
// Acceleration: a uniform g x g grid over [0, 1)^2 with g^2 about F / 2. Each face is listed, with
// the integer offset that brings that copy over the cell, in every cell its bounding box's copies
// overlap. Construction is O(F) and a query O(1) expected.
//
// Barycentric coordinates are those of the planar triangle (affine maps of the lattice keep
// them). A query that no face contains (a folded layout leaves gaps) returns the face nearest to
// containing it, its coordinates clamped into it, and `inside` false.
#pragma once

#include "mesh/surface_point.h"

#include <Eigen/Core>

#include <array>
#include <vector>

namespace smap::location {

class PeriodicLocator {
public:
    using Triangle = std::array<Eigen::Vector2d, 3>;

    PeriodicLocator() = default;
    explicit PeriodicLocator(std::vector<Triangle> faces);

    Location locate(const Eigen::Vector2d& lattice_point) const;
    // The same, trying face `hint` first (where a moving point was last found; -1: none), so that
    // a point that stays in its face costs one test.
    Location locate(const Eigen::Vector2d& lattice_point, int hint) const;
    // The copy of a lattice point in [0, 1)^2.
    static Eigen::Vector2d wrap(const Eigen::Vector2d& lattice_point);
    const Triangle& face(int f) const { return faces_[size_t(f)]; }
    int face_count() const { return int(faces_.size()); }
    int cells_per_side() const { return grid_; }

private:
    struct Entry {
        int face;
        Eigen::Vector2d offset;  // brings this copy of the face over the cell
    };
    std::vector<Triangle> faces_;
    int grid_ = 1;
    std::vector<int> cell_start_;  // CSR over grid_ * grid_ cells
    std::vector<Entry> entries_;
};

}  // namespace smap::location
