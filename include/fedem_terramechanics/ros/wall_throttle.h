// At most once per period of wall time. ROS_*_THROTTLE counts on ros::Time, which in the simulator is
// its own simulated time: its first message would wait until the simulation had run for the period,
// and a run waiting in lock-step (its time stopped) would never say it again.
#pragma once

#include <ros/time.h>

namespace fedem_terramechanics {

class WallThrottle {
 public:
  explicit WallThrottle(double period_s) : period_s_(period_s) {}
  /// True the first time, then once the period has passed since it last was.
  bool due() {
    const ros::WallTime now = ros::WallTime::now();
    if (said_ && (now - last_).toSec() < period_s_) return false;
    said_ = true;
    last_ = now;
    return true;
  }

 private:
  double period_s_;
  ros::WallTime last_;
  bool said_ = false;
};

}  // namespace fedem_terramechanics
