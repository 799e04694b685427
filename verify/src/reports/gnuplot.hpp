#pragma once
// Figures through gnuplot: one script, rendered as PNG and SVG, each file complete or absent.

#include <filesystem>
#include <string>

#include "mintime/output_transaction.hpp"

namespace mintime {

/// `text` as a gnuplot single-quoted string literal (a quote inside is doubled).
std::string gnuplot_quote(const std::string& text);

/// Renders `commands` (everything after `set terminal` and `set output`) to stem.png (pngcairo)
/// and stem.svg, staged in `outputs`: they appear with the command's other outputs when it
/// commits. Throws OutputError with gnuplot's status when it is missing or fails.
void render_figure(const std::string& commands, const std::filesystem::path& stem, OutputTransaction& outputs);

}  // namespace mintime
