#pragma once
// printf into a std::string of any length. The text is the C library's printf (so that reports
// keep their exact text), and the compiler checks each format against its arguments (-Wformat).

#include <string>

namespace mintime {

/// What printf would print for `format` and the arguments, however long.
[[gnu::format(printf, 1, 2)]] std::string printf_string(const char* format, ...);

}  // namespace mintime
