#include "hand/urdf_model.h"

#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>

#include "geometry/convex_hull.h"
#include "geometry/mesh_io.h"

namespace graspsynth {
namespace {

Eigen::Isometry3d ToIsometry(const urdf::Pose& pose) {
  double x, y, z, w;
  pose.rotation.getQuaternion(x, y, z, w);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return X;
}

// Resolves a URDF mesh reference: package://pkg/rel searches the URDF's ancestor folders for a
// folder named pkg; file:// and plain paths are absolute or relative to the URDF's folder.
std::optional<std::filesystem::path> ResolveMeshPath(const std::string& filename, const std::filesystem::path& urdf) {
  const std::filesystem::path base = urdf.parent_path();
  if (filename.rfind("package://", 0) == 0) {
    const std::string rest = filename.substr(10);
    const size_t slash = rest.find('/');
    const std::string package = rest.substr(0, slash);
    const std::string relative = slash == std::string::npos ? "" : rest.substr(slash + 1);
    for (std::filesystem::path dir = std::filesystem::absolute(base); !dir.empty(); dir = dir.parent_path()) {
      if (dir.filename() == package && std::filesystem::exists(dir / relative)) return dir / relative;
      if (std::filesystem::exists(dir / package / relative)) return dir / package / relative;
      if (dir == dir.parent_path()) break;
    }
    return std::nullopt;
  }
  std::filesystem::path p = filename.rfind("file://", 0) == 0 ? filename.substr(7) : filename;
  if (p.is_relative()) p = base / p;
  if (!std::filesystem::exists(p)) return std::nullopt;
  return p.lexically_normal();
}

}  // namespace

std::optional<KinematicModel> KinematicModel::Load(const std::filesystem::path& path, Diagnostics& diagnostics) {
  const SourceLocation file{path.string(), 0, 0};
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    diagnostics.Error(file, "", "URDF file does not exist");
    return std::nullopt;
  }
  const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDFFile(path.string());
  if (!urdf || !urdf->getRoot()) {
    diagnostics.Error(file, "", "cannot be parsed as URDF (expected a <robot> with links and joints; the URDF "
                                "parser's own message is above)");
    return std::nullopt;
  }

  KinematicModel model;
  model.path_ = path;
  model.robot_name_ = urdf->getName();
  bool ok = true;

  // Depth-first from the root so that joints come in topological order.
  std::function<void(const urdf::LinkConstSharedPtr&, int)> add_link = [&](const urdf::LinkConstSharedPtr& link,
                                                                          int parent_joint) {
    const int index = static_cast<int>(model.links_.size());
    LinkInfo info;
    info.name = link->name;
    info.parent_joint = parent_joint;
    for (const urdf::CollisionSharedPtr& collision : link->collision_array) {
      if (!collision || !collision->geometry) continue;
      const Eigen::Isometry3d X_LG = ToIsometry(collision->origin);
      const urdf::Geometry& g = *collision->geometry;
      auto positive = [&](double x) { return std::isfinite(x) && x > 0; };
      auto bad_size = [&](const std::string& what) {
        diagnostics.Error(file, "", "link '" + link->name + "' has a collision " + what +
                                        " that is not a positive finite size (expected > 0 m)");
        ok = false;
      };
      if (!ToIsometry(collision->origin).matrix().allFinite()) {
        diagnostics.Error(file, "", "link '" + link->name + "' has a collision origin that is not finite");
        ok = false;
        continue;
      }
      switch (g.type) {
        case urdf::Geometry::SPHERE: {
          const double r = static_cast<const urdf::Sphere&>(g).radius;
          if (!positive(r)) bad_size("sphere radius");
          else info.collision.primitives.push_back({Primitive::Sphere(r), X_LG});
          break;
        }
        case urdf::Geometry::BOX: {
          const urdf::Vector3& d = static_cast<const urdf::Box&>(g).dim;
          if (!positive(d.x) || !positive(d.y) || !positive(d.z)) bad_size("box size");
          else info.collision.primitives.push_back({Primitive::Box({d.x, d.y, d.z}), X_LG});
          break;
        }
        case urdf::Geometry::CYLINDER: {
          const auto& c = static_cast<const urdf::Cylinder&>(g);
          if (!positive(c.radius) || !positive(c.length)) bad_size("cylinder radius or length");
          else info.collision.primitives.push_back({Primitive::Cylinder(c.radius, c.length), X_LG});
          break;
        }
        case urdf::Geometry::MESH: {
          const auto& m = static_cast<const urdf::Mesh&>(g);
          const std::string where = "link '" + link->name + "' collision mesh '" + m.filename + "'";
          auto resolved = ResolveMeshPath(m.filename, path);
          if (!resolved) {
            diagnostics.Error(file, "", where + " not found (paths are relative to the URDF's folder, or package://)");
            ok = false;
            break;
          }
          // Non-uniform mesh scales are applied per axis after loading.
          auto mesh = LoadMesh(*resolved, 1.0, {file, ""}, diagnostics);
          if (!mesh) {
            ok = false;
            break;
          }
          for (Eigen::Vector3d& v : mesh->vertices) v = v.cwiseProduct(Eigen::Vector3d(m.scale.x, m.scale.y, m.scale.z));
          Mesh hull = ConvexHull(mesh->vertices);
          if (hull.empty()) {
            diagnostics.Error(file, "", where + " is flat or degenerate (expected a solid mesh)");
            ok = false;
            break;
          }
          info.collision.convex_meshes.emplace_back(X_LG, std::move(hull));
          break;
        }
        default:
          diagnostics.Warning(file, "", "link '" + link->name + "' has a collision geometry type graspsynth ignores");
      }
    }
    model.link_index_[info.name] = index;
    model.links_.push_back(std::move(info));

    for (const urdf::JointSharedPtr& joint : link->child_joints) {
      JointInfo j;
      j.name = joint->name;
      j.parent_link = index;
      j.X_PJ = ToIsometry(joint->parent_to_joint_origin_transform);
      const Eigen::Vector3d axis(joint->axis.x, joint->axis.y, joint->axis.z);
      switch (joint->type) {
        case urdf::Joint::REVOLUTE: j.type = JointInfo::Type::kRevolute; break;
        case urdf::Joint::CONTINUOUS: j.type = JointInfo::Type::kContinuous; break;
        case urdf::Joint::PRISMATIC: j.type = JointInfo::Type::kPrismatic; break;
        case urdf::Joint::FIXED: j.type = JointInfo::Type::kFixed; break;
        default:
          diagnostics.Error(file, "", "joint '" + joint->name +
                                          "' is floating or planar (expected revolute, continuous, prismatic or fixed)");
          ok = false;
          j.type = JointInfo::Type::kFixed;
      }
      if (j.type != JointInfo::Type::kFixed) {
        if (axis.norm() < 1e-12) {
          diagnostics.Error(file, "", "joint '" + joint->name + "' has a zero axis (expected a unit vector)");
          ok = false;
        } else {
          j.axis = axis.normalized();
        }
        if (j.type == JointInfo::Type::kContinuous) {
          j.lower = -std::numeric_limits<double>::infinity();
          j.upper = std::numeric_limits<double>::infinity();
        } else if (joint->limits) {
          j.lower = joint->limits->lower;
          j.upper = joint->limits->upper;
          if (!(j.lower <= j.upper)) {
            diagnostics.Error(file, "", "joint '" + joint->name + "' has lower limit above its upper limit");
            ok = false;
          }
        }
        if (joint->mimic && !joint->mimic->joint_name.empty()) {
          j.mimic = JointInfo::Mimic{joint->mimic->joint_name, joint->mimic->multiplier, joint->mimic->offset};
        }
        j.dof = static_cast<int>(model.dof_joints_.size());
        model.dof_joints_.push_back(static_cast<int>(model.joints_.size()));
      }
      const int joint_index = static_cast<int>(model.joints_.size());
      model.joint_index_[j.name] = joint_index;
      model.joints_.push_back(j);
      const urdf::LinkConstSharedPtr child = urdf->getLink(joint->child_link_name);
      add_link(child, joint_index);
      model.joints_[joint_index].child_link = model.link_index_.at(child->name);
    }
  };
  model.root_ = 0;
  add_link(urdf->getRoot(), -1);

  // Mimic leaders must exist, and following mimics from any joint must end at one that mimics
  // nothing (no joint mimics itself, through others or directly).
  for (const JointInfo& j : model.joints_) {
    if (j.mimic && model.JointIndex(j.mimic->leader) < 0) {
      diagnostics.Error(file, "", "joint '" + j.name + "' mimics '" + j.mimic->leader + "', which does not exist");
      ok = false;
    }
  }
  for (const JointInfo& j : model.joints_) {
    std::string chain = j.name;
    const JointInfo* at = &j;
    for (size_t steps = 0; at->mimic; ++steps) {
      const int next = model.JointIndex(at->mimic->leader);
      if (next < 0) break;
      at = &model.joints_[next];
      chain += " -> " + at->name;
      if (at == &j || steps > model.joints_.size()) {
        diagnostics.Error(file, "", "joints mimic each other in a loop (" + chain +
                                        "; expected every mimic chain to end at a joint that mimics none)");
        ok = false;
        break;
      }
    }
  }
  if (!ok) return std::nullopt;
  return model;
}

KinematicModel KinematicModel::Join(const std::string& robot_name, const std::string& root_link,
                                    const std::vector<Attachment>& parts) {
  KinematicModel model;
  model.robot_name_ = robot_name;
  model.root_ = 0;
  model.links_.push_back(LinkInfo{root_link, -1, {}});
  model.link_index_[root_link] = 0;
  auto add_joint = [&](JointInfo j) {
    if (!model.joint_index_.emplace(j.name, static_cast<int>(model.joints_.size())).second)
      throw std::invalid_argument("KinematicModel::Join: two joints are named '" + j.name + "'");
    if (j.type != JointInfo::Type::kFixed) {
      j.dof = static_cast<int>(model.dof_joints_.size());
      model.dof_joints_.push_back(static_cast<int>(model.joints_.size()));
    } else {
      j.dof = -1;
    }
    model.links_[j.child_link].parent_joint = static_cast<int>(model.joints_.size());
    model.joints_.push_back(std::move(j));
  };
  for (const Attachment& a : parts) {
    const KinematicModel& part = *a.part;
    const int offset = static_cast<int>(model.links_.size());
    for (const LinkInfo& l : part.links_) {
      if (!model.link_index_.emplace(l.name, static_cast<int>(model.links_.size())).second)
        throw std::invalid_argument("KinematicModel::Join: two links are named '" + l.name + "'");
      model.links_.push_back(LinkInfo{l.name, -1, l.collision});
    }
    JointInfo attach = a.joint;
    attach.parent_link = 0;
    attach.child_link = offset + part.root_;
    attach.mimic.reset();
    add_joint(attach);
    for (const JointInfo& j : part.joints_) {  // already in topological order
      JointInfo copy = j;
      copy.parent_link += offset;
      copy.child_link += offset;
      add_joint(copy);
    }
  }
  return model;
}

int KinematicModel::LinkIndex(const std::string& name) const {
  auto it = link_index_.find(name);
  return it == link_index_.end() ? -1 : it->second;
}

int KinematicModel::JointIndex(const std::string& name) const {
  auto it = joint_index_.find(name);
  return it == joint_index_.end() ? -1 : it->second;
}

std::vector<std::string> KinematicModel::DofNames() const {
  std::vector<std::string> names;
  for (int j : dof_joints_) names.push_back(joints_[j].name);
  return names;
}

std::vector<Eigen::Isometry3d> KinematicModel::LinkPoses(const Eigen::VectorXd& q) const {
  std::vector<Eigen::Isometry3d> X_RL(links_.size(), Eigen::Isometry3d::Identity());
  for (const JointInfo& j : joints_) {
    Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
    if (j.dof >= 0) {
      const double value = q[j.dof];
      if (j.type == JointInfo::Type::kPrismatic) {
        motion.translation() = value * j.axis;
      } else {
        motion.linear() = Eigen::AngleAxisd(value, j.axis).toRotationMatrix();
      }
    }
    X_RL[j.child_link] = X_RL[j.parent_link] * j.X_PJ * motion;
  }
  return X_RL;
}

std::vector<int> KinematicModel::LinksBelow(int joint) const {
  std::vector<bool> below(links_.size(), false);
  below[joints_[joint].child_link] = true;
  for (const JointInfo& j : joints_) {
    if (below[j.parent_link]) below[j.child_link] = true;
  }
  std::vector<int> result;
  for (size_t i = 0; i < below.size(); ++i)
    if (below[i]) result.push_back(static_cast<int>(i));
  return result;
}

}  // namespace graspsynth
