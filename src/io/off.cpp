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

}  // namespace

Mesh load_off(const uint8_t* data, size_t size) {
    const char* begin = reinterpret_cast<const char*>(data);
    text::TokenReader in(begin, begin + size);
    if (!in.next()) fail(SMAP_ERROR_EMPTY_MESH, "OFF file is empty");
    const char* keyword_start = in.position();
    std::string keyword = in.word();
    // "OFF8 12 0" style: counts glued to the keyword are not legal; "OFF" may be followed by
    // the counts on the same line, which the token reader handles.
    const size_t off = keyword.rfind("OFF");
    if (off == std::string::npos || off + 3 != keyword.size())
        off_fail(SMAP_ERROR_PARSE, in.line(), "expected the OFF header keyword, found " +
                                                  text::token_for_message(keyword_start, in.end()));
    const std::string prefix = keyword.substr(0, off);
    bool has_texcoords = false, has_colors = false, has_normals = false;
    for (size_t i = 0; i < prefix.size(); ++i) {
        if (prefix.compare(i, 2, "ST") == 0) {
            has_texcoords = true;
            ++i;
        } else if (prefix[i] == 'C') {
            has_colors = true;
        } else if (prefix[i] == 'N') {
            has_normals = true;
        } else if (prefix[i] == '4' || prefix[i] == 'n') {
            fail(SMAP_ERROR_UNSUPPORTED_FORMAT, "OFF variant '" + keyword + "' (4D or n-dimensional vertices) is not supported");
        } else {
            off_fail(SMAP_ERROR_PARSE, in.line(), "unknown OFF header keyword '" + keyword + "'");
        }
    }
    if (in.next_on_line() && in.word() == "BINARY")
        fail(SMAP_ERROR_UNSUPPORTED_FORMAT, "binary OFF is not supported");
    // Rewind to just after the keyword; the token reader continues from there.
    in = text::TokenReader(keyword_start + keyword.size(), in.end(), in.line());

    long long counts[3] = {0, 0, 0};
    const char* count_names[3] = {"the vertex count", "the face count", "the edge count"};
    for (int k = 0; k < 2; ++k) {
        if (!in.next()) fail(SMAP_ERROR_TRUNCATED, std::string("OFF ends before ") + count_names[k]);
        if (!in.read_long(counts[k]) || counts[k] < 0 || counts[k] > INT_MAX)
            off_fail(SMAP_ERROR_PARSE, in.line(), std::string("expected ") + count_names[k] + ", found " + in.token());
    }
    if (in.next_on_line() && !in.read_long(counts[2]))
        off_fail(SMAP_ERROR_PARSE, in.line(), "expected the edge count, found " + in.token());
    in.skip_line();
    const size_t vertex_count = size_t(counts[0]), face_count = size_t(counts[1]);

    Mesh mesh;
    // Reserve no more than the remaining bytes could hold, so a lying header cannot exhaust memory.
    const size_t remaining = size_t(in.end() - in.position());
    mesh.positions.reserve(std::min(vertex_count, remaining / 6 + 1));
    std::vector<float> normals, colors, texcoords;
    int color_dimension = 0;
    for (size_t v = 0; v < vertex_count; ++v) {
        Vec3 p;
        for (int k = 0; k < 3; ++k) {
            if (!in.next())
                fail(SMAP_ERROR_TRUNCATED, "OFF ends after " + std::to_string(v) + " of " + std::to_string(vertex_count) +
                                               " vertices");
            if (!in.read_double(p[k]))
                off_fail(SMAP_ERROR_PARSE, in.line(), "vertex " + std::to_string(v) + ": expected a coordinate, found " +
                                                          in.token());
        }
        mesh.positions.push_back(p);
        // The rest of the vertex line.
        double extra[9];
        int extras = 0;
        while (extras < 9 && in.next_on_line()) {
            if (!in.read_double(extra[extras]))
                off_fail(SMAP_ERROR_PARSE, in.line(), "vertex " + std::to_string(v) + ": expected a number, found " + in.token());
            ++extras;
        }
        int used = 0;
        auto need = [&](int n, const char* what) {
            if (extras - used < n)
                off_fail(SMAP_ERROR_PARSE, in.line(), "vertex " + std::to_string(v) + " lacks its " + what);
        };
        if (has_normals) {
            need(3, "normal");
            for (int k = 0; k < 3; ++k) normals.push_back(float(extra[used++]));
        }
        if (has_colors) {
            const int available = extras - used - (has_texcoords ? 2 : 0);
            if (available < 3) off_fail(SMAP_ERROR_PARSE, in.line(), "vertex " + std::to_string(v) + " lacks its colour");
            const int n = std::min(available, 4);
            if (color_dimension == 0) color_dimension = n;
            const bool bytes = std::any_of(extra + used, extra + used + n, [](double c) { return c > 1.0; });
            for (int k = 0; k < color_dimension; ++k)
                colors.push_back(k < n ? float(bytes ? extra[used + k] / 255.0 : extra[used + k]) : 1.0f);
            used += n;
        }
        if (has_texcoords) {
            need(2, "texture coordinates");
            texcoords.push_back(float(extra[used]));
            texcoords.push_back(float(1.0 - extra[used + 1]));
        }
        in.skip_line();
    }

    mesh.faces.reserve(std::min(face_count, size_t(in.end() - in.position()) / 6 + 1));
    std::vector<int> polygon;
    for (size_t f = 0; f < face_count; ++f) {
        long long n;
        if (!in.next())
            fail(SMAP_ERROR_TRUNCATED, "OFF ends after " + std::to_string(f) + " of " + std::to_string(face_count) + " faces");
        if (!in.read_long(n))
            off_fail(SMAP_ERROR_PARSE, in.line(), "face " + std::to_string(f) + ": expected a vertex count, found " + in.token());
        if (n < 3 || n > 1000000)
            off_fail(SMAP_ERROR_PARSE, in.line(), "face " + std::to_string(f) + " has " + std::to_string(n) +
                                                      " vertices (at least 3 needed)");
        polygon.clear();
        for (long long k = 0; k < n; ++k) {
            long long index;
            if (!in.next())
                fail(SMAP_ERROR_TRUNCATED, "OFF ends inside face " + std::to_string(f) + " of " + std::to_string(face_count));
            if (!in.read_long(index))
                off_fail(SMAP_ERROR_PARSE, in.line(), "face " + std::to_string(f) + ": expected a vertex index, found " +
                                                          in.token());
            if (index < INT_MIN || index > INT_MAX)
                off_fail(SMAP_ERROR_INDEX_OUT_OF_RANGE, in.line(),
                         "face " + std::to_string(f) + " has vertex index " + std::to_string(index));
            polygon.push_back(int(index));
        }
        for (size_t k = 1; k + 1 < polygon.size(); ++k) mesh.faces.push_back({polygon[0], polygon[k], polygon[k + 1]});
        in.skip_line();  // an optional face colour
    }

    if (has_normals) mesh.vertex_attributes.add(kChannelNormal, 3, 0).values = std::move(normals);
    if (has_colors) mesh.vertex_attributes.add(kChannelColor, color_dimension, 0).values = std::move(colors);
    if (has_texcoords) {
        Channel& uv = mesh.corner_attributes.add(kChannelUV, 2, 3 * mesh.faces.size());
        for (size_t c = 0; c < 3 * mesh.faces.size(); ++c) {
            const int v = mesh.faces[c / 3][c % 3];
            if (v >= 0 && size_t(v) < vertex_count) std::copy_n(&texcoords[2 * size_t(v)], 2, uv.at(c));
        }
    }
    return mesh;
}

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
