// smap: command-line front end to the library. See `smap help`.
#include "commands.h"

#include "core/error.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <exception>
#include <unistd.h>

namespace smap::cli {

std::vector<Command>& registry() {
    static std::vector<Command> commands;
    return commands;
}

std::string take_option(Args& args, const std::string& name, const std::string& fallback) {
    for (size_t i = 0; i < args.size(); ++i) {
        if (args[i] != name) continue;
        if (i + 1 >= args.size()) fail(SMAP_ERROR_INVALID_ARGUMENT, "option " + name + " needs a value");
        std::string value = args[i + 1];
        args.erase(args.begin() + std::ptrdiff_t(i), args.begin() + std::ptrdiff_t(i) + 2);
        return value;
    }
    return fallback;
}

bool take_flag(Args& args, const std::string& name) {
    auto it = std::find(args.begin(), args.end(), name);
    if (it == args.end()) return false;
    args.erase(it);
    return true;
}

void reject_unknown_options(const Args& args) {
    for (const auto& a : args)
        if (a.size() > 2 && a.compare(0, 2, "--") == 0) fail(SMAP_ERROR_INVALID_ARGUMENT, "unknown option " + a);
}

int parse_int_option(const std::string& text, const char* name, int lo, int hi) {
    char* end = nullptr;
    errno = 0;
    const long value = std::strtol(text.c_str(), &end, 10);
    if (end == text.c_str() || *end != '\0' || errno != 0 || value < lo || value > hi)
        fail(SMAP_ERROR_INVALID_ARGUMENT, std::string(name) + " must be an integer in [" + std::to_string(lo) + ", " +
                                              std::to_string(hi) + "], got '" + text + "'");
    return int(value);
}

double parse_number_option(const std::string& text, const char* name, double lo, double hi) {
    char* end = nullptr;
    errno = 0;
    const double value = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || *end != '\0' || errno != 0 || !std::isfinite(value))
        fail(SMAP_ERROR_INVALID_ARGUMENT, std::string(name) + " must be a number, got '" + text + "'");
    if (value < lo || value > hi) {
        char range[96];
        std::snprintf(range, sizeof range, " must lie in [%g, %g], got '", lo, hi);
        fail(SMAP_ERROR_INVALID_ARGUMENT, std::string(name) + range + text + "'");
    }
    return value;
}

std::vector<int> parse_int_list_option(const std::string& text, const char* name, int lo, int hi) {
    std::vector<int> values;
    size_t begin = 0;
    for (;;) {
        const size_t comma = text.find(',', begin);
        const std::string entry = text.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin);
        const std::string label = std::string(name) + " entry " + std::to_string(values.size() + 1);
        values.push_back(parse_int_option(entry, label.c_str(), lo, hi));
        if (comma == std::string::npos) return values;
        begin = comma + 1;
    }
}

ProgressBar::ProgressBar(std::string label) : label_(std::move(label)), enabled_(isatty(2) != 0) {}

ProgressBar::~ProgressBar() {
    if (enabled_ && last_permille_ >= 0) std::fputs("\n", stderr);
}

void ProgressBar::update(double fraction) {
    if (!enabled_) return;
    const int permille = int(std::clamp(fraction, 0.0, 1.0) * 1000.0);
    if (permille == last_permille_) return;
    last_permille_ = permille;
    const int width = 30, filled = permille * width / 1000;
    std::fprintf(stderr, "\r%-18s [%.*s%*s] %5.1f%%", label_.c_str(), filled, "##############################",
                 width - filled, "", permille / 10.0);
    std::fflush(stderr);
}

int ProgressBar::callback(void* self, double fraction) {
    static_cast<ProgressBar*>(self)->update(fraction);
    return 0;
}

static void print_help() {
    std::printf("smap: shape mapping\n\nusage: smap COMMAND [ARGS]\n\ncommands:\n");
    auto commands = registry();
    std::sort(commands.begin(), commands.end(), [](const Command& a, const Command& b) { return a.name < b.name; });
    for (const auto& c : commands) std::printf("  smap %-58s %s\n", c.usage.c_str(), c.summary.c_str());
    std::printf("\nMeshes: .obj .off .ply .gltf .glb. Exit status 0 on success, 1 on bad input, 2 on usage errors.\n");
}

}  // namespace smap::cli

int main(int argc, char** argv) {
    using namespace smap::cli;
    if (argc < 2 || std::string(argv[1]) == "help" || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
        print_help();
        return argc < 2 ? 2 : 0;
    }
    const std::string name = argv[1];
    for (const auto& c : registry()) {
        if (c.name != name) continue;
        try {
            return c.run(Args(argv + 2, argv + argc));
        } catch (const smap::Error& e) {
            std::fprintf(stderr, "smap %s: %s\n", name.c_str(), e.what());
            return e.status() == SMAP_ERROR_INVALID_ARGUMENT ? 2 : 1;
        } catch (const std::exception& e) {
            std::fprintf(stderr, "smap %s: %s\n", name.c_str(), e.what());
            return 1;
        }
    }
    std::fprintf(stderr, "smap: unknown command '%s' (see smap help)\n", name.c_str());
    return 2;
}
