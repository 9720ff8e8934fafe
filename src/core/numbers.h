// smap core: the mathematical constants every module shares (one definition, so that sources
// compiled together in one unity batch do not redefine them).
#pragma once

namespace smap {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kTwoPi = 2.0 * kPi;
inline constexpr double kInverseFourPi = 0.079577471545947667884441881686257;  // 1 / (4 pi): the Laplace kernel's factor

}  // namespace smap
