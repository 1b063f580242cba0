// bench variants: the generator is seeded and its worlds load with their tasks on level ground;
// a small run writes its files and resumes from the store.

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "terranav/core/atomic_file.hpp"
#include "terranav/core/error.hpp"
#include "terranav/experiments/map_variants.hpp"
#include "terranav/navigation/scenario.hpp"

namespace terranav {
namespace {

namespace fs = std::filesystem;

TEST(MapVariants, TheGeneratorIsSeededAndItsWorldsLoad) {
  const fs::path dir = fs::temp_directory_path() / "terranav_variants_gen";
  fs::create_directories(dir / "robots");
  fs::copy_file(std::string(TERRANAV_SOURCE_DIR) + "/scenarios/robots/mppi_disk.yaml",
                dir / "robots/mppi_disk.yaml", fs::copy_options::overwrite_existing);
  for (const char* family : {"cone", "ramp", "pits"}) {
    EXPECT_EQ(mapVariantYaml(family, 2, 10, 7), mapVariantYaml(family, 2, 10, 7));
    EXPECT_NE(mapVariantYaml(family, 2, 10, 7), mapVariantYaml(family, 3, 10, 7));
    EXPECT_NE(mapVariantYaml(family, 2, 10, 7), mapVariantYaml(family, 2, 10, 8));
    for (int k = 0; k < 4; ++k) {
      const std::string file = (dir / (std::string(family) + ".yaml")).string();
      writeFileAtomically(file, mapVariantYaml(family, k, 10, 7));
      const Scenario s = loadScenario(file, {});
      EXPECT_EQ(s.tasks.size(), 10u) << family << " " << k;
      const auto range = s.map.heightRange();
      ASSERT_TRUE(range.has_value());
      EXPECT_GT(range->second - range->first, 0.03) << family << " " << k << ": no feature";
    }
  }
  fs::remove_all(dir);
}

// The lines of a generated world that differ from another's.
std::vector<std::string> differingLines(const std::string& a, const std::string& b) {
  std::istringstream sa(a), sb(b);
  std::vector<std::string> out;
  std::string la, lb;
  while (std::getline(sa, la) && std::getline(sb, lb))
    if (la != lb) out.push_back(lb);
  return out;
}

TEST(MapVariants, AFixedParameterChangesOnlyItself) {
  const std::string ramp = mapVariantYaml("ramp", 1, 10, 7);
  const std::vector<std::string> lines =
      differingLines(ramp, mapVariantYaml("ramp", 1, 10, 7, {{"width_m", 2.0}}));
  ASSERT_EQ(lines.size(), 2u);  // the comment, and the ramp with its width
  EXPECT_NE(lines[0].find("width_m 2"), std::string::npos) << lines[0];
  EXPECT_NE(lines[1].find("type: ramp"), std::string::npos) << lines[1];
  EXPECT_NE(lines[1].find("width: 2,"), std::string::npos) << lines[1];
  // Both pits take a fixed depth; nothing else moves.
  const std::vector<std::string> pits = differingLines(
      mapVariantYaml("pits", 0, 10, 7), mapVariantYaml("pits", 0, 10, 7, {{"depth_m", 0.1}}));
  ASSERT_EQ(pits.size(), 3u);
  for (std::size_t i = 1; i < pits.size(); ++i)
    EXPECT_NE(pits[i].find("depth: 0.1}"), std::string::npos) << pits[i];
}

TEST(MapVariants, ImpossibleGeneratorSettingsNameTheParameter) {
  const auto message = [](const MapGeneratorSettings& fixed) {
    try {
      mapVariantYaml("ramp", 0, 10, 7, fixed, "study.yaml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message({{"wdth_m", 2.0}}).find("unknown parameter of the ramp generator"),
            std::string::npos);
  EXPECT_NE(message({{"width_m", 9.0}}).find("set.width_m"), std::string::npos);
  // A ramp of 0.6 m at 0.02 rad would start 30 m before the map does.
  EXPECT_NE(message({{"height_m", 0.6}, {"slope_rad", 0.02}}).find("must start on the map"),
            std::string::npos);
  EXPECT_EQ(message({{"width_m", 2.0}}), "");
  EXPECT_EQ(mapGeneratorParameters("cone").size(), 5u);
  EXPECT_TRUE(mapGeneratorParameters("hill").empty());
}

TEST(MapVariants, ASmallRunWritesItsFilesAndResumes) {
  const fs::path dir = fs::temp_directory_path() / "terranav_variants_run";
  fs::remove_all(dir);
  MapVariantsOptions o;
  o.source_dir = TERRANAV_SOURCE_DIR;
  o.output_dir = dir.string();
  o.families = {"pits"};
  o.methods = {"SR+"};
  o.variants = 1;
  o.tasks = 1;
  o.threads = 1;
  std::ostringstream progress;
  const MapVariantsSummary first = runMapVariants(o, progress);
  EXPECT_EQ(first.runs, 2);  // straight line and Theta* path
  EXPECT_EQ(first.computed, 2);
  for (const char* f :
       {"variants.md", "tasks.csv", "README.md", "pits.png", "scenarios/pits_0.yaml"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  EXPECT_NE(first.markdown.find("Theta* path"), std::string::npos);
  const std::string csv = readFile((dir / "tasks.csv").string());
  const MapVariantsSummary again = runMapVariants(o, progress);
  EXPECT_EQ(again.resumed, 2);
  EXPECT_EQ(again.computed, 0);
  EXPECT_EQ(readFile((dir / "tasks.csv").string()).size(), csv.size());
  o.families = {"dunes"};
  EXPECT_THROW(o.validate(), InputError);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace terranav
