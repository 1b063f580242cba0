#include "cli_common.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <vector>

#include "terranav/core/error.hpp"
#include "terranav/core/text_io.hpp"

namespace terranav::apps {

CLI::Option* addInputArgument(CLI::App& command, std::string& path) {
  return command
      .add_option("MAP_OR_SCENARIO", path,
                  "Scenario (.yaml) or elevation map (.xml authors' format, .asc, .png + .yaml)")
      ->required();
}

CLI::Option* addAuthorsDataOption(CLI::App& command, std::string& dir) {
  dir = defaultAuthorsDataDir();
  return command
      .add_option("--authors-data", dir,
                  "Folder of the reference paper's experiment data (holds data/ and results/); "
                  "default: $TERRANAV_AUTHORS_DATA or ../shared/reference/authors-experiments")
      ->type_name("DIR");
}

Scenario loadInput(const std::string& path, const std::string& authors_data_dir,
                   const std::string& option) {
  namespace fs = std::filesystem;
  std::error_code ec;
  TERRANAV_REQUIRE(fs::exists(path, ec), path, option, "file not found", path);
  TERRANAV_REQUIRE(!fs::is_directory(path, ec), path, option,
                   "is a folder; expected a scenario or map file", path);
  ScenarioContext context;
  context.authors_data_dir = authors_data_dir;
  return loadMapOrScenario(path, context);
}

std::vector<double> parseNumberList(const std::string& text, const std::string& command,
                                    const char* option, std::initializer_list<std::size_t> counts,
                                    const std::string& expected) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    double d = 0.0;
    TERRANAV_REQUIRE(io::parseNumber(item, d), command, option, expected, text);
    v.push_back(d);
  }
  TERRANAV_REQUIRE(std::find(counts.begin(), counts.end(), v.size()) != counts.end(), command,
                   option, expected, text);
  return v;
}

Pose2 parsePose(const std::string& text, const std::string& command, const char* option,
                bool& yaw_given) {
  const std::vector<double> v = parseNumberList(
      text, command, option, {2, 3}, "expected x,y or x,y,yaw (numbers in metres and radians)");
  yaw_given = v.size() == 3;
  return {v[0], v[1], yaw_given ? v[2] : 0.0};
}

const NavTask& findTask(const Scenario& scenario, const std::string& input, int task_id) {
  for (const NavTask& t : scenario.tasks)
    if (t.id == task_id) return t;
  throwInputError(input, "--task",
                  scenario.tasks.empty()
                      ? std::string("the input has no tasks")
                      : "no task with this id (ids " + toText(scenario.tasks.front().id) + " .. " +
                            toText(scenario.tasks.back().id) + ")",
                  toText(task_id));
}

std::string sourceDirDefault() {
  const char* env = std::getenv("TERRANAV_SOURCE_DIR");
  return env && *env ? env : ".";
}

RunInfo commandRunInfo(const std::vector<std::string>& args, const std::string& source_dir) {
#if defined(__AVX2__)
  const char* flags = "optimised build with AVX2 (-march=native)";
#elif defined(__OPTIMIZE__)
  const char* flags = "optimised build without -march=native";
#else
  const char* flags = "unoptimised build";
#endif
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  return collectRunInfo(static_cast<int>(argv.size()), argv.data(), source_dir, flags);
}

std::string displayName(const Scenario& scenario, const std::string& path) {
  if (!scenario.name.empty()) return scenario.name;
  return std::filesystem::path(path).filename().string();
}

std::string oneLine(const std::string& message) {
  std::string out;
  out.reserve(message.size());
  for (std::size_t i = 0; i < message.size(); ++i) {
    const char c = message[i];
    if (c == '\r') continue;
    if (c == '\n') {
      // Drop trailing newlines; join inner ones.
      if (message.find_first_not_of("\r\n", i) != std::string::npos) out += "; ";
      while (i + 1 < message.size() && (message[i + 1] == '\n' || message[i + 1] == '\r')) ++i;
      continue;
    }
    out += c;
  }
  return out;
}

void printError(const std::string& message) {
  std::cerr << "terranav: " << oneLine(message) << std::endl;
}

ChildOutcome runInChildProcess(const std::function<std::string()>& work) {
  ChildOutcome outcome;
  int fds[2];
  if (pipe(fds) != 0) {
    outcome.failure = "cannot create a pipe";
    return outcome;
  }
  std::cout.flush();
  std::cerr.flush();
  const pid_t pid = fork();
  if (pid < 0) {
    close(fds[0]);
    close(fds[1]);
    outcome.failure = "fork failed";
    return outcome;
  }
  if (pid == 0) {
    close(fds[0]);
    std::string text;
    try {
      text = work();
    } catch (const std::exception& e) {
      printError(e.what());
      _exit(3);
    }
    for (std::size_t sent = 0; sent < text.size();) {
      const ssize_t n = write(fds[1], text.data() + sent, text.size() - sent);
      if (n <= 0) _exit(4);
      sent += static_cast<std::size_t>(n);
    }
    _exit(0);
  }
  close(fds[1]);
  char buf[4096];
  for (ssize_t n; (n = read(fds[0], buf, sizeof buf)) > 0;)
    outcome.output.append(buf, static_cast<std::size_t>(n));
  close(fds[0]);
  int status = 0;
  if (waitpid(pid, &status, 0) != pid)
    outcome.failure = "lost its process";
  else if (WIFSIGNALED(status))
    outcome.failure = "killed by signal " + std::to_string(WTERMSIG(status));
  else if (WEXITSTATUS(status) != 0)
    outcome.failure = "exit code " + std::to_string(WEXITSTATUS(status));
  return outcome;
}

void abortIfRequestedFor(const std::string& planner) {
  const char* name = std::getenv("TERRANAV_ABORT_IN_PLANNER");
  if (name && planner == name) std::abort();
}

int runApp(CLI::App& app, int argc, char** argv) {
  // CLI11 reports a mistyped subcommand as "a subcommand is required"; name it instead.
  if (argc > 1 && argv[1][0] != '-') {
    const std::string word = argv[1];
    std::string valid;
    bool known = false;
    for (const CLI::App* sub : app.get_subcommands({})) {
      known = known || sub->check_name(word);
      valid += (valid.empty() ? "" : ", ") + sub->get_name();
    }
    if (!known) {
      printError("unknown subcommand '" + word + "'; valid subcommands: " + valid);
      return kExitInputError;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);  // --help and friends: print and exit 0
  } catch (const CLI::ParseError& e) {
    printError(std::string(e.what()) + " (see --help)");
    return kExitInputError;
  } catch (const InputError& e) {
    printError(e.what());
    return kExitInputError;
  } catch (const RunFailure& e) {
    printError(e.what());
    return kExitRunFailure;
  } catch (const std::exception& e) {
    printError(e.what());
    return kExitInputError;
  }
  return 0;
}

ProgressPrinter::ProgressPrinter(std::ostream& out, std::string label, long total)
    : out_(out),
      label_(std::move(label)),
      total_(total),
      start_(std::chrono::steady_clock::now()) {}

void ProgressPrinter::update(long done) {
  if (total_ <= 0 || done <= last_printed_) return;
  if (done * 10 < next_tenth_ * total_) return;
  last_printed_ = done;
  while (next_tenth_ <= 10 && done * 10 >= next_tenth_ * total_) ++next_tenth_;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  out_ << label_ << ": " << done << "/" << total_ << " (" << std::fixed << std::setprecision(1)
       << elapsed << " s)" << std::endl;
  out_.unsetf(std::ios::floatfield);
}

CLI::App* benchGroup(CLI::App& app) {
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
    if (sub->get_name() == "bench") return sub;
  CLI::App* bench = app.add_subcommand("bench", "Experiment and benchmark programs");
  bench->require_subcommand(1);
  return bench;
}

}  // namespace terranav::apps
