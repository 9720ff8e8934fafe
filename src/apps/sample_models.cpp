#include "apps/sample_models.h"

#include "core/error.h"
#include "io/image.h"
#include "mesh/editing.h"
#include "mesh/primitives.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <unordered_map>

namespace smap::apps {

namespace {

// Each chart is inset by this fraction of its atlas cell on every side. The margin is painted
// with the surface's continuation across the chart's edges (the neighbouring charts' pattern),
// as texture atlases bleed their charts, so a triangle straddling a seam reads the right colours
// beyond its chart.
constexpr double kChartMargin = 0.08;

struct CubeFace {
    int axis;      // outward normal along +-axis
    double sign;
    int u_axis, v_axis;  // tangent axes with u x v = outward normal
};

CubeFace cube_face(int chart) {
    CubeFace f;
    f.axis = chart / 2;
    f.sign = chart % 2 == 0 ? 1.0 : -1.0;
    f.u_axis = (f.axis + 1) % 3;
    f.v_axis = (f.axis + 2) % 3;  // e_{a+1} x e_{a+2} = e_a
    if (f.sign < 0) std::swap(f.u_axis, f.v_axis);
    return f;
}

// Chart c sits in column c % 3, row c / 3 of the atlas; (s, t) in [0, 1]^2 within the chart,
// t growing down the image.
Vec2 atlas_uv(int chart, double s, double t) {
    const double inner = 1.0 - 2.0 * kChartMargin;
    return Vec2((chart % 3 + kChartMargin + inner * s) / 3.0, (chart / 3 + kChartMargin + inner * t) / 2.0);
}

// Equal-angle projection: cube coordinate x in [-1, 1] <-> angle x pi / 4.
double cube_coordinate(double x) { return std::tan(x * M_PI / 4.0); }

// Direction of chart coordinates (s, t) (t down the image), also beyond [0, 1]^2.
Vec3 chart_direction(int chart, double s, double t) {
    const CubeFace cf = cube_face(chart);
    Vec3 p;
    p[cf.axis] = cf.sign;
    p[cf.u_axis] = cube_coordinate(2.0 * s - 1.0);
    p[cf.v_axis] = cube_coordinate(2.0 * (1.0 - t) - 1.0);
    return p.normalized();
}

// The chart a direction belongs to and its coordinates there.
int chart_coordinates(const Vec3& d, double& s, double& t) {
    const Vec3 m = d.cwiseAbs();
    const int axis = m[0] >= m[1] && m[0] >= m[2] ? 0 : (m[1] >= m[2] ? 1 : 2);
    const int chart = 2 * axis + (d[axis] >= 0.0 ? 0 : 1);
    const CubeFace cf = cube_face(chart);
    s = (std::atan(d[cf.u_axis] / m[axis]) * 4.0 / M_PI + 1.0) / 2.0;
    t = 1.0 - (std::atan(d[cf.v_axis] / m[axis]) * 4.0 / M_PI + 1.0) / 2.0;
    return chart;
}

const std::array<std::array<const char*, 7>, 6> kDigits = {{
    {"00100", "01100", "00100", "00100", "00100", "00100", "01110"},
    {"01110", "10001", "00001", "00010", "00100", "01000", "11111"},
    {"11110", "00001", "00001", "01110", "00001", "00001", "11110"},
    {"00010", "00110", "01010", "10010", "11111", "00010", "00010"},
    {"11111", "10000", "11110", "00001", "00001", "10001", "01110"},
    {"00110", "01000", "10000", "11110", "10001", "10001", "01110"},
}};

// Light and dark colour of each chart's checkerboard.
const std::array<std::array<uint8_t, 6>, 6> kChartColours = {{
    {250, 200, 190, 200, 50, 40},
    {200, 240, 190, 40, 150, 50},
    {190, 210, 250, 40, 80, 200},
    {250, 240, 170, 200, 160, 20},
    {240, 190, 240, 160, 40, 150},
    {180, 240, 240, 20, 140, 150},
}};

}  // namespace

Mesh make_cube_sphere(int cells, const RadialShape& radius) {
    if (cells < 1 || cells > 1024)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "cube sphere: cells per edge must be in [1, 1024], got " + std::to_string(cells));
    Mesh mesh;
    mesh.name = "cube_sphere";
    const int n = cells;
    std::unordered_map<long long, int> index_of_lattice;
    auto lattice_key = [&](const std::array<int, 3>& k) {
        return (static_cast<long long>(k[0]) * (n + 1) + k[1]) * (n + 1) + k[2];
    };
    std::vector<float> uvs;
    for (int chart = 0; chart < 6; ++chart) {
        const CubeFace cf = cube_face(chart);
        std::vector<int> grid(size_t((n + 1) * (n + 1)));
        for (int i = 0; i <= n; ++i)
            for (int j = 0; j <= n; ++j) {
                std::array<int, 3> k{};
                k[size_t(cf.axis)] = cf.sign > 0 ? n : 0;
                k[size_t(cf.u_axis)] = i;
                k[size_t(cf.v_axis)] = j;
                const long long key = lattice_key(k);
                auto it = index_of_lattice.find(key);
                int v;
                if (it == index_of_lattice.end()) {
                    // Equal-angle projection, which spreads the cells evenly over the sphere.
                    Vec3 p;
                    for (int a = 0; a < 3; ++a) p[a] = cube_coordinate(2.0 * k[size_t(a)] / n - 1.0);
                    const Vec3 d = p.normalized();
                    const double r = radius ? radius(d) : 1.0;
                    if (!(r > 0.0) || !std::isfinite(r))
                        fail(SMAP_ERROR_INVALID_ARGUMENT, "cube sphere: the radius function must be positive and finite");
                    v = mesh.vertex_count();
                    mesh.positions.push_back(r * d);
                    index_of_lattice.emplace(key, v);
                } else {
                    v = it->second;
                }
                grid[size_t(i * (n + 1) + j)] = v;
            }
        auto corner_uv = [&](int i, int j) { return atlas_uv(chart, double(i) / n, 1.0 - double(j) / n); };
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) {
                const std::array<std::array<int, 2>, 4> quad = {{{i, j}, {i + 1, j}, {i + 1, j + 1}, {i, j + 1}}};
                // Split along the diagonal that points away from the face centre, so the
                // triangulation has the cube's symmetry and no cell gets a long sliver.
                const bool flip_diagonal = (2 * i + 1 < n) != (2 * j + 1 < n);
                const std::array<std::array<int, 3>, 2> tris =
                    flip_diagonal ? std::array<std::array<int, 3>, 2>{{{0, 1, 3}, {1, 2, 3}}}
                                  : std::array<std::array<int, 3>, 2>{{{0, 1, 2}, {0, 2, 3}}};
                for (const auto& t : tris) {
                    Face f;
                    for (int c = 0; c < 3; ++c) {
                        const auto& q = quad[size_t(t[size_t(c)])];
                        f[size_t(c)] = grid[size_t(q[0] * (n + 1) + q[1])];
                        const Vec2 uv = corner_uv(q[0], q[1]);
                        uvs.push_back(float(uv.x()));
                        uvs.push_back(float(uv.y()));
                    }
                    mesh.faces.push_back(f);
                }
            }
    }
    mesh.corner_attributes.add(kChannelUV, 2, 0).values = std::move(uvs);
    return mesh;
}

Image make_checker_atlas(int size, int squares) {
    if (size < 16 || size > 8192) fail(SMAP_ERROR_INVALID_ARGUMENT, "checker atlas: size must be in [16, 8192]");
    if (squares < 1 || squares > 256) fail(SMAP_ERROR_INVALID_ARGUMENT, "checker atlas: squares must be in [1, 256]");
    std::vector<uint8_t> pixels(size_t(size) * size_t(size) * 4);
    const double inner = 1.0 - 2.0 * kChartMargin;
    const double digit_half_width = 0.2 * 5.0 / 7.0;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const double u = (x + 0.5) / size, v = (y + 0.5) / size;
            const int col = std::min(int(u * 3.0), 2), row = std::min(int(v * 2.0), 1);
            // The texel's chart coordinates (beyond [0, 1] in the margin), then the chart whose
            // pattern lies there on the surface.
            double s = (u * 3.0 - col - kChartMargin) / inner, t = (v * 2.0 - row - kChartMargin) / inner;
            const int chart = chart_coordinates(chart_direction(row * 3 + col, s, t), s, t);
            s = std::clamp(s, 0.0, 1.0 - 1e-12);
            t = std::clamp(t, 0.0, 1.0 - 1e-12);
            const auto& colours = kChartColours[size_t(chart)];
            const int cx = int(s * squares), cy = int(t * squares);
            const bool dark = (cx + cy) % 2 == 1;
            std::array<uint8_t, 3> rgb = dark ? std::array<uint8_t, 3>{colours[3], colours[4], colours[5]}
                                              : std::array<uint8_t, 3>{colours[0], colours[1], colours[2]};
            const double fs = s * squares - cx, ft = t * squares - cy;
            if (fs < 0.05 || fs > 0.95 || ft < 0.05 || ft > 0.95) rgb = {30, 30, 30};
            const double ds = s - (0.5 - digit_half_width), dt = t - 0.3;
            if (ds >= 0.0 && ds < 2.0 * digit_half_width && dt >= 0.0 && dt < 0.4) {
                const int dc = std::min(int(ds / (2.0 * digit_half_width) * 5.0), 4);
                const int dr = std::min(int(dt / 0.4 * 7.0), 6);
                rgb = kDigits[size_t(chart)][size_t(dr)][dc] == '1' ? std::array<uint8_t, 3>{255, 255, 255}
                                                                    : std::array<uint8_t, 3>{20, 20, 20};
            }
            uint8_t* p = &pixels[(size_t(y) * size_t(size) + size_t(x)) * 4];
            p[0] = rgb[0];
            p[1] = rgb[1];
            p[2] = rgb[2];
            p[3] = 255;
        }
    return io::make_png_image(size, size, 4, std::move(pixels));
}

Mesh make_checker_sphere(int cells, int texture_size) {
    Mesh mesh = make_cube_sphere(cells);
    mesh.name = "checker_sphere";
    mesh.base_color_texture = std::make_shared<Image>(make_checker_atlas(texture_size));
    return mesh;
}

FigureScene make_figure_scene(int cells, int texture_size) {
    // Tall, with a neck at about half the height of the upper half and the head above it.
    Mesh figure = make_cube_sphere(cells, [](const Vec3& d) {
        const double neck = std::exp(-std::pow((d.y() - 0.72) / 0.07, 2));
        return ellipsoid_radius(d, 0.55, 1.25, 0.42) * (1.0 - 0.3 * neck);
    });
    const Image atlas = make_checker_atlas(texture_size);
    auto jpeg = std::make_shared<Image>(
        io::decode_image(io::encode_jpeg(atlas.width, atlas.height, atlas.channels, atlas.pixels.data(), 90)));
    figure.base_color_texture = jpeg;
    std::vector<int> body_faces, head_faces;
    for (int f = 0; f < figure.face_count(); ++f) {
        const Face& face = figure.faces[size_t(f)];
        const double height = (figure.positions[size_t(face[0])].y() + figure.positions[size_t(face[1])].y() +
                               figure.positions[size_t(face[2])].y()) /
                              3.0;
        (height > 0.62 ? head_faces : body_faces).push_back(f);
    }
    FigureScene scene;
    scene.body = extract_faces(figure, body_faces).mesh;
    scene.body.name = "body";
    scene.head = extract_faces(figure, head_faces).mesh;
    scene.head.name = "head";
    // world = 2 R local with R the quarter turn (x, y, z) -> (z, y, -x): local = (-z, y, x) / 2.
    scene.head_matrix << 0, 0, 2, 0, 0, 2, 0, 0, -2, 0, 0, 0, 0, 0, 0, 1;
    for (Vec3& p : scene.head.positions) p = Vec3(-p.z(), p.y(), p.x()) / 2.0;
    return scene;
}

Mesh make_box_checker(Mesh mesh, int texture_size) {
    if (mesh.positions.empty()) fail(SMAP_ERROR_INVALID_ARGUMENT, "box checker: empty mesh");
    Vec3 lo = mesh.positions[0], hi = lo;
    for (const Vec3& p : mesh.positions) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    const Vec3 extent = (hi - lo).cwiseMax(Vec3::Constant(1e-12));
    std::vector<float> uvs;
    uvs.reserve(6 * mesh.faces.size());
    for (const Face& f : mesh.faces) {
        const Vec3& a = mesh.positions[size_t(f[0])];
        const Vec3 normal = (mesh.positions[size_t(f[1])] - a).cross(mesh.positions[size_t(f[2])] - a);
        const Vec3 m = normal.cwiseAbs();
        const int axis = m[0] >= m[1] && m[0] >= m[2] ? 0 : (m[1] >= m[2] ? 1 : 2);
        const int chart = 2 * axis + (normal[axis] >= 0.0 ? 0 : 1);
        const CubeFace cf = cube_face(chart);
        for (int k = 0; k < 3; ++k) {
            const Vec3& p = mesh.positions[size_t(f[size_t(k)])];
            const double s = (p[cf.u_axis] - lo[cf.u_axis]) / extent[cf.u_axis];
            const double t = 1.0 - (p[cf.v_axis] - lo[cf.v_axis]) / extent[cf.v_axis];
            const Vec2 uv = atlas_uv(chart, s, t);
            uvs.push_back(float(uv.x()));
            uvs.push_back(float(uv.y()));
        }
    }
    mesh.corner_attributes.add(kChannelUV, 2, 0).values = std::move(uvs);
    mesh.base_color_texture = std::make_shared<Image>(make_checker_atlas(texture_size));
    return mesh;
}

double ellipsoid_radius(const Vec3& d, double a, double b, double c) {
    return 1.0 / std::sqrt(d.x() * d.x() / (a * a) + d.y() * d.y() / (b * b) + d.z() * d.z() / (c * c));
}

double bumpy_radius(const Vec3& d) {
    return 1.0 + 0.12 * std::sin(4.0 * d.x() + 1.0) * std::sin(4.0 * d.y() + 2.0) * std::sin(4.0 * d.z() + 3.0);
}

double blob_radius(const Vec3& d) {
    const double lobe_pos = std::exp(-3.0 * (d - Vec3::UnitX()).squaredNorm());
    const double lobe_neg = std::exp(-3.0 * (d + Vec3::UnitX()).squaredNorm());
    const double dent = std::exp(-5.0 * (d - Vec3::UnitZ()).squaredNorm());
    return 0.75 + 0.55 * lobe_pos + 0.35 * lobe_neg - 0.2 * dent;
}

Mesh make_checker_torus(double major_radius, double minor_radius, int resolution, int texture_size) {
    if (texture_size < 16 || texture_size > 4096)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "checker torus: texture size must be in [16, 4096], got " + std::to_string(texture_size));
    Mesh mesh = make_torus(major_radius, minor_radius, resolution);
    mesh.name = "checker_torus";
    constexpr double kTau = 6.28318530717958647692;
    auto angles = [&](const Vec3& p) {
        const double u = std::atan2(p.y(), p.x()), rho = std::hypot(p.x(), p.y());
        const double v = std::atan2(p.z(), rho - major_radius);
        return Vec2(u / kTau - std::floor(u / kTau), v / kTau - std::floor(v / kTau));
    };
    std::vector<float> uvs;
    uvs.reserve(6 * mesh.faces.size());
    for (const Face& f : mesh.faces) {
        const Vec2 first = angles(mesh.positions[size_t(f[0])]);
        for (int k = 0; k < 3; ++k) {
            Vec2 uv = angles(mesh.positions[size_t(f[size_t(k)])]);
            for (int axis = 0; axis < 2; ++axis) uv[axis] -= std::round(uv[axis] - first[axis]);
            uvs.push_back(float(uv.x()));
            uvs.push_back(float(uv.y()));
        }
    }
    mesh.corner_attributes.add(kChannelUV, 2, 0).values = std::move(uvs);

    const int size = texture_size;
    std::vector<uint8_t> pixels(size_t(size) * size_t(size) * 4);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const double u = (x + 0.5) / size, v = (y + 0.5) / size;
            const int column = int(u * 12), row = int(v * 4);
            // Hue around the core circle, light and dark squares, dark grid lines.
            const double hue = 6.0 * u;
            const double c = 1.0 - std::abs(std::fmod(hue, 2.0) - 1.0);
            double rgb[3] = {0, 0, 0};
            const int sector = int(hue) % 6;
            const double table[6][3] = {{1, c, 0}, {c, 1, 0}, {0, 1, c}, {0, c, 1}, {c, 0, 1}, {1, 0, c}};
            for (int k = 0; k < 3; ++k) rgb[k] = table[sector][k];
            const double shade = (column + row) % 2 == 0 ? 0.95 : 0.45;
            const double fu = u * 12 - column, fv = v * 4 - row;
            const bool line = fu < 0.04 || fu > 0.96 || fv < 0.04 || fv > 0.96;
            uint8_t* p = &pixels[(size_t(y) * size_t(size) + size_t(x)) * 4];
            for (int k = 0; k < 3; ++k) p[k] = uint8_t(std::lround(255.0 * (line ? 0.1 : shade * (0.35 + 0.65 * rgb[k]))));
            p[3] = 255;
        }
    mesh.base_color_texture = std::make_shared<Image>(io::make_png_image(size, size, 4, std::move(pixels)));
    return mesh;
}

}  // namespace smap::apps
