#pragma once
// Figures through gnuplot: one script, rendered as PNG and SVG, each file complete or absent.

#include <filesystem>
#include <string>

namespace mintime {

/// `text` as a gnuplot single-quoted string literal (a quote inside is doubled).
std::string gnuplot_quote(const std::string& text);

/// Renders `commands` (everything after `set terminal` and `set output`) to stem.png (pngcairo)
/// and stem.svg. gnuplot writes temporary files that are renamed once it has succeeded; throws
/// std::runtime_error with gnuplot's status when it is missing or fails.
void render_figure(const std::string& commands, const std::filesystem::path& stem);

}  // namespace mintime
