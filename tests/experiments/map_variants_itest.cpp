// bench variants: the generator is seeded and its worlds load with their tasks on level ground;
// a small run writes its files and resumes from the store.

#include <filesystem>
#include <sstream>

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
