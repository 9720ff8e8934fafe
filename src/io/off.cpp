// Geomview OFF, ASCII: the header keyword [ST][C][N]OFF, counts, one vertex per line
// (x y z, then normal, colour and texture coordinates as the prefixes announce), then faces as
// "n i1 ... in" with an optional face colour, which is ignored. '#' starts a comment. Polygons
// are triangulated as fans from their first corner. Colours written as integers above 1 are
// read as 0-255 and scaled to [0, 1]. 4OFF, nOFF and binary OFF are not supported.
#include "core/error.h"
#include "io/formats.h"
#include "io/text.h"

#include <algorithm>
#include <climits>

namespace smap::io::detail {

namespace {

[[noreturn]] void off_fail(smap_status status, int line, const std::string& message) {
    fail(status, "OFF line " + std::to_string(line) + ": " + message);
}

class OffReader {
public:
    OffReader(const uint8_t* data, size_t size)
        : in_(reinterpret_cast<const char*>(data), reinterpret_cast<const char*>(data) + size) {}

    Mesh read() {
        read_keyword();
        read_counts();
        read_vertices();
        read_faces();
        return finish();
    }

private:
    void read_keyword();
    void read_keyword_prefix(const std::string& keyword, size_t length);
    void read_counts();
    void read_vertices();
    Vec3 read_position(size_t v);
    int read_vertex_extras(size_t v, double* extra);
    void add_vertex_attributes(size_t v, const double* extra, int extras);
    int add_vertex_color(size_t v, const double* color, int available);
    void read_faces();
    void read_polygon(size_t f);
    Mesh finish();

    text::TokenReader in_;
    bool has_texcoords_ = false, has_colors_ = false, has_normals_ = false;
    size_t vertex_count_ = 0, face_count_ = 0;
    Mesh mesh_;
    std::vector<float> normals_, colors_, texcoords_;
    int color_dimension_ = 0;  // of the first vertex, which every other one follows
    std::vector<int> polygon_;
};

void OffReader::read_keyword() {
    if (!in_.next()) fail(SMAP_ERROR_EMPTY_MESH, "OFF file is empty");
    const char* keyword_start = in_.position();
    const std::string keyword = in_.word();
    // "OFF8 12 0" style: counts glued to the keyword are not legal; "OFF" may be followed by
    // the counts on the same line, which the token reader handles.
    const size_t off = keyword.rfind("OFF");
    if (off == std::string::npos || off + 3 != keyword.size())
        off_fail(SMAP_ERROR_PARSE, in_.line(),
                 "expected the OFF header keyword, found " + text::token_for_message(keyword_start, in_.end()));
    read_keyword_prefix(keyword, off);
    if (in_.next_on_line() && in_.word() == "BINARY")
        fail(SMAP_ERROR_UNSUPPORTED_FORMAT, "binary OFF is not supported");
    // Rewind to just after the keyword; the token reader continues from there.
    in_ = text::TokenReader(keyword_start + keyword.size(), in_.end(), in_.line());
}

// The letters before "OFF" announce what each vertex line carries besides its position.
void OffReader::read_keyword_prefix(const std::string& keyword, size_t length) {
    const std::string prefix = keyword.substr(0, length);
    for (size_t i = 0; i < prefix.size(); ++i) {
        if (prefix.compare(i, 2, "ST") == 0) {
            has_texcoords_ = true;
            ++i;
        } else if (prefix[i] == 'C') {
            has_colors_ = true;
        } else if (prefix[i] == 'N') {
            has_normals_ = true;
        } else if (prefix[i] == '4' || prefix[i] == 'n') {
            fail(SMAP_ERROR_UNSUPPORTED_FORMAT, "OFF variant '" + keyword + "' (4D or n-dimensional vertices) is not supported");
        } else {
            off_fail(SMAP_ERROR_PARSE, in_.line(), "unknown OFF header keyword '" + keyword + "'");
        }
    }
}

void OffReader::read_counts() {
    long long counts[3] = {0, 0, 0};
    const char* count_names[3] = {"the vertex count", "the face count", "the edge count"};
    for (int k = 0; k < 2; ++k) {
        if (!in_.next()) fail(SMAP_ERROR_TRUNCATED, std::string("OFF ends before ") + count_names[k]);
        if (!in_.read_long(counts[k]) || counts[k] < 0 || counts[k] > INT_MAX)
            off_fail(SMAP_ERROR_PARSE, in_.line(),
                     std::string("expected ") + count_names[k] + ", found " + in_.token());
    }
    if (in_.next_on_line() && !in_.read_long(counts[2]))
        off_fail(SMAP_ERROR_PARSE, in_.line(), "expected the edge count, found " + in_.token());
    in_.skip_line();
    vertex_count_ = size_t(counts[0]);
    face_count_ = size_t(counts[1]);
}

void OffReader::read_vertices() {
    // Reserve no more than the remaining bytes could hold, so a lying header cannot exhaust memory.
    const size_t remaining = size_t(in_.end() - in_.position());
    mesh_.positions.reserve(std::min(vertex_count_, remaining / 6 + 1));
    for (size_t v = 0; v < vertex_count_; ++v) {
        mesh_.positions.push_back(read_position(v));
        double extra[9];
        const int extras = read_vertex_extras(v, extra);
        add_vertex_attributes(v, extra, extras);
        in_.skip_line();
    }
}

Vec3 OffReader::read_position(size_t v) {
    Vec3 p;
    for (int k = 0; k < 3; ++k) {
        if (!in_.next())
            fail(SMAP_ERROR_TRUNCATED,
                 "OFF ends after " + std::to_string(v) + " of " + std::to_string(vertex_count_) + " vertices");
        if (!in_.read_double(p[k]))
            off_fail(SMAP_ERROR_PARSE, in_.line(),
                     "vertex " + std::to_string(v) + ": expected a coordinate, found " + in_.token());
    }
    return p;
}

// The numbers after the position on the vertex line, at most 9 (normal, RGBA colour, uv).
int OffReader::read_vertex_extras(size_t v, double* extra) {
    int extras = 0;
    while (extras < 9 && in_.next_on_line()) {
        if (!in_.read_double(extra[extras]))
            off_fail(SMAP_ERROR_PARSE, in_.line(),
                     "vertex " + std::to_string(v) + ": expected a number, found " + in_.token());
        ++extras;
    }
    return extras;
}

void OffReader::add_vertex_attributes(size_t v, const double* extra, int extras) {
    int used = 0;
    auto need = [&](int n, const char* what) {
        if (extras - used < n)
            off_fail(SMAP_ERROR_PARSE, in_.line(), "vertex " + std::to_string(v) + " lacks its " + what);
    };
    if (has_normals_) {
        need(3, "normal");
        for (int k = 0; k < 3; ++k) normals_.push_back(float(extra[used++]));
    }
    // The colour takes what the texture coordinates leave: RGB or RGBA.
    if (has_colors_) used += add_vertex_color(v, extra + used, extras - used - (has_texcoords_ ? 2 : 0));
    if (has_texcoords_) {
        need(2, "texture coordinates");
        texcoords_.push_back(float(extra[used]));
        texcoords_.push_back(float(1.0 - extra[used + 1]));
    }
}

// Returns how many of the `available` values the colour took.
int OffReader::add_vertex_color(size_t v, const double* color, int available) {
    if (available < 3) off_fail(SMAP_ERROR_PARSE, in_.line(), "vertex " + std::to_string(v) + " lacks its colour");
    const int n = std::min(available, 4);
    if (color_dimension_ == 0) color_dimension_ = n;
    const bool bytes = std::any_of(color, color + n, [](double c) { return c > 1.0; });
    for (int k = 0; k < color_dimension_; ++k)
        colors_.push_back(k < n ? float(bytes ? color[k] / 255.0 : color[k]) : 1.0f);
    return n;
}

void OffReader::read_faces() {
    mesh_.faces.reserve(std::min(face_count_, size_t(in_.end() - in_.position()) / 6 + 1));
    for (size_t f = 0; f < face_count_; ++f) {
        read_polygon(f);
        for (size_t k = 1; k + 1 < polygon_.size(); ++k)
            mesh_.faces.push_back({polygon_[0], polygon_[k], polygon_[k + 1]});
        in_.skip_line();  // an optional face colour
    }
}

void OffReader::read_polygon(size_t f) {
    long long n;
    if (!in_.next())
        fail(SMAP_ERROR_TRUNCATED,
             "OFF ends after " + std::to_string(f) + " of " + std::to_string(face_count_) + " faces");
    if (!in_.read_long(n))
        off_fail(SMAP_ERROR_PARSE, in_.line(),
                 "face " + std::to_string(f) + ": expected a vertex count, found " + in_.token());
    if (n < 3 || n > 1000000)
        off_fail(SMAP_ERROR_PARSE, in_.line(),
                 "face " + std::to_string(f) + " has " + std::to_string(n) + " vertices (at least 3 needed)");
    polygon_.clear();
    for (long long k = 0; k < n; ++k) {
        long long index;
        if (!in_.next())
            fail(SMAP_ERROR_TRUNCATED,
                 "OFF ends inside face " + std::to_string(f) + " of " + std::to_string(face_count_));
        if (!in_.read_long(index))
            off_fail(SMAP_ERROR_PARSE, in_.line(),
                     "face " + std::to_string(f) + ": expected a vertex index, found " + in_.token());
        if (index < INT_MIN || index > INT_MAX)
            off_fail(SMAP_ERROR_INDEX_OUT_OF_RANGE, in_.line(),
                     "face " + std::to_string(f) + " has vertex index " + std::to_string(index));
        polygon_.push_back(int(index));
    }
}

Mesh OffReader::finish() {
    if (has_normals_) mesh_.vertex_attributes.add(kChannelNormal, 3, 0).values = std::move(normals_);
    if (has_colors_) mesh_.vertex_attributes.add(kChannelColor, color_dimension_, 0).values = std::move(colors_);
    if (has_texcoords_) add_vertex_uv_as_corners(mesh_, texcoords_);
    return std::move(mesh_);
}

}  // namespace

Mesh load_off(const uint8_t* data, size_t size) { return OffReader(data, size).read(); }

std::vector<uint8_t> save_off(const Mesh& mesh) {
    const Channel* colors = mesh.vertex_attributes.find(kChannelColor);
    if (colors && colors->dimension < 3) colors = nullptr;
    std::string out;
    out.reserve(64 * mesh.positions.size() + 24 * mesh.faces.size());
    out += colors ? "COFF\n" : "OFF\n";
    out += std::to_string(mesh.positions.size()) + " " + std::to_string(mesh.faces.size()) + " 0\n";
    for (size_t v = 0; v < mesh.positions.size(); ++v) {
        for (int k = 0; k < 3; ++k) {
            if (k) out += ' ';
            text::append_double(out, mesh.positions[v][k]);
        }
        if (colors)
            for (int k = 0; k < std::min(colors->dimension, 4); ++k) {
                out += ' ';
                text::append_float(out, colors->at(v)[k]);
            }
        out += '\n';
    }
    for (const Face& f : mesh.faces) {
        out += "3 ";
        out += std::to_string(f[0]);
        out += ' ';
        out += std::to_string(f[1]);
        out += ' ';
        out += std::to_string(f[2]);
        out += '\n';
    }
    return std::vector<uint8_t>(out.begin(), out.end());
}

}  // namespace smap::io::detail
