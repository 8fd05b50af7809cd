// An independent re-checker of written grasp files (SPEC §8), for the end-to-end tests.
//
// It re-poses every grasp marked "valid": true from the file alone (the URDF path, root_pose,
// joints) and checks what validity promises (SPEC §4). It shares no code with what it checks:
// the URDF is parsed here with urdfdom and posed by its own forward kinematics (not lib/hand's),
// distances of contact points to links and to the object are computed here (analytic for
// primitives, brute force over triangles for meshes), and nothing of lib/validate is used. From
// the libraries it takes only the inputs and the oracles: the scene and its Bullet world
// (lib/scene, lib/world) for signed distances, and the qhull hull test of lib/forceclosure.
#pragma once

#include <Eigen/Geometry>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "geometry/mesh.h"
#include "geometry/primitive.h"

namespace graspsynth::testing {

/// What RecheckGraspFile found.
struct RecheckReport {
  int grasps{0};                      ///< grasps in the file
  int valid{0};                       ///< of them marked "valid": true (the ones re-checked)
  std::vector<std::string> problems;  ///< one sentence each, "grasp rank 3: ..."; empty = all good
};

/// Tolerances of the re-check. The defaults, and why, are documented in independent_check.cc.
struct RecheckOptions {
  double contact_distance{0.001};      ///< m; (2) a contact's distance to the object surface and to its link
  double touch_distance{1e-6};         ///< m; (3) a link this close to the object (Bullet signed distance) needs a contact
  double epsilon_relative{1e-6};       ///< (4) written vs recomputed epsilon, relative
  double unit_tolerance{1e-6};         ///< (5) allowed | |n| - 1 |
  double normal_angle{0.1745329252};   ///< rad; (5) written normal vs the object's normal there (10°)
  double normal_band{1e-4};            ///< m; (5) faces this much farther than the closest one also offer a normal
  std::optional<double> penetration_tolerance;  ///< m; (1) overrides the file's validation.penetration_tolerance
};

/// Re-poses every grasp marked "valid": true from its root_pose and joints alone and checks:
/// (1) no link penetrates an obstacle by more than the tolerance (the file's
///     params."validation.penetration_tolerance" unless overridden);
/// (2) every contact lies within `contact_distance` of the object's surface and of the collision
///     geometry of the link it names;
/// (3) every link whose collision geometry touches or penetrates the object (Bullet signed
///     distance <= `touch_distance`) has at least one contact naming it;
/// (4) the contacts are in force closure by the qhull hull test (epsilon > 0) with the file's
///     object.centroid, object.max_radius, force_closure.friction and force_closure.pyramid_edges,
///     and the written epsilon agrees with the recomputed one;
/// (5) contact normals are unit and outward: within `normal_angle` of the object's normal at the
///     closest face (any face within `normal_band` of the closest, so edges accept either side).
/// Besides: a valid grasp says reason "ok", names every non-fixed URDF joint (and no other) with
/// a value within its limits. Paths in the file are tried as given (relative to the current
/// folder), then under the source tree. A file that cannot be read is one problem.
RecheckReport RecheckGraspFile(const std::filesystem::path& grasp_json, const RecheckOptions& options = {});

/// A URDF hand as the re-checker sees it: its own tree, its own collision geometry.
struct RecheckHand {
  struct Joint {
    enum class Type { kRevolute, kContinuous, kPrismatic, kFixed };
    std::string name, parent, child;
    Type type{Type::kFixed};
    Eigen::Isometry3d X_PJ{Eigen::Isometry3d::Identity()};  ///< joint frame in the parent link at value 0
    Eigen::Vector3d axis{1, 0, 0};                          ///< unit, in the joint frame
    double lower{0}, upper{0};                              ///< limits (revolute, prismatic)
  };
  std::string root;
  std::vector<Joint> joints;                          ///< parents before children
  std::map<std::string, CollisionGeometry> collision;  ///< every link, empty geometry for none
};

/// Parses the URDF (urdfdom) and builds each link's collision geometry from its <collision>
/// elements: box, cylinder, sphere, and meshes as their convex hulls (paths relative to the
/// URDF's folder or file://). nullopt with *error set for a URDF it cannot use.
std::optional<RecheckHand> LoadRecheckHand(const std::filesystem::path& urdf, std::string* error);

/// X_WL of every link by forward kinematics from the root placed at X_WR. Joints missing from
/// `q` are taken at 0 (the caller reports them).
std::map<std::string, Eigen::Isometry3d> PoseRecheckHand(const RecheckHand& hand, const Eigen::Isometry3d& X_WR,
                                                         const std::map<std::string, double>& q);

/// Distance from a point to a surface, and the outward unit normals of every face within a band
/// of the closest one.
struct SurfaceDistance {
  double distance{0};                    ///< to the surface, >= 0 (also from inside)
  bool inside{false};                    ///< the point is inside the solid
  std::vector<Eigen::Vector3d> normals;  ///< outward, of the faces within the band
};

/// Against a box, cylinder or sphere in its own frame (p_P in that frame, normals too); exact.
/// Other primitive types are not supported (URDF has none) and abort.
SurfaceDistance PrimitiveSurfaceDistance(const Primitive& primitive, const Eigen::Vector3d& p_P, double band);

/// Against a triangle mesh, every triangle (brute force). `inside` is only meaningful for a
/// closed convex outward mesh (behind every face plane).
SurfaceDistance MeshSurfaceDistance(const Mesh& mesh, const Eigen::Vector3d& p, double band);

/// Distance from p_W to the solid collision geometry of a link posed at X_WL (0 inside).
/// Infinite for empty geometry.
double DistanceToLinkGeometry(const CollisionGeometry& geometry, const Eigen::Isometry3d& X_WL,
                              const Eigen::Vector3d& p_W);

}  // namespace graspsynth::testing
