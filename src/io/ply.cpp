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

[[noreturn]] void header_fail(int line, const std::string& message) {
    fail(SMAP_ERROR_PARSE, "PLY header line " + std::to_string(line) + ": " + message);
}

std::vector<std::string> header_words(const char* p, const char* eol) {
    const char* e = eol;
    while (e > p && text::is_space(e[-1])) --e;
    std::vector<std::string> words;
    for (const char* q = p; q < e;) {
        while (q < e && text::is_blank(*q)) ++q;
        const char* w = q;
        while (q < e && !text::is_blank(*q)) ++q;
        if (q > w) words.emplace_back(w, q);
    }
    return words;
}

Encoding parse_format(const std::vector<std::string>& words, int line) {
    if (words.size() != 3) header_fail(line, "expected 'format <encoding> 1.0'");
    Encoding encoding = Encoding::Ascii;
    if (words[1] == "ascii")
        encoding = Encoding::Ascii;
    else if (words[1] == "binary_little_endian")
        encoding = Encoding::BinaryLittle;
    else if (words[1] == "binary_big_endian")
        encoding = Encoding::BinaryBig;
    else
        header_fail(line, "unknown encoding '" + words[1] + "'");
    if (words[2] != "1.0" && words[2] != "1")
        fail(SMAP_ERROR_UNSUPPORTED_FORMAT, "PLY version " + words[2] + " is not supported (only 1.0)");
    return encoding;
}

PlyElement parse_element(const std::vector<std::string>& words, int line) {
    if (words.size() != 3) header_fail(line, "expected 'element <name> <count>'");
    const char* q = words[2].c_str();
    long long count;
    if (!text::parse_long(q, q + words[2].size(), count) || count < 0 || count > INT_MAX)
        header_fail(line, "element '" + words[1] + "' has an invalid count '" + words[2] + "'");
    return {words[1], size_t(count), {}};
}

// Gives the property its role in `element`; properties without one are skipped when the body is read.
PlyProperty parse_property(const std::vector<std::string>& words, const PlyElement& element, int line) {
    PlyProperty property;
    if (words.size() == 5 && words[1] == "list") {
        property.is_list = true;
        if (!ply_type_from_name(words[2], property.count_type)) header_fail(line, "unknown type '" + words[2] + "'");
        if (!ply_type_from_name(words[3], property.type)) header_fail(line, "unknown type '" + words[3] + "'");
        if (property.count_type == PlyType::Float32 || property.count_type == PlyType::Float64)
            header_fail(line, "list count type must be an integer type");
        property.name = words[4];
        if (element.name == "face" && (property.name == "vertex_indices" || property.name == "vertex_index"))
            property.role = Role::Indices;
        else if (element.name == "face" && property.name == "texcoord")
            property.role = Role::Texcoords;
    } else if (words.size() == 3) {
        if (!ply_type_from_name(words[1], property.type)) header_fail(line, "unknown type '" + words[1] + "'");
        property.name = words[2];
        if (element.name == "vertex") property.role = vertex_role(property.name);
    } else {
        header_fail(line, "expected 'property <type> <name>' or 'property list <type> <type> <name>'");
    }
    for (const PlyProperty& other : element.properties)
        if (other.role != Role::Skip && other.role == property.role)
            header_fail(line, "element '" + element.name + "' has two properties for '" + property.name + "'");
    return property;
}

struct PlyHeader {
    Encoding encoding = Encoding::Ascii;
    std::vector<PlyElement> elements;
    const char* body = nullptr;  // just after the end_header line
    int lines = 0;               // up to end_header, so that body messages count on from there
};

// One statement per line up to end_header.
PlyHeader parse_header(const char* begin, const char* end) {
    PlyHeader header;
    bool have_format = false;
    bool header_done = false;
    const char* p = begin;
    while (p < end && !header_done) {
        const char* eol = static_cast<const char*>(std::memchr(p, '\n', size_t(end - p)));
        if (!eol) break;  // a header line must end with a newline (the body follows it)
        const int line = ++header.lines;
        const std::vector<std::string> words = header_words(p, eol);
        p = eol + 1;
        if (words.empty()) continue;
        const std::string& keyword = words[0];
        if (line == 1) {
            if (keyword != "ply" || words.size() != 1) header_fail(line, "expected 'ply'");
        } else if (keyword == "format") {
            header.encoding = parse_format(words, line);
            have_format = true;
        } else if (keyword == "comment" || keyword == "obj_info") {
        } else if (keyword == "element") {
            header.elements.push_back(parse_element(words, line));
        } else if (keyword == "property") {
            if (header.elements.empty()) header_fail(line, "property before any element");
            PlyElement& element = header.elements.back();
            element.properties.push_back(parse_property(words, element, line));
        } else if (keyword == "end_header") {
            header_done = true;
        } else {
            header_fail(line, "unknown statement '" + keyword + "'");
        }
    }
    if (!header_done) fail(SMAP_ERROR_TRUNCATED, "PLY header ends without 'end_header'");
    if (!have_format) fail(SMAP_ERROR_PARSE, "PLY header has no 'format' line");
    header.body = p;
    return header;
}

// The elements that make the mesh and which of its attributes the file carries.
struct PlyLayout {
    const PlyElement* vertex = nullptr;
    const PlyElement* face = nullptr;
    bool vertex_normals = false;
    bool vertex_uv = false;
    bool vertex_colors = false;
    int color_dimension = 3;
    bool face_texcoords = false;
};

void check_face_element(const PlyElement& face) {
    bool indices = false;
    for (const PlyProperty& property : face.properties) {
        if ((property.role == Role::Indices || property.role == Role::Texcoords) && !property.is_list)
            fail(SMAP_ERROR_PARSE, "PLY face property '" + property.name + "' must be a list");
        indices = indices || property.role == Role::Indices;
    }
    if (!indices && face.count > 0) fail(SMAP_ERROR_PARSE, "PLY face element has no vertex_indices list");
}

PlyLayout check_layout(const std::vector<PlyElement>& elements) {
    PlyLayout layout;
    // Only the first element of each name counts; later ones are skipped like unknown elements.
    for (const PlyElement& element : elements) {
        if (element.name == "vertex" && !layout.vertex) layout.vertex = &element;
        if (element.name == "face" && !layout.face) layout.face = &element;
    }
    if (!layout.vertex) fail(SMAP_ERROR_PARSE, "PLY has no 'vertex' element");
    bool has[int(Role::Texcoords) + 1] = {};
    for (const PlyProperty& property : layout.vertex->properties) has[int(property.role)] = true;
    if (!has[int(Role::X)] || !has[int(Role::Y)] || !has[int(Role::Z)])
        fail(SMAP_ERROR_PARSE, "PLY vertex element lacks x, y or z");
    for (const PlyProperty& property : layout.vertex->properties)
        if (property.is_list && property.role != Role::Skip)
            fail(SMAP_ERROR_PARSE, "PLY vertex property '" + property.name + "' is a list");
    if (layout.face) check_face_element(*layout.face);
    layout.vertex_normals = has[int(Role::NX)] && has[int(Role::NY)] && has[int(Role::NZ)];
    layout.vertex_uv = has[int(Role::U)] && has[int(Role::V)];
    layout.vertex_colors = has[int(Role::Red)] && has[int(Role::Green)] && has[int(Role::Blue)];
    layout.color_dimension = has[int(Role::Alpha)] ? 4 : 3;
    layout.face_texcoords = layout.face && std::any_of(layout.face->properties.begin(), layout.face->properties.end(),
                                                       [](const PlyProperty& q) { return q.role == Role::Texcoords; });
    return layout;
}

// The scalar properties of one element, by role (colours are scaled by their declared type).
struct PlyScalars {
    double values[int(Role::Texcoords) + 1] = {};
    PlyType types[int(Role::Texcoords) + 1] = {};
};

// Reads the body element by element into a mesh and its attributes.
class PlyMeshReader {
public:
    PlyMeshReader(const PlyHeader& header, const char* end, const PlyLayout& layout)
        : body_(header.body, end, header.encoding, header.lines + 1), layout_(layout) {}

    Mesh read(const std::vector<PlyElement>& elements) {
        for (const PlyElement& element : elements) read_element(element);
        return finish();
    }

private:
    void reserve(const PlyElement& element);
    void read_element(const PlyElement& element);
    void read_properties(const PlyElement& element, size_t i, PlyScalars& scalars);
    void read_list(const PlyProperty& property, const PlyElement& element, size_t i, std::vector<double>& target);
    void add_vertex(const PlyScalars& scalars);
    void check_face(size_t i) const;
    void add_face(size_t i);
    Mesh finish();

    PlyBody body_;
    const PlyLayout& layout_;
    Mesh mesh_;
    std::vector<float> normals_, texcoords_, colors_;
    std::vector<float> corner_texcoords_;            // 2 per triangle corner, when the faces carry texcoord lists
    std::vector<double> indices_, pairs_, skipped_;  // the lists of the current element
};

void PlyMeshReader::reserve(const PlyElement& element) {
    // Each element takes at least one byte per property (binary) or two characters (ASCII),
    // so a count the file cannot hold never reserves memory.
    const size_t min_size = std::max<size_t>(1, element.properties.size()) * (body_.binary() ? 1 : 2);
    const size_t reservable = std::min(element.count, body_.remaining() / min_size + 1);
    if (&element == layout_.vertex) {
        mesh_.positions.reserve(reservable);
        if (layout_.vertex_normals) normals_.reserve(3 * reservable);
        if (layout_.vertex_uv) texcoords_.reserve(2 * reservable);
        if (layout_.vertex_colors) colors_.reserve(size_t(layout_.color_dimension) * reservable);
    }
    if (&element == layout_.face) mesh_.faces.reserve(reservable);
}

void PlyMeshReader::read_element(const PlyElement& element) {
    reserve(element);
    PlyScalars scalars;
    // An element without properties occupies no bytes: there is nothing to read however many.
    const size_t count = element.properties.empty() ? 0 : element.count;
    for (size_t i = 0; i < count; ++i) {
        read_properties(element, i, scalars);
        if (&element == layout_.vertex) add_vertex(scalars);
        if (&element == layout_.face) add_face(i);
    }
}

void PlyMeshReader::read_properties(const PlyElement& element, size_t i, PlyScalars& scalars) {
    indices_.clear();
    pairs_.clear();
    const bool is_face = &element == layout_.face;
    for (const PlyProperty& property : element.properties) {
        if (!property.is_list) {
            scalars.values[int(property.role)] = body_.read(property.type, element, i);
            scalars.types[int(property.role)] = property.type;
            continue;
        }
        std::vector<double>& target = !is_face                           ? skipped_
                                      : property.role == Role::Indices   ? indices_
                                      : property.role == Role::Texcoords ? pairs_
                                                                         : skipped_;
        read_list(property, element, i, target);
    }
}

void PlyMeshReader::read_list(const PlyProperty& property, const PlyElement& element, size_t i,
                              std::vector<double>& target) {
    const double count = body_.read(property.count_type, element, i);
    if (!(count >= 0))  // negative, or NaN from an ASCII "nan"
        fail(SMAP_ERROR_PARSE, "PLY " + element.name + " " + std::to_string(i) + ": list '" + property.name +
                                   "' has length " + std::to_string(count));
    // Each value takes at least a byte: a longer list cannot be in the file (and an
    // ASCII count need not fit its declared type, so compare before converting).
    if (count > double(body_.remaining())) body_.truncated(element, i);
    const size_t n = size_t(count);
    target.clear();
    for (size_t k = 0; k < n; ++k) target.push_back(body_.read(property.type, element, i));
}

void PlyMeshReader::add_vertex(const PlyScalars& scalars) {
    const double* values = scalars.values;
    mesh_.positions.emplace_back(values[int(Role::X)], values[int(Role::Y)], values[int(Role::Z)]);
    if (layout_.vertex_normals)
        for (Role r : {Role::NX, Role::NY, Role::NZ}) normals_.push_back(float(values[int(r)]));
    if (layout_.vertex_uv) {
        texcoords_.push_back(float(values[int(Role::U)]));
        texcoords_.push_back(float(1.0 - values[int(Role::V)]));
    }
    if (layout_.vertex_colors)
        for (int k = 0; k < layout_.color_dimension; ++k) {
            const Role r = Role(int(Role::Red) + k);
            colors_.push_back(float(values[int(r)] / ply_color_scale(scalars.types[int(r)])));
        }
}

void PlyMeshReader::check_face(size_t i) const {
    const size_t n = indices_.size();
    if (n < 3)
        fail(SMAP_ERROR_PARSE,
             "PLY face " + std::to_string(i) + " has " + std::to_string(n) + " vertices (at least 3 needed)");
    for (double index : indices_)
        if (index != std::floor(index) || index < INT_MIN || index > INT_MAX)
            fail(SMAP_ERROR_INDEX_OUT_OF_RANGE,
                 "PLY face " + std::to_string(i) + " has vertex index " + std::to_string(index));
    if (!pairs_.empty() && pairs_.size() != 2 * n)
        fail(SMAP_ERROR_PARSE, "PLY face " + std::to_string(i) + " has " + std::to_string(pairs_.size()) +
                                   " texcoord values for " + std::to_string(n) + " corners");
}

void PlyMeshReader::add_face(size_t i) {
    check_face(i);
    const size_t n = indices_.size();
    for (size_t k = 1; k + 1 < n; ++k) {
        const size_t corners[3] = {0, k, k + 1};
        mesh_.faces.push_back({int(indices_[0]), int(indices_[k]), int(indices_[k + 1])});
        if (layout_.face_texcoords)
            for (size_t c : corners) {
                corner_texcoords_.push_back(pairs_.empty() ? 0.0f : float(pairs_[2 * c]));
                corner_texcoords_.push_back(pairs_.empty() ? 0.0f : float(1.0 - pairs_[2 * c + 1]));
            }
    }
}

Mesh PlyMeshReader::finish() {
    if (layout_.vertex_normals) mesh_.vertex_attributes.add(kChannelNormal, 3, 0).values = std::move(normals_);
    if (layout_.vertex_colors)
        mesh_.vertex_attributes.add(kChannelColor, layout_.color_dimension, 0).values = std::move(colors_);
    if (layout_.face_texcoords)
        mesh_.corner_attributes.add(kChannelUV, 2, 0).values = std::move(corner_texcoords_);
    else if (layout_.vertex_uv)
        add_vertex_uv_as_corners(mesh_, texcoords_);
    return std::move(mesh_);
}

}  // namespace

Mesh load_ply(const uint8_t* data, size_t size) {
    const char* begin = reinterpret_cast<const char*>(data);
    const char* end = begin + size;
    if (size == 0) fail(SMAP_ERROR_EMPTY_MESH, "PLY file is empty");
    if (size < 3 || std::memcmp(begin, "ply", 3) != 0)
        fail(SMAP_ERROR_PARSE, "not a PLY file (it does not start with 'ply')");
    const PlyHeader header = parse_header(begin, end);
    const PlyLayout layout = check_layout(header.elements);
    return PlyMeshReader(header, end, layout).read(header.elements);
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
