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

namespace {

// The run the figures show, for their titles.
std::string run_description(const ReproductionReport& report) {
  const ArmSimulationOptions& o = report.request.simulation;
  std::string what = (is_paper_case(o) ? "the paper's case" : "user case") + std::string(", law ") +
                     law_name(report.request);
  if (!o.estimation.enabled) return what + ", exact measurements";
  return what + ", " + std::string(to_string(o.estimation.noise.distribution)) + " noise, " +
         std::string(to_string(o.estimation.observer.kind)) + " observer, seed " +
         std::to_string(o.estimation.noise.seed);
}

// Fig. 2: the end effector's path, true (and measured and estimated), its start and target.
std::string end_effector_figure(const ArmSimulationOptions& o, const std::string& data, const std::string& what) {
  const Eigen::Vector2d target_xy = end_effector_position<double>(o.plant, o.target);
  const Eigen::Vector2d start_xy = end_effector_position<double>(o.plant, o.start);
  std::string path = preamble("Fig. 2: end-effector path - " + what) +
                     "set xlabel 'x (m)'\nset ylabel 'y (m)'\nset size ratio -1\n"
                     "plot ";
  if (o.estimation.enabled)
    path += data + " using 'measured_x':'measured_y' every 5 with dots lc rgb '#aaaaaa' title 'measured', " + data +
            " using 'estimated_x':'estimated_y' with lines lw 1 lc rgb '#d95f02' title 'estimated', ";
  path += data + " using 'x':'y' with lines lw 2 dt 2 lc rgb '#000000' title 'true', ";
  path +=
      "'-' using 1:2 with points pt 7 ps 1.5 title 'start', '-' using 1:2 with points pt 9 ps 2 "
      "title 'target'\n" +
      format_value(start_xy(0)) + "," + format_value(start_xy(1)) + "\ne\n" + format_value(target_xy(0)) + "," +
      format_value(target_xy(1)) + "\ne\n";
  return path;
}

// Figs. 3 and 4: joint i's angle (true, measured, estimated), its target, velocity and v.
std::string joint_figure(const ArmSimulationOptions& o, int i, const std::string& data, const std::string& what) {
  const std::string j = std::to_string(i);
  std::string plot = preamble("Fig. " + std::to_string(i + 2) + ": joint " + j + " - " + what) +
                     "set xlabel 'time t (s)'\n"
                     "set ylabel 'angle (rad), angular velocity (rad/s), v (rad/s^2)' noenhanced\n"
                     "plot ";
  if (o.estimation.enabled)
    plot += data + " using 't':'measured_theta" + j + "' every 5 with dots lc rgb '#bbbbbb' title 'measured theta" +
            j + "', " + data + " using 't':'estimated_theta" + j +
            "' with lines lw 2 dt 3 lc rgb '#1b9e77' title 'estimated theta" + j + "', ";
  plot += data + " using 't':'theta" + j + "' with lines lw 2 dt 2 lc rgb '#000000' title 'true theta" + j + "', " +
          format_value(o.target(i - 1)) + " with lines lw 1 lc rgb '#7570b3' title 'desired theta" + j + "', " + data +
          " using 't':'theta" + j + "_dot' with lines lw 1.5 dt 4 lc rgb '#d95f02' title 'dtheta" + j + "/dt', " +
          data + " using 't':'v" + j + "' with lines lw 1.5 dt 5 lc rgb '#e7298a' title 'v" + j + "'\n";
  return plot;
}

// Fig. 5: both joints' angle errors, true (and estimated).
std::string errors_figure(const ArmSimulationOptions& o, const std::string& data, const std::string& what) {
  std::string errors = preamble("Fig. 5: angle errors - " + what) +
                       "set xlabel 'time t (s)'\nset ylabel 'theta_i - theta_{id} (rad)'\nplot ";
  for (int i = 1; i <= 2; ++i) {
    const std::string j = std::to_string(i), d = format_value(o.target(i - 1));
    errors += data + " using 't':(column('theta" + j + "') - " + d + ") with lines lw 2 title 'e" + j + " true', ";
    if (o.estimation.enabled)
      errors += data + " using 't':(column('estimated_theta" + j + "') - " + d + ") with lines lw 1 dt 3 title 'e" +
                j + " estimated', ";
  }
  errors.resize(errors.size() - 2);
  return errors + "\n";
}

}  // namespace

std::vector<std::filesystem::path> write_paper_figures(const ReproductionReport& report,
                                                       const std::filesystem::path& directory,
                                                       OutputTransaction& outputs) {
  outputs.create_directories(directory);
  const std::filesystem::path csv = directory / "trajectory.csv";
  // gnuplot reads the staged CSV: until the command commits, the one in place may be an earlier run's.
  const std::filesystem::path staged_csv = outputs.stage(csv, trajectory_csv(report));
  std::vector<std::filesystem::path> files{csv};
  const ArmSimulationOptions& o = report.request.simulation;
  const std::string what = run_description(report);
  const std::string data = gnuplot_quote(staged_csv.string());
  auto draw = [&](const std::string& name, const std::string& commands) {
    render_figure(commands, directory / name, outputs);
    files.push_back(directory / (name + ".png"));
    files.push_back(directory / (name + ".svg"));
  };
  draw("fig2_end_effector", end_effector_figure(o, data, what));
  for (int i = 1; i <= 2; ++i)
    draw("fig" + std::to_string(i + 2) + "_joint" + std::to_string(i), joint_figure(o, i, data, what));
  draw("fig5_angle_errors", errors_figure(o, data, what));
  draw("fig6_torques", preamble("Fig. 6: torques (4) - " + what) +
                           "set xlabel 'time t (s)'\nset ylabel 'torque (N m)'\n"
                           "plot " +
                           data + " using 't':'tau1' with lines lw 2 title 'tau1', " + data +
                           " using 't':'tau2' with lines lw 2 dt 2 title 'tau2'\n");
  return files;
}

std::vector<std::filesystem::path> write_reproduction_files(const ReproductionReport& report, const std::string& csv,
                                                            const std::string& plot) {
  OutputTransaction outputs;
  if (!csv.empty()) outputs.stage(csv, trajectory_csv(report));
  std::vector<std::filesystem::path> figures;
  if (!plot.empty()) figures = write_paper_figures(report, plot, outputs);
  outputs.commit();
  return figures;
}

}  // namespace mintime
