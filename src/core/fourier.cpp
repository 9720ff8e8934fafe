#include "core/fourier.h"

#include "core/numbers.h"

#include <algorithm>
#include <cstdint>

namespace smap {

namespace {

using Complex = std::complex<double>;

// In place, n = a.size() a power of two: a_n <- sum_k a_k e^{sign 2 pi i n k / N}.
void fourier_radix2(std::vector<Complex>& a, int sign) {
    const size_t n = a.size();
    for (size_t i = 1, j = 0; i < n; ++i) {
        size_t bit = n >> 1;
        for (; j & bit; bit >>= 1) j ^= bit;
        j ^= bit;
        if (i < j) std::swap(a[i], a[j]);
    }
    std::vector<Complex> roots(n / 2);
    for (size_t k = 0; k < n / 2; ++k) roots[k] = std::polar(1.0, sign * kTwoPi * double(k) / double(n));
    for (size_t length = 2; length <= n; length <<= 1) {
        const size_t half = length / 2, step = n / length;
        for (size_t start = 0; start < n; start += length)
            for (size_t k = 0; k < half; ++k) {
                const Complex u = a[start + k], v = a[start + k + half] * roots[k * step];
                a[start + k] = u + v;
                a[start + k + half] = u - v;
            }
    }
}

// Bluestein: sum_k x_k e^{-2 pi i n k / N} = w_n sum_k (x_k w_k) conj(w_{n - k}), w_k = e^{-i pi k^2 / N}.
std::vector<Complex> fourier_bluestein(const std::vector<Complex>& x) {
    const size_t n = x.size();
    size_t m = 1;
    while (m < 2 * n - 1) m <<= 1;
    std::vector<Complex> chirp(n);
    for (size_t k = 0; k < n; ++k) {
        const uint64_t square = (uint64_t(k) * uint64_t(k)) % (2 * uint64_t(n));
        chirp[k] = std::polar(1.0, -kPi * double(square) / double(n));
    }
    std::vector<Complex> a(m, 0.0), b(m, 0.0);
    for (size_t k = 0; k < n; ++k) a[k] = x[k] * chirp[k];
    b[0] = std::conj(chirp[0]);
    for (size_t k = 1; k < n; ++k) b[k] = b[m - k] = std::conj(chirp[k]);
    fourier_radix2(a, -1);
    fourier_radix2(b, -1);
    for (size_t k = 0; k < m; ++k) a[k] *= b[k];
    fourier_radix2(a, 1);
    std::vector<Complex> out(n);
    for (size_t k = 0; k < n; ++k) out[k] = chirp[k] * a[k] / double(m);
    return out;
}

}  // namespace

std::vector<Complex> fourier_coefficients(const std::vector<Complex>& x) {
    const size_t n = x.size();
    if (n == 0) return {};
    std::vector<Complex> out;
    if ((n & (n - 1)) == 0) {
        out = x;
        fourier_radix2(out, -1);
    } else {
        out = fourier_bluestein(x);
    }
    for (Complex& c : out) c /= double(n);
    return out;
}

std::vector<Complex> fourier_coefficients(const std::vector<double>& x) {
    return fourier_coefficients(std::vector<Complex>(x.begin(), x.end()));
}

std::vector<Complex> fourier_coefficients_2d(std::vector<Complex> values, int n) {
    std::vector<Complex> line(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) {
        std::copy_n(values.begin() + ptrdiff_t(i) * n, n, line.begin());
        const std::vector<Complex> c = fourier_coefficients(line);
        std::copy(c.begin(), c.end(), values.begin() + ptrdiff_t(i) * n);
    }
    for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) line[size_t(i)] = values[size_t(i) * size_t(n) + size_t(j)];
        const std::vector<Complex> c = fourier_coefficients(line);
        for (int i = 0; i < n; ++i) values[size_t(i) * size_t(n) + size_t(j)] = c[size_t(i)];
    }
    return values;
}

}  // namespace smap
