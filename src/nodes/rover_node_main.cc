// fedem_terramechanics rover node. Exit codes: 0 done, 1 bad input, 2 the run diverged, 3 a lock-step
// controller fell silent (rover_node.lock_step_timeout_s).
#include <ros/ros.h>

#include <cstdio>

#include "fedem_terramechanics/core/error.h"
#include "fedem_terramechanics/ros/rover_node.h"

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  ros::init(argc, argv, "fedem_rover");
  try {
    fedem_terramechanics::RoverNode node(ros::NodeHandle(), ros::NodeHandle("~"));
    return node.run();
  } catch (const fedem_terramechanics::core::Error& e) {
    std::fprintf(stderr, "[FATAL] fedem_rover: %s\n", e.what());
    if (ros::isInitialized() && ros::isStarted()) ROS_FATAL("fedem_rover: %s", e.what());
    return 1;
  }
}
