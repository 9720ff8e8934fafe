// Stanford PLY: ASCII, binary little-endian and binary big-endian.
//
// Read: element "vertex" with x, y, z (any numeric type), optional nx, ny, nz, texture
// coordinates (u/v, s/t, texture_u/texture_v, texture_s/texture_t) and colours
// (red, green, blue, alpha; integers are scaled to [0, 1]); element "face" with a
// vertex_indices (or vertex_index) list and an optional per-corner "texcoord" list (MeshLab's
// u0 v0 u1 v1 ...). Every other element and property is skipped by its declared type.
// Polygons are triangulated as fans from their first corner. Texture coordinates, per vertex or
// per corner, become the corner channel kChannelUV with v flipped (PLY, like OBJ, puts the
// origin at the bottom-left).
//
// Write: binary little-endian, positions as doubles (exact), vertex normals and colours when
// present, and texture coordinates per vertex (u, v) when no vertex has two different ones,
// else per corner (the face "texcoord" list), both as doubles so the v flip stays exact.
#include "core/error.h"
#include "io/formats.h"
#include "io/text.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstring>

namespace smap::io::detail {

namespace {

enum class PlyType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

bool ply_type_from_name(const std::string& name, PlyType& type) {
    static const struct {
        const char* name;
        PlyType type;
    } kTypes[] = {{"char", PlyType::Int8},     {"int8", PlyType::Int8},     {"uchar", PlyType::UInt8},
                  {"uint8", PlyType::UInt8},   {"short", PlyType::Int16},   {"int16", PlyType::Int16},
                  {"ushort", PlyType::UInt16}, {"uint16", PlyType::UInt16}, {"int", PlyType::Int32},
                  {"int32", PlyType::Int32},   {"uint", PlyType::UInt32},   {"uint32", PlyType::UInt32},
                  {"float", PlyType::Float32}, {"float32", PlyType::Float32}, {"double", PlyType::Float64},
                  {"float64", PlyType::Float64}};
    for (const auto& t : kTypes)
        if (name == t.name) {
            type = t.type;
            return true;
        }
    return false;
}

size_t ply_type_size(PlyType type) {
    switch (type) {
        case PlyType::Int8:
        case PlyType::UInt8: return 1;
        case PlyType::Int16:
        case PlyType::UInt16: return 2;
        case PlyType::Int32:
        case PlyType::UInt32:
        case PlyType::Float32: return 4;
        case PlyType::Float64: return 8;
    }
    return 1;
}

// Full scale of an integer colour type (floats are already in [0, 1]).
double ply_color_scale(PlyType type) {
    switch (type) {
        case PlyType::UInt8: return 255.0;
        case PlyType::Int8: return 127.0;
        case PlyType::UInt16: return 65535.0;
        case PlyType::Int16: return 32767.0;
        case PlyType::UInt32: return 4294967295.0;
        case PlyType::Int32: return 2147483647.0;
        default: return 1.0;
    }
}

enum class Role {
    Skip, X, Y, Z, NX, NY, NZ, U, V, Red, Green, Blue, Alpha,  // vertex scalars
    Indices, Texcoords                                           // face lists
};

struct PlyProperty {
    std::string name;
    PlyType type = PlyType::Float32;
    bool is_list = false;
    PlyType count_type = PlyType::UInt8;
    Role role = Role::Skip;
};

struct PlyElement {
    std::string name;
    size_t count = 0;
    std::vector<PlyProperty> properties;
};

enum class Encoding { Ascii, BinaryLittle, BinaryBig };

std::string plural(const std::string& element) {
    if (element == "vertex") return "vertices";
    if (element == "face") return "faces";
    return "'" + element + "' elements";
}

// Reads values of the body, ASCII or binary, reporting where the file ended.
class PlyBody {
public:
    PlyBody(const char* begin, const char* end, Encoding encoding, int first_line)
        : encoding_(encoding), p_(begin), end_(end), tokens_(begin, end, first_line) {}

    // Throws TRUNCATED naming the element and how many were complete.
    double read(PlyType type, const PlyElement& element, size_t index) {
        if (encoding_ == Encoding::Ascii) {
            if (!tokens_.next()) truncated(element, index);
            double value;
            if (!tokens_.read_double(value))
                fail(SMAP_ERROR_PARSE, "PLY line " + std::to_string(tokens_.line()) + ": " + element.name + " " +
                                           std::to_string(index) + ": expected a number, found " + tokens_.token());
            if (type != PlyType::Float32 && type != PlyType::Float64 && value != std::floor(value))
                fail(SMAP_ERROR_PARSE, "PLY line " + std::to_string(tokens_.line()) + ": " + element.name + " " +
                                           std::to_string(index) + ": integer property has value " + std::to_string(value));
            return value;
        }
        const size_t n = ply_type_size(type);
        if (size_t(end_ - p_) < n) truncated(element, index);
        unsigned char b[8];
        std::memcpy(b, p_, n);
        p_ += n;
        if (encoding_ == Encoding::BinaryBig) std::reverse(b, b + n);
        switch (type) {
            case PlyType::Int8: return double(int8_t(b[0]));
            case PlyType::UInt8: return double(b[0]);
            case PlyType::Int16: { int16_t v; std::memcpy(&v, b, 2); return double(v); }
            case PlyType::UInt16: { uint16_t v; std::memcpy(&v, b, 2); return double(v); }
            case PlyType::Int32: { int32_t v; std::memcpy(&v, b, 4); return double(v); }
            case PlyType::UInt32: { uint32_t v; std::memcpy(&v, b, 4); return double(v); }
            case PlyType::Float32: { float v; std::memcpy(&v, b, 4); return double(v); }
            case PlyType::Float64: { double v; std::memcpy(&v, b, 8); return v; }
        }
        return 0.0;
    }

    // Bytes (binary) or characters (ASCII) left: bounds how much a header count may reserve.
    size_t remaining() const {
        return encoding_ == Encoding::Ascii ? size_t(tokens_.end() - tokens_.position()) : size_t(end_ - p_);
    }
    bool binary() const { return encoding_ != Encoding::Ascii; }

    [[noreturn]] void truncated(const PlyElement& element, size_t index) const {
        fail(SMAP_ERROR_TRUNCATED, "PLY ends after " + std::to_string(index) + " of " + std::to_string(element.count) + " " +
                                       plural(element.name));
    }

private:
    Encoding encoding_;
    const char* p_;
    const char* end_;
    text::TokenReader tokens_;
};

Role vertex_role(const std::string& name) {
    static const struct {
        const char* name;
        Role role;
    } kRoles[] = {{"x", Role::X},          {"y", Role::Y},          {"z", Role::Z},
                  {"nx", Role::NX},        {"ny", Role::NY},        {"nz", Role::NZ},
                  {"u", Role::U},          {"v", Role::V},          {"s", Role::U},
                  {"t", Role::V},          {"texture_u", Role::U},  {"texture_v", Role::V},
                  {"texture_s", Role::U},  {"texture_t", Role::V},  {"red", Role::Red},
                  {"green", Role::Green},  {"blue", Role::Blue},    {"alpha", Role::Alpha},
                  {"diffuse_red", Role::Red}, {"diffuse_green", Role::Green}, {"diffuse_blue", Role::Blue}};
    for (const auto& r : kRoles)
        if (name == r.name) return r.role;
    return Role::Skip;
}

}  // namespace

Mesh load_ply(const uint8_t* data, size_t size) {
    const char* begin = reinterpret_cast<const char*>(data);
    const char* end = begin + size;
    if (size == 0) fail(SMAP_ERROR_EMPTY_MESH, "PLY file is empty");
    if (size < 3 || std::memcmp(begin, "ply", 3) != 0) fail(SMAP_ERROR_PARSE, "not a PLY file (it does not start with 'ply')");

    // Header: one statement per line up to end_header.
    Encoding encoding = Encoding::Ascii;
    bool have_format = false;
    std::vector<PlyElement> elements;
    const char* p = begin;
    int line = 0;
    bool header_done = false;
    while (p < end) {
        const char* eol = static_cast<const char*>(std::memchr(p, '\n', size_t(end - p)));
        if (!eol) break;  // a header line must end with a newline (the body follows it)
        ++line;
        const char* e = eol;
        while (e > p && text::is_space(e[-1])) --e;
        std::vector<std::string> words;
        for (const char* q = p; q < e;) {
            while (q < e && text::is_blank(*q)) ++q;
            const char* w = q;
            while (q < e && !text::is_blank(*q)) ++q;
            if (q > w) words.emplace_back(w, q);
        }
        p = eol + 1;
        auto header_fail = [&](const std::string& message) {
            fail(SMAP_ERROR_PARSE, "PLY header line " + std::to_string(line) + ": " + message);
        };
        if (words.empty()) continue;
        const std::string& keyword = words[0];
        if (line == 1) {
            if (keyword != "ply" || words.size() != 1) header_fail("expected 'ply'");
        } else if (keyword == "format") {
            if (words.size() != 3) header_fail("expected 'format <encoding> 1.0'");
            if (words[1] == "ascii") encoding = Encoding::Ascii;
            else if (words[1] == "binary_little_endian") encoding = Encoding::BinaryLittle;
            else if (words[1] == "binary_big_endian") encoding = Encoding::BinaryBig;
            else header_fail("unknown encoding '" + words[1] + "'");
            if (words[2] != "1.0" && words[2] != "1")
                fail(SMAP_ERROR_UNSUPPORTED_FORMAT, "PLY version " + words[2] + " is not supported (only 1.0)");
            have_format = true;
        } else if (keyword == "comment" || keyword == "obj_info") {
        } else if (keyword == "element") {
            if (words.size() != 3) header_fail("expected 'element <name> <count>'");
            const char* q = words[2].c_str();
            long long count;
            if (!text::parse_long(q, q + words[2].size(), count) || count < 0 || count > INT_MAX)
                header_fail("element '" + words[1] + "' has an invalid count '" + words[2] + "'");
            elements.push_back({words[1], size_t(count), {}});
        } else if (keyword == "property") {
            if (elements.empty()) header_fail("property before any element");
            PlyProperty property;
            PlyElement& element = elements.back();
            if (words.size() == 5 && words[1] == "list") {
                property.is_list = true;
                if (!ply_type_from_name(words[2], property.count_type)) header_fail("unknown type '" + words[2] + "'");
                if (!ply_type_from_name(words[3], property.type)) header_fail("unknown type '" + words[3] + "'");
                if (property.count_type == PlyType::Float32 || property.count_type == PlyType::Float64)
                    header_fail("list count type must be an integer type");
                property.name = words[4];
                if (element.name == "face" && (property.name == "vertex_indices" || property.name == "vertex_index"))
                    property.role = Role::Indices;
                else if (element.name == "face" && property.name == "texcoord")
                    property.role = Role::Texcoords;
            } else if (words.size() == 3) {
                if (!ply_type_from_name(words[1], property.type)) header_fail("unknown type '" + words[1] + "'");
                property.name = words[2];
                if (element.name == "vertex") property.role = vertex_role(property.name);
            } else {
                header_fail("expected 'property <type> <name>' or 'property list <type> <type> <name>'");
            }
            for (const PlyProperty& other : element.properties)
                if (other.role != Role::Skip && other.role == property.role)
                    header_fail("element '" + element.name + "' has two properties for '" + property.name + "'");
            element.properties.push_back(property);
        } else if (keyword == "end_header") {
            header_done = true;
            break;
        } else {
            header_fail("unknown statement '" + keyword + "'");
        }
    }
    if (!header_done) fail(SMAP_ERROR_TRUNCATED, "PLY header ends without 'end_header'");
    if (!have_format) fail(SMAP_ERROR_PARSE, "PLY header has no 'format' line");

    const PlyElement* vertex_element = nullptr;
    const PlyElement* face_element = nullptr;
    for (const PlyElement& element : elements) {
        if (element.name == "vertex" && !vertex_element) vertex_element = &element;
        if (element.name == "face" && !face_element) face_element = &element;
    }
    if (!vertex_element) fail(SMAP_ERROR_PARSE, "PLY has no 'vertex' element");
    bool has[int(Role::Texcoords) + 1] = {};
    for (const PlyProperty& property : vertex_element->properties) has[int(property.role)] = true;
    if (!has[int(Role::X)] || !has[int(Role::Y)] || !has[int(Role::Z)])
        fail(SMAP_ERROR_PARSE, "PLY vertex element lacks x, y or z");
    for (const PlyProperty& property : vertex_element->properties)
        if (property.is_list && property.role != Role::Skip)
            fail(SMAP_ERROR_PARSE, "PLY vertex property '" + property.name + "' is a list");
    if (face_element) {
        bool indices = false;
        for (const PlyProperty& property : face_element->properties) {
            if ((property.role == Role::Indices || property.role == Role::Texcoords) && !property.is_list)
                fail(SMAP_ERROR_PARSE, "PLY face property '" + property.name + "' must be a list");
            indices = indices || property.role == Role::Indices;
        }
        if (!indices && face_element->count > 0) fail(SMAP_ERROR_PARSE, "PLY face element has no vertex_indices list");
    }
    const bool vertex_normals = has[int(Role::NX)] && has[int(Role::NY)] && has[int(Role::NZ)];
    const bool vertex_uv = has[int(Role::U)] && has[int(Role::V)];
    const bool vertex_colors = has[int(Role::Red)] && has[int(Role::Green)] && has[int(Role::Blue)];
    const int color_dimension = has[int(Role::Alpha)] ? 4 : 3;

    Mesh mesh;
    std::vector<float> normals, texcoords, colors;
    std::vector<float> corner_texcoords;  // 2 per triangle corner, when the faces carry texcoord lists
    const bool face_texcoords = face_element && std::any_of(face_element->properties.begin(), face_element->properties.end(),
                                                            [](const PlyProperty& q) { return q.role == Role::Texcoords; });
    PlyBody body(p, end, encoding, line + 1);
    std::vector<double> indices, pairs, skipped;
    for (const PlyElement& element : elements) {
        const bool is_vertex = &element == vertex_element, is_face = &element == face_element;
        // Each element takes at least one byte per property (binary) or two characters (ASCII),
        // so a count the file cannot hold never reserves memory.
        const size_t min_size = std::max<size_t>(1, element.properties.size()) * (body.binary() ? 1 : 2);
        const size_t reservable = std::min(element.count, body.remaining() / min_size + 1);
        if (is_vertex) {
            mesh.positions.reserve(reservable);
            if (vertex_normals) normals.reserve(3 * reservable);
            if (vertex_uv) texcoords.reserve(2 * reservable);
            if (vertex_colors) colors.reserve(size_t(color_dimension) * reservable);
        }
        if (is_face) mesh.faces.reserve(reservable);
        double values[int(Role::Texcoords) + 1] = {};
        PlyType types[int(Role::Texcoords) + 1] = {};
        // An element without properties occupies no bytes: there is nothing to read however many.
        const size_t count = element.properties.empty() ? 0 : element.count;
        for (size_t i = 0; i < count; ++i) {
            indices.clear();
            pairs.clear();
            for (const PlyProperty& property : element.properties) {
                if (!property.is_list) {
                    values[int(property.role)] = body.read(property.type, element, i);
                    types[int(property.role)] = property.type;
                    continue;
                }
                const double count = body.read(property.count_type, element, i);
                if (!(count >= 0))  // negative, or NaN from an ASCII "nan"
                    fail(SMAP_ERROR_PARSE, "PLY " + element.name + " " + std::to_string(i) + ": list '" + property.name +
                                               "' has length " + std::to_string(count));
                // Each value takes at least a byte: a longer list cannot be in the file (and an
                // ASCII count need not fit its declared type, so compare before converting).
                if (count > double(body.remaining())) body.truncated(element, i);
                const size_t n = size_t(count);
                std::vector<double>& target =
                    !is_face ? skipped : property.role == Role::Indices ? indices : property.role == Role::Texcoords ? pairs : skipped;
                target.clear();
                for (size_t k = 0; k < n; ++k) target.push_back(body.read(property.type, element, i));
            }
            if (is_vertex) {
                mesh.positions.emplace_back(values[int(Role::X)], values[int(Role::Y)], values[int(Role::Z)]);
                if (vertex_normals)
                    for (Role r : {Role::NX, Role::NY, Role::NZ}) normals.push_back(float(values[int(r)]));
                if (vertex_uv) {
                    texcoords.push_back(float(values[int(Role::U)]));
                    texcoords.push_back(float(1.0 - values[int(Role::V)]));
                }
                if (vertex_colors)
                    for (int k = 0; k < color_dimension; ++k) {
                        const Role r = Role(int(Role::Red) + k);
                        colors.push_back(float(values[int(r)] / ply_color_scale(types[int(r)])));
                    }
            }
            if (is_face) {
                const size_t n = indices.size();
                if (n < 3)
                    fail(SMAP_ERROR_PARSE, "PLY face " + std::to_string(i) + " has " + std::to_string(n) +
                                               " vertices (at least 3 needed)");
                for (double index : indices)
                    if (index != std::floor(index) || index < INT_MIN || index > INT_MAX)
                        fail(SMAP_ERROR_INDEX_OUT_OF_RANGE,
                             "PLY face " + std::to_string(i) + " has vertex index " + std::to_string(index));
                if (!pairs.empty() && pairs.size() != 2 * n)
                    fail(SMAP_ERROR_PARSE, "PLY face " + std::to_string(i) + " has " + std::to_string(pairs.size()) +
                                               " texcoord values for " + std::to_string(n) + " corners");
                for (size_t k = 1; k + 1 < n; ++k) {
                    const size_t corners[3] = {0, k, k + 1};
                    mesh.faces.push_back({int(indices[0]), int(indices[k]), int(indices[k + 1])});
                    if (face_texcoords)
                        for (size_t c : corners) {
                            corner_texcoords.push_back(pairs.empty() ? 0.0f : float(pairs[2 * c]));
                            corner_texcoords.push_back(pairs.empty() ? 0.0f : float(1.0 - pairs[2 * c + 1]));
                        }
                }
            }
        }
    }

    if (vertex_normals) mesh.vertex_attributes.add(kChannelNormal, 3, 0).values = std::move(normals);
    if (vertex_colors) mesh.vertex_attributes.add(kChannelColor, color_dimension, 0).values = std::move(colors);
    if (face_texcoords) {
        mesh.corner_attributes.add(kChannelUV, 2, 0).values = std::move(corner_texcoords);
    } else if (vertex_uv) {
        Channel& uv = mesh.corner_attributes.add(kChannelUV, 2, 3 * mesh.faces.size());
        const size_t nv = mesh.positions.size();
        for (size_t c = 0; c < 3 * mesh.faces.size(); ++c) {
            const int v = mesh.faces[c / 3][c % 3];
            if (v >= 0 && size_t(v) < nv) std::copy_n(&texcoords[2 * size_t(v)], 2, uv.at(c));
        }
    }
    return mesh;
}

// ---------------------------------------------------------------------------------------------

namespace {

class LittleEndianWriter {
public:
    explicit LittleEndianWriter(std::vector<uint8_t>& out) : out_(out) {}
    template <class T>
    void put(T value) {
        uint8_t bytes[sizeof(T)];
        std::memcpy(bytes, &value, sizeof(T));
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
        std::reverse(bytes, bytes + sizeof(T));
#endif
        out_.insert(out_.end(), bytes, bytes + sizeof(T));
    }

private:
    std::vector<uint8_t>& out_;
};

// True if every corner of each vertex carries bitwise the same values of `channel`; then
// `per_vertex` receives them (zeros for unreferenced vertices).
bool corner_channel_is_per_vertex(const Mesh& mesh, const Channel& channel, std::vector<float>& per_vertex) {
    const size_t d = size_t(channel.dimension);
    per_vertex.assign(mesh.positions.size() * d, 0.0f);
    std::vector<char> seen(mesh.positions.size(), 0);
    for (size_t c = 0; c < 3 * mesh.faces.size(); ++c) {
        const size_t v = size_t(mesh.faces[c / 3][c % 3]);
        if (!seen[v]) {
            seen[v] = 1;
            std::copy_n(channel.at(c), d, &per_vertex[v * d]);
        } else if (std::memcmp(channel.at(c), &per_vertex[v * d], d * sizeof(float)) != 0) {
            return false;
        }
    }
    return true;
}

}  // namespace

std::vector<uint8_t> save_ply(const Mesh& mesh) {
    const Channel* uv = mesh.uvs();
    if (uv && uv->dimension != 2) uv = nullptr;
    std::vector<float> vertex_uv;
    const bool uv_per_vertex = uv && corner_channel_is_per_vertex(mesh, *uv, vertex_uv);

    std::vector<float> normals;
    if (const Channel* n = mesh.vertex_attributes.find(kChannelNormal); n && n->dimension == 3) {
        normals = n->values;
    } else if (const Channel* cn = mesh.corner_attributes.find(kChannelNormal); cn && cn->dimension == 3) {
        // Corner normals that differ at a vertex (creases) have no per-vertex PLY form: dropped.
        if (!corner_channel_is_per_vertex(mesh, *cn, normals)) normals.clear();
    }
    const Channel* colors = mesh.vertex_attributes.find(kChannelColor);
    if (colors && (colors->dimension < 3 || colors->dimension > 4)) colors = nullptr;

    std::string header = "ply\nformat binary_little_endian 1.0\n";
    header += "element vertex " + std::to_string(mesh.positions.size()) + "\n";
    header += "property double x\nproperty double y\nproperty double z\n";
    if (!normals.empty()) header += "property float nx\nproperty float ny\nproperty float nz\n";
    if (uv_per_vertex) header += "property double u\nproperty double v\n";
    if (colors) {
        header += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
        if (colors->dimension == 4) header += "property uchar alpha\n";
    }
    header += "element face " + std::to_string(mesh.faces.size()) + "\n";
    header += "property list uchar int vertex_indices\n";
    if (uv && !uv_per_vertex) header += "property list uchar double texcoord\n";
    header += "end_header\n";

    std::vector<uint8_t> out(header.begin(), header.end());
    out.reserve(out.size() + mesh.positions.size() * 48 + mesh.faces.size() * (uv && !uv_per_vertex ? 62 : 13));
    LittleEndianWriter w(out);
    for (size_t v = 0; v < mesh.positions.size(); ++v) {
        for (int k = 0; k < 3; ++k) w.put(mesh.positions[v][k]);
        if (!normals.empty())
            for (int k = 0; k < 3; ++k) w.put(normals[3 * v + size_t(k)]);
        if (uv_per_vertex) {
            w.put(double(vertex_uv[2 * v]));
            w.put(1.0 - double(vertex_uv[2 * v + 1]));
        }
        if (colors)
            for (int k = 0; k < colors->dimension; ++k) {
                const float c = colors->at(v)[k];
                const double clamped = c > 0.0f ? (c < 1.0f ? double(c) : 1.0) : 0.0;  // NaN -> 0
                w.put(uint8_t(std::lround(clamped * 255.0)));
            }
    }
    for (size_t f = 0; f < mesh.faces.size(); ++f) {
        w.put(uint8_t(3));
        for (int v : mesh.faces[f]) w.put(int32_t(v));
        if (uv && !uv_per_vertex) {
            w.put(uint8_t(6));
            for (size_t c = 3 * f; c < 3 * f + 3; ++c) {
                w.put(double(uv->at(c)[0]));
                w.put(1.0 - double(uv->at(c)[1]));
            }
        }
    }
    return out;
}

}  // namespace smap::io::detail
