// config_reference: prints the configuration reference (docs/configuration.md) generated from the
// schemas of the nodes' settings and of the scene. Exit codes: 0 done, 1 bad input.
#include "fedem_terramechanics/io/config_reference.h"

#include <cstdio>
#include <fstream>
#include <iostream>

#include "fedem_terramechanics/ros/node_config.h"
#include "fedem_terramechanics/ros/rover_node_config.h"
#include "fedem_terramechanics/ros/terrain_node_config.h"
#include "tool_args.h"

int main(int argc, char** argv) {
  namespace fedem = fedem_terramechanics;
  CLI::App app{"Prints the scene's configuration reference (Markdown) from its schema.", "config_reference"};
  std::string out;
  app.add_option("--out", out, "write it to this file instead of standard output");
  FEDEM_PARSE_ARGS(app, argc, argv);
  std::vector<fedem::io::SceneKey> keys = fedem::nodeConfigKeys();
  for (const auto& k : fedem::terrainNodeConfigKeys()) keys.push_back(k);
  for (const auto& k : fedem::roverNodeConfigKeys()) keys.push_back(k);
  for (const auto& k : fedem::io::sceneReferenceKeys()) keys.push_back(k);
  const std::string text = fedem::io::configurationReference(keys);
  if (out.empty()) {
    std::cout << text;
    return 0;
  }
  std::ofstream f(out);
  if (!(f << text)) {
    std::fprintf(stderr, "config_reference: cannot write '%s'\n", out.c_str());
    return 1;
  }
  return 0;
}
