// fedem_terramechanics simulator node. Exit codes: 0 done, 1 bad input, 2 the run diverged.
#include <ros/ros.h>

#include <cstdio>

#include "fedem_terramechanics/core/error.h"
#include "fedem_terramechanics/ros/sim_node.h"

int main(int argc, char** argv) {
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
