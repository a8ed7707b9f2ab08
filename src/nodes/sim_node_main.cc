// fedem_terramechanics simulator node. Exit codes: 0 done, 1 bad input, 2 the run diverged, 3 a
// lock-step controller fell silent (node.lock_step_timeout_s).
#include <ros/ros.h>

#include <cstdio>

#include "fedem_terramechanics/core/error.h"
#include "fedem_terramechanics/ros/sim_node.h"

int main(int argc, char** argv) {
  // A line at a time, also into a log file or a pipe (roslaunch's output="screen" redirected): what the
  // node says is there when it says it, not when it exits.
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  ros::init(argc, argv, "fedem_sim");
  try {
    fedem_terramechanics::SimNode node(ros::NodeHandle(), ros::NodeHandle("~"));
    return node.run();
  } catch (const fedem_terramechanics::core::Error& e) {
    // Straight to stderr as well: the message must reach the user even when rosconsole is not set up.
    std::fprintf(stderr, "[FATAL] fedem_sim: %s\n", e.what());
    if (ros::isInitialized() && ros::isStarted()) ROS_FATAL("fedem_sim: %s", e.what());
    return 1;
  }
}
