// smap mesh: differential geometry of triangle meshes.
//
// The Laplacian convention is the positive semidefinite one: (L x)_i = sum_j w_ij (x_i - x_j)
// with w_ij = (cot alpha_ij + cot beta_ij) / 2, so L is symmetric with zero row sums.
// Angle defects are the discrete Gaussian curvature: 2 pi minus the angle sum at interior
// vertices and pi minus the angle sum at boundary vertices (the boundary's geodesic turning),
// so that their total is 2 pi chi (Gauss-Bonnet) exactly up to rounding.
#pragma once

#include "mesh/connectivity.h"
#include "mesh/mesh.h"

#include <Eigen/SparseCore>

#include <algorithm>
#include <array>
#include <utility>
#include <vector>

namespace smap {

using SparseMatrix = Eigen::SparseMatrix<double>;

struct BoundingBox {
    Vec3 min = Vec3::Zero();
    Vec3 max = Vec3::Zero();
    Vec3 center() const { return 0.5 * (min + max); }
    double diagonal() const { return (max - min).norm(); }
};

double face_area(const Mesh& mesh, int face);
std::vector<double> face_areas(const Mesh& mesh);
double total_area(const Mesh& mesh);
// Mean over the faces' sides (an interior edge counts once per face); 0 without faces.
double mean_edge_length(const Mesh& mesh);
std::vector<Vec3> face_normals(const Mesh& mesh);   // unit; zero for degenerate faces
std::vector<Vec3> vertex_normals(const Mesh& mesh); // area-weighted face normals, unit
// Interior angle at each corner: result[f][k] is the angle at corner k of face f.
std::vector<std::array<double, 3>> corner_angles(const Mesh& mesh);
// Cotangent of the angle at each corner (robust formula from dot and cross products).
std::vector<std::array<double, 3>> corner_cotangents(const Mesh& mesh);

SparseMatrix cotan_laplacian(const Mesh& mesh);

// The symmetric Laplacian of weighted vertex pairs: L_ij = -(sum of the weights listed for the
// pair {i, j}, in either order), L_ii = the sum of the weights of i's pairs; columns compressed,
// rows sorted, every diagonal entry stored. for_each_pair(emit) must call emit(i, j, w) for the
// same pairs in the same order each time: it is called twice, to count the entries per column
// and to fill them, so no triplet list is built (setFromTriplets takes its triplets, 16 bytes an
// entry, plus a row-major copy: three times the memory, most of it touched for the first time
// in a process, where a page fault is the dearest part of assembly).
template <class ForEachPair>
SparseMatrix assemble_laplacian(int vertex_count, ForEachPair&& for_each_pair);
// Lumped (barycentric) mass matrix: a third of the incident face areas on the diagonal.
SparseMatrix lumped_mass(const Mesh& mesh);
std::vector<double> vertex_areas(const Mesh& mesh);

// Mixed Voronoi areas (Meyer, Desbrun, Schroeder and Barr 2003): the Voronoi cell inside
// non-obtuse triangles, and halves or quarters of obtuse ones. Like vertex_areas they sum to the
// total area; unlike them they make pointwise curvature estimates consistent on irregular meshes.
std::vector<double> voronoi_areas(const Mesh& mesh);

std::vector<double> angle_defects(const Mesh& mesh, const Connectivity& connectivity);
// Mean curvature magnitude per vertex, |L x|_i / (2 A_i) with A_i the mixed Voronoi area,
// signed by the vertex normal (positive on a sphere with outward normals). At boundary vertices
// L x also carries the boundary's curvature, so the value there is not an estimate of H.
std::vector<double> mean_curvature(const Mesh& mesh);

BoundingBox bounding_box(const Mesh& mesh);
// Scale about the area centroid so the total area is 1 (returns the scale applied).
double normalize_unit_area(Mesh& mesh);
// Translate and scale uniformly so the bounding box fits [-1/2, 1/2]^3 centred at the origin.
double normalize_unit_box(Mesh& mesh);

template <class ForEachPair>
SparseMatrix assemble_laplacian(int vertex_count, ForEachPair&& for_each_pair) {
    const size_t n = size_t(vertex_count);
    // Column c gets a slot for its diagonal and one per pair with an end at c, in the matrix's
    // own storage; each column is then sorted and merged, and the columns compacted in place
    // (a column never grows, so writing never overtakes reading).
    std::vector<int> start(n + 1, 0);
    for_each_pair([&](int i, int j, double) {
        ++start[size_t(i) + 1];
        ++start[size_t(j) + 1];
    });
    for (size_t v = 0; v < n; ++v) start[v + 1] += start[v] + 1;
    SparseMatrix L(vertex_count, vertex_count);
    L.resizeNonZeros(start[n]);
    int* rows = L.innerIndexPtr();
    double* values = L.valuePtr();
    std::vector<int> cursor(n);
    for (size_t c = 0; c < n; ++c) {
        rows[start[c]] = int(c);
        values[start[c]] = 0.0;
        cursor[c] = start[c] + 1;
    }
    for_each_pair([&](int i, int j, double w) {
        rows[cursor[size_t(i)]] = j;
        values[cursor[size_t(i)]++] = -w;
        rows[cursor[size_t(j)]] = i;
        values[cursor[size_t(j)]++] = -w;
        values[start[size_t(i)]] += w;
        values[start[size_t(j)]] += w;
    });
    int* outer = L.outerIndexPtr();
    int write = 0;
    for (size_t c = 0; c < n; ++c) {
        const int first = start[c], last = start[c + 1];
        for (int a = first + 1; a < last; ++a)  // insertion sort by row: columns are short
            for (int b = a; b > first && rows[b - 1] > rows[b]; --b) {
                std::swap(rows[b - 1], rows[b]);
                std::swap(values[b - 1], values[b]);
            }
        outer[c] = write;
        for (int a = first; a < last; ++a) {
            if (write > outer[c] && rows[write - 1] == rows[a]) {
                values[write - 1] += values[a];  // the pair listed twice, or (c, c) on the diagonal
            } else {
                rows[write] = rows[a];
                values[write++] = values[a];
            }
        }
    }
    outer[n] = write;
    L.data().resize(write);
    return L;
}

}  // namespace smap
