// A user's own "sim_node": fills fedem_terramechanics's command message and checks a scene with its
// core library, the two things a controller package takes from it.
#include <fedem_terramechanics/WheelCommand.h>
#include <fedem_terramechanics/core/rig/scene_config.h>

#include <cstdio>

int main() {
  fedem_terramechanics::WheelCommand cmd;
  cmd.angular_velocity = 5.0;
  fedem_terramechanics::core::SceneConfig scene;
  scene.validate();
  std::printf("command w = %g rad/s; default load %g N\n", cmd.angular_velocity, scene.rig.vertical_load_n);
  return 0;
}
