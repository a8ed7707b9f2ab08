// Periodic checkpoints: written at their period, restored by resume, and a write that fails (a full
// disk) is counted and named while the last checkpoint stays in place.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <csignal>
#include <filesystem>
#include <memory>

#include "../test_wheels.h"
#include "fedem_terramechanics/core/error.h"
#include "fedem_terramechanics/core/rig/checkpoint.h"
#include "fedem_terramechanics/core/rig/wheel_simulation.h"

using namespace fedem_terramechanics::core;

namespace {
std::string tmpPath(const char* name) { return ::testing::TempDir() + name; }
std::unique_ptr<WheelSimulation> settled() {
  auto s = std::make_unique<WheelSimulation>(SceneConfig{}, test_support::rigWheel());
  s->setCommand({3.0, 0.2});
  s->advanceTo(0.7);
  return s;
}
}  // namespace

TEST(Checkpointer, WritesAtItsPeriodAndResumes) {
  const auto settled_ = settled();
  WheelSimulation& a = *settled_;
  const std::string path = tmpPath("checkpoint.bin");
  std::filesystem::remove(path);
  Checkpointer every_day(path, 86400.0, "scene");
  EXPECT_FALSE(every_day.maybeWrite(a));  // a period has not passed
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_TRUE(Checkpointer(path, 1e-9, "scene").maybeWrite(a));
  EXPECT_FALSE(Checkpointer(path, 0.0, "scene").maybeWrite(a));  // 0: only when asked
  a.advanceTo(0.9);
  ASSERT_TRUE(every_day.write(a));
  EXPECT_EQ(every_day.written(), 1u);
  EXPECT_EQ(every_day.lastSimTime(), a.state().time_s);

  WheelSimulation b(SceneConfig{}, test_support::rigWheel());
  EXPECT_TRUE(Checkpointer(path, 0.0, "scene").resume(b));
  EXPECT_EQ(b.state().step, a.state().step);
  EXPECT_FALSE(Checkpointer(tmpPath("no_checkpoint.bin"), 0.0, "scene").resume(b));  // none: from the start
  EXPECT_THROW(Checkpointer(path, 0.0, "another scene").resume(b), Error);
}

TEST(Checkpointer, AFullDiskKeepsTheLastCheckpoint) {
  const auto settled_ = settled();
  WheelSimulation& a = *settled_;
  const std::string path = tmpPath("checkpoint_full.bin");
  Checkpointer c(path, 0.0, "scene");
  ASSERT_TRUE(c.write(a));
  const std::int64_t good_step = a.state().step;
  const auto size = std::filesystem::file_size(path);
  a.advanceTo(1.0);
  // The disk is full after half a checkpoint: the write fails with EFBIG, as it would with ENOSPC.
  rlimit old{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old), 0);
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = old;
  small.rlim_cur = size / 2;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  const bool wrote = c.write(a);
  setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_FALSE(wrote);
  EXPECT_EQ(c.failures(), 1u);
  EXPECT_NE(c.lastError().find("failed writing state file '" + path + ".tmp'"), std::string::npos)
      << c.lastError();
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  WheelSimulation b(SceneConfig{}, test_support::rigWheel());
  ASSERT_TRUE(c.resume(b));
  EXPECT_EQ(b.state().step, good_step);  // the last good checkpoint
  ASSERT_TRUE(c.write(a));               // room again: the next write succeeds and clears the error
  EXPECT_TRUE(c.lastError().empty());
}
