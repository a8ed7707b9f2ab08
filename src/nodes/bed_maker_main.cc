// fedem_terramechanics bed-making node: offers ~make_bed (see ros/bed_maker_node.h).
#include <ros/ros.h>

#include "fedem_terramechanics/ros/bed_maker_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "bed_maker");
  fedem_terramechanics::BedMakerNode node(ros::NodeHandle("~"));
  ros::spin();
  return 0;
}
