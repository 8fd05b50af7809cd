// Poses, quaternions and the seeded random generator shared by every stage.
//
// Frame convention (monogram notation, as in Drake): X_AB is the pose of frame B in frame A, so a
// point p_B in B is p_A = X_AB * p_B. W is the world, H the hand (approach) frame, L a link, O the
// object, B a body. p_ is a position, n_ a unit normal, R_ a rotation. Units: metres, radians.
// Quaternions in files are (w, x, y, z) with unit norm.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <string>

namespace graspsynth {

/// A pose from a position and a (w, x, y, z) unit quaternion.
Eigen::Isometry3d MakePose(const Eigen::Vector3d& p, const Eigen::Quaterniond& q);
/// (w, x, y, z) of a quaternion, in that order.
std::array<double, 4> QuatToWxyz(const Eigen::Quaterniond& q);
/// The rotation of a pose as a unit quaternion with w >= 0 (a canonical sign for output).
Eigen::Quaterniond CanonicalQuat(const Eigen::Isometry3d& X);
/// A rotation that takes +z to the unit vector `z`, with no particular roll.
Eigen::Matrix3d RotationZTo(const Eigen::Vector3d& z);

/// A seeded pseudo-random generator (xoshiro256**, seeded through splitmix64). Its outputs are
/// defined by this code alone, not by the standard library, so a seed gives the same numbers on
/// every platform. Every random draw in graspsynth comes from one of these, passed explicitly.
class Rng {
 public:
  explicit Rng(uint64_t seed);
  /// An independent generator for sub-task `stream` (a scene, a run, a thread-independent chunk):
  /// the same (seed, stream) gives the same child whatever was drawn before.
  Rng Child(uint64_t stream) const;

  uint64_t NextU64();
  /// Uniform in [0, 1), 53 bits.
  double Uniform();
  /// Uniform in [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  /// Uniform integer in [0, n), n > 0, without modulo bias.
  uint64_t UniformIndex(uint64_t n);
  /// A uniformly random rotation (Shoemake's method).
  Eigen::Quaterniond UniformRotation();

 private:
  uint64_t seed_;
  std::array<uint64_t, 4> s_;
};

}  // namespace graspsynth
