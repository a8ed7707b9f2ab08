#include "fedem_terramechanics/ros/bed_maker_node.h"

#include <chrono>
#include <string>

#include "fedem_terramechanics/core/error.h"
#include "fedem_terramechanics/io/bed_maker.h"
#include "fedem_terramechanics/io/scene_yaml.h"

namespace fedem_terramechanics {

BedMakerNode::BedMakerNode(ros::NodeHandle pnh) : pnh_(pnh) {
  srv_ = pnh_.advertiseService("make_bed", &BedMakerNode::onMakeBed, this);
}

bool BedMakerNode::onMakeBed(MakeBed::Request& req, MakeBed::Response& res) {
  const auto start = std::chrono::steady_clock::now();
  std::string config = req.config;
  if (config.empty()) pnh_.param<std::string>("config", config, "");
  try {
    if (config.empty())
      throw core::ConfigError({"make_bed: no config in the request and no ~config parameter"});
    io::BedJob job = io::bedJobFromScene(io::loadSceneFile(config), config);
    if (!req.out.empty()) job.out = req.out;
    res.bed_file = job.out;
    const core::BedDescription description = job.description();
    if (!req.force && io::bedUpToDate(job.out, description)) {
      res.success = true;
      res.steady = true;
      res.message = job.out + " is up to date (hash " + core::bedHash(description) + ")";
    } else {
      ROS_INFO("make_bed: %s -> %s ...", config.c_str(), job.out.c_str());
      double next = 0.0;
      auto progress = [&](const core::EnergySample& s) {
        if (s.time_s + 1e-9 < next) return;
        next = s.time_s + 0.05;
        ROS_INFO("make_bed: consolidating t = %.3f s, kinetic energy %.3e J", s.time_s, s.kinetic_j);
      };
      const io::MadeBed made = io::makeBed(job, progress);
      res.success = true;
      res.spheres = std::uint32_t(made.spheres);
      res.steady = made.consolidation.steady;
      res.message = "wrote " + made.path + " (hash " + made.hash + "): " + made.consolidation.reason;
    }
  } catch (const core::Error& e) {  // bad input or a diverged consolidation: said, and the node goes on
    res.success = false;
    res.message = e.what();
  }
  res.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (res.success)
    ROS_INFO("make_bed: %s", res.message.c_str());
  else
    ROS_ERROR("make_bed: %s", res.message.c_str());
  return true;  // the answer, good or bad, is in the response
}

}  // namespace fedem_terramechanics
