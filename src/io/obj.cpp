// Wavefront OBJ: a hand-written single-pass parser over the file's bytes, and the writer.
//
// Read: v (with optional r g b colours), vt, vn, f with any number of corners in the forms v,
// v/vt, v//vn and v/vt/vn, positive and negative (relative) indices, o and g (merged, or one
// selected by LoadOptions::object), usemtl and mtllib (the first used material with a map_Kd
// gives the texture, read relative to the .mtl file, only when loading from a path; a library
// or texture file that cannot be read is a warning in the LoadReport, not an error), comments,
// CRLF and backslash line continuations. Other statements (s, l, p, curves) are skipped.
// Polygons are triangulated as fans from their first corner, which is exact for convex (and
// star-shaped from that corner) polygons, the ones OBJ exporters write.
//
// OBJ puts the texture origin at the bottom-left of the image; smap's kChannelUV follows
// glTF (origin top-left), so v is flipped on the way in and out (in double precision, which
// keeps the flip exact for float texture coordinates). Parameterizations are written from
// their doubles instead (io::save_mesh_with_parameters): vt u v as computed, unflipped.
#include "core/error.h"
#include "io/formats.h"
#include "io/text.h"

#include <climits>
#include <cstdio>
#include <cstring>
#include <string_view>
#include <unordered_map>

namespace smap::io::detail {

namespace {

using text::is_blank;
using text::is_space;

[[noreturn]] void obj_fail(smap_status status, int line, const std::string& message) {
    fail(status, "OBJ line " + std::to_string(line) + ": " + message);
}

class ObjParser {
public:
    ObjParser(const uint8_t* data, size_t size, const LoadOptions& options)
        : p_(reinterpret_cast<const char*>(data)), end_(p_ + size), options_(options) {}

    Mesh parse(const FileContext& context, LoadReport* report);

private:
    // Skips blanks inside a statement, following "\" line continuations.
    void skip_blanks() {
        for (;;) {
            while (p_ != end_ && is_blank(*p_)) ++p_;
            if (p_ != end_ && *p_ == '\\') {
                const char* q = p_ + 1;
                while (q != end_ && *q == '\r') ++q;
                if (q != end_ && *q == '\n') {
                    p_ = q + 1;
                    ++line_;
                    continue;
                }
            }
            return;
        }
    }
    bool at_statement_end() {
        skip_blanks();
        return p_ == end_ || *p_ == '\n' || *p_ == '#';
    }
    void skip_line() {
        while (p_ != end_ && *p_ != '\n') ++p_;
    }
    // The rest of the statement, trimmed (names, file names).
    std::string rest_of_line() {
        skip_blanks();
        const char* begin = p_;
        skip_line();
        const char* last = p_;
        while (last != begin && is_space(last[-1])) --last;
        return std::string(begin, last);
    }
    double number(const char* what) {
        skip_blanks();
        double value;
        if (!text::parse_double(p_, end_, value))
            obj_fail(SMAP_ERROR_PARSE, line_, std::string("expected ") + what + ", found " +
                                                  text::token_for_message(p_, end_));
        return value;
    }
    bool optional_number(double& value) {
        if (at_statement_end()) return false;
        if (!text::parse_double(p_, end_, value))
            obj_fail(SMAP_ERROR_PARSE, line_, "expected a number, found " + text::token_for_message(p_, end_));
        return true;
    }
    // Resolves a 1-based or negative (relative) OBJ index against `count` elements so far.
    int resolve(long long index, size_t count, const char* kind) {
        if (index > 0) {
            if (index > INT_MAX) obj_fail(SMAP_ERROR_INDEX_OUT_OF_RANGE, line_, std::string(kind) + " index " + std::to_string(index) + " is too large");
            return int(index - 1);
        }
        if (index == 0) obj_fail(SMAP_ERROR_INDEX_OUT_OF_RANGE, line_, std::string(kind) + " index 0 (OBJ indices start at 1)");
        if (-index > (long long)count)
            obj_fail(SMAP_ERROR_INDEX_OUT_OF_RANGE, line_, std::string(kind) + " index " + std::to_string(index) +
                                                               " reaches before the first of the " + std::to_string(count) +
                                                               " defined so far");
        return int((long long)count + index);
    }
    long long index_token(const char* kind) {
        long long value;
        if (!text::parse_long(p_, end_, value))
            obj_fail(SMAP_ERROR_PARSE, line_, std::string("expected a ") + kind + " index, found " +
                                                  text::token_for_message(p_, end_));
        return value;
    }

    void parse_statements();
    void parse_statement(std::string_view word);
    void parse_vertex();
    void parse_texcoord();
    void parse_face();
    void parse_group(bool is_object);
    // After the last statement: what only the whole file can tell.
    void check_object_found() const;
    void check_vertex_references() const;
    void take_all_vertices(Mesh& mesh);
    void take_used_vertices(Mesh& mesh);
    void add_corner_channels(Mesh& mesh) const;
    bool selected() const { return options_.object.empty() || object_selected_ || group_selected_; }
    // Unreadable material libraries and texture files become warnings in `report`.
    std::shared_ptr<const Image> texture_from_materials(const FileContext& context, LoadReport* report);

    const char* p_;
    const char* end_;
    const LoadOptions& options_;
    int line_ = 1;

    std::vector<Vec3> positions_;
    std::vector<float> colors_;     // 3 per vertex once any vertex has a colour
    std::vector<float> texcoords_;  // 2 per vt, already flipped to smap's convention
    std::vector<float> normals_;    // 3 per vn
    std::vector<Face> faces_;
    std::vector<int> corner_texcoord_;  // per corner, -1 if none; from the first face with a vt on
    std::vector<int> corner_normal_;
    bool has_texcoords_ = false, has_normals_ = false;

    struct Corner {
        int v, vt, vn;
    };
    std::vector<Corner> polygon_;

    // Objects and groups.
    bool object_selected_ = false;
    bool group_selected_ = false;
    bool name_seen_ = false;
    std::string first_object_name_;
    std::vector<std::string> names_;  // for the "no such object" message

    // Materials: libraries (with their line) and the used material names in order of first use.
    std::vector<std::pair<std::string, int>> material_libraries_;
    std::vector<std::string> used_materials_;
    std::string current_material_;
    bool material_pending_ = false;

    // Vertex indices beyond the vertices defined so far are forward references, checked at the end.
    long long max_vertex_index_ = -1;
    int max_vertex_index_line_ = 0;
};

void ObjParser::parse_vertex() {
    Vec3 p;
    p.x() = number("an x coordinate");
    p.y() = number("a y coordinate");
    p.z() = number("a z coordinate");
    double extra[4];
    int extras = 0;
    double value;
    while (extras < 4 && optional_number(value)) extra[extras++] = value;
    // "v x y z r g b" is the common colour extension; a lone fourth value is the weight w.
    if (extras >= 3) {
        if (colors_.empty()) colors_.assign(3 * positions_.size(), 0.0f);
        for (int k = 0; k < 3; ++k) colors_.push_back(float(extra[k]));
    } else if (!colors_.empty()) {
        colors_.insert(colors_.end(), 3, 0.0f);
    }
    positions_.push_back(p);
}

void ObjParser::parse_face() {
    polygon_.clear();
    while (!at_statement_end()) {
        Corner c{0, -1, -1};
        const long long v = index_token("vertex");
        c.v = resolve(v, positions_.size(), "vertex");
        if (v > 0 && v > max_vertex_index_) {
            max_vertex_index_ = v;
            max_vertex_index_line_ = line_;
        }
        if (p_ != end_ && *p_ == '/') {
            ++p_;
            if (p_ != end_ && *p_ != '/') {
                c.vt = resolve(index_token("texture coordinate"), texcoords_.size() / 2, "texture coordinate");
                if (size_t(c.vt) >= texcoords_.size() / 2)
                    obj_fail(SMAP_ERROR_INDEX_OUT_OF_RANGE, line_, "texture coordinate index " + std::to_string(c.vt + 1) +
                                                                        " but only " + std::to_string(texcoords_.size() / 2) +
                                                                        " are defined before it");
            }
            if (p_ != end_ && *p_ == '/') {
                ++p_;
                c.vn = resolve(index_token("normal"), normals_.size() / 3, "normal");
                if (size_t(c.vn) >= normals_.size() / 3)
                    obj_fail(SMAP_ERROR_INDEX_OUT_OF_RANGE, line_, "normal index " + std::to_string(c.vn + 1) + " but only " +
                                                                        std::to_string(normals_.size() / 3) +
                                                                        " are defined before it");
            }
        }
        if (p_ != end_ && !is_space(*p_) && *p_ != '#')
            obj_fail(SMAP_ERROR_PARSE, line_, "malformed face corner near " + text::token_for_message(p_, end_));
        polygon_.push_back(c);
    }
    if (polygon_.size() < 3)
        obj_fail(SMAP_ERROR_PARSE, line_, "face has " + std::to_string(polygon_.size()) + " corners (at least 3 needed)");
    if (!selected()) return;
    if (material_pending_) {
        material_pending_ = false;
        bool known = false;
        for (const auto& m : used_materials_) known = known || m == current_material_;
        if (!known) used_materials_.push_back(current_material_);
    }
    bool any_texcoord = false, any_normal = false;
    for (const Corner& c : polygon_) {
        any_texcoord = any_texcoord || c.vt >= 0;
        any_normal = any_normal || c.vn >= 0;
    }
    if (any_texcoord && !has_texcoords_) {
        has_texcoords_ = true;
        corner_texcoord_.assign(3 * faces_.size(), -1);
    }
    if (any_normal && !has_normals_) {
        has_normals_ = true;
        corner_normal_.assign(3 * faces_.size(), -1);
    }
    for (size_t k = 1; k + 1 < polygon_.size(); ++k) {
        const Corner* corners[3] = {&polygon_[0], &polygon_[k], &polygon_[k + 1]};
        faces_.push_back({corners[0]->v, corners[1]->v, corners[2]->v});
        if (has_texcoords_)
            for (const Corner* c : corners) corner_texcoord_.push_back(c->vt);
        if (has_normals_)
            for (const Corner* c : corners) corner_normal_.push_back(c->vn);
    }
}

void ObjParser::parse_group(bool is_object) {
    const std::string rest = rest_of_line();
    if (is_object) {
        if (first_object_name_.empty()) first_object_name_ = rest;
        object_selected_ = rest == options_.object;
        group_selected_ = false;
        if (!rest.empty()) names_.push_back(rest);
        name_seen_ = name_seen_ || object_selected_;
        return;
    }
    // "g a b" puts the following faces in groups a and b.
    group_selected_ = false;
    size_t i = 0;
    while (i < rest.size()) {
        while (i < rest.size() && is_space(rest[i])) ++i;
        size_t j = i;
        while (j < rest.size() && !is_space(rest[j])) ++j;
        if (j > i) {
            const std::string name = rest.substr(i, j - i);
            names_.push_back(name);
            if (name == options_.object) group_selected_ = true;
        }
        i = j;
    }
    name_seen_ = name_seen_ || group_selected_;
}

Mesh ObjParser::parse(const FileContext& context, LoadReport* report) {
    parse_statements();
    check_object_found();
    check_vertex_references();
    Mesh mesh;
    mesh.name = options_.object.empty() ? first_object_name_ : options_.object;
    if (options_.object.empty())
        take_all_vertices(mesh);
    else
        take_used_vertices(mesh);
    add_corner_channels(mesh);
    mesh.faces = std::move(faces_);
    if (context.from_path) mesh.base_color_texture = texture_from_materials(context, report);
    return mesh;
}

void ObjParser::parse_statements() {
    while (p_ != end_) {
        while (p_ != end_ && is_blank(*p_)) ++p_;
        if (p_ == end_) break;
        if (*p_ == '\n') {
            ++p_;
            ++line_;
            continue;
        }
        const char* keyword = p_;
        while (p_ != end_ && !is_space(*p_)) ++p_;
        const std::string_view word(keyword, size_t(p_ - keyword));
        parse_statement(word);
        if (!at_statement_end())
            obj_fail(SMAP_ERROR_PARSE, line_, "unexpected " + text::token_for_message(p_, end_) + " after '" +
                                                  std::string(word.substr(0, 16)) + "' statement");
        skip_line();
    }
}

void ObjParser::parse_statement(std::string_view word) {
    if (word[0] == '#') {
        skip_line();
    } else if (word == "v") {
        parse_vertex();
    } else if (word == "vt") {
        parse_texcoord();
    } else if (word == "vn") {
        for (const char* axis : {"a normal x", "a normal y", "a normal z"}) normals_.push_back(float(number(axis)));
    } else if (word == "f") {
        parse_face();
    } else if (word == "o") {
        parse_group(true);
    } else if (word == "g") {
        parse_group(false);
    } else if (word == "usemtl") {
        current_material_ = rest_of_line();
        material_pending_ = true;
    } else if (word == "mtllib") {
        material_libraries_.emplace_back(rest_of_line(), line_);
    } else {
        skip_line();  // s, l, p, vp, curves and surfaces: not part of a triangle mesh
    }
}

void ObjParser::parse_texcoord() {
    const double u = number("a texture coordinate u");
    double v = 0.0, w;
    optional_number(v);
    optional_number(w);
    texcoords_.push_back(float(u));
    texcoords_.push_back(float(1.0 - v));
}

void ObjParser::check_object_found() const {
    if (options_.object.empty() || name_seen_) return;
    std::string known;
    for (size_t i = 0; i < names_.size() && i < 20; ++i) {
        bool repeated = false;
        for (size_t j = 0; j < i; ++j) repeated = repeated || names_[j] == names_[i];
        if (!repeated) known += (known.empty() ? "" : ", ") + ("'" + names_[i] + "'");
    }
    fail(SMAP_ERROR_INVALID_ARGUMENT,
         "OBJ has no object or group named '" + options_.object + "'" +
             (known.empty() ? std::string(" (it names none)") : " (it has " + known + ")"));
}

void ObjParser::check_vertex_references() const {
    if (max_vertex_index_ > (long long)positions_.size())
        obj_fail(SMAP_ERROR_INDEX_OUT_OF_RANGE, max_vertex_index_line_,
                 "vertex index " + std::to_string(max_vertex_index_) + " but the file defines " +
                     std::to_string(positions_.size()) + " vertices");
}

void ObjParser::take_all_vertices(Mesh& mesh) {
    mesh.positions = std::move(positions_);
    if (!colors_.empty()) mesh.vertex_attributes.add(kChannelColor, 3, 0).values = std::move(colors_);
}

// Keeps only the vertices the selected faces use, in file order, and renumbers the faces.
void ObjParser::take_used_vertices(Mesh& mesh) {
    std::vector<int> new_index(positions_.size(), -1);
    for (const Face& f : faces_)
        for (int v : f) new_index[size_t(v)] = 0;
    std::vector<int> source;
    for (size_t v = 0; v < positions_.size(); ++v)
        if (new_index[v] == 0) {
            new_index[v] = int(source.size());
            source.push_back(int(v));
        }
    for (Face& f : faces_)
        for (int& v : f) v = new_index[size_t(v)];
    mesh.positions.reserve(source.size());
    for (int v : source) mesh.positions.push_back(positions_[size_t(v)]);
    if (!colors_.empty()) {
        Channel& c = mesh.vertex_attributes.add(kChannelColor, 3, source.size());
        for (size_t i = 0; i < source.size(); ++i) std::copy_n(&colors_[3 * size_t(source[i])], 3, c.at(i));
    }
}

void ObjParser::add_corner_channels(Mesh& mesh) const {
    const size_t corners = 3 * faces_.size();
    if (has_texcoords_) {
        Channel& uv = mesh.corner_attributes.add(kChannelUV, 2, corners);
        for (size_t c = 0; c < corners; ++c)
            if (corner_texcoord_[c] >= 0) std::copy_n(&texcoords_[2 * size_t(corner_texcoord_[c])], 2, uv.at(c));
    }
    if (has_normals_) {
        Channel& n = mesh.corner_attributes.add(kChannelNormal, 3, corners);
        for (size_t c = 0; c < corners; ++c)
            if (corner_normal_[c] >= 0) std::copy_n(&normals_[3 * size_t(corner_normal_[c])], 3, n.at(c));
    }
}

// map_Kd options and how many arguments each takes (-o, -s and -t take one to three numbers).
int texture_option_arguments(const std::string& option) {
    static const char* one[] = {"-blendu", "-blendv", "-boost", "-texres", "-clamp", "-bm", "-imfchan", "-type", "-cc"};
    for (const char* o : one)
        if (option == o) return 1;
    if (option == "-mm") return 2;
    if (option == "-o" || option == "-s" || option == "-t") return 3;
    return 0;
}

// The file name of a map_Kd statement after its options.
std::string texture_file_name(const std::string& rest) {
    size_t i = 0;
    auto skip = [&] { while (i < rest.size() && is_space(rest[i])) ++i; };
    auto word = [&] {
        skip();
        const size_t b = i;
        while (i < rest.size() && !is_space(rest[i])) ++i;
        return rest.substr(b, i - b);
    };
    for (;;) {
        skip();
        if (i >= rest.size() || rest[i] != '-') break;
        const size_t before = i;
        const std::string option = word();
        const int arguments = texture_option_arguments(option);
        if (arguments == 0) {
            i = before;  // a file name that starts with '-'
            break;
        }
        for (int k = 0; k < arguments; ++k) {
            skip();
            const size_t b = i;
            const std::string argument = word();
            const char* q = argument.c_str();
            double ignored;
            // -o/-s/-t take up to three numbers: stop at the first non-number.
            if (arguments == 3 && k > 0 && !text::parse_double(q, q + argument.size(), ignored)) {
                i = b;
                break;
            }
        }
    }
    std::string name = rest.substr(i);
    for (char& c : name)
        if (c == '\\') c = '/';
    return name;
}

bool file_exists(const std::string& path) {
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) return false;
    std::fclose(f);
    return true;
}

std::shared_ptr<const Image> ObjParser::texture_from_materials(const FileContext& context, LoadReport* report) {
    // Libraries are read even when no face uses a material, so that a missing one is reported.
    if (material_libraries_.empty()) return nullptr;
    // material name -> texture path, from every library in order (the first definition wins).
    std::unordered_map<std::string, std::string> textures;
    for (const auto& [library_text, line] : material_libraries_) {
        // "mtllib a.mtl b.mtl" names several files, but a single name may contain spaces.
        std::vector<std::string> names;
        if (file_exists(join_path(context.directory, library_text))) {
            names.push_back(library_text);
        } else {
            size_t i = 0;
            while (i < library_text.size()) {
                while (i < library_text.size() && is_space(library_text[i])) ++i;
                size_t j = i;
                while (j < library_text.size() && !is_space(library_text[j])) ++j;
                if (j > i) names.push_back(library_text.substr(i, j - i));
                i = j;
            }
        }
        for (std::string name : names) {
            for (char& c : name)
                if (c == '\\') c = '/';
            const std::string path = join_path(context.directory, name);
            std::vector<uint8_t> bytes;
            try {
                bytes = read_file(path);
            } catch (const Error& e) {
                if (e.status() != SMAP_ERROR_IO) throw;
                // The geometry does not depend on materials: load without them, as Blender and three.js do.
                report->warnings.push_back("OBJ line " + std::to_string(line) + ": material library '" + name +
                                           "' cannot be read (" + e.what() + "); loaded without its materials");
                continue;
            }
            const std::string library_directory = directory_of(path);
            const char* p = reinterpret_cast<const char*>(bytes.data());
            const char* end = p + bytes.size();
            std::string material;
            while (p < end) {
                const char* eol = static_cast<const char*>(std::memchr(p, '\n', size_t(end - p)));
                if (!eol) eol = end;
                const char* b = p;
                while (b < eol && is_blank(*b)) ++b;
                const char* e = eol;
                while (e > b && is_space(e[-1])) --e;
                const std::string statement(b, e);
                p = eol + (eol < end ? 1 : 0);
                const size_t space = statement.find_first_of(" \t");
                const std::string keyword = statement.substr(0, space);
                const std::string rest = space == std::string::npos ? "" : statement.substr(space + 1);
                if (keyword == "newmtl") {
                    material = rest;
                    while (!material.empty() && is_space(material.front())) material.erase(material.begin());
                } else if (keyword == "map_Kd" && !material.empty() && !textures.count(material)) {
                    const std::string file = texture_file_name(rest);
                    if (!file.empty()) textures[material] = join_path(library_directory, file);
                }
            }
        }
    }
    for (const std::string& material : used_materials_) {
        const auto it = textures.find(material);
        if (it == textures.end()) continue;
        if (!file_exists(it->second)) {
            report->warnings.push_back("texture '" + it->second + "' of material '" + material +
                                       "' cannot be read; loaded without a texture");
            return nullptr;
        }
        return load_texture_file(it->second);
    }
    return nullptr;
}

}  // namespace

Mesh load_obj(const uint8_t* data, size_t size, const LoadOptions& options, const FileContext& context,
              LoadReport* report) {
    ObjParser parser(data, size, options);
    return parser.parse(context, report);
}

// ---------------------------------------------------------------------------------------------

namespace {

void append_obj_header(std::string& out, const Mesh& mesh, const std::string& mtllib) {
    out += "# written by smap\n";
    if (!mtllib.empty()) out += "mtllib " + mtllib + "\n";
    std::string name = mesh.name;
    for (char& c : name)
        if (c == '\n' || c == '\r') c = ' ';  // one statement per line
    // A backslash at the end of a line continues it onto the next (the reader joins them), which
    // would swallow the first vertex; trailing blanks go with it.
    while (!name.empty() && (name.back() == '\\' || name.back() == ' ' || name.back() == '\t')) name.pop_back();
    if (!name.empty()) out += "o " + name + "\n";
}

void append_obj_vertices(std::string& out, const Mesh& mesh) {
    const Channel* colors = mesh.vertex_attributes.find(kChannelColor);
    if (colors && colors->dimension < 3) colors = nullptr;
    for (size_t v = 0; v < mesh.positions.size(); ++v) {
        out += "v ";
        text::append_double(out, mesh.positions[v].x());
        out += ' ';
        text::append_double(out, mesh.positions[v].y());
        out += ' ';
        text::append_double(out, mesh.positions[v].z());
        if (colors)
            for (int k = 0; k < 3; ++k) {
                out += ' ';
                text::append_float(out, colors->at(v)[k]);
            }
        out += '\n';
    }
}

// Texture coordinates, one vt per distinct value (bitwise), in order of first use: the exact
// parameter points as given, or the float channel with v flipped back to OBJ's origin. Returns
// the vt index of every corner, or nothing without texture coordinates.
std::vector<int> append_obj_texcoords(std::string& out, const Mesh& mesh, const std::vector<Vec2>* exact_uv) {
    const size_t corners = 3 * mesh.faces.size();
    const Channel* uv = exact_uv ? nullptr : mesh.uvs();
    if (uv && uv->dimension != 2) uv = nullptr;
    std::vector<int> corner_vt;
    if (!exact_uv && !uv) return corner_vt;
    corner_vt.resize(corners);
    std::unordered_map<std::string_view, int> index_of;
    index_of.reserve(corners / 2);
    std::vector<double> flipped;  // the channel's texture coordinates in OBJ's convention
    if (uv) {
        flipped.resize(2 * corners);
        for (size_t c = 0; c < corners; ++c) {
            flipped[2 * c] = double(uv->at(c)[0]);
            flipped[2 * c + 1] = 1.0 - double(uv->at(c)[1]);
        }
    }
    for (size_t c = 0; c < corners; ++c) {
        const double* point = exact_uv ? (*exact_uv)[c].data() : &flipped[2 * c];
        const std::string_view key(reinterpret_cast<const char*>(point), 2 * sizeof(double));
        const auto [it, inserted] = index_of.emplace(key, int(index_of.size()));
        corner_vt[c] = it->second;
        if (inserted) {
            out += "vt ";
            if (exact_uv)
                text::append_double(out, point[0]);
            else
                text::append_float(out, uv->at(c)[0]);
            out += ' ';
            text::append_double(out, point[1]);
            out += '\n';
        }
    }
    return corner_vt;
}

void append_obj_normal(std::string& out, const float* n) {
    out += "vn ";
    for (int k = 0; k < 3; ++k) {
        if (k) out += ' ';
        text::append_float(out, n[k]);
    }
    out += '\n';
}

// Normals: corner normals deduplicated like texture coordinates, vertex normals one per vertex.
// Returns the vn index of every corner, or nothing without normals.
std::vector<int> append_obj_normals(std::string& out, const Mesh& mesh) {
    const size_t corners = 3 * mesh.faces.size();
    std::vector<int> corner_vn;
    const Channel* corner_normals = mesh.corner_attributes.find(kChannelNormal);
    const Channel* vertex_normals = mesh.vertex_attributes.find(kChannelNormal);
    if (corner_normals && corner_normals->dimension != 3) corner_normals = nullptr;
    if (vertex_normals && vertex_normals->dimension != 3) vertex_normals = nullptr;
    if (corner_normals) {
        corner_vn.resize(corners);
        std::unordered_map<std::string_view, int> index_of;
        for (size_t c = 0; c < corners; ++c) {
            const std::string_view key(reinterpret_cast<const char*>(corner_normals->at(c)), 12);
            const auto [it, inserted] = index_of.emplace(key, int(index_of.size()));
            corner_vn[c] = it->second;
            if (inserted) append_obj_normal(out, corner_normals->at(c));
        }
    } else if (vertex_normals) {
        corner_vn.resize(corners);
        for (size_t v = 0; v < mesh.positions.size(); ++v) append_obj_normal(out, vertex_normals->at(v));
        for (size_t c = 0; c < corners; ++c) corner_vn[c] = mesh.faces[c / 3][c % 3];
    }
    return corner_vn;
}

void append_obj_faces(std::string& out, const Mesh& mesh, const std::string& material,
                      const std::vector<int>& corner_vt, const std::vector<int>& corner_vn) {
    if (!material.empty()) out += "usemtl " + material + "\n";
    for (size_t f = 0; f < mesh.faces.size(); ++f) {
        out += 'f';
        for (int k = 0; k < 3; ++k) {
            const size_t c = 3 * f + size_t(k);
            out += ' ';
            out += std::to_string(mesh.faces[f][size_t(k)] + 1);
            if (!corner_vt.empty() || !corner_vn.empty()) {
                out += '/';
                if (!corner_vt.empty()) out += std::to_string(corner_vt[c] + 1);
                if (!corner_vn.empty()) {
                    out += '/';
                    out += std::to_string(corner_vn[c] + 1);
                }
            }
        }
        out += '\n';
    }
}

}  // namespace

std::vector<uint8_t> save_obj(const Mesh& mesh, const std::string& mtllib, const std::string& material,
                              const std::vector<Vec2>* exact_uv) {
    std::string out;
    out.reserve(64 * mesh.positions.size() + 48 * mesh.faces.size());
    append_obj_header(out, mesh, mtllib);
    append_obj_vertices(out, mesh);
    const std::vector<int> corner_vt = append_obj_texcoords(out, mesh, exact_uv);
    const std::vector<int> corner_vn = append_obj_normals(out, mesh);
    append_obj_faces(out, mesh, material, corner_vt, corner_vn);
    return std::vector<uint8_t>(out.begin(), out.end());
}

}  // namespace smap::io::detail
