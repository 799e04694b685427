#include "mintime/paper_figures.hpp"

#include "gnuplot.hpp"
#include "mintime/arm_kinematics.hpp"
#include "mintime/error.hpp"

namespace mintime {
namespace {

// Common settings: CSV with a header row, a title naming the case, the law and the seed.
std::string preamble(const std::string& title) {
  return "set datafile separator ','\n"
         "set key outside right top box opaque\n"
         "set grid\n"
         "set title " +
         gnuplot_quote(title) + " noenhanced\n";
}

}  // namespace

std::vector<std::filesystem::path> write_paper_figures(const ReproductionReport& report,
                                                       const std::filesystem::path& directory,
                                                       OutputTransaction& outputs) {
  std::filesystem::create_directories(directory);
  const std::filesystem::path csv = directory / "trajectory.csv";
  // gnuplot reads the staged CSV: until the command commits, the one in place may be an earlier run's.
  const std::filesystem::path staged_csv = outputs.stage(csv, trajectory_csv(report));
  std::vector<std::filesystem::path> files{csv};

  const ArmSimulationOptions& o = report.request.simulation;
  const bool estimating = o.estimation.enabled;
  std::string what = (is_paper_case(o) ? "the paper's case" : "user case") + std::string(", law ") +
                     std::string(to_string(report.request.law));
  if (estimating) {
    what += ", " + std::string(to_string(o.estimation.noise.distribution)) + " noise, " +
            std::string(to_string(o.estimation.observer.kind)) + " observer, seed " +
            std::to_string(o.estimation.noise.seed);
  } else {
    what += ", exact measurements";
  }
  const std::string data = gnuplot_quote(staged_csv.string());
  auto draw = [&](const std::string& name, const std::string& commands) {
    render_figure(commands, directory / name, outputs);
    files.push_back(directory / (name + ".png"));
    files.push_back(directory / (name + ".svg"));
  };

  const Eigen::Vector2d target_xy = end_effector_position<double>(o.plant, o.target);
  const Eigen::Vector2d start_xy = end_effector_position<double>(o.plant, o.start);
  std::string path = preamble("Fig. 2: end-effector path - " + what) +
                     "set xlabel 'x (m)'\nset ylabel 'y (m)'\nset size ratio -1\n"
                     "plot ";
  if (estimating)
    path +=
        data +
        " using 'measured_x':'measured_y' every 5 with dots lc rgb '#aaaaaa' title 'measured', " +
        data +
        " using 'estimated_x':'estimated_y' with lines lw 1 lc rgb '#d95f02' title 'estimated', ";
  path += data + " using 'x':'y' with lines lw 2 dt 2 lc rgb '#000000' title 'true', ";
  path +=
      "'-' using 1:2 with points pt 7 ps 1.5 title 'start', '-' using 1:2 with points pt 9 ps 2 "
      "title 'target'\n" +
      format_value(start_xy(0)) + "," + format_value(start_xy(1)) + "\ne\n" +
      format_value(target_xy(0)) + "," + format_value(target_xy(1)) + "\ne\n";
  draw("fig2_end_effector", path);

  for (int i = 1; i <= 2; ++i) {
    const std::string j = std::to_string(i);
    std::string plot =
        preamble("Fig. " + std::to_string(i + 2) + ": joint " + j + " - " + what) +
        "set xlabel 'time t (s)'\n"
        "set ylabel 'angle (rad), angular velocity (rad/s), v (rad/s^2)' noenhanced\n"
        "plot ";
    if (estimating)
      plot += data + " using 't':'measured_theta" + j +
              "' every 5 with dots lc rgb '#bbbbbb' title 'measured theta" + j + "', " + data +
              " using 't':'estimated_theta" + j +
              "' with lines lw 2 dt 3 lc rgb '#1b9e77' title 'estimated theta" + j + "', ";
    plot += data + " using 't':'theta" + j +
            "' with lines lw 2 dt 2 lc rgb '#000000' title 'true theta" + j + "', " +
            format_value(o.target(i - 1)) + " with lines lw 1 lc rgb '#7570b3' title 'desired theta" + j +
            "', " + data + " using 't':'theta" + j +
            "_dot' with lines lw 1.5 dt 4 lc rgb '#d95f02' title 'dtheta" + j + "/dt', " + data +
            " using 't':'v" + j + "' with lines lw 1.5 dt 5 lc rgb '#e7298a' title 'v" + j + "'\n";
    draw("fig" + std::to_string(i + 2) + "_joint" + j, plot);
  }

  std::string errors = preamble("Fig. 5: angle errors - " + what) +
                       "set xlabel 'time t (s)'\nset ylabel 'theta_i - theta_{id} (rad)'\nplot ";
  for (int i = 1; i <= 2; ++i) {
    const std::string j = std::to_string(i), d = format_value(o.target(i - 1));
    errors += data + " using 't':(column('theta" + j + "') - " + d + ") with lines lw 2 title 'e" +
              j + " true', ";
    if (estimating)
      errors += data + " using 't':(column('estimated_theta" + j + "') - " + d +
                ") with lines lw 1 dt 3 title 'e" + j + " estimated', ";
  }
  errors.resize(errors.size() - 2);
  draw("fig5_angle_errors", errors + "\n");

  draw("fig6_torques", preamble("Fig. 6: torques (4) - " + what) +
                           "set xlabel 'time t (s)'\nset ylabel 'torque (N m)'\n"
                           "plot " +
                           data + " using 't':'tau1' with lines lw 2 title 'tau1', " + data +
                           " using 't':'tau2' with lines lw 2 dt 2 title 'tau2'\n");
  return files;
}

}  // namespace mintime
