#pragma once
// Physical parameters of the two-link planar arm with point masses at the link ends.

namespace mintime {

/// Masses (kg) at the ends of links of lengths (m), and gravity (m/s²) acting along −y.
/// Defaults are the paper's arm (Section 5); the paper gives no g, 9.81 is the choice of docs/errata.md.
struct ArmParameters {
  double m1 = 1.0;  ///< mass at the elbow (end of link 1), kg
  double m2 = 1.0;  ///< mass at the end effector (end of link 2), kg
  double l1 = 1.0;  ///< length of link 1, m
  double l2 = 1.0;  ///< length of link 2, m
  double g = 9.81;  ///< gravitational acceleration, m/s²; 0 models a horizontal arm
};

/// Throws InvalidInput naming the first field that is not finite and positive (g: non-negative).
/// prefix is prepended to field names, e.g. "plant." gives "plant.m1".
void validate(const ArmParameters& parameters, const char* prefix = "");

}  // namespace mintime
