// The bed-making node: a thin adapter over io::makeBed, for making beds from a running ROS system.
//
// Parameters: ~config (default scene file for requests that name none).
// Services: ~make_bed (MakeBed): generates and consolidates the bed of a scene and writes it, or says
// it is up to date; progress is logged every 0.05 s of simulated consolidation time. Bad input (no
// file, a scene that is not a DEM one, bad values) and a diverging consolidation come back as
// success = false with the message; the node carries on.
#pragma once

#include <ros/ros.h>

#include "fedem_terramechanics/MakeBed.h"

namespace fedem_terramechanics {

class BedMakerNode {
 public:
  explicit BedMakerNode(ros::NodeHandle pnh);

 private:
  bool onMakeBed(MakeBed::Request& req, MakeBed::Response& res);
  ros::NodeHandle pnh_;
  ros::ServiceServer srv_;
};

}  // namespace fedem_terramechanics
