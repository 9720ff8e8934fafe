// smap core: the discrete Fourier transform (the one home for it).
//
// fourier_coefficients(x) returns c_n = (1 / N) sum_k x_k e^{-2 pi i n k / N}, n = 0 .. N - 1, for
// any N >= 1, so that x_k = sum_n c_n e^{2 pi i n k / N}: the Fourier coefficients of the
// periodic function sampled at 2 pi k / N (for a real x, c_{N - n} = conj(c_n) is the coefficient
// of frequency -n). An iterative radix-2 FFT when N is a power of two, else Bluestein's
// chirp-z transform (the DFT as a convolution, done by radix-2 FFTs of a power of two >= 2N - 1):
// O(N log N) either way. The twiddle factors are computed from exact integer angles (k^2 mod 2N
// for the chirp), so the error stays at a few units of rounding times log N.
#pragma once

#include <complex>
#include <vector>

namespace smap {

std::vector<std::complex<double>> fourier_coefficients(const std::vector<std::complex<double>>& x);
std::vector<std::complex<double>> fourier_coefficients(const std::vector<double>& x);

// The same in two dimensions for an n x n row-major grid (x[i n + j]): c[k n + l] =
// (1 / n^2) sum_{i, j} x[i n + j] e^{-2 pi i (k i + l j) / n}, rows then columns.
std::vector<std::complex<double>> fourier_coefficients_2d(std::vector<std::complex<double>> x, int n);

}  // namespace smap
