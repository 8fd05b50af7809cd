#include "verify/verify.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <glpk.h>
#include <urdf_parser/urdf_parser.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cone.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/distance.h>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

#include "verify/surface.h"

namespace graspsynth::verify {
namespace {

constexpr double kReach = 0.02;       // m; distances beyond this are reported as this
constexpr double kHashCell = 0.002;   // m; the object surface's hash cell
constexpr long kMaxSteps = 200000;    // distance evaluations per path segment before giving up
constexpr double kPathTolerance = 1e-9;  // rad or m; the path's end must equal the joints; limits slack

using Geometry = std::shared_ptr<fcl::CollisionGeometryd>;

[[noreturn]] void Fail(const std::filesystem::path& file, const YAML::Node& node, const std::string& what) {
  std::ostringstream out;
  out << file.string();
  if (node.IsDefined() && node.Mark().line >= 0) out << ":" << node.Mark().line + 1;
  out << ": " << what;
  throw std::runtime_error(out.str());
}

double Number(const std::filesystem::path& file, const YAML::Node& node, const std::string& key) {
  try {
    const double v = node.as<double>();
    if (!std::isfinite(v)) Fail(file, node, key + ": expected a finite number");
    return v;
  } catch (const YAML::Exception&) {
    Fail(file, node, key + ": expected a number");
  }
}

Eigen::Vector3d Vector(const std::filesystem::path& file, const YAML::Node& node, const std::string& key) {
  if (!node.IsSequence() || node.size() != 3) Fail(file, node, key + ": expected 3 numbers");
  return {Number(file, node[0], key), Number(file, node[1], key), Number(file, node[2], key)};
}

// {position: [x, y, z], orientation: [w, x, y, z]}
Eigen::Isometry3d Pose(const std::filesystem::path& file, const YAML::Node& node, const std::string& key) {
  if (!node.IsMap()) Fail(file, node, key + ": expected {position, orientation}");
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  if (node["position"]) X.translation() = Vector(file, node["position"], key + ".position");
  if (const YAML::Node o = node["orientation"]) {
    if (!o.IsSequence() || o.size() != 4) Fail(file, o, key + ".orientation: expected 4 numbers (w, x, y, z)");
    Eigen::Quaterniond q(Number(file, o[0], key), Number(file, o[1], key), Number(file, o[2], key), Number(file, o[3], key));
    if (std::abs(q.norm() - 1) > 1e-6) Fail(file, o, key + ".orientation: expected a unit quaternion");
    X.linear() = q.normalized().toRotationMatrix();
  }
  return X;
}

std::filesystem::path Relative(const std::filesystem::path& file, const YAML::Node& node, const std::string& key) {
  std::string text;
  try {
    text = node.as<std::string>();
  } catch (const YAML::Exception&) {
    Fail(file, node, key + ": expected a file name");
  }
  std::filesystem::path p(text);
  if (p.is_relative()) p = file.parent_path() / p;
  p = p.lexically_normal();
  if (!std::filesystem::is_regular_file(p)) Fail(file, node, key + ": file '" + p.string() + "' does not exist");
  return p;
}

YAML::Node LoadYaml(const std::filesystem::path& file) {
  if (!std::filesystem::is_regular_file(file)) throw std::runtime_error(file.string() + ": file does not exist");
  try {
    return YAML::LoadFile(file.string());
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(file.string() + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> triangles;
};

TriangleMesh ReadMesh(const std::filesystem::path& path, const Eigen::Vector3d& scale, const std::string& where) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path.string(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                                              aiProcess_PreTransformVertices);
  if (!scene || !scene->mRootNode) throw std::runtime_error(where + ": mesh '" + path.string() + "' cannot be read (" + importer.GetErrorString() + ")");
  TriangleMesh mesh;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* ai = scene->mMeshes[m];
    const int base = static_cast<int>(mesh.vertices.size());
    for (unsigned v = 0; v < ai->mNumVertices; ++v) {
      const Eigen::Vector3d p(ai->mVertices[v].x, ai->mVertices[v].y, ai->mVertices[v].z);
      if (!p.allFinite()) throw std::runtime_error(where + ": mesh '" + path.string() + "' has a vertex that is not finite");
      mesh.vertices.push_back(p.cwiseProduct(scale));
    }
    for (unsigned f = 0; f < ai->mNumFaces; ++f)
      if (ai->mFaces[f].mNumIndices == 3)
        mesh.triangles.emplace_back(base + ai->mFaces[f].mIndices[0], base + ai->mFaces[f].mIndices[1], base + ai->mFaces[f].mIndices[2]);
  }
  if (mesh.triangles.empty()) throw std::runtime_error(where + ": mesh '" + path.string() + "' has no triangles");
  return mesh;
}

Geometry Bvh(const TriangleMesh& mesh) {
  auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Vector3d> v(mesh.vertices.begin(), mesh.vertices.end());
  std::vector<fcl::Triangle> t;
  for (const Eigen::Vector3i& tri : mesh.triangles) t.emplace_back(tri[0], tri[1], tri[2]);
  model->beginModel();
  model->addSubModel(v, t);
  model->endModel();
  return model;
}

// A solid's exact shape for the verifier.
struct Shape {
  enum class Kind { kBox, kSphere, kCylinder, kCapsule, kCone, kMesh } kind{Kind::kBox};
  Eigen::Vector3d size{0, 0, 0};  // box extents
  double radius{0}, length{0};
  std::shared_ptr<TriangleMesh> mesh;
  Geometry fcl;
  double bound{0};  // radius of a sphere about the shape's origin that contains it
  Eigen::Vector3d centre_offset{0, 0, 0};  // that sphere's centre (mesh: its vertices' box centre)
};

Shape MakeShape(Shape s) {
  switch (s.kind) {
    case Shape::Kind::kBox: s.fcl = std::make_shared<fcl::Boxd>(s.size.x(), s.size.y(), s.size.z()); s.bound = 0.5 * s.size.norm(); break;
    case Shape::Kind::kSphere: s.fcl = std::make_shared<fcl::Sphered>(s.radius); s.bound = s.radius; break;
    case Shape::Kind::kCylinder: s.fcl = std::make_shared<fcl::Cylinderd>(s.radius, s.length); s.bound = std::hypot(s.radius, 0.5 * s.length); break;
    case Shape::Kind::kCapsule: s.fcl = std::make_shared<fcl::Capsuled>(s.radius, s.length); s.bound = s.radius + 0.5 * s.length; break;
    case Shape::Kind::kCone: s.fcl = std::make_shared<fcl::Coned>(s.radius, s.length); s.bound = std::hypot(s.radius, 0.5 * s.length); break;
    case Shape::Kind::kMesh: {
      Eigen::Vector3d lo = s.mesh->vertices[0], hi = lo;
      for (const Eigen::Vector3d& v : s.mesh->vertices) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
      s.centre_offset = 0.5 * (lo + hi);
      for (const Eigen::Vector3d& v : s.mesh->vertices) s.bound = std::max(s.bound, (v - s.centre_offset).norm());
      s.fcl = Bvh(*s.mesh);
      break;
    }
  }
  return s;
}

// Whether a point (in the shape's frame) is inside the shape (meshes: not answered here).
bool ContainsPoint(const Shape& s, const Eigen::Vector3d& p) {
  switch (s.kind) {
    case Shape::Kind::kBox: return (p.cwiseAbs().array() <= 0.5 * s.size.array()).all();
    case Shape::Kind::kSphere: return p.norm() <= s.radius;
    case Shape::Kind::kCylinder: return std::abs(p.z()) <= 0.5 * s.length && p.head<2>().norm() <= s.radius;
    case Shape::Kind::kCapsule: {
      const double z = std::clamp(p.z(), -0.5 * s.length, 0.5 * s.length);
      return (p - Eigen::Vector3d(0, 0, z)).norm() <= s.radius;
    }
    case Shape::Kind::kCone: {
      const double h = s.length;
      if (std::abs(p.z()) > 0.5 * h) return false;
      return p.head<2>().norm() <= s.radius * (0.5 * h - p.z()) / h;
    }
    case Shape::Kind::kMesh: return false;
  }
  return false;
}

// Points on a shape's surface about `h` apart, in the shape's frame.
std::vector<Eigen::Vector3d> SurfaceSamples(const Shape& s, double h) {
  std::vector<Eigen::Vector3d> out;
  auto steps = [h](double length) { return std::max(1, static_cast<int>(std::ceil(length / h))); };
  auto disc = [&](double z, double radius) {
    out.emplace_back(0, 0, z);
    const int rings = steps(radius);
    for (int r = 1; r <= rings; ++r) {
      const double rho = radius * r / rings;
      const int n = steps(2 * M_PI * rho);
      for (int k = 0; k < n; ++k) out.emplace_back(rho * std::cos(2 * M_PI * k / n), rho * std::sin(2 * M_PI * k / n), z);
    }
  };
  auto side = [&](double radius, double z0, double z1) {
    const int rings = steps(z1 - z0), n = steps(2 * M_PI * radius);
    for (int r = 0; r <= rings; ++r)
      for (int k = 0; k < n; ++k)
        out.emplace_back(radius * std::cos(2 * M_PI * k / n), radius * std::sin(2 * M_PI * k / n), z0 + (z1 - z0) * r / rings);
  };
  auto sphere = [&](double radius, const Eigen::Vector3d& centre, int hemisphere) {
    const int n = std::max(8, static_cast<int>(std::ceil(4 * M_PI * radius * radius / (h * h))));
    const double golden = M_PI * (3 - std::sqrt(5.0));
    for (int i = 0; i < n; ++i) {
      const double z = 1 - 2 * (i + 0.5) / n, r = std::sqrt(1 - z * z);
      if (hemisphere * z < 0) continue;
      out.push_back(centre + radius * Eigen::Vector3d(r * std::cos(golden * i), r * std::sin(golden * i), z));
    }
  };
  switch (s.kind) {
    case Shape::Kind::kBox: {
      const Eigen::Vector3d half = 0.5 * s.size;
      for (int axis = 0; axis < 3; ++axis) {
        const int u = (axis + 1) % 3, v = (axis + 2) % 3;
        const int nu = steps(s.size[u]), nv = steps(s.size[v]);
        for (int sign : {-1, 1})
          for (int i = 0; i <= nu; ++i)
            for (int j = 0; j <= nv; ++j) {
              Eigen::Vector3d p;
              p[axis] = sign * half[axis];
              p[u] = -half[u] + s.size[u] * i / nu;
              p[v] = -half[v] + s.size[v] * j / nv;
              out.push_back(p);
            }
      }
      break;
    }
    case Shape::Kind::kSphere: sphere(s.radius, Eigen::Vector3d::Zero(), 0); break;
    case Shape::Kind::kCylinder:
      side(s.radius, -0.5 * s.length, 0.5 * s.length);
      disc(-0.5 * s.length, s.radius);
      disc(0.5 * s.length, s.radius);
      break;
    case Shape::Kind::kCapsule:
      side(s.radius, -0.5 * s.length, 0.5 * s.length);
      sphere(s.radius, Eigen::Vector3d(0, 0, 0.5 * s.length), 1);
      sphere(s.radius, Eigen::Vector3d(0, 0, -0.5 * s.length), -1);
      break;
    case Shape::Kind::kCone: {
      disc(-0.5 * s.length, s.radius);
      const int rings = steps(std::hypot(s.radius, s.length));
      for (int r = 0; r < rings; ++r) {
        const double t = static_cast<double>(r) / rings, rho = s.radius * (1 - t);
        const int n = steps(2 * M_PI * rho);
        for (int k = 0; k < n; ++k) out.emplace_back(rho * std::cos(2 * M_PI * k / n), rho * std::sin(2 * M_PI * k / n), -0.5 * s.length + t * s.length);
      }
      out.emplace_back(0, 0, 0.5 * s.length);
      break;
    }
    case Shape::Kind::kMesh:
      for (const Eigen::Vector3i& t : s.mesh->triangles) {
        const Eigen::Vector3d a = s.mesh->vertices[t[0]], b = s.mesh->vertices[t[1]], c = s.mesh->vertices[t[2]];
        const int n = steps(std::max({(b - a).norm(), (c - a).norm(), (c - b).norm()}));
        for (int i = 0; i <= n; ++i)
          for (int j = 0; i + j <= n; ++j) out.push_back(a + (b - a) * i / n + (c - a) * j / n);
      }
      break;
  }
  return out;
}

// The outward unit normal of a primitive's surface at (or next to) p, in its frame; zero for a
// mesh (the caller falls back to the object's own normal).
Eigen::Vector3d ShapeNormal(const Shape& s, const Eigen::Vector3d& p) {
  switch (s.kind) {
    case Shape::Kind::kBox: {
      const Eigen::Vector3d out = p.cwiseAbs() - 0.5 * s.size;
      int axis = 0;
      out.maxCoeff(&axis);
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      n[axis] = p[axis] >= 0 ? 1 : -1;
      return n;
    }
    case Shape::Kind::kSphere: return p.norm() > 0 ? Eigen::Vector3d(p.normalized()) : Eigen::Vector3d::UnitZ();
    case Shape::Kind::kCylinder: {
      const double radial = p.head<2>().norm() - s.radius, axial = std::abs(p.z()) - 0.5 * s.length;
      if (axial > radial || p.head<2>().norm() == 0) return Eigen::Vector3d(0, 0, p.z() >= 0 ? 1 : -1);
      return Eigen::Vector3d(p.x(), p.y(), 0).normalized();
    }
    case Shape::Kind::kCapsule: {
      const Eigen::Vector3d d = p - Eigen::Vector3d(0, 0, std::clamp(p.z(), -0.5 * s.length, 0.5 * s.length));
      return d.norm() > 0 ? Eigen::Vector3d(d.normalized()) : Eigen::Vector3d::UnitX();
    }
    case Shape::Kind::kCone: {
      if (p.z() <= -0.5 * s.length + 1e-12) return -Eigen::Vector3d::UnitZ();
      const Eigen::Vector3d radial = p.head<2>().norm() > 0 ? Eigen::Vector3d(p.x(), p.y(), 0).normalized() : Eigen::Vector3d::UnitX();
      return (s.length * radial + s.radius * Eigen::Vector3d::UnitZ()).normalized();
    }
    case Shape::Kind::kMesh: return Eigen::Vector3d::Zero();
  }
  return Eigen::Vector3d::Zero();
}

struct Body {
  std::string name;
  Shape shape;
  Eigen::Isometry3d X_WB{Eigen::Isometry3d::Identity()};
  std::unique_ptr<TriangleSurface> surface;  // meshes: for the inside test
  Eigen::Vector3d lower, upper;              // world box
};

struct Piece {
  Shape shape;
  Eigen::Isometry3d X_LG{Eigen::Isometry3d::Identity()};
  std::vector<Eigen::Vector3d> samples;  // on its surface, in G
};

struct Link {
  std::string name;
  int parent_joint{-1};
  std::vector<Piece> pieces;
  double reach{0};  // the farthest any of its points is from its frame's origin
};

struct Joint {
  std::string name;
  enum class Type { kFixed, kRevolute, kPrismatic } type{Type::kFixed};
  int parent{-1}, child{-1};
  Eigen::Isometry3d X_PJ{Eigen::Isometry3d::Identity()};
  Eigen::Vector3d axis{1, 0, 0};
  double lower{-INFINITY}, upper{INFINITY};
  int value{-1};  // index into the configuration (movable joints)
  std::string mimic;
  double multiplier{1}, offset{0};
};

}  // namespace

class Model {
 public:
  Settings settings;
  std::vector<Link> links;     // root first, parents before children
  std::vector<Joint> joints;   // parents before children
  std::vector<std::string> movable;  // names, the configuration's order here
  std::string approach_link;
  Eigen::Isometry3d X_LH{Eigen::Isometry3d::Identity()};
  bool approach_on_root{true};  // the approach link is fixed to the root
  Eigen::Isometry3d X_RA{Eigen::Isometry3d::Identity()};  // the approach link in the root frame (when fixed)
  std::vector<Body> obstacles;
  std::optional<std::pair<Eigen::Vector3d, double>> plane;  // support: n·x <= d is solid
  // The object.
  std::unique_ptr<TriangleSurface> object;
  Shape object_shape;  // its triangle BVH, for FCL distances to link pieces
  Eigen::Isometry3d X_WO{Eigen::Isometry3d::Identity()};
  Eigen::Vector3d object_lower, object_upper;  // world box
  Eigen::Vector3d centroid_W{0, 0, 0};
  double max_radius{0};
  // For each (joint, link): a bound on how far the link's points are from the joint's axis.
  std::vector<std::vector<double>> lever;  // [joint][link], 0 when the link is not below the joint

  std::vector<Eigen::Isometry3d> LinkPoses(const Eigen::VectorXd& q) const {
    std::vector<Eigen::Isometry3d> X(links.size(), Eigen::Isometry3d::Identity());
    for (const Joint& j : joints) {
      Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
      if (j.type == Joint::Type::kRevolute) motion.linear() = Eigen::AngleAxisd(q[j.value], j.axis).toRotationMatrix();
      if (j.type == Joint::Type::kPrismatic) motion.translation() = q[j.value] * j.axis;
      X[j.child] = X[j.parent] * j.X_PJ * motion;
    }
    return X;
  }
};

namespace {

void LoadHand(Model* m, const std::filesystem::path& sidecar) {
  const YAML::Node root = LoadYaml(sidecar);
  if (root["pair"]) {
    Fail(sidecar, root["pair"], "a two-handed pair: the verifier re-checks grasps of one hand only (docs/two-handed.md)");
  }
  if (!root["urdf"]) Fail(sidecar, root, "missing key 'urdf'");
  const std::filesystem::path urdf_path = Relative(sidecar, root["urdf"], "urdf");
  const YAML::Node approach = root["approach_frame"];
  if (!approach || !approach["link"]) Fail(sidecar, root, "missing approach_frame.link");
  m->approach_link = approach["link"].as<std::string>();
  if (approach["pose"]) m->X_LH = Pose(sidecar, approach["pose"], "approach_frame.pose");

  const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDFFile(urdf_path.string());
  if (!urdf || !urdf->getRoot()) throw std::runtime_error(urdf_path.string() + ": cannot be parsed as URDF");
  auto iso = [](const urdf::Pose& p) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
    X.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized().toRotationMatrix();
    return X;
  };
  std::map<std::string, int> link_index;
  std::function<void(const urdf::LinkConstSharedPtr&, int)> add = [&](const urdf::LinkConstSharedPtr& l, int parent_joint) {
    Link link;
    link.name = l->name;
    link.parent_joint = parent_joint;
    for (const urdf::CollisionSharedPtr& c : l->collision_array) {
      if (!c || !c->geometry) continue;
      Piece piece;
      piece.X_LG = iso(c->origin);
      Shape s;
      switch (c->geometry->type) {
        case urdf::Geometry::BOX: {
          const auto& b = static_cast<const urdf::Box&>(*c->geometry);
          s.kind = Shape::Kind::kBox, s.size = {b.dim.x, b.dim.y, b.dim.z};
          break;
        }
        case urdf::Geometry::SPHERE: s.kind = Shape::Kind::kSphere, s.radius = static_cast<const urdf::Sphere&>(*c->geometry).radius; break;
        case urdf::Geometry::CYLINDER: {
          const auto& y = static_cast<const urdf::Cylinder&>(*c->geometry);
          s.kind = Shape::Kind::kCylinder, s.radius = y.radius, s.length = y.length;
          break;
        }
        case urdf::Geometry::MESH: {
          const auto& g = static_cast<const urdf::Mesh&>(*c->geometry);
          std::string file = g.filename;
          if (file.rfind("package://", 0) == 0) {
            file = file.substr(10);
            file = file.substr(file.find('/') + 1);  // a package's files are found beside the URDF
          } else if (file.rfind("file://", 0) == 0) {
            file = file.substr(7);
          }
          std::filesystem::path p(file);
          if (p.is_relative()) p = urdf_path.parent_path() / p;
          s.kind = Shape::Kind::kMesh;
          s.mesh = std::make_shared<TriangleMesh>(ReadMesh(p, {g.scale.x, g.scale.y, g.scale.z}, urdf_path.string() + ": link '" + l->name + "'"));
          break;
        }
        default: continue;
      }
      piece.shape = MakeShape(s);
      piece.samples = SurfaceSamples(piece.shape, m->settings.contact_spacing);
      link.reach = std::max(link.reach, (piece.X_LG * piece.shape.centre_offset).norm() + piece.shape.bound);
      link.pieces.push_back(std::move(piece));
    }
    const int index = static_cast<int>(m->links.size());
    link_index[link.name] = index;
    m->links.push_back(std::move(link));
    for (const urdf::JointSharedPtr& uj : l->child_joints) {
      Joint j;
      j.name = uj->name;
      j.parent = index;
      j.X_PJ = iso(uj->parent_to_joint_origin_transform);
      const Eigen::Vector3d axis(uj->axis.x, uj->axis.y, uj->axis.z);
      switch (uj->type) {
        case urdf::Joint::REVOLUTE:
        case urdf::Joint::CONTINUOUS: j.type = Joint::Type::kRevolute; break;
        case urdf::Joint::PRISMATIC: j.type = Joint::Type::kPrismatic; break;
        case urdf::Joint::FIXED: j.type = Joint::Type::kFixed; break;
        default: throw std::runtime_error(urdf_path.string() + ": joint '" + uj->name + "' is floating or planar");
      }
      if (j.type != Joint::Type::kFixed) {
        if (axis.norm() == 0) throw std::runtime_error(urdf_path.string() + ": joint '" + uj->name + "' has a zero axis");
        j.axis = axis.normalized();
        if (uj->type != urdf::Joint::CONTINUOUS && uj->limits) j.lower = uj->limits->lower, j.upper = uj->limits->upper;
        if (uj->mimic && !uj->mimic->joint_name.empty()) j.mimic = uj->mimic->joint_name, j.multiplier = uj->mimic->multiplier, j.offset = uj->mimic->offset;
        j.value = static_cast<int>(m->movable.size());
        m->movable.push_back(j.name);
      }
      const int joint_index = static_cast<int>(m->joints.size());
      m->joints.push_back(j);
      add(urdf->getLink(uj->child_link_name), joint_index);
      m->joints[joint_index].child = link_index.at(uj->child_link_name);
    }
  };
  add(urdf->getRoot(), -1);
  if (!link_index.count(m->approach_link)) Fail(sidecar, approach["link"], "approach_frame.link: no link '" + m->approach_link + "' in " + urdf_path.string());
  // Is the approach link fixed to the root (then a hand-frame pose gives the root pose)?
  for (int l = link_index.at(m->approach_link); m->links[l].parent_joint >= 0;) {
    const Joint& j = m->joints[m->links[l].parent_joint];
    if (j.type != Joint::Type::kFixed) m->approach_on_root = false;
    m->X_RA = j.X_PJ * m->X_RA;
    l = j.parent;
  }
  // Levers: for a link below joint j, its points are at most the chain's offsets (and the travel
  // of prismatic joints between) plus its reach from j's origin (which lies on j's axis),
  // whatever the joints between them do.
  m->lever.assign(m->joints.size(), std::vector<double>(m->links.size(), 0.0));
  for (size_t l = 0; l < m->links.size(); ++l) {
    double chain = m->links[l].reach;
    for (int ji = m->links[l].parent_joint; ji >= 0; ji = m->links[m->joints[ji].parent].parent_joint) {
      if (m->joints[ji].type == Joint::Type::kPrismatic) m->lever[ji][l] = 1.0;
      else if (m->joints[ji].type == Joint::Type::kRevolute) m->lever[ji][l] = chain;
      chain += m->joints[ji].X_PJ.translation().norm();
      if (m->joints[ji].type == Joint::Type::kPrismatic)  // its travel lengthens the chain above it
        chain += std::max(std::abs(m->joints[ji].lower), std::abs(m->joints[ji].upper));
    }
  }
}

Shape ReadPrimitive(const std::filesystem::path& file, const YAML::Node& node, double scale) {
  if (!node.IsMap() || !node["type"]) Fail(file, node, "primitive: expected {type, ...}");
  const std::string type = node["type"].as<std::string>();
  Shape s;
  if (type == "box") s.kind = Shape::Kind::kBox, s.size = scale * Vector(file, node["size"], "primitive.size");
  else if (type == "sphere") s.kind = Shape::Kind::kSphere, s.radius = scale * Number(file, node["radius"], "primitive.radius");
  else if (type == "cylinder" || type == "capsule" || type == "cone") {
    s.kind = type == "cylinder" ? Shape::Kind::kCylinder : type == "capsule" ? Shape::Kind::kCapsule : Shape::Kind::kCone;
    s.radius = scale * Number(file, node["radius"], "primitive.radius");
    s.length = scale * Number(file, node["length"], "primitive.length");
  } else {
    Fail(file, node["type"], "primitive.type: expected box, sphere, cylinder, capsule or cone");
  }
  return MakeShape(s);
}

void WorldBox(const Shape& s, const Eigen::Isometry3d& X, Eigen::Vector3d* lower, Eigen::Vector3d* upper) {
  if (s.kind == Shape::Kind::kMesh) {
    *lower = *upper = X * s.mesh->vertices[0];
    for (const Eigen::Vector3d& v : s.mesh->vertices) *lower = lower->cwiseMin(X * v), *upper = upper->cwiseMax(X * v);
    return;
  }
  const Eigen::Vector3d c = X * s.centre_offset;
  *lower = c - Eigen::Vector3d::Constant(s.bound), *upper = c + Eigen::Vector3d::Constant(s.bound);
}

void LoadScene(Model* m, const std::filesystem::path& given) {
  const YAML::Node root = LoadYaml(given);
  // Paths in the scene are relative to the folder the file really is in (a linked folder too).
  const std::filesystem::path file = std::filesystem::canonical(given);
  const YAML::Node object = root["object"];
  if (!object || !object.IsMap()) Fail(file, root, "missing 'object'");
  if (!object["mesh"]) Fail(file, object, "object: the verifier needs a mesh object (a primitive object is not supported)");
  const double scale = object["scale"] ? Number(file, object["scale"], "object.scale") : 1.0;
  TriangleMesh mesh = ReadMesh(Relative(file, object["mesh"], "object.mesh"), Eigen::Vector3d::Constant(scale), file.string());
  m->X_WO = Pose(file, object["pose"], "object.pose");
  // The solid's volume centroid (signed tetrahedra from the origin) and its largest radius.
  double volume = 0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3i& t : mesh.triangles) {
    const Eigen::Vector3d &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    const double v = a.dot(b.cross(c)) / 6;
    volume += v;
    moment += v * (a + b + c) / 4;
  }
  if (!(std::abs(volume) > 0)) throw std::runtime_error(file.string() + ": object mesh encloses no volume");
  const Eigen::Vector3d centroid_O = moment / volume;
  m->centroid_W = m->X_WO * centroid_O;
  for (const Eigen::Vector3d& v : mesh.vertices) m->max_radius = std::max(m->max_radius, (v - centroid_O).norm());
  m->object_shape.kind = Shape::Kind::kMesh;
  m->object_shape.fcl = Bvh(mesh);
  m->object_lower = m->object_upper = m->X_WO * mesh.vertices[0];
  for (const Eigen::Vector3d& v : mesh.vertices) m->object_lower = m->object_lower.cwiseMin(m->X_WO * v), m->object_upper = m->object_upper.cwiseMax(m->X_WO * v);
  m->object = std::make_unique<TriangleSurface>(mesh.vertices, mesh.triangles, m->settings.contact_band, kHashCell);

  if (const YAML::Node obstacles = root["obstacles"]) {
    if (!obstacles.IsSequence()) Fail(file, obstacles, "obstacles: expected a list");
    for (size_t i = 0; i < obstacles.size(); ++i) {
      const YAML::Node o = obstacles[i];
      const std::string key = "obstacles[" + std::to_string(i) + "]";
      Body b;
      b.name = o["name"] ? o["name"].as<std::string>() : key;
      const double s = o["scale"] ? Number(file, o["scale"], key + ".scale") : 1.0;
      b.X_WB = Pose(file, o["pose"], key + ".pose");
      if (o["mesh"]) {
        Shape shape;
        shape.kind = Shape::Kind::kMesh;
        shape.mesh = std::make_shared<TriangleMesh>(ReadMesh(Relative(file, o["mesh"], key + ".mesh"), Eigen::Vector3d::Constant(s), file.string()));
        b.shape = MakeShape(shape);
        b.surface = std::make_unique<TriangleSurface>(shape.mesh->vertices, shape.mesh->triangles, 0.0, 0.0);
      } else if (o["primitive"]) {
        b.shape = ReadPrimitive(file, o["primitive"], s);
      } else {
        Fail(file, o, key + ": expected 'mesh' or 'primitive'");
      }
      WorldBox(b.shape, b.X_WB, &b.lower, &b.upper);
      m->obstacles.push_back(std::move(b));
    }
  }
  if (const YAML::Node plane = root["support_plane"]) {
    const Eigen::Vector3d point = Vector(file, plane["point"], "support_plane.point");
    Eigen::Vector3d n = plane["normal"] ? Vector(file, plane["normal"], "support_plane.normal") : Eigen::Vector3d::UnitZ();
    if (n.norm() < 1e-9) Fail(file, plane["normal"], "support_plane.normal: expected a non-zero vector");
    n.normalize();
    m->plane = {n, n.dot(point)};
  }
  // A scene's own friction parameters apply to it.
  if (const YAML::Node params = root["params"]; params && params["force_closure"]) {
    const YAML::Node fc = params["force_closure"];
    if (fc["friction"]) m->settings.friction = Number(file, fc["friction"], "params.force_closure.friction");
    if (fc["pyramid_edges"]) m->settings.pyramid_edges = static_cast<int>(Number(file, fc["pyramid_edges"], "params.force_closure.pyramid_edges"));
  }
  if (const YAML::Node params = root["params"]; params && params["validation"] && params["validation"]["contact_merge_distance"])
    m->settings.merge_distance = Number(file, params["validation"]["contact_merge_distance"], "params.validation.contact_merge_distance");
}

// The signed distance of a shape at X to the half-space n·x <= d (negative: it dips in).
double PlaneDistance(const Shape& s, const Eigen::Isometry3d& X, const Eigen::Vector3d& n, double d) {
  const Eigen::Vector3d local = X.linear().transpose() * n;  // n in the shape's frame
  const double centre = n.dot(X.translation()) - d;
  switch (s.kind) {
    case Shape::Kind::kBox: return centre - 0.5 * (s.size.cwiseProduct(local.cwiseAbs())).sum();
    case Shape::Kind::kSphere: return centre - s.radius;
    case Shape::Kind::kCylinder:
      return centre - 0.5 * s.length * std::abs(local.z()) - s.radius * std::sqrt(std::max(0.0, 1 - local.z() * local.z()));
    case Shape::Kind::kCapsule: return centre - 0.5 * s.length * std::abs(local.z()) - s.radius;
    case Shape::Kind::kCone: {
      const double side = s.radius * std::sqrt(std::max(0.0, 1 - local.z() * local.z()));
      return centre + std::min(0.5 * s.length * local.z(), -0.5 * s.length * local.z() - side);
    }
    case Shape::Kind::kMesh: {
      double lowest = INFINITY;
      for (const Eigen::Vector3d& v : s.mesh->vertices) lowest = std::min(lowest, n.dot(X * v) - d);
      return lowest;
    }
  }
  return 0;
}

double BoxGap(const Eigen::Vector3d& p, const Eigen::Vector3d& lower, const Eigen::Vector3d& upper) {
  return (lower - p).cwiseMax(p - upper).cwiseMax(Eigen::Vector3d::Zero()).norm();
}

// FCL's distance between two shapes (meshes first, as FCL's dispatch wants); <= 0 when they meet.
double ShapeDistance(const Shape& a, const Eigen::Isometry3d& X_a, const Shape& b, const Eigen::Isometry3d& X_b,
                     Eigen::Vector3d* point_on_a = nullptr, Eigen::Vector3d* point_on_b = nullptr) {
  fcl::DistanceRequestd request;
  request.enable_nearest_points = point_on_a != nullptr || point_on_b != nullptr;
  request.gjk_solver_type = fcl::GST_INDEP;
  fcl::DistanceResultd result;
  const bool swap = b.kind == Shape::Kind::kMesh && a.kind != Shape::Kind::kMesh;
  if (swap) fcl::distance(b.fcl.get(), X_b, a.fcl.get(), X_a, request, result);
  else fcl::distance(a.fcl.get(), X_a, b.fcl.get(), X_b, request, result);
  // FCL 0.7 reports a mesh–shape pair's nearest points in each geometry's own frame and a
  // shape–shape pair's in the world: take the reading whose points are the distance apart.
  if (point_on_a || point_on_b) {
    const Eigen::Vector3d pa = result.nearest_points[swap ? 1 : 0], pb = result.nearest_points[swap ? 0 : 1];
    Eigen::Vector3d best_a = pa, best_b = pb;
    double best = INFINITY;
    for (const Eigen::Vector3d& a_W : {pa, Eigen::Vector3d(X_a * pa)})
      for (const Eigen::Vector3d& b_W : {pb, Eigen::Vector3d(X_b * pb)})
        if (const double e = std::abs((a_W - b_W).norm() - result.min_distance); e < best) best = e, best_a = a_W, best_b = b_W;
    if (point_on_a) *point_on_a = best_a;
    if (point_on_b) *point_on_b = best_b;
    if (best > 1e-7) {  // no reading fits: no nearest pair to use
      if (point_on_a) *point_on_a = Eigen::Vector3d::Constant(NAN);
      if (point_on_b) *point_on_b = Eigen::Vector3d::Constant(NAN);
    }
  }
  return result.min_distance;
}

struct Nearest {
  double distance{kReach};
  std::string body;
};

// The least distance of a link's pieces to the clutter (capped at kReach), with the body.
Nearest ClutterDistance(const Model& m, const Link& link, const Eigen::Isometry3d& X_WL) {
  Nearest out;
  for (const Piece& piece : link.pieces) {
    const Eigen::Isometry3d X = X_WL * piece.X_LG;
    const Eigen::Vector3d centre = X * piece.shape.centre_offset;
    if (m.plane) {
      const double d = PlaneDistance(piece.shape, X, m.plane->first, m.plane->second);
      if (d < out.distance) out = {d, "support_plane"};
    }
    for (const Body& b : m.obstacles) {
      const double gap = BoxGap(centre, b.lower, b.upper) - piece.shape.bound;
      if (gap >= out.distance) continue;
      const double d = ShapeDistance(piece.shape, X, b.shape, b.X_WB);
      if (d < out.distance) out = {d, b.name};
    }
  }
  return out;
}

// A link wholly inside an obstacle, or an obstacle wholly inside a link, has no distance to
// show it: tested once at the start (a continuous motion cannot get there without touching).
std::string EnclosedBody(const Model& m, const Link& link, const Eigen::Isometry3d& X_WL) {
  for (const Piece& piece : link.pieces) {
    const Eigen::Isometry3d X = X_WL * piece.X_LG;
    const Eigen::Vector3d centre = X * piece.shape.centre_offset;
    if (m.plane && m.plane->first.dot(centre) <= m.plane->second) return "support_plane";
    for (const Body& b : m.obstacles) {
      if (BoxGap(centre, b.lower, b.upper) > 0) continue;
      const Eigen::Vector3d c_B = b.X_WB.inverse() * centre;
      if (b.surface ? b.surface->Inside(c_B) : ContainsPoint(b.shape, c_B)) return b.name;
      const Eigen::Vector3d some_point = b.X_WB * (b.shape.kind == Shape::Kind::kMesh ? b.shape.mesh->vertices[0] : Eigen::Vector3d::Zero());
      if (piece.shape.kind != Shape::Kind::kMesh && ContainsPoint(piece.shape, X.inverse() * some_point)) return b.name;
    }
  }
  return "";
}

// The twelve LPs: min Σλ s.t. W λ = ±e_k, λ >= 0. Returns q = min_k 1 / Σλ_k, 0 if any is infeasible.
double TwelveLps(const Eigen::MatrixXd& W) {
  // GLPK's per-thread environment is freed when the thread ends (else each verifier thread
  // leaks it; the planner's LP does the same on its own).
  struct GlpkThreadEnvironment {
    ~GlpkThreadEnvironment() { glp_free_env(); }
  };
  thread_local GlpkThreadEnvironment environment;
  const int n = static_cast<int>(W.cols());
  if (n == 0) return 0;
  glp_prob* lp = glp_create_prob();
  glp_set_obj_dir(lp, GLP_MIN);
  glp_add_rows(lp, 6);
  glp_add_cols(lp, n);
  std::vector<int> ia(1), ja(1);
  std::vector<double> ar(1);
  for (int c = 0; c < n; ++c) {
    glp_set_col_bnds(lp, c + 1, GLP_LO, 0.0, 0.0);
    glp_set_obj_coef(lp, c + 1, 1.0);
    for (int r = 0; r < 6; ++r)
      if (W(r, c) != 0) ia.push_back(r + 1), ja.push_back(c + 1), ar.push_back(W(r, c));
  }
  glp_load_matrix(lp, static_cast<int>(ia.size()) - 1, ia.data(), ja.data(), ar.data());
  glp_smcp options;
  glp_init_smcp(&options);
  options.msg_lev = GLP_MSG_OFF;
  double quality = INFINITY;
  for (int k = 0; k < 6 && quality > 0; ++k) {
    for (double sign : {1.0, -1.0}) {
      for (int r = 0; r < 6; ++r) glp_set_row_bnds(lp, r + 1, GLP_FX, r == k ? sign : 0.0, r == k ? sign : 0.0);
      const int code = glp_simplex(lp, &options);
      if (code != 0) {
        glp_adv_basis(lp, 0);  // a singular basis from the last solve: start over
        if (glp_simplex(lp, &options) != 0) {
          quality = 0;
          break;
        }
      }
      if (glp_get_status(lp) != GLP_OPT) {
        quality = 0;
        break;
      }
      quality = std::min(quality, 1.0 / glp_get_obj_val(lp));
    }
  }
  glp_delete_prob(lp);
  return std::isfinite(quality) ? quality : 0;
}

constexpr double kLocalGap = 2.5e-5;   // m; a contact this much farther than one near it is its side
constexpr double kDuplicate = 2.5e-4;  // m; half the sample spacing: closer contacts are one

struct Candidate {
  double distance;
  Eigen::Vector3d point, normal;
};

// One link's contacts with one normal (to 1e-3 rad) on one plane, reduced to the corners of their
// convex hull in it: a contact's wrenches are linear in its position for a given normal, so those
// inside the hull add nothing to the wrench cone. Others are kept as they are.
std::vector<Candidate> ReduceFlat(const std::vector<Candidate>& in) {
  std::vector<Candidate> out;
  std::vector<bool> done(in.size(), false);
  for (size_t i = 0; i < in.size(); ++i) {
    if (done[i]) continue;
    std::vector<size_t> group;
    for (size_t k = i; k < in.size(); ++k)
      if (!done[k] && in[k].normal.dot(in[i].normal) > std::cos(1e-3) && std::abs((in[k].point - in[i].point).dot(in[i].normal)) < 1e-5)
        group.push_back(k), done[k] = true;
    if (group.size() < 4) {
      for (size_t k : group) out.push_back(in[k]);
      continue;
    }
    const Eigen::Vector3d u = in[i].normal.unitOrthogonal(), w = in[i].normal.cross(u);
    std::vector<std::pair<Eigen::Vector2d, size_t>> pts;
    for (size_t k : group) {
      const Eigen::Vector3d d = in[k].point - in[i].point;
      pts.push_back({{d.dot(u), d.dot(w)}, k});
    }
    std::sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) {
      return a.first.x() < b.first.x() || (a.first.x() == b.first.x() && a.first.y() < b.first.y());
    });
    auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
      return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
    };
    std::vector<size_t> hull;  // Andrew's monotone chain, collinear points dropped
    for (int pass = 0; pass < 2; ++pass) {
      const size_t start = hull.size();
      for (size_t j = 0; j < pts.size(); ++j) {
        const size_t idx = pass == 0 ? j : pts.size() - 1 - j;
        while (hull.size() >= start + 2 && cross(pts[hull[hull.size() - 2]].first, pts[hull.back()].first, pts[idx].first) <= 1e-12) hull.pop_back();
        hull.push_back(idx);
      }
      hull.pop_back();
    }
    std::set<size_t> corners;
    for (size_t h : hull) corners.insert(pts[h].second);
    for (size_t k : corners) out.push_back(in[k]);
  }
  return out;
}

}  // namespace

Settings ReadSettings(const std::filesystem::path& file, Settings base) {
  const YAML::Node root = LoadYaml(file);
  if (const YAML::Node fc = root["force_closure"]) {
    if (fc["friction"]) base.friction = Number(file, fc["friction"], "force_closure.friction");
    if (fc["pyramid_edges"]) {
      const double rho = Number(file, fc["pyramid_edges"], "force_closure.pyramid_edges");
      if (rho < 3 || rho != std::floor(rho)) Fail(file, fc["pyramid_edges"], "force_closure.pyramid_edges: expected an integer >= 3");
      base.pyramid_edges = static_cast<int>(rho);
    }
  }
  if (const YAML::Node v = root["validation"]; v && v["contact_merge_distance"])
    base.merge_distance = Number(file, v["contact_merge_distance"], "validation.contact_merge_distance");
  if (!(base.merge_distance >= 0)) throw std::runtime_error(file.string() + ": validation.contact_merge_distance: expected a number >= 0");
  if (!(base.friction >= 0)) throw std::runtime_error(file.string() + ": force_closure.friction: expected a number >= 0");
  return base;
}

std::shared_ptr<const Model> LoadModel(const std::filesystem::path& scene_file, const std::filesystem::path& hand_sidecar,
                                       const Settings& settings) {
  auto m = std::make_shared<Model>();
  m->settings = settings;
  LoadHand(m.get(), hand_sidecar);
  LoadScene(m.get(), scene_file);
  return m;
}

std::vector<std::string> MovableJoints(const Model& model) { return model.movable; }

std::filesystem::path SceneHand(const std::filesystem::path& scene_file) {
  const YAML::Node root = LoadYaml(scene_file);
  if (!root.IsMap() || !root["hand"]) return {};
  return Relative(std::filesystem::canonical(scene_file), root["hand"], "hand");
}

double ConeQuality(const Eigen::MatrixXd& W) {
  if (W.rows() != 6) throw std::invalid_argument("ConeQuality: expected 6 rows");
  return TwelveLps(W);
}

Eigen::Isometry3d LinkPose(const Model& model, const std::string& link, const std::vector<std::string>& joint_names,
                           const std::vector<double>& values) {
  if (joint_names.size() != values.size()) throw std::invalid_argument("LinkPose: names and values differ in number");
  Eigen::VectorXd q = Eigen::VectorXd::Zero(static_cast<int>(model.movable.size()));
  for (size_t k = 0; k < joint_names.size(); ++k) {
    const auto it = std::find(model.movable.begin(), model.movable.end(), joint_names[k]);
    if (it == model.movable.end()) throw std::invalid_argument("LinkPose: no movable joint '" + joint_names[k] + "'");
    q[static_cast<int>(it - model.movable.begin())] = values[k];
  }
  for (size_t l = 0; l < model.links.size(); ++l)
    if (model.links[l].name == link) return model.LinkPoses(q)[l];
  throw std::invalid_argument("LinkPose: no link '" + link + "'");
}

Verdict Check(const Model& m, const Grasp& g) {
  Verdict v;
  v.min_clearance = kReach;
  auto bad = [&](const std::string& what) {
    v.reason = "bad_grasp";
    v.detail = what;
    return v;
  };
  // The configuration in this model's order, from the grasp's names.
  std::vector<int> slot(m.movable.size(), -1);
  for (size_t k = 0; k < g.joint_names.size(); ++k) {
    const auto it = std::find(m.movable.begin(), m.movable.end(), g.joint_names[k]);
    if (it == m.movable.end()) return bad("joint '" + g.joint_names[k] + "' is not a movable joint of the hand");
    slot[it - m.movable.begin()] = static_cast<int>(k);
  }
  for (size_t i = 0; i < slot.size(); ++i)
    if (slot[i] < 0) return bad("no value for joint '" + m.movable[i] + "'");
  if (g.joints.size() != g.joint_names.size()) return bad("joints and names differ in number");
  auto configuration = [&](const std::vector<double>& values, const std::string& what, Eigen::VectorXd* q) -> std::string {
    if (values.size() != g.joint_names.size()) return what + ": expected " + std::to_string(g.joint_names.size()) + " values";
    q->resize(static_cast<int>(m.movable.size()));
    for (size_t i = 0; i < slot.size(); ++i) (*q)[static_cast<int>(i)] = values[slot[i]];
    for (const Joint& j : m.joints) {
      if (j.value < 0) continue;
      const double x = (*q)[j.value];
      if (!std::isfinite(x)) return what + ": joint '" + j.name + "' is not finite";
      if (x < j.lower - kPathTolerance || x > j.upper + kPathTolerance)
        return what + ": joint '" + j.name + "' = " + std::to_string(x) + " is outside its limits";
    }
    return "";
  };
  Eigen::VectorXd q_end;
  if (std::string e = configuration(g.joints, "joints", &q_end); !e.empty()) return bad(e);
  std::vector<Eigen::VectorXd> path;
  for (size_t w = 0; w < g.path.size(); ++w) {
    Eigen::VectorXd q;
    if (std::string e = configuration(g.path[w], "path[" + std::to_string(w) + "]", &q); !e.empty()) return bad(e);
    path.push_back(q);
  }
  if (path.empty()) return bad("no controller path (a grasp file written before paths were recorded)");
  if ((path.back() - q_end).cwiseAbs().maxCoeff() > kPathTolerance) return bad("the path does not end at the joints");
  Eigen::Isometry3d X_WR = g.X_WR;
  if (!g.root_given) {
    if (!m.approach_on_root) return bad("the hand's approach frame moves with its joints: give the root pose");
    X_WR = g.X_WH * (m.X_RA * m.X_LH).inverse();
  }

  // 1. Clutter: every link at the start, then each moving link along each segment.
  {
    const std::vector<Eigen::Isometry3d> X = m.LinkPoses(path[0]);
    for (size_t l = 0; l < m.links.size(); ++l) {
      const Nearest n = ClutterDistance(m, m.links[l], X_WR * X[l]);
      ++v.steps;
      if (n.distance < v.min_clearance) v.min_clearance = n.distance, v.clearance_body = n.body;
      std::string enclosed = n.distance <= m.settings.touch_distance ? n.body : EnclosedBody(m, m.links[l], X_WR * X[l]);
      if (!enclosed.empty()) {
        v.reason = "clutter_at_start";
        v.detail = m.links[l].name + " " + enclosed;
        return v;
      }
    }
  }
  for (size_t w = 1; w < path.size(); ++w) {
    const Eigen::VectorXd delta = path[w] - path[w - 1];
    // The moving links and a bound on their points' speed per unit of the segment's parameter.
    std::vector<std::pair<int, double>> moving;
    for (size_t l = 0; l < m.links.size(); ++l) {
      double speed = 0;
      for (size_t j = 0; j < m.joints.size(); ++j)
        if (m.joints[j].value >= 0) speed += std::abs(delta[m.joints[j].value]) * m.lever[j][l];
      if (speed > 0 && !m.links[l].pieces.empty()) moving.emplace_back(static_cast<int>(l), speed);
    }
    if (moving.empty()) continue;
    double s = 0;
    for (long step = 0;; ++step) {
      if (step > kMaxSteps) {
        v.reason = "clutter_on_path";
        v.detail = "unresolved: the path stays within the touch distance's reach for too many steps";
        return v;
      }
      const std::vector<Eigen::Isometry3d> X = m.LinkPoses(path[w - 1] + s * delta);
      double advance = INFINITY;
      for (const auto& [l, speed] : moving) {
        const Nearest n = ClutterDistance(m, m.links[l], X_WR * X[l]);
        ++v.steps;
        if (n.distance < v.min_clearance) v.min_clearance = n.distance, v.clearance_body = n.body;
        if (n.distance <= m.settings.touch_distance) {
          v.reason = "clutter_on_path";
          v.detail = m.links[l].name + " " + n.body;
          return v;
        }
        advance = std::min(advance, n.distance / speed);
      }
      if (s >= 1) break;
      s = std::min(1.0, s + advance);
    }
  }

  // 2. Contacts: link surface samples within the band of the object's true surface.
  const std::vector<Eigen::Isometry3d> X = m.LinkPoses(q_end);
  const Eigen::Isometry3d X_OW = m.X_WO.inverse();
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> contacts;  // (point, outward normal), world
  std::vector<std::string> contact_links;
  for (size_t l = 0; l < m.links.size(); ++l) {
    // Candidates first; then, nearest to the surface first, those where the gap is locally least,
    // one per kDuplicate, a flat patch reduced to its corners.
    std::vector<Candidate> candidates;
    // A link point p_W near the object: a contact at the closest surface point. Inside a face the
    // normal is the face's. At an edge or a vertex of the object, where the faces' normals span a
    // cone, it is the link's own normal there (the smooth side decides the push: a fingertip on a
    // box's edge pushes along the fingertip's normal), when that lies on the cone's side, else the
    // direction from the surface to the point, else the feature's pseudo-normal.
    auto add = [&](const Eigen::Vector3d& p_W, const Eigen::Vector3d& link_normal_W) {
      const TriangleSurface::Closest c = m.object->ClosestNear(X_OW * p_W);
      if (!c.near) return;
      Eigen::Vector3d n_O = c.normal;
      const Eigen::Vector3d against_O = -(X_OW.linear() * link_normal_W);
      if (!c.on_face && against_O.norm() > 0.5 && against_O.dot(c.pseudo) > 0) n_O = against_O.normalized();
      if (!(n_O.norm() > 0.5)) return;  // no normal to push along
      candidates.push_back({c.distance, m.X_WO * c.point, m.X_WO.linear() * n_O});
    };
    for (const Piece& piece : m.links[l].pieces) {
      const Eigen::Isometry3d X_WG = X_WR * X[l] * piece.X_LG;
      if (BoxGap(X_WG * piece.shape.centre_offset, m.object_lower, m.object_upper) > piece.shape.bound + m.settings.contact_band) continue;
      Eigen::Vector3d nearest, nearest_on_link;
      const double d = ShapeDistance(m.object_shape, m.X_WO, piece.shape, X_WG, &nearest, &nearest_on_link);
      if (d > m.settings.contact_band) continue;
      // FCL's nearest pair (its link point; the link's normal there is along the gap), then the samples.
      if (d > 1e-9 && nearest.allFinite() && nearest_on_link.allFinite()) add(nearest_on_link, (nearest - nearest_on_link).normalized());
      for (const Eigen::Vector3d& p : piece.samples) add(X_WG * p, X_WG.linear() * ShapeNormal(piece.shape, p));
    }
    std::stable_sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) { return a.distance < b.distance; });
    // Only where the gap is locally least: a candidate with a nearer one within the merge distance
    // by more than kLocalGap is the side of a contact, not a contact (a face 0.2 mm from a corner
    // that presses on a tilted face). A line or a patch of contact, whose gap barely varies, stays.
    std::vector<Candidate> kept;
    for (const Candidate& c : candidates) {
      bool side = false, duplicate = false;
      for (const Candidate& k : kept) {
        const double apart = (k.point - c.point).norm();
        side |= apart < m.settings.merge_distance && k.distance < c.distance - kLocalGap;
        duplicate |= apart < kDuplicate;
      }
      if (!side && !duplicate) kept.push_back(c);
    }
    const size_t first = contacts.size();
    for (const Candidate& c : ReduceFlat(kept)) {
      contacts.emplace_back(c.point, c.normal);
      contact_links.push_back(m.links[l].name);
    }
    if (contacts.size() > first) ++v.links_in_contact;
  }
  v.contacts = static_cast<int>(contacts.size());
  for (size_t i = 0; i < contacts.size(); ++i) v.contact_points.push_back({contacts[i].first, contacts[i].second, contact_links[i]});
  if (contacts.size() < 2) {
    v.reason = "too_few_contacts";
    return v;
  }

  // 3. Force closure: pyramids of ρ unit edges about each inward normal, torques about the centroid.
  const int rho = m.settings.pyramid_edges;
  Eigen::MatrixXd W(6, static_cast<int>(contacts.size()) * rho);
  for (size_t i = 0; i < contacts.size(); ++i) {
    const Eigen::Vector3d inward = -contacts[i].second.normalized();
    const Eigen::Vector3d u = inward.unitOrthogonal(), w = inward.cross(u);
    for (int k = 0; k < rho; ++k) {
      const double angle = 2 * M_PI * k / rho;
      const Eigen::Vector3d f = (inward + m.settings.friction * (std::cos(angle) * u + std::sin(angle) * w)).normalized();
      const int c = static_cast<int>(i) * rho + k;
      W.col(c).head<3>() = f;
      W.col(c).tail<3>() = (contacts[i].first - m.centroid_W).cross(f) / m.max_radius;
    }
  }
  v.quality = TwelveLps(W);
  if (v.quality <= m.settings.min_quality) {
    v.quality = 0;
    v.reason = "not_force_closure";
    return v;
  }
  v.valid = true;
  v.reason = "ok";
  return v;
}

}  // namespace graspsynth::verify
