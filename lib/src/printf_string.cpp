#include "mintime/printf_string.hpp"

#include <cstdarg>
#include <cstdio>

namespace mintime {

std::string printf_string(const char* format, ...) {
  va_list arguments;
  va_start(arguments, format);
  va_list again;
  va_copy(again, arguments);
  const int size = std::vsnprintf(nullptr, 0, format, arguments);  // the length, without writing
  va_end(arguments);
  std::string text;
  if (size > 0) {
    text.resize(static_cast<std::size_t>(size));
    std::vsnprintf(text.data(), text.size() + 1, format, again);  // C++17: data() has room for the '\0'
  }
  va_end(again);
  return text;
}

}  // namespace mintime
