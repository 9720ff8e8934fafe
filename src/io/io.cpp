#include "io/io.h"

#include "core/error.h"
#include "io/formats.h"
#include "io/image.h"
#include "io/text.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace smap::io {

namespace {

std::string lower(std::string s) {
    for (char& c : s)
        if (c >= 'A' && c <= 'Z') c = char(c - 'A' + 'a');
    return s;
}

bool format_from_extension(const std::string& name, Format& format) {
    const std::string ext = lower(name);
    if (ext == "obj") format = Format::Obj;
    else if (ext == "off") format = Format::Off;
    else if (ext == "ply") format = Format::Ply;
    else if (ext == "gltf") format = Format::Gltf;
    else if (ext == "glb") format = Format::Glb;
    else return false;
    return true;
}

std::string extension_of(const std::string& path) {
    const size_t slash = path.find_last_of("/\\");
    const size_t dot = path.find_last_of('.');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
    return path.substr(dot + 1);
}

// The first word of the content after whitespace and '#' comment lines (OFF allows comments
// before its header keyword).
std::string first_word(const uint8_t* data, size_t size) {
    size_t i = 0;
    for (;;) {
        while (i < size && text::is_space(char(data[i]))) ++i;
        if (i < size && data[i] == '#') {
            while (i < size && data[i] != '\n') ++i;
            continue;
        }
        break;
    }
    size_t j = i;
    while (j < size && j - i < 16 && !text::is_space(char(data[j]))) ++j;
    return std::string(reinterpret_cast<const char*>(data) + i, j - i);
}

}  // namespace

Format format_from_path(const std::string& path) {
    Format format;
    const std::string ext = extension_of(path);
    if (!format_from_extension(ext, format))
        fail(SMAP_ERROR_UNSUPPORTED_FORMAT,
             "'" + path + "': unknown mesh format" + (ext.empty() ? " (no extension)" : " '." + ext + "'") +
                 "; supported: .obj .off .ply .gltf .glb");
    return format;
}

Format format_from_hint(const std::string& hint, const uint8_t* data, size_t size) {
    if (!hint.empty()) {
        std::string ext = extension_of(hint);
        if (ext.empty()) ext = hint;
        Format format;
        if (!format_from_extension(ext, format))
            fail(SMAP_ERROR_UNSUPPORTED_FORMAT,
                 "unknown mesh format '" + hint + "'; supported: obj off ply gltf glb");
        return format;
    }
    if (!data || size == 0) fail(SMAP_ERROR_EMPTY_MESH, "no bytes to detect a mesh format from");
    if (size >= 4 && std::memcmp(data, "glTF", 4) == 0) return Format::Glb;
    if (size >= 3 && std::memcmp(data, "ply", 3) == 0) return Format::Ply;
    const std::string word = first_word(data, size);
    if (!word.empty() && word[0] == '{') return Format::Gltf;
    // OFF variants: [ST][C][N][4][n]OFF, possibly followed directly by the counts.
    const size_t off = word.find("OFF");
    if (off != std::string::npos && off <= 5 && word.find_first_not_of("STCN4n") >= off) return Format::Off;
    return Format::Obj;
}

const char* format_name(Format format) {
    switch (format) {
        case Format::Obj: return "OBJ";
        case Format::Off: return "OFF";
        case Format::Ply: return "PLY";
        case Format::Gltf: return "glTF";
        case Format::Glb: return "GLB";
    }
    return "unknown";
}

namespace {

Mesh load_with_context(const uint8_t* data, size_t size, Format format, const LoadOptions& options,
                       const detail::FileContext& context, LoadReport* report) {
    if (!options.object.empty() && format != Format::Obj)
        fail(SMAP_ERROR_INVALID_ARGUMENT, std::string("selecting object '") + options.object + "' needs an OBJ file, not " +
                                              format_name(format));
    LoadReport scratch;
    LoadReport& r = report ? *report : scratch;
    r = LoadReport{};
    switch (format) {
        case Format::Obj: return detail::load_obj(data, size, options, context, &r);
        case Format::Off: return detail::load_off(data, size);
        case Format::Ply: return detail::load_ply(data, size);
        case Format::Gltf: return detail::load_gltf(data, size, false, context, &r);
        case Format::Glb: return detail::load_gltf(data, size, true, context, &r);
    }
    fail(SMAP_ERROR_INVALID_ARGUMENT, "unknown format");
}

// Writers index positions and channels by the faces: check what a hand-built mesh could get wrong.
void check_writable(const Mesh& mesh) {
    const int n = mesh.vertex_count();
    for (size_t f = 0; f < mesh.faces.size(); ++f)
        for (int v : mesh.faces[f])
            if (v < 0 || v >= n)
                fail(SMAP_ERROR_INDEX_OUT_OF_RANGE, "cannot write: face " + std::to_string(f) + " has vertex index " +
                                                        std::to_string(v) + " outside [0, " + std::to_string(n) + ")");
    auto check = [](const Attributes& attributes, size_t count, const char* kind) {
        for (const Channel& c : attributes.channels())
            if (c.dimension < 1 || c.values.size() != count * size_t(c.dimension))
                fail(SMAP_ERROR_SIZE_MISMATCH, std::string("cannot write: ") + kind + " channel '" + c.name + "' has " +
                                                   std::to_string(c.values.size()) + " values for " + std::to_string(count) +
                                                   " elements of dimension " + std::to_string(c.dimension));
    };
    check(mesh.vertex_attributes, mesh.positions.size(), "vertex");
    check(mesh.corner_attributes, 3 * mesh.faces.size(), "corner");
}

}  // namespace

Mesh load_mesh(const std::string& path, const LoadOptions& options, LoadReport* report) {
    const Format format = format_from_path(path);
    const std::vector<uint8_t> bytes = read_file(path);
    detail::FileContext context;
    context.from_path = true;
    context.directory = detail::directory_of(path);
    return load_with_context(bytes.data(), bytes.size(), format, options, context, report);
}

Mesh load_mesh_memory(const uint8_t* data, size_t size, Format format, const LoadOptions& options, LoadReport* report) {
    if (!data && size > 0) fail(SMAP_ERROR_INVALID_ARGUMENT, "data is NULL");
    static const uint8_t kNothing = 0;
    return load_with_context(data ? data : &kNothing, size, format, options, detail::FileContext{}, report);
}

std::vector<std::string> load_report_lines(const LoadReport& report, size_t max_positions) {
    std::vector<std::string> lines;
    if (report.primitives > 1)
        lines.push_back("merged " + std::to_string(report.primitives) + " primitives of " +
                        std::to_string(report.nodes) + (report.nodes == 1 ? " node" : " nodes") + " into one surface");
    for (const std::string& warning : report.warnings) lines.push_back("warning: " + warning);
    if (report.welded_vertices > 0)
        lines.push_back("welded " + std::to_string(report.welded_vertices) + " of the file's " +
                        std::to_string(report.file_vertices) + " vertices into others at the same position");
    if (!report.kept_apart.empty()) {
        size_t vertices = 0;
        for (const std::vector<int>& group : report.kept_apart) vertices += group.size();
        lines.push_back("kept " + std::to_string(vertices) + " vertices at " + std::to_string(report.kept_apart.size()) +
                        (report.kept_apart.size() == 1 ? " position" : " positions") +
                        " apart: welding them would make the surface non-manifold");
        for (size_t i = 0; i < report.kept_apart.size() && i < max_positions; ++i) {
            std::string line = "  vertices";
            for (size_t k = 0; k < report.kept_apart[i].size(); ++k)
                line += (k == 0 ? " " : k + 1 == report.kept_apart[i].size() ? " and " : ", ") +
                        std::to_string(report.kept_apart[i][k]);
            line += " share a position";
            if (i < report.kept_apart_positions.size()) {
                const Vec3& p = report.kept_apart_positions[i];
                line += " (";
                for (int k = 0; k < 3; ++k) {
                    if (k) line += ", ";
                    text::append_double(line, p[k]);
                }
                line += ")";
            }
            lines.push_back(line);
        }
        if (report.kept_apart.size() > max_positions)
            lines.push_back("  ... and " + std::to_string(report.kept_apart.size() - max_positions) + " more positions");
    }
    return lines;
}

namespace {

std::vector<uint8_t> encode(const Mesh& mesh, Format format, const std::vector<Vec2>* exact_uv) {
    check_writable(mesh);
    switch (format) {
        case Format::Obj: return detail::save_obj(mesh, "", "", exact_uv);
        case Format::Off: return detail::save_off(mesh);
        case Format::Ply: return detail::save_ply(mesh);
        case Format::Gltf: return detail::save_gltf(mesh, false);
        case Format::Glb: return detail::save_gltf(mesh, true);
    }
    fail(SMAP_ERROR_INVALID_ARGUMENT, "unknown format");
}

void save(const Mesh& mesh, const std::string& path, const std::vector<Vec2>* exact_uv) {
    const Format format = format_from_path(path);
    check_writable(mesh);
    std::vector<uint8_t> texture;
    std::string mime;
    if (format == Format::Obj && detail::texture_for_writing(mesh, texture, mime)) {
        // OBJ keeps its texture beside it: <stem>.mtl names <stem>.png (or .jpg).
        const size_t slash = path.find_last_of("/\\");
        const std::string file = slash == std::string::npos ? path : path.substr(slash + 1);
        const std::string stem = file.substr(0, file.find_last_of('.'));
        const std::string directory = detail::directory_of(path);
        const std::string texture_name = stem + (mime == "image/jpeg" ? ".jpg" : ".png");
        const std::string mtl_name = stem + ".mtl";
        const std::string mtl = "newmtl material0\nKd 1 1 1\nmap_Kd " + texture_name + "\n";
        write_file(detail::join_path(directory, texture_name), texture.data(), texture.size());
        write_file(detail::join_path(directory, mtl_name), reinterpret_cast<const uint8_t*>(mtl.data()), mtl.size());
        const std::vector<uint8_t> obj = detail::save_obj(mesh, mtl_name, "material0", exact_uv);
        write_file(path, obj.data(), obj.size());
        return;
    }
    const std::vector<uint8_t> bytes = encode(mesh, format, exact_uv);
    write_file(path, bytes.data(), bytes.size());
}

// The mesh with corner_uv as its float uv channel in smap's (glTF) convention, v down.
Mesh with_parameter_channel(const Mesh& mesh, const std::vector<Vec2>& corner_uv) {
    if (corner_uv.size() != 3 * mesh.faces.size())
        fail(SMAP_ERROR_SIZE_MISMATCH, "cannot write: " + std::to_string(corner_uv.size()) +
                                           " parameter points for " + std::to_string(3 * mesh.faces.size()) +
                                           " corners (3 per face)");
    Mesh out = mesh;
    Channel& uv = out.corner_attributes.add(kChannelUV, 2, corner_uv.size());
    for (size_t c = 0; c < corner_uv.size(); ++c) {
        uv.at(c)[0] = float(corner_uv[c].x());
        uv.at(c)[1] = float(1.0 - corner_uv[c].y());
    }
    return out;
}

}  // namespace

void save_mesh(const Mesh& mesh, const std::string& path) { save(mesh, path, nullptr); }

std::vector<uint8_t> save_mesh_memory(const Mesh& mesh, Format format) { return encode(mesh, format, nullptr); }

void save_mesh_with_parameters(const Mesh& mesh, const std::vector<Vec2>& corner_uv, const std::string& path) {
    save(with_parameter_channel(mesh, corner_uv), path, &corner_uv);
}

std::vector<uint8_t> save_mesh_with_parameters_memory(const Mesh& mesh, const std::vector<Vec2>& corner_uv,
                                                      Format format) {
    return encode(with_parameter_channel(mesh, corner_uv), format, &corner_uv);
}

std::vector<Vec2> corner_parameters(const Mesh& mesh, const std::vector<Vec2>& vertex_uv) {
    if (vertex_uv.size() != mesh.positions.size())
        fail(SMAP_ERROR_SIZE_MISMATCH, std::to_string(vertex_uv.size()) + " parameter points for " +
                                           std::to_string(mesh.positions.size()) + " vertices");
    std::vector<Vec2> corners(3 * mesh.faces.size());
    for (size_t f = 0; f < mesh.faces.size(); ++f)
        for (size_t k = 0; k < 3; ++k) {
            const int v = mesh.faces[f][k];
            if (v < 0 || size_t(v) >= vertex_uv.size())
                fail(SMAP_ERROR_INDEX_OUT_OF_RANGE, "face " + std::to_string(f) + " has vertex index " +
                                                        std::to_string(v) + " outside [0, " +
                                                        std::to_string(vertex_uv.size()) + ")");
            corners[3 * f + k] = vertex_uv[size_t(v)];
        }
    return corners;
}

std::vector<uint8_t> read_file(const std::string& path) {
    std::FILE* file = std::fopen(path.c_str(), "rb");
    if (!file) fail(SMAP_ERROR_IO, "cannot open '" + path + "': " + std::strerror(errno));
    std::vector<uint8_t> bytes;
    uint8_t chunk[1 << 16];
    // Size from fseek/ftell lets us read big files in one allocation; fall back to growing.
    if (std::fseek(file, 0, SEEK_END) == 0) {
        const long length = std::ftell(file);
        if (length > 0) bytes.reserve(size_t(length));
        std::fseek(file, 0, SEEK_SET);
    }
    for (;;) {
        const size_t n = std::fread(chunk, 1, sizeof chunk, file);
        bytes.insert(bytes.end(), chunk, chunk + n);
        if (n < sizeof chunk) break;
    }
    const bool failed = std::ferror(file) != 0;
    const int error = errno;
    std::fclose(file);
    if (failed) fail(SMAP_ERROR_IO, "cannot read '" + path + "': " + std::strerror(error));
    return bytes;
}

void write_file(const std::string& path, const uint8_t* data, size_t size) {
    std::FILE* file = std::fopen(path.c_str(), "wb");
    if (!file) fail(SMAP_ERROR_IO, "cannot create '" + path + "': " + std::strerror(errno));
    const size_t written = size > 0 ? std::fwrite(data, 1, size, file) : 0;
    const int write_error = errno;
    const bool closed = std::fclose(file) == 0;
    if (written != size) fail(SMAP_ERROR_IO, "cannot write '" + path + "': " + std::strerror(write_error));
    if (!closed) fail(SMAP_ERROR_IO, "cannot write '" + path + "': " + std::strerror(errno));
}

namespace detail {

std::string directory_of(const std::string& path) {
    const size_t slash = path.find_last_of("/\\");
    if (slash == std::string::npos) return "";
    if (slash == 0) return "/";
    return path.substr(0, slash);
}

std::string join_path(const std::string& directory, const std::string& relative) {
    if (directory.empty() || relative.empty() || relative[0] == '/') return relative;
    if (directory.back() == '/') return directory + relative;
    return directory + "/" + relative;
}

std::string sniff_image_mime_type(const uint8_t* data, size_t size) {
    static const uint8_t kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (size >= 8 && std::memcmp(data, kPng, 8) == 0) return "image/png";
    if (size >= 3 && data[0] == 0xff && data[1] == 0xd8 && data[2] == 0xff) return "image/jpeg";
    return "";
}

std::shared_ptr<const Image> load_texture_file(const std::string& path) {
    const std::vector<uint8_t> bytes = read_file(path);
    try {
        return std::make_shared<const Image>(decode_image(bytes));
    } catch (const Error& e) {
        fail(e.status(), "texture '" + path + "': " + e.what());
    }
}

void add_vertex_uv_as_corners(Mesh& mesh, const std::vector<float>& vertex_uv) {
    Channel& uv = mesh.corner_attributes.add(kChannelUV, 2, 3 * mesh.faces.size());
    const size_t nv = mesh.positions.size();
    for (size_t c = 0; c < 3 * mesh.faces.size(); ++c) {
        const int v = mesh.faces[c / 3][c % 3];
        if (v >= 0 && size_t(v) < nv) std::copy_n(&vertex_uv[2 * size_t(v)], 2, uv.at(c));
    }
}

std::vector<Vec3> area_weighted_vertex_normals(const Mesh& mesh) {
    std::vector<Vec3> normals(mesh.positions.size(), Vec3::Zero());
    const int n = mesh.vertex_count();
    for (const Face& f : mesh.faces) {
        if (f[0] < 0 || f[1] < 0 || f[2] < 0 || f[0] >= n || f[1] >= n || f[2] >= n) continue;
        const Vec3& a = mesh.positions[size_t(f[0])];
        // The cross product's length is twice the area: summing it weights faces by area.
        const Vec3 cross = (mesh.positions[size_t(f[1])] - a).cross(mesh.positions[size_t(f[2])] - a);
        for (int v : f) normals[size_t(v)] += cross;
    }
    for (Vec3& normal : normals) {
        const double length = normal.norm();
        normal = length > 0.0 && std::isfinite(length) ? Vec3(normal / length) : Vec3::Zero();
    }
    return normals;
}

bool texture_for_writing(const Mesh& mesh, std::vector<uint8_t>& bytes, std::string& mime_type) {
    const Image* image = mesh.base_color_texture.get();
    if (!image) return false;
    if (!image->encoded.empty()) {
        mime_type = sniff_image_mime_type(image->encoded.data(), image->encoded.size());
        if (mime_type.empty())
            fail(SMAP_ERROR_UNSUPPORTED_FORMAT, "the mesh's texture is neither PNG nor JPEG (" +
                                                    (image->mime_type.empty() ? std::string("no MIME type") : image->mime_type) +
                                                    ")");
        bytes = image->encoded;
        return true;
    }
    if (image->pixels.empty()) return false;
    bytes = encode_png(image->width, image->height, image->channels, image->pixels.data());
    mime_type = "image/png";
    return true;
}

}  // namespace detail

}  // namespace smap::io
