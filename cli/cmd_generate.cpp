// smap generate KIND OUT [--resolution N] [--genus G] [shape options]: write a primitive.
//
// Every primitive of mesh/primitives.h, written through the IO writers in the format OUT's
// extension names, so demos and tests can make inputs without shipping files. Shape options
// default to a shape of unit size; each kind accepts only its own.
#include "commands.h"

#include "core/error.h"
#include "io/io.h"
#include "mesh/primitives.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace smap::cli {

namespace {

struct ShapeOption {
    std::string name;  // without the leading --
    double fallback;
};

struct Kind {
    std::string name;
    int default_resolution;
    std::vector<ShapeOption> options;
    // Builds the mesh from the resolution and the option values, in the order of `options`.
    std::function<Mesh(int resolution, const std::vector<double>& values)> make;
};

const std::vector<Kind>& kinds() {
    static const std::vector<Kind> all = {
        {"uv_sphere", 32, {{"radius", 1.0}},
         [](int n, const std::vector<double>& v) { return make_uv_sphere(v[0], n); }},
        {"icosphere", 3, {{"radius", 1.0}},
         [](int n, const std::vector<double>& v) { return make_icosphere(v[0], n); }},
        {"ellipsoid", 32, {{"a", 1.0}, {"b", 0.75}, {"c", 0.5}},
         [](int n, const std::vector<double>& v) { return make_ellipsoid(v[0], v[1], v[2], n); }},
        {"disk", 32, {{"radius", 1.0}},
         [](int n, const std::vector<double>& v) { return make_disk(v[0], n); }},
        {"annulus", 32, {{"inner-radius", 0.5}, {"outer-radius", 1.0}},
         [](int n, const std::vector<double>& v) { return make_annulus(v[0], v[1], n); }},
        {"rectangle", 32, {{"width", 1.0}, {"height", 1.0}},
         [](int n, const std::vector<double>& v) { return make_rectangle(v[0], v[1], n); }},
        {"cylinder", 32, {{"radius", 1.0}, {"height", 2.0}},
         [](int n, const std::vector<double>& v) { return make_cylinder(v[0], v[1], n); }},
        {"torus", 32, {{"major-radius", 1.0}, {"minor-radius", 0.4}},
         [](int n, const std::vector<double>& v) { return make_torus(v[0], v[1], n); }},
        {"genus", 32, {{"genus", 2.0}},
         [](int n, const std::vector<double>& v) {
             if (v[0] != std::floor(v[0]) || v[0] < 1.0 || v[0] > 64.0)
                 fail(SMAP_ERROR_INVALID_ARGUMENT, "--genus must be an integer in [1, 64]");
             return make_genus_surface(int(v[0]), n);
         }},
    };
    return all;
}

// "uv_sphere [--radius 1], ..., genus [--genus 2]"
std::string describe_kinds() {
    std::string text;
    for (const auto& k : kinds()) {
        text += (text.empty() ? "" : ", ") + k.name;
        for (const auto& o : k.options) {
            char fallback[32];
            std::snprintf(fallback, sizeof fallback, "%g", o.fallback);
            text += " [--" + o.name + " " + fallback + "]";
        }
    }
    return text;
}

const Kind& find_kind(const std::string& name) {
    for (const auto& k : kinds())
        if (k.name == name || (k.name == "genus" && name == "genus_g")) return k;
    fail(SMAP_ERROR_INVALID_ARGUMENT, "unknown primitive '" + name + "'; kinds and their options: " + describe_kinds());
}

double parse_number(const std::string& option, const std::string& text) {
    char* end = nullptr;
    errno = 0;
    const double value = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(value))
        fail(SMAP_ERROR_INVALID_ARGUMENT, "--" + option + " needs a finite number, got '" + text + "'");
    return value;
}

int parse_resolution(const std::string& text) {
    const double value = parse_number("resolution", text);
    if (value != std::floor(value) || value < 0.0 || value > 1e6)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "--resolution needs a non-negative integer, got '" + text + "'");
    return int(value);
}

// The shortest decimal text that reads back as exactly `value`.
std::string shortest_text(double value) {
    char text[32];
    for (int digits = 1; digits <= 17; ++digits) {
        std::snprintf(text, sizeof text, "%.*g", digits, value);
        if (std::strtod(text, nullptr) == value) break;
    }
    return text;
}

int run_generate(const Args& arguments) {
    Args args = arguments;
    if (args.empty() || args[0].compare(0, 2, "--") == 0)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "expected KIND and OUT; kinds and their options: " + describe_kinds());
    const Kind& kind = find_kind(args[0]);
    args.erase(args.begin());

    const std::string resolution_text = take_option(args, "--resolution");
    const int resolution = resolution_text.empty() ? kind.default_resolution : parse_resolution(resolution_text);
    std::vector<double> values;
    for (const auto& option : kind.options) {
        const std::string text = take_option(args, "--" + option.name);
        values.push_back(text.empty() ? option.fallback : parse_number(option.name, text));
    }
    reject_unknown_options(args);
    if (args.size() != 1) fail(SMAP_ERROR_INVALID_ARGUMENT, "expected one OUT path after KIND, got " + std::to_string(args.size()));
    const std::string& out = args[0];
    const io::Format format = io::format_from_path(out);  // before the work, so a typo fails fast

    const Mesh mesh = kind.make(resolution, values);
    io::save_mesh(mesh, out);
    // The full parameter set, so the output can be reproduced exactly.
    std::string parameters = "--resolution " + std::to_string(resolution);
    for (size_t i = 0; i < values.size(); ++i) {
        parameters += " --" + kind.options[i].name + " " + shortest_text(values[i]);
    }
    std::printf("%s %s -> %s (%s): %d vertices, %d faces\n", kind.name.c_str(), parameters.c_str(), out.c_str(),
                io::format_name(format), mesh.vertex_count(), mesh.face_count());
    return 0;
}

std::string summary() {
    std::string s = "write a primitive (";
    for (size_t i = 0; i < kinds().size(); ++i) s += (i ? ", " : "") + kinds()[i].name;
    return s + ")";
}

const Registrar generate_command({"generate", "generate KIND OUT [--resolution N] [--genus G] [--radius R ...]",
                                   summary(), run_generate});

}  // namespace

}  // namespace smap::cli
