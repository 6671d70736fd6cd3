// The world's rigid ground seen by the contact element: the contact model's HeightField interface
// over the vehicle's Terrain, so tires and collision boxes stand on one and the same ground.
#pragma once

#include <memory>

#include "physics/contact/contact_heightfield.h"
#include "physics/vehicle/vehicle_terrain.h"

namespace hudsim::physics {

class TerrainHeightField final : public contact::HeightField {
 public:
  explicit TerrainHeightField(std::shared_ptr<const vehicle::Terrain> t) : terrain_(std::move(t)) {}
  double height(double x, double y) const override { return terrain_->height(x, y); }
  Eigen::Vector3d normal(double x, double y) const override { return terrain_->normal(x, y); }
  double max_height() const override { return terrain_->max_height(); }

 private:
  std::shared_ptr<const vehicle::Terrain> terrain_;
};

}  // namespace hudsim::physics
