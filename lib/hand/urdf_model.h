// A robot's kinematic tree from a URDF file (urdfdom): links with collision geometry, joints
// with axes and limits, and forward kinematics with Eigen.
#pragma once

#include <Eigen/Geometry>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/diagnostics.h"
#include "geometry/primitive.h"

namespace graspsynth {

/// One joint of the tree. Fixed joints carry no value.
struct JointInfo {
  enum class Type { kRevolute, kContinuous, kPrismatic, kFixed };
  std::string name;
  Type type{Type::kFixed};
  int parent_link{-1};
  int child_link{-1};
  Eigen::Isometry3d X_PJ{Eigen::Isometry3d::Identity()};  ///< joint frame in the parent link at value 0
  Eigen::Vector3d axis{1, 0, 0};                          ///< unit axis in the joint (= child) frame
  double lower{0};                                        ///< limits (rad or m); ±inf for continuous
  double upper{0};
  int dof{-1};  ///< index of the joint's value in a configuration vector, -1 for fixed joints
  /// A URDF <mimic> tag: value = multiplier · leader + offset.
  struct Mimic {
    std::string leader;
    double multiplier{1};
    double offset{0};
  };
  std::optional<Mimic> mimic;
};

/// One link with its collision geometry in the link frame.
struct LinkInfo {
  std::string name;
  int parent_joint{-1};  ///< -1 for the root
  CollisionGeometry collision;
};

/// A kinematic tree loaded from URDF. Const once loaded.
class KinematicModel {
 public:
  /// Parses a URDF file; mesh collisions are loaded (relative, absolute, file:// and package://
  /// paths) and used through their convex hulls. Problems go to `diagnostics`; nullopt on error.
  static std::optional<KinematicModel> Load(const std::filesystem::path& urdf, Diagnostics& diagnostics);

  /// One model hung below a new root by a joint of its own (the virtual gripper of a hand pair):
  /// `joint`'s parent is the new root; its child is the part's root link; its dof is assigned here.
  struct Attachment {
    const KinematicModel* part{nullptr};
    JointInfo joint;
  };
  /// A tree whose root is a new link `root_link` (no geometry) with every part attached below it,
  /// in order. Link and joint names must be unique across the parts (std::invalid_argument if not).
  static KinematicModel Join(const std::string& robot_name, const std::string& root_link,
                             const std::vector<Attachment>& parts);

  const std::filesystem::path& path() const { return path_; }
  const std::string& robot_name() const { return robot_name_; }
  const std::vector<LinkInfo>& links() const { return links_; }
  const std::vector<JointInfo>& joints() const { return joints_; }
  int root_link() const { return root_; }
  /// Number of joints with a value (every non-fixed joint).
  int num_dofs() const { return static_cast<int>(dof_joints_.size()); }
  /// The joint whose value is at configuration index `dof`.
  const JointInfo& dof_joint(int dof) const { return joints_[dof_joints_[dof]]; }
  /// -1 when absent.
  int LinkIndex(const std::string& name) const;
  int JointIndex(const std::string& name) const;
  /// Names of the joints with a value, in configuration order.
  std::vector<std::string> DofNames() const;

  /// X_RL of every link (R = the root link's frame) at configuration q (size num_dofs()).
  std::vector<Eigen::Isometry3d> LinkPoses(const Eigen::VectorXd& q) const;
  /// Indices of the links moved by joint j (its child and everything below it).
  std::vector<int> LinksBelow(int joint) const;

 private:
  std::filesystem::path path_;
  std::string robot_name_;
  std::vector<LinkInfo> links_;
  std::vector<JointInfo> joints_;  ///< in topological order (parents before children)
  std::vector<int> dof_joints_;
  int root_{-1};
  std::map<std::string, int> link_index_, joint_index_;
};

}  // namespace graspsynth
