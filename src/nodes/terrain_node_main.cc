// fedem_terramechanics co-simulation terrain node. Exit codes: 0 done, 1 bad input, 2 the terrain
// stopped (a guard; its last good state saved), 3 the partner fell silent (cosim.timeout_s).
#include <ros/ros.h>

#include <cstdio>

#include "fedem_terramechanics/core/error.h"
#include "fedem_terramechanics/ros/terrain_node.h"

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  ros::init(argc, argv, "fedem_terrain");
  try {
    fedem_terramechanics::TerrainNode node(ros::NodeHandle(), ros::NodeHandle("~"));
    return node.run();
  } catch (const fedem_terramechanics::core::Error& e) {
    std::fprintf(stderr, "[FATAL] fedem_terrain: %s\n", e.what());
    if (ros::isInitialized() && ros::isStarted()) ROS_FATAL("fedem_terrain: %s", e.what());
    return 1;
  }
}
