// smap io internals: fast number parsing and shortest round-trip number printing for the text
// formats (OBJ, OFF, ASCII PLY).
//
// Parsing works on [p, end) without a terminating NUL (the input is a file's bytes). Decimal
// numbers with at most 15 significant digits and a small exponent take Clinger's exact fast
// path (one correctly rounded multiplication or division by a power of ten); everything else
// (long mantissas, large exponents, nan, inf) falls back to strtod, so every result is the
// correctly rounded double. Printing emits the shortest text that reads back to the same value,
// so text files round-trip doubles and floats bit for bit.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace smap::io::text {

inline bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }
inline bool is_space(char c) { return is_blank(c) || c == '\n'; }

// Parses a number starting exactly at p and ending before `end` or at a character in
// `stops` / whitespace. On success advances p past it. Returns false (p unchanged) when the
// text there is not a complete number.
bool parse_double(const char*& p, const char* end, double& out);
bool parse_long(const char*& p, const char* end, long long& out);

// Appends the shortest decimal text that parses back to exactly `value`.
void append_double(std::string& out, double value);
void append_float(std::string& out, float value);

// The text of the token at p (up to whitespace), at most `limit` characters, for messages.
std::string token_for_message(const char* p, const char* end, size_t limit = 24);

}  // namespace smap::io::text

namespace smap::io::text {

// Whitespace-separated tokens over lines, with '#' comments to the end of a line (OFF and
// ASCII PLY bodies). Tracks the line number for messages.
class TokenReader {
public:
    TokenReader(const char* begin, const char* end, int first_line = 1) : p_(begin), end_(end), line_(first_line) {}

    // Moves to the start of the next token on any line; false at the end of the input.
    bool next() {
        for (;;) {
            while (p_ != end_ && is_space(*p_)) {
                if (*p_ == '\n') ++line_;
                ++p_;
            }
            if (p_ != end_ && *p_ == '#') {
                while (p_ != end_ && *p_ != '\n') ++p_;
                continue;
            }
            return p_ != end_;
        }
    }
    // Moves to the next token if it is on the current line; false at a line end or comment.
    bool next_on_line() {
        while (p_ != end_ && is_blank(*p_)) ++p_;
        return p_ != end_ && *p_ != '\n' && *p_ != '#';
    }
    void skip_line() {
        while (p_ != end_ && *p_ != '\n') ++p_;
    }
    void skip_token() {
        while (p_ != end_ && !is_space(*p_)) ++p_;
    }
    bool read_double(double& value) { return parse_double(p_, end_, value); }
    bool read_long(long long& value) { return parse_long(p_, end_, value); }
    std::string token() const { return token_for_message(p_, end_); }
    std::string word() {
        const char* b = p_;
        skip_token();
        return std::string(b, p_);
    }

    const char* position() const { return p_; }
    const char* end() const { return end_; }
    int line() const { return line_; }

private:
    const char* p_;
    const char* end_;
    int line_;
};

}  // namespace smap::io::text
