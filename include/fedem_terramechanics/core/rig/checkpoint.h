// Periodic checkpoints of a run: the whole simulation (rig/state_file.h) written atomically to one
// file each period of wall time, so that a run killed at any moment loses at most a period of work
// and resumes from the last checkpoint bit for bit.
#pragma once

#include <chrono>
#include <cstddef>
#include <string>

namespace fedem_terramechanics {
namespace core {

class WheelSimulation;

class Checkpointer {
 public:
  /// Writes to `path` every `period_s` of wall time (0: only when asked); `fingerprint` names the
  /// scene (a checkpoint is refused by another scene).
  Checkpointer(std::string path, double period_s, std::string fingerprint);

  /// Writes when a period has passed since the last write (or since construction); returns whether
  /// it wrote. Never throws: a failed write (a full disk) is counted and its message kept, and the
  /// previous checkpoint stays in place.
  bool maybeWrite(const WheelSimulation& sim);
  /// Writes now; the same as maybeWrite otherwise.
  bool write(const WheelSimulation& sim);
  /// Restores `sim` from the file when there is one (returns false when there is none); throws Error
  /// for a file that is there but cannot be used (another scene, corrupt), leaving `sim` as it was.
  bool resume(WheelSimulation& sim) const;

  const std::string& path() const { return path_; }
  double period() const { return period_s_; }
  std::size_t written() const { return written_; }
  std::size_t failures() const { return failures_; }
  /// Wall time spent writing, in all and the last write [s].
  double secondsWriting() const { return seconds_writing_; }
  double lastWriteSeconds() const { return last_write_s_; }
  /// The simulated time of the last checkpoint written [s] (NaN before the first).
  double lastSimTime() const { return last_sim_time_s_; }
  /// The message of the last failed write; empty once a write has succeeded after it.
  const std::string& lastError() const { return last_error_; }

 private:
  std::string path_, fingerprint_;
  double period_s_;
  std::chrono::steady_clock::time_point last_;
  std::size_t written_ = 0, failures_ = 0;
  double seconds_writing_ = 0.0, last_write_s_ = 0.0;
  double last_sim_time_s_;
  std::string last_error_;
};

}  // namespace core
}  // namespace fedem_terramechanics
