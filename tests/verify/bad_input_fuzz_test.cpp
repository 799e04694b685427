// A seeded fuzzer of bad input over every option of every subcommand, as read from each one's
// --help: every value it sends is invalid for the option whatever the rest of the command line
// (empty, NaN, infinities, overflow, words where numbers or names belong), alone and in seeded
// pairs. Each run must end within its time limit with exit status 2 and an error naming one of
// the options it was given: no crash, no hang, no exit 0 or 1 on an invalid value.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cli_runner.hpp"

namespace {

using mintime::testing::read_file;
using mintime::testing::scratch_dir;

struct OptionSpec {
  std::string command, name, type;
};

// `--name TYPE` of every option with a value, from `mintime COMMAND --help`.
std::vector<OptionSpec> options_of(const std::string& command) {
  const auto help = scratch_dir() / ("help-" + command);
  const std::string line = std::string("'") + MINTIME_CLI + "' " + command + " --help >'" + help.string() + "'";
  EXPECT_EQ(std::system(line.c_str()), 0) << line;
  std::vector<OptionSpec> options;
  std::istringstream text(read_file(help));
  const std::regex option(R"(^\s+(?:-\w,)?(--[a-z0-9-]+) ([A-Z]+[^ ]*))");
  for (std::string l; std::getline(text, l);) {
    std::smatch m;
    if (std::regex_search(l, m, option)) options.push_back({command, m[1], m[2]});
  }
  return options;
}

// Values invalid for the option whatever else is on the command line.
std::vector<std::string> bad_values(const OptionSpec& o) {
  const std::string& t = o.type;
  if (t.rfind("FLOAT", 0) == 0) return {"", "nan", "inf", "-inf", "abc", "1e999", "1,5"};
  if (t.rfind("UINT", 0) == 0) return {"", "abc", "1.5", "nan", "-1", "99999999999999999999999"};
  if (t.rfind("INT", 0) == 0) return {"", "abc", "1.5", "nan", "99999999999999999999999"};
  if (t.rfind("TEXT:{", 0) == 0) return {"", "abc", "NaN"};
  // Paths: any name may be a file to write, so only the empty one is invalid everywhere.
  for (const char* path : {"--report", "--output", "--csv", "--plot"})
    if (o.name == path) return {""};
  if (o.name == "--law-library" || t == "TEXT:FILE") return {"", "/nonexistent/mintime-fuzz"};
  return {"", "abc", "nan"};  // angles, mesh and guess lists, shards, boxes: parsed by mintime
}

std::string quoted(const std::string& value) { return "'" + value + "'"; }

struct Case {
  std::string command;
  std::vector<std::pair<std::string, std::string>> options;  // name, bad value
};

struct Result {
  int status;
  std::string err;
};

// One run under `timeout` (status 124 when it hangs), with files of its own per worker thread.
Result run(const Case& c, int worker) {
  const auto err = scratch_dir() / ("fuzz-err-" + std::to_string(worker));
  // In a folder of its own: a value taken for a file name lands there, not in the source tree.
  const auto cwd = scratch_dir() / ("fuzz-cwd-" + std::to_string(worker));
  std::filesystem::create_directories(cwd);
  std::string line = "cd '" + cwd.string() + "' && timeout 30 '" + std::string(MINTIME_CLI) + "' " + c.command;
  for (const auto& [name, value] : c.options) line += " " + name + "=" + quoted(value);
  line += " >/dev/null 2>'" + err.string() + "' </dev/null";
  const int raw = std::system(line.c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, read_file(err)};
}

std::string describe(const Case& c) {
  std::string d = "mintime " + c.command;
  for (const auto& [name, value] : c.options) d += " " + name + "=" + quoted(value);
  return d;
}

TEST(BadInputFuzz, EveryOptionOfEveryCommandRefusesEveryBadValueByName) {
  std::vector<OptionSpec> all;
  for (const char* command : {"verify", "reproduce", "solve", "merge"}) {
    const std::vector<OptionSpec> found = options_of(command);
    EXPECT_FALSE(found.empty()) << command;
    all.insert(all.end(), found.begin(), found.end());
  }
  std::vector<Case> cases;
  for (const OptionSpec& o : all)
    for (const std::string& v : bad_values(o)) cases.push_back({o.command, {{o.name, v}}});
  // Seeded pairs of bad options on one command line: one of the two must be named.
  const unsigned seed = 20261215;
  std::mt19937 engine(seed);
  std::uniform_int_distribution<std::size_t> pick(0, all.size() - 1);
  for (int k = 0; k < 1600; ++k) {
    const OptionSpec& a = all[pick(engine)];
    std::vector<const OptionSpec*> others;  // merge has one option with a value: no pair
    for (const OptionSpec& o : all)
      if (o.command == a.command && o.name != a.name) others.push_back(&o);
    if (others.empty()) continue;
    const OptionSpec* b = others[engine() % others.size()];
    const std::vector<std::string> va = bad_values(a), vb = bad_values(*b);
    cases.push_back({a.command, {{a.name, va[engine() % va.size()]}, {b->name, vb[engine() % vb.size()]}}});
  }
  std::atomic<std::size_t> next{0};
  std::mutex failures_mutex;
  std::vector<std::string> failures;
  auto worker = [&](int id) {
    for (std::size_t k = next++; k < cases.size(); k = next++) {
      const Case& c = cases[k];
      const Result r = run(c, id);
      bool named = false;
      for (const auto& [name, value] : c.options) named = named || r.err.find(name) != std::string::npos;
      if (r.status != 2 || !named) {
        const std::lock_guard<std::mutex> lock(failures_mutex);
        failures.push_back(describe(c) + "\n  exit " + std::to_string(r.status) + ": " + r.err);
      }
    }
  };
  std::thread first(worker, 0), second(worker, 1);
  first.join();
  second.join();
  EXPECT_GT(cases.size(), 2000u);
  for (std::size_t k = 0; k < failures.size() && k < 25; ++k) ADD_FAILURE() << failures[k];
  EXPECT_TRUE(failures.empty()) << failures.size() << " of " << cases.size() << " cases (seed " << seed << ")";
}

}  // namespace
