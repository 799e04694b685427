#pragma once
// sin and cos of one angle together, inline and without a library call: what the torque (4)
// needs twice per controller step. Range reduction by π/2 in three parts (Cody & Waite, "Software
// Manual for the Elementary Functions", 1980) and the polynomial kernels of fdlibm's __kernel_sin
// and __kernel_cos (Sun Microsystems, 1993), which are within about one ulp on [−π/4, π/4].

#include <bit>
#include <cmath>
#include <cstdint>

namespace mintime {

/// The pair (sin x, cos x).
struct SinCos {
  double sin;
  double cos;
};

/// std::sin and std::cos, out of line: the rare path of fast_sincos, kept out of its code.
[[gnu::cold]] SinCos library_sincos(double x);

/// sin x and cos x within a few ulp of std::sin and std::cos (tested over random angles) for
/// |x| < 1e6 rad; beyond that, or for NaN and infinities, it returns std::sin and std::cos.
inline SinCos fast_sincos(double x) {
  constexpr double two_over_pi = 6.36619772367581382433e-01;
  // π/2 = p1 + p2 + p3, p1 and p2 with 33 significant bits, so that n·p1 and n·p2 are exact
  // for |n| < 2^20 and the reduced angle keeps its relative accuracy near multiples of π/2.
  constexpr double p1 = 1.57079632673412561417e+00;
  constexpr double p2 = 6.07710050630396597660e-11;
  constexpr double p3 = 2.02226624879595063154e-21;
  if (!(std::abs(x) < 1e6)) [[unlikely]]
    return library_sincos(x);
  // Round to nearest by adding and subtracting 1.5·2^52 (exact for |x·2/π| < 2^51): two adds,
  // where std::nearbyint is a library call on baseline x86-64 (no SSE4.1 roundsd).
  constexpr double shifter = 0x1.8p52;
  const double n = (x * two_over_pi + shifter) - shifter;
  const double r = ((x - n * p1) - n * p2) - n * p3;
  // Estrin's scheme: the pairs are independent, so the dependency chain is about half of Horner's
  // (baseline x86-64 has no fused multiply-add, so each Horner step is a multiply then an add).
  const double z = r * r, z2 = z * z, z4 = z2 * z2;
  const double sin_poly = (-1.66666666666666324348e-01 + z * 8.33333333332248946124e-03) +
                          z2 * (-1.98412698298579493134e-04 + z * 2.75573137070700676789e-06) +
                          z4 * (-2.50507602534068634195e-08 + z * 1.58969099521155010221e-10);
  const double cos_poly = (4.16666666666666019037e-02 + z * -1.38888888888741095749e-03) +
                          z2 * (2.48015872894767294178e-05 + z * -2.75573143513906633035e-07) +
                          z4 * (2.08757232129817482790e-09 + z * -1.13596475577881948265e-11);
  const double s = r + r * z * sin_poly;
  const double c = 1.0 - 0.5 * z + z2 * cos_poly;
  // Quadrant q = n mod 4: (s, c), (c, −s), (−s, −c), (−c, s). Selected without branches, since
  // a controller's angles do not stay in one quadrant and a mispredicted switch costs more than
  // the polynomials.
  const auto q = static_cast<std::uint64_t>(static_cast<std::int64_t>(n));
  const bool odd = (q & 1U) != 0;
  const double sin_r = odd ? c : s, cos_r = odd ? s : c;
  const std::uint64_t sin_flip = (q & 2U) << 62, cos_flip = ((q + 1U) & 2U) << 62;
  return {std::bit_cast<double>(std::bit_cast<std::uint64_t>(sin_r) ^ sin_flip),
          std::bit_cast<double>(std::bit_cast<std::uint64_t>(cos_r) ^ cos_flip)};
}

}  // namespace mintime
