#include "fedem_terramechanics/vehicle/terrain_link.h"

#include <sstream>

#include "fedem_terramechanics/core/terrain/terrain_exchange.h"
#include "fedem_terramechanics/core/terrain/terrain_factory.h"

namespace fedem_terramechanics {
namespace vehicle {
namespace {

class LocalTerrainLink : public TerrainLink {
 public:
  LocalTerrainLink(const core::SceneConfig& scene, const std::vector<LinkedWheel>& wheels, double period_s) {
    std::vector<core::TerrainBody> bodies;
    for (const LinkedWheel& w : wheels) bodies.push_back(w.body);
    std::unique_ptr<core::Terrain> terrain = core::makeTerrain(scene, bodies);
    const std::vector<double> loads = core::bodyWeights(bodies);
    core::checkedStableTimeStep(*terrain, scene, loads);
    stable_period_s_ = core::couplingPeriodLimit(*terrain, scene, loads);
    const double dt = scene.integrator.time_step_s;
    exchange_ = std::make_unique<core::TerrainExchange>(
        std::move(terrain), dt, period_s > 0.0 ? period_s : dt, scene.guards.max_overlap_fraction,
        scene.guards.max_speed_m_s);
  }

  const std::vector<core::TerrainForces>& exchange(
      const std::vector<core::WheelKinematics>& wheels) override {
    return exchange_->exchange(exchange_->time(), wheels);
  }
  double time() const override { return exchange_->time(); }
  double period() const override { return exchange_->period(); }
  double highestPointUnder(double x, double y, double half_x, double half_y) const override {
    return exchange_->terrain().highestPointUnder(x, y, half_x, half_y);
  }
  double stablePeriod() const override { return stable_period_s_; }
  std::string description() const override {
    std::ostringstream s;
    s << "terrain '" << exchange_->terrain().modelName() << "' (" << exchange_->terrain().particleCount()
      << " particles)";
    return s.str();
  }
  const core::Terrain* localTerrain() const override { return &exchange_->terrain(); }

 private:
  std::unique_ptr<core::TerrainExchange> exchange_;
  double stable_period_s_ = 0.0;
};

}  // namespace

std::unique_ptr<TerrainLink> makeLocalTerrainLink(const core::SceneConfig& scene,
                                                  const std::vector<LinkedWheel>& wheels, double period_s) {
  return std::make_unique<LocalTerrainLink>(scene, wheels, period_s);
}

}  // namespace vehicle
}  // namespace fedem_terramechanics
