// smap core: complex products and quotients of finite values, written out.
//
// std::complex's operator* and operator/ follow C99 Annex G: they recover infinities from NaN
// results and scale quotients against overflow (libc++ calls logb and scalbn for every
// quotient). The hot loops of the disk's isometries and the signature fit only see finite
// values of moderate size, where that costs a factor of about 2 in WebAssembly and buys nothing.
#pragma once

#include <complex>

namespace smap {

inline std::complex<double> plain_product(std::complex<double> a, std::complex<double> b) {
    return {a.real() * b.real() - a.imag() * b.imag(), a.real() * b.imag() + a.imag() * b.real()};
}

// a / b for b away from 0 and infinity (|b| between 1e-150 and 1e150).
inline std::complex<double> plain_quotient(std::complex<double> a, std::complex<double> b) {
    const double scale = 1.0 / (b.real() * b.real() + b.imag() * b.imag());
    return {(a.real() * b.real() + a.imag() * b.imag()) * scale, (a.imag() * b.real() - a.real() * b.imag()) * scale};
}

}  // namespace smap
