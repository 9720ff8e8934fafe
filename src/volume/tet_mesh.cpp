#include "volume/tet_mesh.h"

#include "core/error.h"
#include "io/io.h"
#include "io/text.h"
#include "core/parallel.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>

namespace smap::volume {

double tet_six_volume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
    return (b - a).dot((c - a).cross(d - a));
}

TetQuality tet_quality(const TetMesh& mesh) {
    TetQuality q;
    q.tet_count = int(mesh.tets.size());
    q.min_volume = mesh.tets.empty() ? 0.0 : std::numeric_limits<double>::infinity();
    for (const Tet& t : mesh.tets) {
        const double v = tet_six_volume(mesh.vertices[size_t(t[0])], mesh.vertices[size_t(t[1])],
                                        mesh.vertices[size_t(t[2])], mesh.vertices[size_t(t[3])]) / 6.0;
        q.total_volume += v;
        q.min_volume = std::min(q.min_volume, v);
        if (!(v > 0.0)) ++q.inverted_count;
    }
    return q;
}

namespace {

using io::text::TokenReader;

class Parser {
public:
    Parser(const std::string& text, std::string format) : reader_(text.data(), text.data() + text.size()), format_(std::move(format)) {}

    bool at_token() { return reader_.next(); }
    bool at_keyword() { return reader_.next() && std::isalpha(static_cast<unsigned char>(*reader_.position())); }
    std::string word() { return reader_.word(); }
    int line() const { return reader_.line(); }

    long long integer(const char* what) {
        require(what);
        long long v = 0;
        if (!reader_.read_long(v)) error(std::string("expected an integer ") + what + ", found '" + reader_.token() + "'");
        return v;
    }
    double number(const char* what) {
        require(what);
        double v = 0.0;
        if (!reader_.read_double(v)) error(std::string("expected a number ") + what + ", found '" + reader_.token() + "'");
        if (!std::isfinite(v)) fail(SMAP_ERROR_NON_FINITE_COORDINATE, where() + what + " is not finite");
        return v;
    }
    long long count(const char* what) {
        const long long n = integer(what);
        if (n < 0 || n > std::numeric_limits<int>::max()) error(std::string("bad ") + what + " " + std::to_string(n));
        return n;
    }
    // Skips the numbers of a section we do not read, up to the next keyword.
    void skip_section() {
        while (reader_.next() && !std::isalpha(static_cast<unsigned char>(*reader_.position()))) reader_.skip_token();
    }
    [[noreturn]] void error(const std::string& message) const { fail(SMAP_ERROR_PARSE, where() + message); }
    std::string where() const { return format_ + " line " + std::to_string(reader_.line()) + ": "; }

private:
    void require(const char* what) {
        if (!reader_.next()) fail(SMAP_ERROR_TRUNCATED, format_ + ": the file ends before " + what);
    }

    TokenReader reader_;
    std::string format_;
};

void check_indices(const TetMesh& mesh, const std::string& format) {
    const int n = int(mesh.vertices.size());
    for (size_t t = 0; t < mesh.tets.size(); ++t)
        for (int v : mesh.tets[t])
            if (v < 0 || v >= n)
                fail(SMAP_ERROR_INDEX_OUT_OF_RANGE, format + ": tetrahedron " + std::to_string(t) +
                                                        " refers to vertex " + std::to_string(v) + " of " +
                                                        std::to_string(n));
}

std::string extension_of(const std::string& path) {
    const size_t dot = path.find_last_of('.');
    const size_t slash = path.find_last_of('/');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
    std::string e = path.substr(dot);
    for (char& c : e) c = char(std::tolower(static_cast<unsigned char>(c)));
    return e;
}

std::string with_extension(const std::string& path, const std::string& extension) {
    return path.substr(0, path.find_last_of('.')) + extension;
}

std::string read_text(const std::string& path) {
    const std::vector<uint8_t> bytes = io::read_file(path);
    return std::string(bytes.begin(), bytes.end());
}

void write_text(const std::string& path, const std::string& text) {
    io::write_file(path, reinterpret_cast<const uint8_t*>(text.data()), text.size());
}

// The six Freudenthal tetrahedra of a cube as corner masks (x = 1, y = 2, z = 4), positive.
std::array<Tet, 6> cube_tets() {
    const int orders[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    auto corner = [](int mask) { return Vec3(mask & 1, (mask >> 1) & 1, (mask >> 2) & 1); };
    std::array<Tet, 6> tets{};
    for (int t = 0; t < 6; ++t) {
        const int a = 1 << orders[t][0];
        const int b = a | (1 << orders[t][1]);
        Tet tet = {0, a, b, 7};
        if (tet_six_volume(corner(tet[0]), corner(tet[1]), corner(tet[2]), corner(tet[3])) < 0) std::swap(tet[2], tet[3]);
        tets[size_t(t)] = tet;
    }
    return tets;
}

// Grid of cells over [lo, hi] with `resolution` cells along the longest side; calls keep(i, j, k)
// for each cell and builds the tetrahedra of the kept ones on compacted vertices.
template <class Keep>
TetMesh grid_tets(const Vec3& lo, const Vec3& hi, int resolution, Keep&& keep) {
    if (!(hi.array() > lo.array()).all() || !lo.allFinite() || !hi.allFinite())
        fail(SMAP_ERROR_INVALID_ARGUMENT, "tetrahedral grid: the box must be finite with hi > lo");
    if (resolution < 1 || resolution > 512)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "tetrahedral grid: resolution must be in [1, 512], got " + std::to_string(resolution));
    const Vec3 extent = hi - lo;
    const double h = extent.maxCoeff() / resolution;
    int n[3];
    Vec3 step;
    for (int a = 0; a < 3; ++a) {
        n[a] = std::max(1, int(std::ceil(extent[a] / h - 1e-9)));
        step[a] = extent[a] / n[a];
    }
    auto vertex_id = [&](int i, int j, int k) { return i + (n[0] + 1) * (j + (n[1] + 1) * k); };
    const std::array<Tet, 6> pattern = cube_tets();
    std::vector<int> remap(size_t(n[0] + 1) * size_t(n[1] + 1) * size_t(n[2] + 1), -1);
    TetMesh mesh;
    for (int k = 0; k < n[2]; ++k)
        for (int j = 0; j < n[1]; ++j)
            for (int i = 0; i < n[0]; ++i) {
                if (!keep(lo + step.cwiseProduct(Vec3(i + 0.5, j + 0.5, k + 0.5)))) continue;
                for (const Tet& t : pattern) {
                    Tet tet{};
                    for (int c = 0; c < 4; ++c) {
                        const int mask = t[size_t(c)];
                        const int ci = i + (mask & 1), cj = j + ((mask >> 1) & 1), ck = k + ((mask >> 2) & 1);
                        int& id = remap[size_t(vertex_id(ci, cj, ck))];
                        if (id < 0) {
                            id = int(mesh.vertices.size());
                            mesh.vertices.push_back(lo + step.cwiseProduct(Vec3(ci, cj, ck)));
                        }
                        tet[size_t(c)] = id;
                    }
                    mesh.tets.push_back(tet);
                }
            }
    mesh.vertex_labels.assign(mesh.vertices.size(), 0);
    mesh.tet_labels.assign(mesh.tets.size(), 0);
    return mesh;
}

}  // namespace

TetMesh parse_medit(const std::string& text) {
    Parser p(text, "MEDIT");
    TetMesh mesh;
    bool dimension_seen = false;
    while (p.at_token()) {
        if (!p.at_keyword()) p.error("expected a keyword");
        const std::string keyword = p.word();
        if (keyword == "MeshVersionFormatted") {
            p.integer("after MeshVersionFormatted");
        } else if (keyword == "Dimension") {
            const long long d = p.integer("after Dimension");
            if (d != 3) fail(SMAP_ERROR_UNSUPPORTED_FORMAT, p.where() + "only 3D meshes are supported (Dimension " + std::to_string(d) + ")");
            dimension_seen = true;
        } else if (keyword == "Vertices") {
            const long long n = p.count("vertex count");
            mesh.vertices.resize(size_t(n));
            mesh.vertex_labels.resize(size_t(n));
            for (long long i = 0; i < n; ++i) {
                for (int c = 0; c < 3; ++c) mesh.vertices[size_t(i)][c] = p.number("(vertex coordinate)");
                mesh.vertex_labels[size_t(i)] = int(p.integer("(vertex reference)"));
            }
        } else if (keyword == "Tetrahedra") {
            const long long n = p.count("tetrahedron count");
            mesh.tets.resize(size_t(n));
            mesh.tet_labels.resize(size_t(n));
            for (long long t = 0; t < n; ++t) {
                for (int c = 0; c < 4; ++c) mesh.tets[size_t(t)][size_t(c)] = int(p.integer("(tetrahedron vertex)") - 1);
                mesh.tet_labels[size_t(t)] = int(p.integer("(tetrahedron reference)"));
            }
        } else if (keyword == "End") {
            break;
        } else {
            p.skip_section();
        }
    }
    if (!dimension_seen && !mesh.vertices.empty())
        fail(SMAP_ERROR_PARSE, "MEDIT: no Dimension keyword before the data");
    check_indices(mesh, "MEDIT");
    return mesh;
}

std::string format_medit(const TetMesh& mesh) {
    std::string out = "MeshVersionFormatted 2\nDimension 3\n\nVertices\n" + std::to_string(mesh.vertices.size()) + "\n";
    for (size_t v = 0; v < mesh.vertices.size(); ++v) {
        for (int c = 0; c < 3; ++c) {
            io::text::append_double(out, mesh.vertices[v][c]);
            out += ' ';
        }
        out += std::to_string(v < mesh.vertex_labels.size() ? mesh.vertex_labels[v] : 0) + "\n";
    }
    out += "\nTetrahedra\n" + std::to_string(mesh.tets.size()) + "\n";
    for (size_t t = 0; t < mesh.tets.size(); ++t) {
        for (int v : mesh.tets[t]) out += std::to_string(v + 1) + " ";
        out += std::to_string(t < mesh.tet_labels.size() ? mesh.tet_labels[t] : 0) + "\n";
    }
    out += "\nEnd\n";
    return out;
}

TetMesh parse_tetgen(const std::string& node_text, const std::string& ele_text) {
    TetMesh mesh;
    long long base = 0;
    {
        Parser p(node_text, "TetGen .node");
        const long long n = p.count("point count");
        const long long dimension = p.integer("(dimension)");
        if (dimension != 3) fail(SMAP_ERROR_UNSUPPORTED_FORMAT, p.where() + "only 3D nodes are supported");
        const long long attributes = p.count("attribute count");
        const long long markers = p.integer("(boundary marker flag)");
        if (markers != 0 && markers != 1) p.error("the boundary marker flag must be 0 or 1");
        mesh.vertices.resize(size_t(n));
        mesh.vertex_labels.assign(size_t(n), 0);
        for (long long i = 0; i < n; ++i) {
            const long long index = p.integer("(point index)");
            if (i == 0) {
                if (index != 0 && index != 1) p.error("the first point index must be 0 or 1");
                base = index;
            } else if (index != base + i) {
                p.error("point index " + std::to_string(index) + " out of sequence (expected " + std::to_string(base + i) + ")");
            }
            for (int c = 0; c < 3; ++c) mesh.vertices[size_t(i)][c] = p.number("(point coordinate)");
            for (long long a = 0; a < attributes; ++a) {
                const double attribute = p.number("(point attribute)");
                if (a == 0 && markers == 0) mesh.vertex_labels[size_t(i)] = int(std::lround(attribute));
            }
            if (markers) mesh.vertex_labels[size_t(i)] = int(p.integer("(boundary marker)"));
        }
    }
    {
        Parser p(ele_text, "TetGen .ele");
        const long long n = p.count("tetrahedron count");
        const long long nodes = p.integer("(nodes per tetrahedron)");
        if (nodes == 10) fail(SMAP_ERROR_UNSUPPORTED_FORMAT, p.where() + "quadratic (10-node) tetrahedra are not supported");
        if (nodes != 4) p.error("nodes per tetrahedron must be 4, got " + std::to_string(nodes));
        const long long regions = p.integer("(region attribute flag)");
        if (regions < 0) p.error("negative attribute count");
        mesh.tets.resize(size_t(n));
        mesh.tet_labels.assign(size_t(n), 0);
        for (long long t = 0; t < n; ++t) {
            p.integer("(tetrahedron index)");
            for (int c = 0; c < 4; ++c) mesh.tets[size_t(t)][size_t(c)] = int(p.integer("(tetrahedron node)") - base);
            for (long long a = 0; a < regions; ++a) {
                const double attribute = p.number("(region attribute)");
                if (a == 0) mesh.tet_labels[size_t(t)] = int(std::lround(attribute));
            }
        }
    }
    check_indices(mesh, "TetGen");
    return mesh;
}

std::pair<std::string, std::string> format_tetgen(const TetMesh& mesh) {
    std::string node = "# smap tetrahedral mesh\n" + std::to_string(mesh.vertices.size()) + " 3 0 1\n";
    for (size_t v = 0; v < mesh.vertices.size(); ++v) {
        node += std::to_string(v + 1);
        for (int c = 0; c < 3; ++c) {
            node += ' ';
            io::text::append_double(node, mesh.vertices[v][c]);
        }
        node += " " + std::to_string(v < mesh.vertex_labels.size() ? mesh.vertex_labels[v] : 0) + "\n";
    }
    std::string ele = "# smap tetrahedral mesh\n" + std::to_string(mesh.tets.size()) + " 4 1\n";
    for (size_t t = 0; t < mesh.tets.size(); ++t) {
        ele += std::to_string(t + 1);
        for (int v : mesh.tets[t]) ele += " " + std::to_string(v + 1);
        ele += " " + std::to_string(t < mesh.tet_labels.size() ? mesh.tet_labels[t] : 0) + "\n";
    }
    return {node, ele};
}

TetMesh read_tet_mesh(const std::string& path) {
    const std::string e = extension_of(path);
    if (e == ".mesh") return parse_medit(read_text(path));
    if (e == ".node" || e == ".ele")
        return parse_tetgen(read_text(with_extension(path, ".node")), read_text(with_extension(path, ".ele")));
    fail(SMAP_ERROR_UNSUPPORTED_FORMAT, "tetrahedral mesh '" + path + "': expected .mesh (MEDIT) or .node/.ele (TetGen)");
}

void write_tet_mesh(const TetMesh& mesh, const std::string& path) {
    const std::string e = extension_of(path);
    if (e == ".mesh") return write_text(path, format_medit(mesh));
    if (e == ".node" || e == ".ele") {
        const auto [node, ele] = format_tetgen(mesh);
        write_text(with_extension(path, ".node"), node);
        write_text(with_extension(path, ".ele"), ele);
        return;
    }
    fail(SMAP_ERROR_UNSUPPORTED_FORMAT, "tetrahedral mesh '" + path + "': expected .mesh (MEDIT) or .node/.ele (TetGen)");
}

TetMesh box_tet_grid(const Vec3& lo, const Vec3& hi, int resolution) {
    return grid_tets(lo, hi, resolution, [](const Vec3&) { return true; });
}

TetMesh voxel_tet_mesh(const Solid& solid, int resolution, int threads) {
    const Vec3 lo = solid.box().min, hi = solid.box().max;
    // Classify the cell centres in parallel first; grid_tets visits them in the same order.
    std::vector<Vec3> centres;
    grid_tets(lo, hi, resolution, [&](const Vec3& c) {
        centres.push_back(c);
        return false;
    });
    std::vector<char> inside(centres.size(), 0);
    parallel_for(std::ptrdiff_t(centres.size()), resolve_threads(threads), 256, [&](std::ptrdiff_t b, std::ptrdiff_t e) {
        for (std::ptrdiff_t i = b; i < e; ++i) inside[size_t(i)] = solid.contains(centres[size_t(i)]) ? 1 : 0;
    });
    size_t next = 0;
    return grid_tets(lo, hi, resolution, [&](const Vec3&) { return inside[next++] != 0; });
}

TetMesh map_tet_mesh(const TetMesh& mesh, const HarmonicField& map, TetQuality* quality, int threads) {
    PointMatrix points(Eigen::Index(mesh.vertices.size()), 3);
    for (size_t v = 0; v < mesh.vertices.size(); ++v) points.row(Eigen::Index(v)) = mesh.vertices[v].transpose();
    const PointMatrix mapped = map.map_points(points, threads);
    TetMesh out = mesh;
    for (size_t v = 0; v < out.vertices.size(); ++v) out.vertices[v] = mapped.row(Eigen::Index(v)).transpose();
    if (quality) *quality = tet_quality(out);
    return out;
}

}  // namespace smap::volume
