#include "cli_common.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <new>
#include <sstream>
#include <vector>

#include "terranav/core/error.hpp"
#include "terranav/core/text_io.hpp"
#include "terranav/terrain/map_io.hpp"

namespace terranav::apps {

CLI::Option* addInputArgument(CLI::App& command, std::string& path) {
  // How a GDAL raster map is read (process-wide, like the size budget; set while parsing).
  command.add_option_function<int>(
      "--band",
      [](int band) {
        RasterReadOptions r = rasterReadOptions();
        r.band = band;
        setRasterReadOptions(r);
      },
      "Band of a GDAL raster map (.tif, ...) holding the elevation (default 1)");
  command
      .add_option_function<double>(
          "--resample",
          [](double metres) {
            TERRANAV_REQUIRE(std::isfinite(metres) && metres > 0.0, "terranav", "--resample",
                             "must be a positive cell size in metres", toText(metres));
            RasterReadOptions r = rasterReadOptions();
            r.resample_m = metres;
            setRasterReadOptions(r);
          },
          "Warp a GDAL raster map (bilinear) to square cells of this size, in its CRS or, for a "
          "geographic CRS, in the UTM zone of its centre (default: refuse such rasters)")
      ->type_name("M");
  return command
      .add_option("MAP_OR_SCENARIO", path,
                  "Scenario (.yaml) or elevation map (.xml authors' format, .asc, .png + .yaml, "
                  "GeoTIFF .tif or another GDAL raster: .vrt, .img, .hgt, .dem)")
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
  return {v[0], v[1], yaw_given ? wrapAngle(v[2]) : 0.0};  // 1e300 rad would never turn
}

bool parseStartAndGoal(const std::string& start_text, const std::string& goal_text,
                       const std::string& command, Pose2& start, bool& start_yaw_given,
                       Pose2& goal) {
  if (start_text.empty() && goal_text.empty()) return false;
  TERRANAV_REQUIRE(!start_text.empty() && !goal_text.empty(), command, "--start/--goal",
                   "give both", start_text + " " + goal_text);
  bool goal_yaw_given = false;
  start = parsePose(start_text, command, "--start", start_yaw_given);
  goal = parsePose(goal_text, command, "--goal", goal_yaw_given);
  return true;
}

std::string sourceDirDefault() {
  const char* env = std::getenv("TERRANAV_SOURCE_DIR");
  return env && *env ? env : ".";
}

RunInfo commandRunInfo(const std::vector<std::string>& args) {
#if defined(__AVX2__)
  const char* flags = "optimised build with AVX2 (-march=native)";
#elif defined(__OPTIMIZE__)
  const char* flags = "optimised build without -march=native";
#else
  const char* flags = "unoptimised build";
#endif
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  return collectRunInfo(static_cast<int>(argv.size()), argv.data(), flags);
}

void printError(const std::string& message) {
  std::cerr << "terranav: " << oneLine(message) << std::endl;
}

std::string commandContext(const CLI::App& app) {
  std::string text;
  const CLI::App* current = &app;
  for (auto subs = app.get_subcommands(); !subs.empty(); subs = current->get_subcommands()) {
    current = subs.front();
    text += (text.empty() ? "" : " ") + current->get_name();
  }
  for (const char* name : {"MAP_OR_SCENARIO", "CLOUD"}) {
    const CLI::Option* input = current->get_option_no_throw(name);
    if (input && input->count() > 0) return text + " " + input->results().front();
  }
  return text.empty() ? std::string("terranav") : text;
}

void addBudgetOption(CLI::App& app) {
  app.add_option_function<std::string>(
         "--budget",
         [](const std::string& text) {
           SizeBudget budget = sizeBudget();
           budget.parse(text, "--budget");
           setSizeBudget(budget);
         },
         "Raise (or lower) the size budget, e.g. cells=2e8,points=1e8 (keys: cells, points, "
         "samples, tasks, bumps; defaults " +
             std::to_string(SizeBudget{}.cells) + " cells, " + std::to_string(SizeBudget{}.points) +
             " points, " + std::to_string(SizeBudget{}.samples) + " samples, " +
             std::to_string(SizeBudget{}.tasks) + " tasks, " + std::to_string(SizeBudget{}.bumps) +
             " bumps)")
      ->type_name("KEY=N,...");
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
  } catch (const std::bad_alloc&) {
    printError(commandContext(app) +
               ": out of memory (raise the limit or use a smaller "
               "input; terranav --budget bounds what one input may allocate)");
    return kExitRunFailure;
  } catch (const std::exception& e) {
    // Last resort: an error no layer named; name the command and its input at least.
    printError(commandContext(app) + ": " + e.what());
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
