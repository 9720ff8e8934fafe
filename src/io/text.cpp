#include "io/text.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace smap::io::text {

namespace {

constexpr double kExactPowersOfTen[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                        1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                        1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// A number ends at whitespace, at the end, or at '/' (OBJ's v/vt/vn separator).
bool is_terminator(const char* p, const char* end) { return p == end || is_space(*p) || *p == '/'; }

bool parse_with_strtod(const char*& p, const char* end, double& out) {
    const char* q = p;
    while (q != end && !is_space(*q) && *q != '/') ++q;
    const size_t length = size_t(q - p);
    if (length == 0 || length > 512) return false;
    char buffer[520];
    std::memcpy(buffer, p, length);
    buffer[length] = '\0';
    char* stop = nullptr;
    const double value = std::strtod(buffer, &stop);
    if (stop != buffer + length) return false;
    out = value;
    p = q;
    return true;
}

#ifdef __SIZEOF_INT128__
using u128 = unsigned __int128;

int bit_length(u128 x) {
    const uint64_t high = uint64_t(x >> 64);
    if (high) return 128 - __builtin_clzll(high);
    const uint64_t low = uint64_t(x);
    return low ? 64 - __builtin_clzll(low) : 0;
}

// The double nearest to q * 2^-scale (ties to even), where `inexact` says the true value is a
// little above q (a nonzero division remainder).
double round_to_double(u128 q, bool inexact, int scale) {
    const int bits = bit_length(q);
    if (bits <= 53 && !inexact) return std::ldexp(double(uint64_t(q)), -scale);
    const int drop = bits - 53;  // >= 2 whenever inexact (q >= 2^54 by construction)
    uint64_t mantissa = uint64_t(q >> drop);
    const u128 rest = q & ((u128(1) << drop) - 1), half = u128(1) << (drop - 1);
    if (rest > half || (rest == half && (inexact || (mantissa & 1)))) ++mantissa;
    return std::ldexp(double(mantissa), drop - scale);  // a carry to 2^53 is still exact
}

// mantissa * 10^exponent correctly rounded by exact 128-bit integer arithmetic, for the
// 16 to 19 significant digits that shortest round-trip printing produces. Musl's strtod (the
// wasm libc) is several times slower than this for such input. False when out of range.
bool parse_wide(uint64_t mantissa, int exponent, double& out) {
    if (exponent >= 0) {
        if (exponent > 19) return false;  // 10^19 * 10^19 < 2^128
        u128 value = mantissa;
        for (int i = 0; i < exponent; ++i) value *= 10;
        out = round_to_double(value, false, 0);
        return true;
    }
    if (exponent < -21) return false;  // 10^21 < 2^70, so the shifted numerator fits in 128 bits
    u128 divisor = 1;
    for (int i = 0; i < -exponent; ++i) divisor *= 10;
    // Scale so that the quotient has at least 55 bits: 53 for the mantissa and two for rounding.
    const int shift = std::max(0, 55 + bit_length(divisor) - bit_length(mantissa));
    const u128 numerator = u128(mantissa) << shift;
    const u128 quotient = numerator / divisor;
    out = round_to_double(quotient, numerator % divisor != 0, shift);
    return true;
}
#endif

}  // namespace

bool parse_double(const char*& p, const char* end, double& out) {
    const char* q = p;
    bool negative = false;
    if (q != end && (*q == '-' || *q == '+')) {
        negative = *q == '-';
        ++q;
    }
    uint64_t mantissa = 0;
    int significant = 0;  // digits accumulated into mantissa, leading zeros excluded
    int exponent = 0;     // decimal exponent applied to mantissa
    bool any_digit = false;
    while (q != end && is_digit(*q)) {
        any_digit = true;
        if (mantissa != 0 || *q != '0') {
            if (significant >= 19) return parse_with_strtod(p, end, out);
            mantissa = mantissa * 10 + uint64_t(*q - '0');
            ++significant;
        }
        ++q;
    }
    if (q != end && *q == '.') {
        ++q;
        while (q != end && is_digit(*q)) {
            any_digit = true;
            if (mantissa != 0 || *q != '0') {
                if (significant >= 19) return parse_with_strtod(p, end, out);
                mantissa = mantissa * 10 + uint64_t(*q - '0');
                ++significant;
            }
            --exponent;
            ++q;
        }
    }
    if (!any_digit) return parse_with_strtod(p, end, out);  // nan, inf, or not a number
    if (q != end && (*q == 'e' || *q == 'E')) {
        ++q;
        bool negative_exponent = false;
        if (q != end && (*q == '-' || *q == '+')) {
            negative_exponent = *q == '-';
            ++q;
        }
        if (q == end || !is_digit(*q)) return false;
        int e = 0;
        while (q != end && is_digit(*q)) {
            if (e < 100000) e = e * 10 + (*q - '0');
            ++q;
        }
        exponent += negative_exponent ? -e : e;
    }
    if (!is_terminator(q, end)) return false;
    if (significant > 15 || exponent < -22 || exponent > 22) {
#ifdef __SIZEOF_INT128__
        double value = 0;
        if (mantissa != 0 && parse_wide(mantissa, exponent, value)) {
            out = negative ? -value : value;
            p = q;
            return true;
        }
#endif
        return parse_with_strtod(p, end, out);
    }
    // Both operands are exact doubles (mantissa < 10^15 < 2^53), so one IEEE operation gives
    // the correctly rounded result.
    double value = double(mantissa);
    if (exponent < 0)
        value /= kExactPowersOfTen[-exponent];
    else
        value *= kExactPowersOfTen[exponent];
    out = negative ? -value : value;
    p = q;
    return true;
}

bool parse_long(const char*& p, const char* end, long long& out) {
    const char* q = p;
    bool negative = false;
    if (q != end && (*q == '-' || *q == '+')) {
        negative = *q == '-';
        ++q;
    }
    if (q == end || !is_digit(*q)) return false;
    long long value = 0;
    while (q != end && is_digit(*q)) {
        if (value > (INT64_MAX - 9) / 10) return false;
        value = value * 10 + (*q - '0');
        ++q;
    }
    if (!is_terminator(q, end)) return false;
    out = negative ? -value : value;
    p = q;
    return true;
}

void append_double(std::string& out, double value) {
    char buffer[40];
#if defined(__cpp_lib_to_chars)
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    out.append(buffer, result.ptr);
#else
    // Shortest of 15, 16 or 17 significant digits that reads back exactly (17 always does).
    for (int digits = 15; digits <= 17; ++digits) {
        const int n = std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
        // parse_double, not strtod: correctly rounded too, and several times faster on musl.
        const char* p = buffer;
        double back = 0.0;
        if (digits == 17 || (parse_double(p, buffer + n, back) && back == value)) {
            out.append(buffer, size_t(n));
            return;
        }
    }
#endif
}

void append_float(std::string& out, float value) {
    char buffer[32];
#if defined(__cpp_lib_to_chars)
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    out.append(buffer, result.ptr);
#else
    for (int digits = 6; digits <= 9; ++digits) {
        const int n = std::snprintf(buffer, sizeof buffer, "%.*g", digits, double(value));
        if (digits == 9 || std::strtof(buffer, nullptr) == value) {
            out.append(buffer, size_t(n));
            return;
        }
    }
#endif
}

std::string token_for_message(const char* p, const char* end, size_t limit) {
    if (p == end) return "end of file";
    const char* q = p;
    while (q != end && !is_space(*q) && size_t(q - p) < limit) ++q;
    if (q == p) return *p == '\n' ? "end of line" : "whitespace";
    std::string text = "'" + std::string(p, q) + "'";
    for (char& c : text)
        if (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126) c = '?';
    return text;
}

}  // namespace smap::io::text
