// smap command line: each subcommand lives in its own cli/cmd_*.cpp and registers itself here,
// so adding a command never touches main.cpp.
#pragma once

#include "mesh/editing.h"

#include <functional>
#include <string>
#include <vector>

namespace smap::cli {

using Args = std::vector<std::string>;  // arguments after the command name

struct Command {
    std::string name;
    std::string usage;    // one line: "info FILE [--json]"
    std::string summary;  // one line of what it does
    std::function<int(const Args&)> run;  // returns the process exit status
};

std::vector<Command>& registry();

struct Registrar {
    explicit Registrar(Command command) { registry().push_back(std::move(command)); }
};

// Small argument helpers shared by the commands.
// Removes "--name value" from args and returns value (or fallback if absent).
std::string take_option(Args& args, const std::string& name, const std::string& fallback = "");
// Removes "--name" and returns whether it was present.
bool take_flag(Args& args, const std::string& name);
// Throws a usage error if any argument starting with "--" is left.
void reject_unknown_options(const Args& args);
inline constexpr int kMaxInt = 2147483647;  // the widest range an int option can allow

// Option values: an integer, or a finite number, in [lo, hi]; anything else is a usage error
// naming the option and the range.
int parse_int_option(const std::string& text, const char* name, int lo, int hi);
double parse_number_option(const std::string& text, const char* name, double lo = -1e308, double hi = 1e308);
// A comma-separated list of integers in [lo, hi], e.g. "1,0,2" (SMAP_ERROR_INVALID_ARGUMENT naming the entry).
std::vector<int> parse_int_list_option(const std::string& text, const char* name, int lo, int hi);

// The curves of a CURVES.json for the map by curves: all as vertex cycles, or, when any curve is a
// polyline ({"points": [...]}), all as polylines (a vertex cycle as the polyline of its vertices).
struct MapCurves {
    std::vector<std::vector<int>> cycles;
    std::vector<std::vector<PathPoint>> polylines;
};
MapCurves read_map_curves(const std::string& path);

// Progress bar on stderr, drawn only when stderr is a terminal. Use as an smap_progress_fn:
//   ProgressBar bar("sphere map"); fn(&bar, fraction) ...
class ProgressBar {
public:
    explicit ProgressBar(std::string label);
    ~ProgressBar();
    void update(double fraction);
    static int callback(void* self, double fraction);  // matches smap_progress_fn

private:
    std::string label_;
    bool enabled_;
    int last_permille_ = -1;
};

}  // namespace smap::cli
