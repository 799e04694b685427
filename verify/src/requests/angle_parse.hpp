#pragma once
// Angles on the command line: plain radians or multiples of π.

#include <string>

namespace mintime {

/// Parses radians: a number ("1.5708") or a multiple of π ("pi/2", "-pi/3", "2*pi/3", "0.5pi").
/// Throws InvalidInput naming `field` when the text is neither or the value is not finite.
double parse_angle(const std::string& field, const std::string& text);

}  // namespace mintime
