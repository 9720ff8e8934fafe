#include "convergence_plot.h"

#include "core/error.h"

#include <algorithm>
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

// One panel: frame [left, right] x [top, bottom] in pixels, x from 0 to last_iteration.
void draw_panel(Canvas& canvas, int left, int top, int right, int bottom, int last_iteration,
                const std::vector<Series>& series, const std::string& y_label) {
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
    const double x_span = std::max(1, last_iteration);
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
        if (t != std::floor(t)) continue;  // iterations are whole numbers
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
            const double x = px(double(i)), y = py(s.values[i]);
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
    draw_panel(canvas, kLeft, 30, kRight, 250, last, {energy}, "harmonic energy");
    draw_panel(canvas, kLeft, 320, kRight, 540, last, {mean, max}, "dilatation D'");
    const std::string x_label = "iteration";
    canvas.text((kLeft + kRight - Canvas::text_width(x_label, 2)) / 2, kPlotHeight - 26, x_label, kInk);
    return canvas.take();
}

}  // namespace smap::cli
