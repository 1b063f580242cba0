// The Table 1 runner on a small subset: files written, resume, thread-count independence, and
// the authors' results files read back to their published figures.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "terranav/core/atomic_file.hpp"
#include "terranav/core/error.hpp"
#include "terranav/experiments/table1.hpp"

namespace terranav {
namespace {

namespace fs = std::filesystem;

/// tasks.csv without the two control-time columns (wall time differs between runs).
std::string withoutTimes(const std::string& csv) {
  std::stringstream in(csv);
  std::string out, line;
  while (std::getline(in, line)) out += line.substr(0, line.rfind(',', line.rfind(',') - 1)) + "\n";
  return out;
}

/// An empty folder in the process's own temp folder (tests/support/private_temp_dir.cpp).
fs::path freshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / name;
  fs::remove_all(dir);
  return dir;
}

Table1Options smallRun(const std::string& out, int threads) {
  Table1Options o;
  o.source_dir = TERRANAV_SOURCE_DIR;
  o.output_dir = out;
  o.maps = {"cone"};
  o.methods = {"SR", "ST"};
  o.tasks = 2;
  o.threads = threads;
  o.run_info.command = "terranav bench table1 --maps cone --methods SR,ST --tasks 2";
  return o;
}

TEST(Table1, SmallRunWritesResumesAndIgnoresThreadCount) {
  const fs::path dir = freshDir("terranav_table1_itest");
  std::ostringstream progress;
  const Table1Summary first = runTable1(smallRun((dir / "a").string(), 2), progress);
  EXPECT_EQ(first.runs, 4);
  EXPECT_EQ(first.computed, 4);
  for (const char* f : {"table1.md", "tasks.csv", "cone.png", "config/SR.yaml", "config/ST.yaml"})
    EXPECT_TRUE(fs::exists(dir / "a" / f)) << f;
  const std::string csv = readFile((dir / "a" / "tasks.csv").string());
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5);
  EXPECT_NE(first.markdown.find("| procedural cone | SR |"), std::string::npos) << first.markdown;
  EXPECT_NE(progress.str().find("4/4 done"), std::string::npos) << progress.str();

  const Table1Summary again = runTable1(smallRun((dir / "a").string(), 2), progress);
  EXPECT_EQ(again.resumed, 4);
  EXPECT_EQ(again.computed, 0);
  EXPECT_EQ(readFile((dir / "a" / "tasks.csv").string()), csv);

  // Task 1's stored record under task 0's file name is not task 0's result: it runs again.
  std::string task0, task1;
  for (const auto& entry : fs::directory_iterator(dir / "a" / ".runs")) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("cone_SR_0_", 0) == 0) task0 = entry.path().string();
    if (name.rfind("cone_SR_1_", 0) == 0) task1 = entry.path().string();
  }
  ASSERT_FALSE(task0.empty() || task1.empty());
  fs::copy_file(task1, task0, fs::copy_options::overwrite_existing);
  const Table1Summary mixed = runTable1(smallRun((dir / "a").string(), 2), progress);
  EXPECT_EQ(mixed.resumed, 3);
  EXPECT_EQ(mixed.computed, 1);
  EXPECT_EQ(withoutTimes(readFile((dir / "a" / "tasks.csv").string())), withoutTimes(csv));

  const Table1Summary single = runTable1(smallRun((dir / "b").string(), 1), progress);
  EXPECT_EQ(single.computed, 4);
  EXPECT_EQ(withoutTimes(readFile((dir / "b" / "tasks.csv").string())), withoutTimes(csv));
  fs::remove_all(dir);
}

TEST(Table1, TheBulletPlantAddsPhysicalSafety) {
  const fs::path dir = freshDir("terranav_table1_bullet_itest");
  Table1Options o = smallRun(dir.string(), 2);
  o.methods = {"SR"};
  o.plant = PlantKind::kBullet;
  o.figures = false;
  std::ostringstream progress;
  const Table1Summary s = runTable1(o, progress);
  EXPECT_EQ(s.computed, 2);
  EXPECT_NE(s.markdown.find("physically safe"), std::string::npos);
  EXPECT_NE(s.markdown.find("## Physically, in Bullet"), std::string::npos) << s.markdown;
  const std::string csv = readFile((dir / "tasks.csv").string());
  EXPECT_NE(csv.find(",bullet,"), std::string::npos) << csv;
  // Read back from the store, the records keep their plant and events.
  const Table1Summary again = runTable1(o, progress);
  EXPECT_EQ(again.resumed, 2);
  EXPECT_EQ(readFile((dir / "tasks.csv").string()), csv);
  fs::remove_all(dir);
}

TEST(Table1, AReplayInBulletJudgesTheKinematicSuccessesPhysically) {
  const fs::path dir = freshDir("terranav_table1_replay_itest");
  Table1Options o = smallRun(dir.string(), 2);
  o.methods = {"SR"};
  o.figures = false;
  std::ostringstream progress;
  const Table1Summary plain = runTable1(o, progress);
  EXPECT_EQ(plain.markdown.find("## Physically, in Bullet"), std::string::npos);
  o.replay_bullet = true;
  const Table1Summary replayed = runTable1(o, progress);
  EXPECT_EQ(replayed.computed, 2);  // not the plain runs read back
  EXPECT_NE(replayed.markdown.find("replayed on the four-wheel robot in Bullet"),
            std::string::npos);
  EXPECT_NE(replayed.markdown.find("## Physically, in Bullet"), std::string::npos);
  const std::string csv = readFile((dir / "tasks.csv").string());
  // Every success is judged (1 or 0), and the plant stays kinematic.
  std::stringstream rows(csv);
  std::string row;
  std::getline(rows, row);
  int judged = 0;
  while (std::getline(rows, row))
    if (row.find(",reached,") != std::string::npos) {
      EXPECT_TRUE(row.find(",kinematic,1,") != std::string::npos ||
                  row.find(",kinematic,0,") != std::string::npos)
          << row;
      ++judged;
    }
  EXPECT_GT(judged, 0) << csv;
  const Table1Summary again = runTable1(o, progress);
  EXPECT_EQ(again.resumed, 2);
  EXPECT_EQ(withoutTimes(readFile((dir / "tasks.csv").string())), withoutTimes(csv));
  o.plant = PlantKind::kBullet;
  EXPECT_THROW(o.validate(), InputError);
  fs::remove_all(dir);
}

TEST(Table1, TheGlobalReferenceIsItsOwnJob) {
  const fs::path dir = freshDir("terranav_table1_global_itest");
  Table1Options o = smallRun(dir.string(), 2);
  o.methods = {"SR"};
  o.figures = false;
  std::ostringstream progress;
  EXPECT_EQ(runTable1(o, progress).computed, 2);
  o.reference = "global";
  const Table1Summary global = runTable1(o, progress);
  EXPECT_EQ(global.computed, 2);  // not the straight-line runs read back
  EXPECT_EQ(global.resumed, 0);
  EXPECT_NE(global.markdown.find("Theta* path"), std::string::npos) << global.markdown;
  o.reference = "spline";
  EXPECT_THROW(o.validate(), InputError);
  fs::remove_all(dir);
}

TEST(Table1, UnknownIdsAreInputErrors) {
  Table1Options o = smallRun("/tmp/unused", 1);
  o.maps = {"map9"};
  EXPECT_THROW(o.validate(), InputError);
  o = smallRun("/tmp/unused", 1);
  o.methods = {"XY"};
  EXPECT_THROW(o.validate(), InputError);
}

TEST(Table1, AuthorsResultsFilesReadBack) {
  const char* env = std::getenv("TERRANAV_AUTHORS_DATA");
  if (!env || !*env)
    GTEST_SKIP() << "TERRANAV_AUTHORS_DATA is empty: the authors' folder is absent";
  const std::string dir = std::string(env) + "/results/";
  const AuthorsTaskResult r = readAuthorsTaskResult(dir + "map_1_sr_result_task_0.txt");
  EXPECT_TRUE(r.reached);
  EXPECT_EQ(r.steps, 329);  // 331 lines: 329 poses, True, the time
  EXPECT_NEAR(r.control_time_s, 0.0666177, 1e-7);
  // Their README's figure: map 1, SR, mean path length 11.18 m over 100 successes.
  double length = 0.0;
  int solved = 0;
  for (int k = 0; k < 100; ++k) {
    const AuthorsTaskResult t =
        readAuthorsTaskResult(dir + "map_1_sr_result_task_" + std::to_string(k) + ".txt");
    if (!t.reached) continue;
    ++solved;
    length += t.path_length_m;
  }
  EXPECT_EQ(solved, 100);
  EXPECT_NEAR(length / solved, 11.18, 0.005);
}

}  // namespace
}  // namespace terranav
