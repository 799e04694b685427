// The switch-aligned mesh: a node on the switch, equal intervals around it, fractions summing to 1.

#include "mintime/switch_aligned_mesh.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "mintime/error.hpp"

namespace mintime {
namespace {

TEST(SwitchAlignedMesh, PutsANodeOnTheSwitchWithEqualIntervalsBesideIt) {
  for (const double s : {0.5, 0.3, 0.7071067811865476, 0.013, 0.99})
    for (const int n : {2, 7, 50, 400}) {
      const std::vector<double> f = switch_aligned_fractions(s, n);
      EXPECT_NEAR(std::accumulate(f.begin(), f.end(), 0.0), 1.0, 1e-12) << s << " " << n;
      // Some node lies on the switch.
      double t = 0.0, nearest = 1.0;
      for (double tau : f) {
        t += tau;
        nearest = std::min(nearest, std::abs(t - s));
      }
      EXPECT_LT(nearest, 1e-12) << s << " " << n;
      // Interior intervals are 1/N; the end ones within (1/4, 5/4)/N, or the piece up to the
      // switch.
      for (std::size_t k = 1; k + 1 < f.size(); ++k)
        EXPECT_NEAR(f[k] * n, 1.0, 1e-9) << s << " " << n;
      for (const double end : {f.front(), f.back()})
        EXPECT_TRUE((end * n > 0.25 - 1e-9 && end * n < 1.25 + 1e-9) || std::abs(end - s) < 1e-12 ||
                    std::abs(end - (1.0 - s)) < 1e-12)
            << s << " " << n << " " << end * n;
      EXPECT_GE(f.size(), static_cast<std::size_t>(n) - 1);
      EXPECT_LE(f.size(), static_cast<std::size_t>(n) + 1);
    }
  // s = 1/2 with N even is the uniform mesh.
  for (double tau : switch_aligned_fractions(0.5, 10)) EXPECT_NEAR(tau, 0.1, 1e-15);
}

TEST(SwitchAlignedMesh, RejectsASwitchOutsideTheInterval) {
  EXPECT_THROW(switch_aligned_fractions(0.0, 10), InvalidInput);
  EXPECT_THROW(switch_aligned_fractions(1.0, 10), InvalidInput);
  EXPECT_THROW(switch_aligned_fractions(std::nan(""), 10), InvalidInput);
  EXPECT_THROW(switch_aligned_fractions(0.5, 1), InvalidInput);
}

}  // namespace
}  // namespace mintime
