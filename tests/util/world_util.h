// Helpers for tests that build worlds by hand: a body from a primitive, and poses.
#pragma once

#include <memory>

#include "geometry/primitive.h"
#include "world/world.h"

namespace graspsynth::testing {

/// A body whose geometry is the primitive (exact rays and projection, tessellated surface).
inline std::shared_ptr<BodyGeometry> PrimitiveBody(const Primitive& p) {
  auto g = std::make_shared<BodyGeometry>();
  g->name = p.TypeName();
  g->primitive = p;
  g->surface = Tessellate(p);
  return g;
}

inline Eigen::Isometry3d At(const Eigen::Vector3d& p, const Eigen::Matrix3d& R = Eigen::Matrix3d::Identity()) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R;
  X.translation() = p;
  return X;
}

inline Eigen::Isometry3d At(double x, double y, double z) { return At(Eigen::Vector3d(x, y, z)); }

}  // namespace graspsynth::testing
