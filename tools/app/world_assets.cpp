#include "app/world_assets.h"

namespace winta::app {

std::shared_ptr<const WorldAssets> build_world_assets(const Scenario& s) {
  auto assets = std::make_shared<WorldAssets>();
  assets->model = std::make_unique<sim::SimModel>(s.world, s.vehicle, s.physics);
  assets->scene = std::make_unique<sim::EmbreeScene>(assets->model->model(), assets->model->vehicle_root_body());
  return assets;
}

std::shared_ptr<const WorldAssets> WorldCache::get(const Scenario& s) {
  const nlohmann::json full = scenario_to_json(s);
  // the moving objects are per run, not part of the compiled world: drawing them never rebuilds it
  nlohmann::json world = full["world"];
  world.erase("dynamic_objects");
  world.erase("dynamic_objects_random");
  const std::string key = world.dump() + full["vehicle"].dump() + full["physics"].dump();
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = assets_.find(key);
  if (it != assets_.end()) return it->second;
  // Built under the lock: concurrent runs wanting the same world wait instead of building twice.
  auto built = build_world_assets(s);
  assets_.emplace(key, built);
  return built;
}

std::size_t WorldCache::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return assets_.size();
}

}  // namespace winta::app
