#include "convergence_plot.h"

#include "core/error.h"

#include <algorithm>
#include <cctype>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

namespace smap::cli {

namespace {

using Rgb = std::array<uint8_t, 3>;
constexpr Rgb kWhite{255, 255, 255}, kInk{30, 30, 30}, kGrid{225, 225, 225};
constexpr Rgb kEnergyColour{30, 90, 200}, kMeanColour{20, 150, 60}, kMaxColour{210, 50, 30};

// 5 x 7 glyphs, one string per row, '#' inked: only the characters the plot writes.
struct Glyph {
    char c;
    std::array<const char*, 7> rows;
};
const Glyph kFont[] = {
    {'0', {".###.", "#...#", "#..##", "#.#.#", "##..#", "#...#", ".###."}},
    {'1', {"..#..", ".##..", "..#..", "..#..", "..#..", "..#..", ".###."}},
    {'2', {".###.", "#...#", "....#", "...#.", "..#..", ".#...", "#####"}},
    {'3', {"####.", "....#", "....#", ".###.", "....#", "....#", "####."}},
    {'4', {"...#.", "..##.", ".#.#.", "#..#.", "#####", "...#.", "...#."}},
    {'5', {"#####", "#....", "####.", "....#", "....#", "#...#", ".###."}},
    {'6', {"..##.", ".#...", "#....", "####.", "#...#", "#...#", ".###."}},
    {'7', {"#####", "....#", "...#.", "..#..", ".#...", ".#...", ".#..."}},
    {'8', {".###.", "#...#", "#...#", ".###.", "#...#", "#...#", ".###."}},
    {'9', {".###.", "#...#", "#...#", ".####", "....#", "...#.", ".##.."}},
    {'.', {".....", ".....", ".....", ".....", ".....", ".##..", ".##.."}},
    {'-', {".....", ".....", ".....", "#####", ".....", ".....", "....."}},
    {'+', {".....", "..#..", "..#..", "#####", "..#..", "..#..", "....."}},
    {'\'', {"..#..", "..#..", ".#...", ".....", ".....", ".....", "....."}},
    {'(', {"...#.", "..#..", ".#...", ".#...", ".#...", "..#..", "...#."}},
    {')', {".#...", "..#..", "...#.", "...#.", "...#.", "..#..", ".#..."}},
    {',', {".....", ".....", ".....", ".....", ".##..", "..#..", ".#..."}},
    {'D', {"####.", "#...#", "#...#", "#...#", "#...#", "#...#", "####."}},
    {'a', {".....", ".....", ".###.", "....#", ".####", "#...#", ".####"}},
    {'c', {".....", ".....", ".###.", "#....", "#....", "#...#", ".###."}},
    {'d', {"....#", "....#", ".##.#", "#..##", "#...#", "#...#", ".####"}},
    {'e', {".....", ".....", ".###.", "#...#", "#####", "#....", ".###."}},
    {'g', {".....", ".####", "#...#", "#...#", ".####", "....#", ".###."}},
    {'h', {"#....", "#....", "#.##.", "##..#", "#...#", "#...#", "#...#"}},
    {'i', {"..#..", ".....", ".##..", "..#..", "..#..", "..#..", ".###."}},
    {'l', {".##..", "..#..", "..#..", "..#..", "..#..", "..#..", ".###."}},
    {'m', {".....", ".....", "##.#.", "#.#.#", "#.#.#", "#...#", "#...#"}},
    {'n', {".....", ".....", "#.##.", "##..#", "#...#", "#...#", "#...#"}},
    {'o', {".....", ".....", ".###.", "#...#", "#...#", "#...#", ".###."}},
    {'r', {".....", ".....", "#.##.", "##..#", "#....", "#....", "#...."}},
    {'s', {".....", ".....", ".####", "#....", ".###.", "....#", "####."}},
    {'t', {".#...", ".#...", "###..", ".#...", ".#...", ".#..#", "..##."}},
    {'u', {".....", ".....", "#...#", "#...#", "#...#", "#..##", ".##.#"}},
    {'v', {".....", ".....", "#...#", "#...#", "#...#", ".#.#.", "..#.."}},
    {'x', {".....", ".....", "#...#", ".#.#.", "..#..", ".#.#.", "#...#"}},
    {'y', {".....", ".....", "#...#", "#...#", ".####", "....#", ".###."}},
    {'b', {"#....", "#....", "#.##.", "##..#", "#...#", "#...#", "####."}},
    {'f', {"..##.", ".#..#", ".#...", "###..", ".#...", ".#...", ".#..."}},
    {'j', {"...#.", ".....", "..##.", "...#.", "...#.", "#..#.", ".##.."}},
    {'k', {"#....", "#....", "#..#.", "#.#..", "##...", "#.#..", "#..#."}},
    {'p', {".....", ".....", "####.", "#...#", "####.", "#....", "#...."}},
    {'q', {".....", ".....", ".##.#", "#..##", ".####", "....#", "....#"}},
    {'w', {".....", ".....", "#...#", "#...#", "#.#.#", "#.#.#", ".#.#."}},
    {'z', {".....", ".....", "#####", "...#.", "..#..", ".#...", "#####"}},
    {'_', {".....", ".....", ".....", ".....", ".....", ".....", "#####"}},
};

class Canvas {
public:
    Canvas(int width, int height) : width_(width), height_(height), pixels_(size_t(width) * size_t(height) * 3, 255) {}

    void set(int x, int y, const Rgb& c) {
        if (x < 0 || y < 0 || x >= width_ || y >= height_) return;
        std::copy(c.begin(), c.end(), pixels_.begin() + (ptrdiff_t(y) * width_ + x) * 3);
    }
    void fill(int x0, int y0, int x1, int y1, const Rgb& c) {
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) set(x, y, c);
    }
    // A line `thickness` pixels wide (a square brush stepped along it).
    void line(double x0, double y0, double x1, double y1, const Rgb& c, int thickness = 1) {
        const int steps = std::max(1, int(std::ceil(std::max(std::abs(x1 - x0), std::abs(y1 - y0)))));
        const int half = thickness / 2;
        for (int i = 0; i <= steps; ++i) {
            const double t = double(i) / steps;
            const int x = int(std::lround(x0 + t * (x1 - x0))), y = int(std::lround(y0 + t * (y1 - y0)));
            fill(x - half, y - half, x - half + thickness - 1, y - half + thickness - 1, c);
        }
    }
    static int text_width(const std::string& text, int scale) { return int(text.size()) * 6 * scale - scale; }
    // Left-aligned at x, top at y; characters without a glyph leave a gap (spaces).
    void text(int x, int y, const std::string& text, const Rgb& c, int scale = 2) {
        for (char ch : text) {
            for (const Glyph& g : kFont)
                if (g.c == ch)
                    for (int row = 0; row < 7; ++row)
                        for (int col = 0; col < 5; ++col)
                            if (g.rows[size_t(row)][col] == '#')
                                fill(x + col * scale, y + row * scale, x + (col + 1) * scale - 1,
                                     y + (row + 1) * scale - 1, c);
            x += 6 * scale;
        }
    }
    // Rotated a quarter turn counter-clockwise (reads bottom to top), centred on (cx, cy).
    void vertical_text(int cx, int cy, const std::string& text, const Rgb& c, int scale = 2) {
        const int length = text_width(text, scale);
        int y = cy + length / 2;
        for (char ch : text) {
            for (const Glyph& g : kFont)
                if (g.c == ch)
                    for (int row = 0; row < 7; ++row)
                        for (int col = 0; col < 5; ++col)
                            if (g.rows[size_t(row)][col] == '#') {
                                const int px = cx - 7 * scale / 2 + row * scale, py = y - (col + 1) * scale + 1;
                                fill(px, py, px + scale - 1, py + scale - 1, c);
                            }
            y -= 6 * scale;
        }
    }
    std::vector<uint8_t> take() { return std::move(pixels_); }

private:
    int width_, height_;
    std::vector<uint8_t> pixels_;
};

// Tick positions at 1, 2 or 5 times a power of ten, about `count` of them over [lo, hi].
std::vector<double> nice_ticks(double lo, double hi, int count) {
    const double raw = (hi - lo) / count;
    const double power = std::pow(10.0, std::floor(std::log10(raw)));
    double step = power;
    for (double m : {2.0, 5.0, 10.0})
        if (step < raw) step = m * power;
    std::vector<double> ticks;
    for (double t = std::ceil(lo / step - 1e-9) * step; t <= hi + 1e-9 * step; t += step)
        ticks.push_back(std::abs(t) < 1e-12 * step ? 0.0 : t);
    return ticks;
}

std::string tick_label(double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", v);
    return buffer;
}

struct Series {
    std::vector<double> values;
    Rgb colour;
    std::string name;
};

// One panel: frame [left, right] x [top, bottom] in pixels, x from 0 to x_span; value i of a
// series is drawn at x = i * x_step. whole_ticks: x ticks at whole numbers only (iterations).
void draw_panel(Canvas& canvas, int left, int top, int right, int bottom, double x_span, double x_step,
                bool whole_ticks, const std::vector<Series>& series, const std::string& y_label) {
    double lo = INFINITY, hi = -INFINITY;
    for (const Series& s : series)
        for (double v : s.values)
            if (std::isfinite(v)) {
                lo = std::min(lo, v);
                hi = std::max(hi, v);
            }
    if (!std::isfinite(lo)) lo = 0.0, hi = 1.0;
    // A flat curve still gets a readable axis: a band around the value.
    const double pad = hi > lo ? 0.05 * (hi - lo) : std::max(std::abs(lo) * 0.01, 1e-9);
    lo -= pad;
    hi += pad;
    auto px = [&](double i) { return left + (right - left) * i / x_span; };
    auto py = [&](double v) { return bottom - (bottom - top) * (v - lo) / (hi - lo); };

    for (double t : nice_ticks(lo, hi, 5)) {
        const int y = int(std::lround(py(t)));
        canvas.line(left, y, right, y, kGrid);
        canvas.line(left - 6, y, left, y, kInk);
        const std::string label = tick_label(t);
        canvas.text(left - 10 - Canvas::text_width(label, 2), y - 7, label, kInk);
    }
    for (double t : nice_ticks(0.0, x_span, 8)) {
        if (whole_ticks && t != std::floor(t)) continue;
        const int x = int(std::lround(px(t)));
        canvas.line(x, top, x, bottom, kGrid);
        canvas.line(x, bottom, x, bottom + 6, kInk);
        const std::string label = tick_label(t);
        canvas.text(x - Canvas::text_width(label, 2) / 2, bottom + 10, label, kInk);
    }
    canvas.line(left, top, left, bottom, kInk, 2);
    canvas.line(left, bottom, right, bottom, kInk, 2);
    canvas.line(left, top, right, top, kInk);
    canvas.line(right, top, right, bottom, kInk);
    canvas.vertical_text(left - 120, (top + bottom) / 2, y_label, kInk);

    int legend_x = right - 10;
    for (auto s = series.rbegin(); s != series.rend(); ++s) {
        legend_x -= Canvas::text_width(s->name, 2) + 34;
        canvas.line(legend_x, top + 14, legend_x + 20, top + 14, s->colour, 3);
        canvas.text(legend_x + 26, top + 8, s->name, s->colour);
    }
    for (const Series& s : series) {
        bool have_previous = false;
        double x_prev = 0.0, y_prev = 0.0;
        for (size_t i = 0; i < s.values.size(); ++i) {
            if (!std::isfinite(s.values[i])) {
                have_previous = false;
                continue;
            }
            const double x = px(double(i) * x_step), y = py(s.values[i]);
            if (have_previous) canvas.line(x_prev, y_prev, x, y, s.colour, 3);
            canvas.fill(int(x) - 2, int(y) - 2, int(x) + 2, int(y) + 2, s.colour);  // a lone point still shows
            x_prev = x, y_prev = y;
            have_previous = true;
        }
    }
}

double value_of(const Json& entry, const char* key) {
    const auto it = entry.find(key);
    return it != entry.end() && it->is_number() ? it->get<double>() : NAN;
}

}  // namespace

std::vector<uint8_t> plot_convergence(const Json& history) {
    if (!history.is_array() || history.empty())
        fail(SMAP_ERROR_INVALID_ARGUMENT, "the convergence plot needs at least one history entry");
    Series energy{{}, kEnergyColour, "energy"}, mean{{}, kMeanColour, "mean D'"}, max{{}, kMaxColour, "max D'"};
    for (const Json& entry : history) {
        energy.values.push_back(value_of(entry, "energy"));
        mean.values.push_back(value_of(entry, "mean_dilatation"));
        max.values.push_back(value_of(entry, "max_dilatation"));
    }
    Canvas canvas(kPlotWidth, kPlotHeight);
    const int last = int(history.size()) - 1;
    constexpr int kLeft = 150, kRight = kPlotWidth - 30;
    const double span = std::max(1, last);
    draw_panel(canvas, kLeft, 30, kRight, 250, span, 1.0, true, {energy}, "harmonic energy");
    draw_panel(canvas, kLeft, 320, kRight, 540, span, 1.0, true, {mean, max}, "dilatation D'");
    const std::string x_label = "iteration";
    canvas.text((kLeft + kRight - Canvas::text_width(x_label, 2)) / 2, kPlotHeight - 26, x_label, kInk);
    return canvas.take();
}

std::vector<uint8_t> plot_signatures(const std::vector<std::vector<double>>& signatures) {
    if (signatures.empty()) fail(SMAP_ERROR_INVALID_ARGUMENT, "the signature plot needs at least one signature");
    static const Rgb palette[] = {{30, 90, 200},  {210, 50, 30},  {20, 150, 60},   {150, 60, 170},
                                  {230, 140, 20}, {20, 160, 170}, {120, 120, 120}, {180, 40, 110}};
    std::vector<Series> series;
    for (size_t i = 0; i < signatures.size(); ++i) {
        Series s{signatures[i], palette[i % (sizeof palette / sizeof palette[0])], "curve " + std::to_string(i)};
        if (!s.values.empty()) s.values.push_back(s.values.front() + 2.0 * M_PI);  // close the period
        series.push_back(std::move(s));
    }
    const size_t n = signatures.front().size();
    Canvas canvas(kPlotWidth, kPlotHeight);
    constexpr int kLeft = 150, kRight = kPlotWidth - 30;
    draw_panel(canvas, kLeft, 30, kRight, 540, 2.0 * M_PI, n > 0 ? 2.0 * M_PI / double(n) : 1.0, false, series,
               "psi(t)");
    const std::string x_label = "t (radians)";
    canvas.text((kLeft + kRight - Canvas::text_width(x_label, 2)) / 2, kPlotHeight - 26, x_label, kInk);
    return canvas.take();
}

std::array<uint8_t, 3> heat_colour(double value) {
    const double t = std::clamp(std::isfinite(value) ? value : 0.0, 0.0, 1.0) * 4.0;
    const int k = std::min(3, int(t));
    const double f = t - k;
    static const double stops[5][3] = {{0, 0, 255}, {0, 255, 255}, {0, 200, 0}, {255, 230, 0}, {230, 0, 0}};
    Rgb c;
    for (int j = 0; j < 3; ++j) c[size_t(j)] = uint8_t(std::lround((1 - f) * stops[k][j] + f * stops[k + 1][j]));
    return c;
}

HeatMap plot_heat_map(const std::vector<std::string>& names, const std::vector<double>& matrix) {
    const size_t n = names.size();
    if (n == 0 || matrix.size() != n * n)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "the heat map needs an n x n matrix for n names");
    std::vector<std::string> labels;
    size_t longest = 0;
    for (const std::string& name : names) {
        std::string label;
        for (char c : name) label += char(std::tolower(static_cast<unsigned char>(c)));
        if (label.size() > 16) label = label.substr(0, 16);
        longest = std::max(longest, label.size());
        labels.push_back(label);
    }
    const int cell = int(std::clamp<size_t>(640 / n, 6, 40));
    const int scale = cell >= 16 ? 2 : 1;
    const int margin = Canvas::text_width(std::string(longest, 'm'), scale) + 20;
    const int grid = cell * int(n);
    HeatMap h;
    h.width = margin + grid + 140;
    h.height = margin + grid + 30;
    Canvas canvas(h.width, h.height);
    double lo = INFINITY, hi = -INFINITY;
    for (double v : matrix)
        if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
    if (!std::isfinite(lo)) lo = 0.0, hi = 1.0;
    if (hi <= lo) hi = lo + 1.0;
    const auto colour = [&](double v) -> Rgb { return std::isfinite(v) ? heat_colour((v - lo) / (hi - lo)) : kGrid; };
    for (size_t i = 0; i < n; ++i) {
        for (size_t j = 0; j < n; ++j)
            canvas.fill(margin + int(j) * cell, margin + int(i) * cell, margin + int(j + 1) * cell - 1,
                        margin + int(i + 1) * cell - 1, colour(matrix[i * n + j]));
        const int middle = margin + int(i) * cell + cell / 2;
        canvas.text(margin - 10 - Canvas::text_width(labels[i], scale), middle - 7 * scale / 2, labels[i], kInk, scale);
        canvas.vertical_text(middle, margin / 2, labels[i], kInk, scale);
    }
    // Colour bar with the range.
    const int bar_left = margin + grid + 30;
    for (int y = 0; y < grid; ++y)
        canvas.fill(bar_left, margin + y, bar_left + 20, margin + y,
                    colour(hi - (hi - lo) * y / std::max(1, grid - 1)));
    canvas.text(bar_left + 26, margin, tick_label(hi), kInk, 1);
    canvas.text(bar_left + 26, margin + grid - 7, tick_label(lo), kInk, 1);
    h.pixels = canvas.take();
    return h;
}

}  // namespace smap::cli
