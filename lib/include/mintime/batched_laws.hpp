#pragma once
// The switching-curve law (22) and the time-to-go over arrays of states, written without
// branches so that the compiler vectorizes them: what a sweep or a verifier spends its time on.
// Compiled twice (GCC target_clones): for AVX2, four states per instruction, chosen at run time
// on a CPU that has it, and for baseline x86-64 (SSE2, two). No FMA in either, so both give the
// scalar functions' roundings.

#include <cstddef>

#include "mintime/double_integrator.hpp"

namespace mintime {

/// v[i] = law (22) at (x1[i], x2[i]) for i < count; the same values as switching_curve_law.
void switching_curve_law_batch(const double* x1, const double* x2, double* v, std::size_t count,
                               const ControlBounds& b);

/// T[i] = time_to_go at (x1[i], x2[i]) for i < count.
void time_to_go_batch(const double* x1, const double* x2, double* t, std::size_t count,
                      const ControlBounds& b);

}  // namespace mintime
