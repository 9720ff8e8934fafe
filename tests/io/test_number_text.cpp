// The text-format number parser against the C library's strtod, which is correctly rounded on
// glibc: every path of parse_double (Clinger's fast path, the 128-bit integer path for 16 to 19
// digits, the strtod fallback) must give the same bits. And shortest printing must read back.
#include "io/text.h"

#include <doctest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>

using namespace smap::io;

namespace {

uint64_t bits_of(double x) {
    uint64_t b;
    std::memcpy(&b, &x, sizeof b);
    return b;
}

bool parses_like_strtod(const std::string& text) {
    const char* p = text.data();
    double ours = 0;
    if (!text::parse_double(p, text.data() + text.size(), ours)) return false;
    if (p != text.data() + text.size()) return false;
    return bits_of(ours) == bits_of(std::strtod(text.c_str(), nullptr));
}

}  // namespace

TEST_CASE("parse_double_is_correctly_rounded_for_every_digit_count_and_exponent") {
    std::mt19937_64 rng(20261213);
    int checked = 0, mismatches = 0;
    for (int digits = 1; digits <= 22; ++digits) {
        for (int exponent = -30; exponent <= 24; ++exponent) {
            for (int trial = 0; trial < 40; ++trial) {
                std::string mantissa;
                for (int d = 0; d < digits; ++d) mantissa += char('0' + rng() % 10);
                if (mantissa[0] == '0') mantissa[0] = '1' + char(rng() % 9);
                // The same value written three ways: scientific, with a decimal point, signed.
                const std::string scientific = mantissa + "e" + std::to_string(exponent);
                const int point = int(rng() % (digits + 1));
                const std::string dotted = mantissa.substr(0, size_t(point)) + "." + mantissa.substr(size_t(point)) +
                                           "E" + std::to_string(exponent);
                for (const std::string& t : {scientific, dotted, "-" + scientific}) {
                    ++checked;
                    if (!parses_like_strtod(t)) {
                        ++mismatches;
                        if (mismatches < 5) MESSAGE("differs from strtod: " << t);
                    }
                }
            }
        }
    }
    INFO(checked << " numbers checked");
    CHECK(mismatches == 0);
}

TEST_CASE("parse_double_handles_halfway_cases_and_boundaries") {
    // Exactly halfway between two doubles (ties to even), and one digit above / below.
    for (const char* t : {"9007199254740993", "9007199254740993.0000000001", "9007199254740992.9999999999",
                          "9007199254740995", "18014398509481990", "0.1", "0.30000000000000004",
                          "2.2250738585072014e-308", "1.7976931348623157e308", "4.9e-324", "123456789012345678",
                          "1234567890123456789", "0.000000000000000000001234567890123456", "-0.0", "0", "1e22",
                          "1e23", "8.98846567431158e307", "3.141592653589793238462643383279"}) {
        INFO(t);
        CHECK(parses_like_strtod(t));
    }
}

TEST_CASE("shortest_printing_reads_back_bit_for_bit") {
    std::mt19937_64 rng(7);
    for (int i = 0; i < 20000; ++i) {
        double x;
        const uint64_t b = rng();
        std::memcpy(&x, &b, sizeof x);
        if (!std::isfinite(x)) continue;
        std::string s;
        text::append_double(s, x);
        const char* p = s.data();
        double back = 0;
        REQUIRE(text::parse_double(p, s.data() + s.size(), back));
        CHECK(bits_of(back) == bits_of(x));
    }
}
