// The result store: a result comes back only for its own job key and fingerprint; a changed
// input file or build id invalidates it; writes leave no temporary files.

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "terranav/core/atomic_file.hpp"
#include "terranav/core/run_info.hpp"
#include "terranav/experiments/result_store.hpp"

namespace terranav {
namespace {

namespace fs = std::filesystem;

class ResultStoreTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("terranav_store_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    input_ = (dir_ / "map.asc").string();
    writeFileAtomically(input_, "map v1\n");
  }
  void TearDown() override { fs::remove_all(dir_); }

  Fingerprint fingerprint(const std::string& build = "build-1") const {
    Fingerprint fp(build);
    fp.addFile("map", input_).add("seed", "1");
    return fp;
  }

  fs::path dir_;
  std::string input_;
};

TEST_F(ResultStoreTest, SavedResultLoadsBackUnderItsJobKey) {
  const ResultStore store((dir_ / "runs").string(), ".txt");
  EXPECT_FALSE(store.load("cone_SR_7", fingerprint()));
  store.save("cone_SR_7", fingerprint(), "row 7\n");
  const auto got = store.load("cone_SR_7", fingerprint());
  ASSERT_TRUE(got);
  EXPECT_EQ(*got, "row 7\n");
}

TEST_F(ResultStoreTest, ARecordSavedUnderAnotherJobKeyIsRecomputed) {
  const ResultStore store((dir_ / "runs").string(), ".txt");
  store.save("cone_SR_8", fingerprint(), "row 8\n");
  // Task 8's file under task 7's name: same fingerprint, other job.
  fs::copy_file(store.path("cone_SR_8", fingerprint()), store.path("cone_SR_7", fingerprint()));
  EXPECT_FALSE(store.load("cone_SR_7", fingerprint()));
  EXPECT_TRUE(store.load("cone_SR_8", fingerprint()));
}

TEST_F(ResultStoreTest, AChangedInputFileInvalidates) {
  const ResultStore store((dir_ / "runs").string(), ".txt");
  store.save("job", fingerprint(), "result\n");
  writeFileAtomically(input_, "map v2\n");
  EXPECT_FALSE(store.load("job", fingerprint()));
}

TEST_F(ResultStoreTest, AChangedBuildIdInvalidates) {
  const ResultStore store((dir_ / "runs").string(), ".txt");
  store.save("job", fingerprint("build-1"), "result\n");
  EXPECT_FALSE(store.load("job", fingerprint("build-2")));
  EXPECT_EQ(Fingerprint().text(), Fingerprint(buildId()).text());
}

TEST_F(ResultStoreTest, AForgedFingerprintLineIsNotReused) {
  const ResultStore store((dir_ / "runs").string(), ".txt");
  store.save("job", fingerprint(), "result\n");
  // Same file name, different recorded fingerprint (e.g. a collision of the 8-digit name).
  const std::string file = store.path("job", fingerprint());
  std::string text = readFile(file);
  text.replace(text.find("# fingerprint ") + 14, 4, "0000");
  writeFileAtomically(file, text);
  EXPECT_FALSE(store.load("job", fingerprint()));
}

TEST_F(ResultStoreTest, SaveIsAtomicAndReplacesOtherFingerprints) {
  const ResultStore store((dir_ / "runs").string(), ".tsv");
  store.save("a", fingerprint("build-1"), "old\n");
  store.save("a_b", fingerprint("build-1"), "other job\n");
  store.save("a", fingerprint("build-2"), "new\n");
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir_ / "runs")) {
    ++files;
    EXPECT_EQ(entry.path().extension(), ".tsv") << entry.path();  // no temporary file left
  }
  EXPECT_EQ(files, 2);
  EXPECT_EQ(*store.load("a", fingerprint("build-2")), "new\n");
  EXPECT_EQ(*store.load("a_b", fingerprint("build-1")), "other job\n");
}

TEST_F(ResultStoreTest, StaleRunningMarkersAreRemoved) {
  const ResultStore store((dir_ / "runs").string(), ".tsv");
  store.save("a", fingerprint(), "rows\n");
  std::ofstream(store.runningMarker("a")) << "rrtstar\t0\n";
  EXPECT_EQ(store.removeStaleMarkers(), 1);
  EXPECT_FALSE(fs::exists(store.runningMarker("a")));
  EXPECT_TRUE(store.load("a", fingerprint()));
}

TEST(BuildIdTest, NamesTheRevision) {
  EXPECT_FALSE(buildRevision().empty());
  EXPECT_EQ(buildId().rfind(buildRevision(), 0), 0u);
}

}  // namespace
}  // namespace terranav
