// A sweep's heat maps: log10 of the relative gaps over the x1-x2 grid, drawn by gnuplot from the
// sweep's CSV file, with the cell sizes and the title from its table.

#include <set>
#include <string>
#include <variant>

#include "gnuplot.hpp"
#include "mintime/error.hpp"
#include "mintime/sweep_table.hpp"

namespace mintime {
namespace {

// The values of one figure column over the rows, each once.
std::set<double> distinct(const SweepTable& table, const char* column) {
  const std::optional<std::size_t> c = figure_index(table.parameters, column);
  std::set<double> values;
  if (!c) return values;  // a problem of one state has no x2
  for (const SweepTableRow& r : table.rows) values.insert(r.figures[*c]);
  return values;
}

// Half the spacing of a grid's coordinates: half a heat map cell.
double half_cell(const std::set<double>& v) {
  return v.size() > 1 ? (*v.rbegin() - *v.begin()) / (2.0 * static_cast<double>(v.size() - 1)) : 0.5;
}

// The gnuplot commands every map shares: ranges, the CSV's layout, labels, the palette.
std::string common_commands(const SweepTable& table) {
  const std::set<double> x1s = distinct(table, "x1"), x2s = distinct(table, "x2");
  const double dx = half_cell(x1s), dy = half_cell(x2s);
  std::string ranges;
  if (!x1s.empty() && !x2s.empty())
    ranges = "set xrange [" + format_value(*x1s.begin() - dx) + ":" + format_value(*x1s.rbegin() + dx) +
             "]\nset yrange [" + format_value(*x2s.begin() - dy) + ":" + format_value(*x2s.rbegin() + dy) + "]\n";
  return ranges +
         "set datafile separator ','\nset datafile commentschars '#'\nset key above\n"
         "set xlabel 'x1 = e (rad)'\nset ylabel 'x2 = de/dt (rad/s)'\nset palette rgbformulae 33,13,10\n"
         "dx = " + format_value(dx) + "\ndy = " + format_value(dy) + "\n"
         "failed(col) = strcol('verdict') eq 'fail' ? column(col) : NaN\n";
}

}  // namespace

void write_sweep_heat_maps(const SweepTable& table, const std::string& csv_path, const std::string& directory,
                           OutputTransaction& outputs) {
  const std::string data = gnuplot_quote(csv_path);
  const std::string law = ", law " + std::visit([](const auto& p) { return p.law; }, table.parameters);
  const std::string common = common_commands(table);
  auto map = [&](const std::string& name, const std::string& column, const std::string& title,
                 const std::string& label) {
    // log10 of a zero gap is −inf; 1e-17 floors it below double precision.
    const std::string commands =
        common + "set title " + gnuplot_quote(title + law) + " noenhanced\nset cblabel " + gnuplot_quote(label) +
        " noenhanced\nplot " + data + " using 'x1':'x2':(dx):(dy):(log10(abs(column('" + column +
        "')) + 1e-17)) with boxxyerror fs solid 1.0 noborder lc palette title '', " + data +
        " using 'x1':(failed('x2')) with points pt 2 ps 1.5 lc rgb 'black' title 'a check failed'\n";
    render_figure(commands, directory + "/" + name, outputs);
  };
  map("collocation_gap", "relative_gap", "Relative gap |tf - T| / T: Hermite-Simpson collocation vs the optimum",
      "log10 |tf_HS - T| / T");
  map("closed_loop_gap", "closed_loop_relative_gap",
      "Relative gap |arrival - T| / T: the law in closed loop vs the optimum", "log10 |arrival - T| / T");
}

}  // namespace mintime
