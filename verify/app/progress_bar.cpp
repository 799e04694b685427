#include "progress_bar.hpp"

#include <unistd.h>

#include <cstdio>

namespace mintime::cli {

ProgressCallback terminal_progress(std::string label) {
  if (::isatty(STDERR_FILENO) == 0) return {};
  return [label = std::move(label)](std::size_t done, std::size_t total) {
    constexpr int width = 40;
    const int filled = total == 0 ? width : static_cast<int>(width * done / total);
    std::fprintf(stderr, "\r%s [%.*s%*s] %zu/%zu", label.c_str(), filled,
                 "########################################", width - filled, "", done, total);
    if (done == total) std::fputc('\n', stderr);
    std::fflush(stderr);
  };
}

}  // namespace mintime::cli
