#include "apps/preview.h"

#include "apps/texture_sampling.h"
#include "core/error.h"
#include "io/image.h"
#include "mesh/geometry.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

namespace smap::apps {

namespace {

struct Camera {
    Vec3 eye, right, up, forward;
    double focal = 1.0;      // pixels per unit of x / z
    double centre_x = 0.0;   // panel centre in pixels
    double centre_y = 0.0;
};

Camera frame_mesh(const Mesh& mesh, const Vec3& direction, double panel_x0, double panel_width, double height) {
    const BoundingBox box = bounding_box(mesh);
    const Vec3 centre = box.center();
    double radius = 0.0;
    for (const Vec3& p : mesh.positions) radius = std::max(radius, (p - centre).norm());
    if (!(radius > 0.0)) radius = 1.0;
    const double half_fov = 15.0 * M_PI / 180.0;
    Camera c;
    const Vec3 to_camera = direction.normalized();
    c.eye = centre + to_camera * (radius / std::sin(half_fov) * 1.05);
    c.forward = -to_camera;
    Vec3 world_up = std::abs(c.forward.dot(Vec3::UnitY())) > 0.99 ? Vec3::UnitZ() : Vec3::UnitY();
    c.right = c.forward.cross(world_up).normalized();
    c.up = c.right.cross(c.forward);
    c.focal = 0.5 * std::min(panel_width, height) / std::tan(half_fov);
    c.centre_x = panel_x0 + 0.5 * panel_width;
    c.centre_y = 0.5 * height;
    return c;
}

void check_preview_options(const std::vector<const Mesh*>& meshes, const PreviewOptions& options) {
    if (meshes.empty()) fail(SMAP_ERROR_INVALID_ARGUMENT, "preview: no meshes to draw");
    if (options.width < 16 || options.height < 16 || options.width > 8192 || options.height > 8192)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "preview: image size must be in [16, 8192]");
    if (options.supersample < 1 || options.supersample > 4)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "preview: supersample must be in [1, 4]");
    if (!(options.view_direction.norm() > 0.0)) fail(SMAP_ERROR_INVALID_ARGUMENT, "preview: zero view direction");
}

// The supersampled image, `supersample` samples a pixel each way: colour and depth per sample.
struct SampleBuffer {
    int width = 0, height = 0;
    std::vector<float> depth;
    std::vector<std::array<float, 3>> colour;

    explicit SampleBuffer(const PreviewOptions& options)
        : width(options.width * options.supersample),
          height(options.height * options.supersample),
          depth(size_t(width) * size_t(height), std::numeric_limits<float>::infinity()),
          colour(size_t(width) * size_t(height)) {
        for (auto& c : colour)
            for (int k = 0; k < 3; ++k) c[size_t(k)] = options.background[size_t(k)] / 255.0f;
    }
};

// One mesh as its panel draws it.
struct PanelMesh {
    const Mesh* mesh = nullptr;
    std::vector<Vec3> screen;  // x, y in pixels, z = camera depth
    std::vector<Vec3> normals;
    const Channel* uv = nullptr;
    std::shared_ptr<const Image> texture;
    int x_min = 0, x_max = 0;  // the panel's sample columns
};

std::vector<Vec3> project_to_screen(const Mesh& mesh, const Camera& cam) {
    std::vector<Vec3> screen(mesh.positions.size());
    for (size_t v = 0; v < screen.size(); ++v) {
        const Vec3 d = mesh.positions[v] - cam.eye;
        const double z = d.dot(cam.forward);
        screen[v] =
            Vec3(cam.centre_x + cam.focal * d.dot(cam.right) / z, cam.centre_y - cam.focal * d.dot(cam.up) / z, z);
    }
    return screen;
}

// The colour of face f at barycentric point `bary`: its texture (or the untextured colour)
// under a headlight, with an ambient floor so that faces turned away stay visible.
std::array<float, 3> shaded_colour(const PanelMesh& panel, int f, const Vec3& bary, const Vec3& light,
                                   const PreviewOptions& options) {
    const Face& t = panel.mesh->faces[size_t(f)];
    const std::vector<Vec3>& normals = panel.normals;
    Vec3 n = bary[0] * normals[size_t(t[0])] + bary[1] * normals[size_t(t[1])] + bary[2] * normals[size_t(t[2])];
    const double length = n.norm();
    const double lambert = length > 0.0 ? std::max(0.0, n.dot(light) / length) : 0.5;
    const double shade = 0.35 + 0.65 * lambert;
    std::array<float, 3> base{options.untextured[0] / 255.0f, options.untextured[1] / 255.0f,
                              options.untextured[2] / 255.0f};
    if (panel.texture) {
        double u = 0.0, v = 0.0;
        for (int k = 0; k < 3; ++k) {
            u += bary[k] * panel.uv->at(3 * size_t(f) + size_t(k))[0];
            v += bary[k] * panel.uv->at(3 * size_t(f) + size_t(k))[1];
        }
        const std::array<float, 4> texel = sample_bilinear(*panel.texture, u, v);
        base = {texel[0], texel[1], texel[2]};
    }
    std::array<float, 3> out;
    for (int k = 0; k < 3; ++k) out[size_t(k)] = float(base[size_t(k)] * shade);
    return out;
}

// Face f into the samples it covers within its panel, nearest face first.
void draw_face(const PanelMesh& panel, int f, const Vec3& light, const PreviewOptions& options, SampleBuffer& buffer) {
    const Face& t = panel.mesh->faces[size_t(f)];
    const Vec3& a = panel.screen[size_t(t[0])];
    const Vec3& b = panel.screen[size_t(t[1])];
    const Vec3& c = panel.screen[size_t(t[2])];
    if (a.z() <= 0.0 || b.z() <= 0.0 || c.z() <= 0.0) return;
    // Screen y grows downwards, so a front face (counter-clockwise seen from outside)
    // has negative signed area here.
    const double area = (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
    if (!(area < 0.0)) return;
    const int x0 = std::max(panel.x_min, int(std::floor(std::min({a.x(), b.x(), c.x()}))));
    const int x1 = std::min(panel.x_max, int(std::ceil(std::max({a.x(), b.x(), c.x()}))));
    const int y0 = std::max(0, int(std::floor(std::min({a.y(), b.y(), c.y()}))));
    const int y1 = std::min(buffer.height - 1, int(std::ceil(std::max({a.y(), b.y(), c.y()}))));
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
            const double px = x + 0.5, py = y + 0.5;
            const double w0 = ((b.x() - px) * (c.y() - py) - (c.x() - px) * (b.y() - py)) / area;
            const double w1 = ((c.x() - px) * (a.y() - py) - (a.x() - px) * (c.y() - py)) / area;
            const double w2 = 1.0 - w0 - w1;
            if (w0 < 0.0 || w1 < 0.0 || w2 < 0.0) continue;
            // Perspective-correct weights: screen weights divided by depth, renormalized.
            const double p0 = w0 / a.z(), p1 = w1 / b.z(), p2 = w2 / c.z();
            const double sum = p0 + p1 + p2;
            const double z = 1.0 / sum;
            const size_t index = size_t(y) * size_t(buffer.width) + size_t(x);
            if (!(z < buffer.depth[index])) continue;
            buffer.depth[index] = float(z);
            buffer.colour[index] = shaded_colour(panel, f, Vec3(p0 / sum, p1 / sum, p2 / sum), light, options);
        }
}

// Mesh m of the row, framed alone in the m-th of the panels side by side.
void draw_panel(const Mesh& mesh, size_t m, double panel_width, const Vec3& light, const PreviewOptions& options,
                SampleBuffer& buffer) {
    const Camera cam = frame_mesh(mesh, options.view_direction, panel_width * double(m), panel_width, buffer.height);
    PanelMesh panel;
    panel.mesh = &mesh;
    panel.normals = vertex_normals(mesh);
    panel.uv = mesh.uvs();
    panel.texture = panel.uv ? decoded(mesh.base_color_texture) : nullptr;
    panel.x_min = int(panel_width * double(m));
    panel.x_max = std::min(buffer.width - 1, int(panel_width * double(m + 1)) - 1);
    panel.screen = project_to_screen(mesh, cam);
    for (int f = 0; f < mesh.face_count(); ++f) draw_face(panel, f, light, options, buffer);
}

// RGB8 pixels, each the mean of its supersample x supersample samples.
std::vector<uint8_t> average_samples(const SampleBuffer& buffer, const PreviewOptions& options) {
    const int s = options.supersample;
    std::vector<uint8_t> pixels(size_t(options.width) * size_t(options.height) * 3);
    for (int y = 0; y < options.height; ++y)
        for (int x = 0; x < options.width; ++x)
            for (int k = 0; k < 3; ++k) {
                double sum = 0.0;
                for (int dy = 0; dy < s; ++dy)
                    for (int dx = 0; dx < s; ++dx)
                        sum += buffer.colour[size_t(y * s + dy) * size_t(buffer.width) + size_t(x * s + dx)][size_t(k)];
                pixels[(size_t(y) * size_t(options.width) + size_t(x)) * 3 + size_t(k)] =
                    uint8_t(std::lround(std::clamp(sum / (s * s), 0.0, 1.0) * 255.0));
            }
    return pixels;
}

}  // namespace

Image render_preview(const std::vector<const Mesh*>& meshes, const PreviewOptions& options) {
    check_preview_options(meshes, options);
    SampleBuffer buffer(options);
    const Vec3 light = (options.view_direction.normalized() + Vec3(0.3, 0.6, 0.0)).normalized();
    const double panel_width = double(buffer.width) / double(meshes.size());
    for (size_t m = 0; m < meshes.size(); ++m)
        if (!meshes[m]->faces.empty()) draw_panel(*meshes[m], m, panel_width, light, options, buffer);
    return io::make_png_image(options.width, options.height, 3, average_samples(buffer, options));
}

}  // namespace smap::apps
