#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "fedem_terramechanics/core/error.h"
#include "fedem_terramechanics/io/data_paths.h"

namespace fi = fedem_terramechanics::io;

namespace {

// Sets (or, with nullptr, unsets) an environment variable for one test and restores it after.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    const char* old = std::getenv(name);
    had_ = old != nullptr;
    if (had_) old_ = old;
    if (value)
      setenv(name, value, 1);
    else
      unsetenv(name);
  }
  ~ScopedEnv() {
    if (had_)
      setenv(name_, old_.c_str(), 1);
    else
      unsetenv(name_);
  }

 private:
  const char* name_;
  bool had_ = false;
  std::string old_;
};

std::string noPackage(const std::string&) { return ""; }

}  // namespace

TEST(DataPaths, TheDataDirectoryFollowsFedemDataDirThenRosHomeThenHome) {
  ScopedEnv home("HOME", "/home/u");
  {
    ScopedEnv own("FEDEM_DATA_DIR", "/data/fedem");
    ScopedEnv ros("ROS_HOME", "/tmp/roshome");
    EXPECT_EQ(fi::dataDirectory(), "/data/fedem");
  }
  {
    ScopedEnv own("FEDEM_DATA_DIR", nullptr);
    ScopedEnv ros("ROS_HOME", "/tmp/roshome");
    EXPECT_EQ(fi::dataDirectory(), "/tmp/roshome/fedem_terramechanics");
  }
  ScopedEnv own("FEDEM_DATA_DIR", nullptr);
  ScopedEnv ros("ROS_HOME", nullptr);
  EXPECT_EQ(fi::dataDirectory(), "/home/u/.ros/fedem_terramechanics");
  ScopedEnv nohome("HOME", nullptr);
  EXPECT_THROW(fi::dataDirectory(), fedem_terramechanics::core::Error);
}

TEST(DataPaths, RelativePathsGoUnderTheDataDirectoryAbsoluteOnesStay) {
  ScopedEnv own("FEDEM_DATA_DIR", "/data/fedem");
  EXPECT_EQ(fi::dataPath("beds/a.fedembed", noPackage), "/data/fedem/beds/a.fedembed");
  EXPECT_EQ(fi::dataPath("/abs/a.bin", noPackage), "/abs/a.bin");
  EXPECT_EQ(fi::dataPath("file:///abs/b.bin", noPackage), "/abs/b.bin");
  EXPECT_EQ(fi::dataPath("package://pkg/x.bin", [](const std::string& p) { return "/share/" + p; }),
            "/share/pkg/x.bin");
  EXPECT_THROW(fi::dataPath("package://missing/x.bin", noPackage), fedem_terramechanics::core::Error);
  EXPECT_THROW(fi::dataPath("", noPackage), fedem_terramechanics::core::Error);
}

TEST(DataPaths, WritingARelativePathMakesItsFoldersUnderTheDataDirectory) {
  const std::string dir = ::testing::TempDir() + "fedem_data_paths_test";
  ScopedEnv own("FEDEM_DATA_DIR", dir.c_str());
  const std::string path = fi::dataPathForWriting("states/run1/state.bin", noPackage);
  EXPECT_EQ(path, dir + "/states/run1/state.bin");
  EXPECT_TRUE(std::filesystem::is_directory(dir + "/states/run1"));
  // An absolute path is the caller's: its folders are not made.
  EXPECT_EQ(fi::dataPathForWriting("/nonexistent_fedem_dir/x.bin", noPackage),
            "/nonexistent_fedem_dir/x.bin");
  EXPECT_FALSE(std::filesystem::exists("/nonexistent_fedem_dir"));
}
