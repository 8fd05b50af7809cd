// The independent re-checker of grasp files. Tolerances (RecheckOptions) and why:
//
// - contact_distance 1 mm: the controller locates a touch by bisection within a step of at most
//   validation.finger_step (1 mm), so a contact is at most a fraction of that from the link; the
//   object's surface is a mesh, or a primitive whose tessellation is within 0.1 mm of it. 1 mm is
//   loose enough for both and still catches a contact put on the wrong face or left in the air.
// - touch_distance 1 µm: the validator's own notion of touching is a Bullet signed distance <= 0
//   in the same world (MakeWorld, default margins), and the re-posed links agree with its poses
//   to about 1e-15 m (the file's numbers are shortest round-trip). The slack only absorbs
//   floating-point noise of Bullet's GJK/EPA at exactly zero. A larger slack (0.2 mm was
//   considered) flags honest grasps: refinement can leave the palm just short of the object
//   ("forward until it barely touches" in 1 mm steps) and a finger link can pass within a fraction
//   of a millimetre of the object without touching it; neither is a contact.
// - epsilon_relative 1e-6: the same contacts through the same qhull hull test give the same
//   number to rounding; anything larger means the written epsilon came from other contacts.
// - unit_tolerance 1e-6: normals are written with every digit; a normalised vector is unit to
//   ~1e-16, so 1e-6 only lets through the rounding of an honest normalisation.
// - normal_angle 10°, normal_band 0.1 mm: the spec takes the normal from the mesh, the exact
//   surface of a primitive object is also accepted; a tessellated cylinder's facets are a few
//   degrees from its exact normal, and at an edge or a vertex every face within the band is a
//   candidate. An inward normal is 180° off and a normal of the wrong face 90°.
#include "validate/independent_check.h"

#include <yaml-cpp/yaml.h>

#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>
#include <set>

#include "core/diagnostics.h"
#include "forceclosure/force_closure.h"
#include "geometry/convex_hull.h"
#include "geometry/mesh_io.h"
#include "params/params.h"
#include "scene/scene.h"
#include "world/world.h"

namespace graspsynth::testing {
namespace {

namespace fs = std::filesystem;
constexpr double kInf = std::numeric_limits<double>::infinity();

// "12.345 mm": the unit every message uses for lengths.
std::string Mm(double metres) {
  char buffer[48];
  std::snprintf(buffer, sizeof(buffer), "%.3f mm", 1000 * metres);
  return buffer;
}

std::string Num(double x) {
  char buffer[48];
  std::snprintf(buffer, sizeof(buffer), "%.9g", x);
  return buffer;
}

// The closest point of triangle abc to p, derived differently from lib/geometry's Voronoi-region
// walk (Ericson) so that the two cannot share a bug: the projection onto the triangle's plane
// when its barycentric coordinates are all non-negative, else the nearest of the three edges'
// closest points.
Eigen::Vector3d ClosestOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                  const Eigen::Vector3d& c) {
  auto on_segment = [&](const Eigen::Vector3d& u, const Eigen::Vector3d& v) -> Eigen::Vector3d {
    const Eigen::Vector3d e = v - u;
    const double len2 = e.squaredNorm();
    if (len2 == 0) return u;
    return u + std::clamp((p - u).dot(e) / len2, 0.0, 1.0) * e;
  };
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double area2 = n.squaredNorm();
  if (area2 > 0) {
    const Eigen::Vector3d q = p - ((p - a).dot(n) / area2) * n;
    const double wa = (b - q).cross(c - q).dot(n), wb = (c - q).cross(a - q).dot(n), wc = (a - q).cross(b - q).dot(n);
    if (wa >= 0 && wb >= 0 && wc >= 0) return q;
  }
  Eigen::Vector3d best = on_segment(a, b);
  for (const Eigen::Vector3d& x : {on_segment(b, c), on_segment(c, a)})
    if ((x - p).squaredNorm() < (best - p).squaredNorm()) best = x;
  return best;
}

// Keeps the normals of the faces within `band` of the closest.
SurfaceDistance FromFaces(const std::vector<std::pair<double, Eigen::Vector3d>>& faces, bool inside, double band) {
  SurfaceDistance out;
  out.inside = inside;
  out.distance = kInf;
  for (const auto& [d, n] : faces) out.distance = std::min(out.distance, d);
  for (const auto& [d, n] : faces) {
    if (d <= out.distance + band && n.squaredNorm() > 0) out.normals.push_back(n);
  }
  return out;
}

Eigen::Isometry3d ToIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  X.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return X;
}

// A URDF mesh reference: package://pkg/rel searched in the URDF's ancestor folders, file:// and
// plain paths absolute or relative to the URDF's folder (the convention of ROS tools).
std::optional<fs::path> ResolveMesh(const std::string& filename, const fs::path& urdf) {
  const fs::path folder = fs::absolute(urdf).parent_path();
  if (filename.rfind("package://", 0) == 0) {
    const std::string rest = filename.substr(10);
    const size_t slash = rest.find('/');
    if (slash == std::string::npos) return std::nullopt;
    const std::string package = rest.substr(0, slash);
    const fs::path relative = rest.substr(slash + 1);
    for (fs::path dir = folder; !dir.empty(); dir = dir.parent_path()) {
      if (dir.filename() == package && fs::exists(dir / relative)) return dir / relative;
      if (fs::exists(dir / package / relative)) return dir / package / relative;
      if (dir == dir.parent_path()) break;
    }
    return std::nullopt;
  }
  fs::path p = filename.rfind("file://", 0) == 0 ? fs::path(filename.substr(7)) : fs::path(filename);
  if (p.is_relative()) p = folder / p;
  if (!fs::exists(p)) return std::nullopt;
  return p;
}

// A path written in the grasp file: as given (relative to the current folder), else under the
// source tree (the tests run from the build folder, the tool from anywhere).
std::optional<fs::path> ResolveInput(const std::string& written) {
  const fs::path p(written);
  std::error_code ec;
  if (fs::is_regular_file(p, ec)) return p;
  if (p.is_relative() && fs::is_regular_file(fs::path(GRASPSYNTH_SOURCE_DIR) / p, ec)) {
    return fs::path(GRASPSYNTH_SOURCE_DIR) / p;
  }
  return std::nullopt;
}

Eigen::Vector3d ReadVec3(const YAML::Node& node, const std::string& what) {
  if (!node || !node.IsSequence() || node.size() != 3) throw std::runtime_error(what + " is not a list of 3 numbers");
  return {node[0].as<double>(), node[1].as<double>(), node[2].as<double>()};
}

// {position: [x, y, z], orientation: [w, x, y, z]}; the quaternion must be unit to rounding.
Eigen::Isometry3d ReadPose(const YAML::Node& node, const std::string& what, std::vector<std::string>* problems) {
  if (!node || !node.IsMap()) throw std::runtime_error(what + " is not a {position, orientation} map");
  const YAML::Node o = node["orientation"];
  if (!o || !o.IsSequence() || o.size() != 4) throw std::runtime_error(what + ".orientation is not [w, x, y, z]");
  Eigen::Quaterniond q(o[0].as<double>(), o[1].as<double>(), o[2].as<double>(), o[3].as<double>());
  if (std::abs(q.norm() - 1) > 1e-6) problems->push_back(what + ".orientation is not unit (norm " + Num(q.norm()) + ")");
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = q.normalized().toRotationMatrix();
  X.translation() = ReadVec3(node["position"], what + ".position");
  return X;
}

// A number of the file's flattened params, or the default with a problem when it is missing.
double ReadParam(const YAML::Node& params, const std::string& key, double fallback, std::vector<std::string>* problems) {
  if (params && params.IsMap() && params[key]) return params[key].as<double>();
  problems->push_back("params has no '" + key + "' (SPEC §8: every parameter in force); using " + Num(fallback));
  return fallback;
}

// The object as the checks (2) and (5) see it: its world mesh, and its exact primitive if it is
// one this file can measure.
struct ObjectSurface {
  Mesh mesh_W;
  std::optional<Primitive> primitive;
  Eigen::Isometry3d X_WB{Eigen::Isometry3d::Identity()};

  SurfaceDistance Query(const Eigen::Vector3d& p_W, double band) const {
    SurfaceDistance s = MeshSurfaceDistance(mesh_W, p_W, band);
    if (primitive) {
      const SurfaceDistance exact = PrimitiveSurfaceDistance(*primitive, X_WB.inverse() * p_W, band);
      s.distance = exact.distance;
      s.inside = exact.inside;
      for (const Eigen::Vector3d& n : exact.normals) s.normals.push_back(X_WB.linear() * n);
    }
    return s;
  }
};

// Everything the per-grasp checks share, loaded once per file.
struct FileContext {
  const RecheckOptions* options;
  RecheckHand hand;
  std::map<std::string, std::unique_ptr<CollisionShape>> shapes;  ///< links with geometry
  const Scene* scene;
  const World* world;
  ContactQuery* query;
  ObjectSurface object;
  Eigen::Vector3d centroid{0, 0, 0};
  double max_radius{0};
  double penetration_tolerance{0};
  ForceClosureOptions force_closure;

  std::string BodyName(int body) const {
    if (body == 0) return scene->object.name;
    if (body - 1 < static_cast<int>(scene->obstacles.size())) return scene->obstacles[body - 1].name;
    return std::string("body ") + std::to_string(body);
  }
};

struct WrittenContact {
  Eigen::Vector3d p_W, n_W;
  std::string link;
};

void CheckGrasp(const FileContext& c, const YAML::Node& g, const std::string& label, std::vector<std::string>* problems) {
  auto problem = [&](const std::string& text) { problems->push_back(label + ": " + text); };

  // What the grasp says about itself.
  const std::string reason = g["reason"] ? g["reason"].as<std::string>() : "";
  if (reason != "ok") problem("marked valid but its reason is '" + reason + "' (expected 'ok')");

  // The configuration: every non-fixed joint named, nothing else, within its limits.
  std::vector<std::string> pose_problems;
  const Eigen::Isometry3d X_WR = ReadPose(g["root_pose"], "root_pose", &pose_problems);
  for (const std::string& p : pose_problems) problem(p);
  const YAML::Node joints = g["joints"];
  if (!joints || !joints.IsMap()) throw std::runtime_error("joints is not a map");
  std::map<std::string, double> q;
  for (const auto& entry : joints) q[entry.first.as<std::string>()] = entry.second.as<double>();
  std::set<std::string> known;
  bool complete = true;
  for (const RecheckHand::Joint& j : c.hand.joints) {
    if (j.type == RecheckHand::Joint::Type::kFixed) continue;
    known.insert(j.name);
    const auto it = q.find(j.name);
    if (it == q.end()) {
      problem("joints has no value for URDF joint '" + j.name + "'");
      complete = false;
      continue;
    }
    const bool limited = j.type != RecheckHand::Joint::Type::kContinuous;
    if (limited && (it->second < j.lower - 1e-9 || it->second > j.upper + 1e-9)) {
      problem("joint '" + j.name + "' = " + Num(it->second) + " is outside its limits [" + Num(j.lower) + ", " +
              Num(j.upper) + "]");
    }
  }
  for (const auto& [name, value] : q) {
    if (!known.count(name)) problem("joints names '" + name + "', which is not a non-fixed joint of the URDF");
  }
  if (!complete) return;  // a pose with guessed joints would only produce noise
  const std::map<std::string, Eigen::Isometry3d> X_WL = PoseRecheckHand(c.hand, X_WR, q);

  // The written contacts.
  std::vector<WrittenContact> contacts;
  const YAML::Node written = g["contacts"];
  if (!written || !written.IsSequence()) throw std::runtime_error("contacts is not a list");
  for (size_t k = 0; k < written.size(); ++k) {
    const std::string what = "contacts[" + std::to_string(k) + "]";
    contacts.push_back({ReadVec3(written[k]["position"], what + ".position"), ReadVec3(written[k]["normal"], what + ".normal"),
                        written[k]["link"] ? written[k]["link"].as<std::string>() : ""});
  }
  std::set<std::string> contact_links;
  for (const WrittenContact& k : contacts) contact_links.insert(k.link);

  for (const auto& [link, shape] : c.shapes) {
    const Eigen::Isometry3d& X = X_WL.at(link);
    // (1) Penetration of obstacles, the deepest per obstacle.
    std::map<int, double> depth;
    for (const Contact& k : c.query->Contacts(*shape, X, BodyFilter::kObstacles, 0.0)) {
      depth[k.body] = std::max(depth[k.body], -k.distance);
    }
    for (const auto& [body, d] : depth) {
      if (d > c.penetration_tolerance) {
        problem("link '" + link + "' penetrates obstacle '" + c.BodyName(body) + "' by " + Mm(d) +
                " (more than the tolerance " + Mm(c.penetration_tolerance) + ")");
      }
    }
    // (3) A link touching the object must have made a contact.
    double closest = kInf;
    for (const Contact& k : c.query->Contacts(*shape, X, BodyFilter::kObject, c.options->touch_distance)) {
      closest = std::min(closest, k.distance);
    }
    if (closest <= c.options->touch_distance && !contact_links.count(link)) {
      problem("link '" + link + "' touches the object (signed distance " + Mm(closest) + ") but no contact names it");
    }
  }

  for (size_t k = 0; k < contacts.size(); ++k) {
    const WrittenContact& w = contacts[k];
    const std::string name = "contact " + std::to_string(k) + " (link '" + w.link + "')";
    // (2) On the object's surface, and on (or within reach of) the link that made it.
    const SurfaceDistance surface = c.object.Query(w.p_W, c.options->normal_band);
    if (surface.distance > c.options->contact_distance) {
      problem(name + " is " + Mm(surface.distance) + " from the object's surface (more than " +
              Mm(c.options->contact_distance) + ")");
    }
    const auto shape = c.hand.collision.find(w.link);
    if (shape == c.hand.collision.end()) {
      problem(name + " names a link the URDF does not have");
    } else if (shape->second.empty()) {
      problem(name + " names a link without collision geometry");
    } else {
      const double d = DistanceToLinkGeometry(shape->second, X_WL.at(w.link), w.p_W);
      if (d > c.options->contact_distance) {
        problem(name + " is " + Mm(d) + " from that link's collision geometry (more than " +
                Mm(c.options->contact_distance) + ")");
      }
    }
    // (5) Unit, and the object's outward normal there (a face's, or at an edge or vertex a
    // direction of the cone of its faces' normals).
    const double norm = w.n_W.norm();
    if (std::abs(norm - 1) > c.options->unit_tolerance) problem(name + " has a normal of length " + Num(norm) + ", not unit");
    if (norm > 0 && !surface.normals.empty()) {
      double best = -kInf;
      for (const Eigen::Vector3d& n : surface.normals) best = std::max(best, n.dot(w.n_W) / norm);
      // At an edge or a vertex the outward normal is any direction of the cone its faces'
      // normals span: a non-negative combination of two or three of them.
      const std::vector<Eigen::Vector3d>& f = surface.normals;
      auto in_cone = [&](const Eigen::MatrixXd& A) {
        const Eigen::VectorXd x = A.colPivHouseholderQr().solve(w.n_W / norm);
        if (x.minCoeff() < -1e-9) return false;
        const Eigen::Vector3d combination = A * x;
        return combination.norm() > 0 && combination.normalized().dot(w.n_W / norm) >= std::cos(c.options->normal_angle);
      };
      for (size_t i = 0; i < f.size() && best < std::cos(c.options->normal_angle); ++i) {
        for (size_t j = i + 1; j < f.size(); ++j) {
          Eigen::MatrixXd A(3, 2);
          A << f[i], f[j];
          if (f[i].dot(f[j]) < 1 - 1e-9 && in_cone(A)) best = 1;
          for (size_t k = j + 1; k < f.size() && best < 1; ++k) {
            Eigen::Matrix3d B;
            B << f[i], f[j], f[k];
            if (std::abs(B.determinant()) > 1e-9 && in_cone(B)) best = 1;
          }
        }
      }
      if (best < std::cos(c.options->normal_angle)) {
        const double angle_deg = std::acos(std::clamp(best, -1.0, 1.0)) * 180 / M_PI;
        problem(name + " has a normal " + Num(angle_deg) + " deg from the object's outward normal there" +
                (best <= 0 ? " (it points into the object)" : ""));
      }
    }
  }

  // (4) Force closure by the qhull hull test, and the written epsilon.
  std::vector<ContactPoint> points;
  for (const WrittenContact& w : contacts) {
    if (w.n_W.norm() > 0) points.push_back({w.p_W, -w.n_W.normalized()});
  }
  double epsilon = 0;
  if (!points.empty()) {
    epsilon = WrenchHullTest(WrenchMatrix(points, c.centroid, c.max_radius, c.force_closure)).epsilon;
  }
  if (!(epsilon > 0)) {
    problem("its " + std::to_string(contacts.size()) + " contacts are not in force closure by the hull test (epsilon " +
            Num(epsilon) + ")");
  }
  const double written_epsilon = g["epsilon"].as<double>();
  if (std::abs(written_epsilon - epsilon) > c.options->epsilon_relative * std::max(std::abs(written_epsilon), std::abs(epsilon))) {
    problem("written epsilon " + Num(written_epsilon) + " but the contacts give " + Num(epsilon));
  }
}

}  // namespace

SurfaceDistance PrimitiveSurfaceDistance(const Primitive& primitive, const Eigen::Vector3d& p, double band) {
  std::vector<std::pair<double, Eigen::Vector3d>> faces;
  switch (primitive.type) {
    case PrimitiveType::kBox: {
      // Each of the six faces is a rectangle: clamp into the box, then onto the face's plane.
      const Eigen::Vector3d h = 0.5 * primitive.size;
      const bool inside = (p.cwiseAbs() - h).maxCoeff() <= 0;
      for (int axis = 0; axis < 3; ++axis) {
        for (double side : {-1.0, 1.0}) {
          Eigen::Vector3d q = p.cwiseMax(-h).cwiseMin(h);
          q[axis] = side * h[axis];
          faces.push_back({(p - q).norm(), side * Eigen::Vector3d::Unit(axis)});
        }
      }
      return FromFaces(faces, inside, band);
    }
    case PrimitiveType::kCylinder: {
      // The side (radial normal) and the two caps (discs at z = ±length/2).
      const double r = primitive.radius, hl = 0.5 * primitive.length;
      const double rho = std::hypot(p.x(), p.y());
      const bool inside = rho <= r && std::abs(p.z()) <= hl;
      const double z_side = std::clamp(p.z(), -hl, hl);
      const Eigen::Vector3d radial = rho > 0 ? Eigen::Vector3d(p.x() / rho, p.y() / rho, 0) : Eigen::Vector3d::Zero();
      faces.push_back({std::hypot(rho - r, p.z() - z_side), radial});
      for (double side : {-1.0, 1.0}) {
        faces.push_back({std::hypot(rho - std::min(rho, r), p.z() - side * hl), Eigen::Vector3d(0, 0, side)});
      }
      return FromFaces(faces, inside, band);
    }
    case PrimitiveType::kSphere: {
      const double n = p.norm();
      faces.push_back({std::abs(n - primitive.radius), n > 0 ? Eigen::Vector3d(p / n) : Eigen::Vector3d::Zero()});
      return FromFaces(faces, n <= primitive.radius, band);
    }
    case PrimitiveType::kCapsule:
    case PrimitiveType::kCone: break;
  }
  std::fprintf(stderr, "PrimitiveSurfaceDistance: unsupported primitive '%s'\n", primitive.TypeName().c_str());
  std::abort();
}

SurfaceDistance MeshSurfaceDistance(const Mesh& mesh, const Eigen::Vector3d& p, double band) {
  std::vector<std::pair<double, Eigen::Vector3d>> faces;
  faces.reserve(mesh.triangles.size());
  bool inside = !mesh.triangles.empty();
  for (const Eigen::Vector3i& t : mesh.triangles) {
    const Eigen::Vector3d &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    const Eigen::Vector3d cross = (b - a).cross(c - a);
    const Eigen::Vector3d n = cross.norm() > 0 ? Eigen::Vector3d(cross.normalized()) : Eigen::Vector3d::Zero();
    if (n.dot(p - a) > 0) inside = false;
    faces.push_back({(p - ClosestOnTriangle(p, a, b, c)).norm(), n});
  }
  return FromFaces(faces, inside, band);
}

double DistanceToLinkGeometry(const CollisionGeometry& geometry, const Eigen::Isometry3d& X_WL, const Eigen::Vector3d& p_W) {
  double best = kInf;
  for (const PosedPrimitive& pp : geometry.primitives) {
    const SurfaceDistance s = PrimitiveSurfaceDistance(pp.shape, (X_WL * pp.X_BP).inverse() * p_W, 0);
    best = std::min(best, s.inside ? 0.0 : s.distance);
  }
  for (const auto& [X_LM, hull] : geometry.convex_meshes) {
    const SurfaceDistance s = MeshSurfaceDistance(hull, (X_WL * X_LM).inverse() * p_W, 0);
    best = std::min(best, s.inside ? 0.0 : s.distance);
  }
  return best;
}

std::optional<RecheckHand> LoadRecheckHand(const fs::path& urdf_path, std::string* error) {
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDFFile(urdf_path.string());
  } catch (const std::exception& e) {
    *error = "urdfdom could not parse '" + urdf_path.string() + "': " + e.what();
    return std::nullopt;
  }
  if (!model || !model->getRoot()) {
    *error = "urdfdom could not parse '" + urdf_path.string() + "'";
    return std::nullopt;
  }
  RecheckHand hand;
  hand.root = model->getRoot()->name;
  // Breadth-first from the root: parents come before children.
  std::vector<urdf::LinkConstSharedPtr> queue{model->getRoot()};
  for (size_t next = 0; next < queue.size(); ++next) {
    const urdf::LinkConstSharedPtr link = queue[next];
    // The link's collision elements, each posed in the link frame.
    CollisionGeometry& geometry = hand.collision[link->name];
    std::vector<urdf::CollisionSharedPtr> elements = link->collision_array;
    if (elements.empty() && link->collision) elements.push_back(link->collision);
    for (const urdf::CollisionSharedPtr& element : elements) {
      if (!element || !element->geometry) continue;
      const Eigen::Isometry3d X_LC = ToIsometry(element->origin);
      const urdf::Geometry& g = *element->geometry;
      switch (g.type) {
        case urdf::Geometry::BOX: {
          const auto& box = static_cast<const urdf::Box&>(g);
          geometry.primitives.push_back({Primitive::Box({box.dim.x, box.dim.y, box.dim.z}), X_LC});
          break;
        }
        case urdf::Geometry::CYLINDER: {
          const auto& cylinder = static_cast<const urdf::Cylinder&>(g);
          geometry.primitives.push_back({Primitive::Cylinder(cylinder.radius, cylinder.length), X_LC});
          break;
        }
        case urdf::Geometry::SPHERE:
          geometry.primitives.push_back({Primitive::Sphere(static_cast<const urdf::Sphere&>(g).radius), X_LC});
          break;
        case urdf::Geometry::MESH: {
          const auto& mesh = static_cast<const urdf::Mesh&>(g);
          const std::optional<fs::path> path = ResolveMesh(mesh.filename, urdf_path);
          if (!path) {
            *error = "link '" + link->name + "': mesh '" + mesh.filename + "' not found";
            return std::nullopt;
          }
          Diagnostics diagnostics;
          MeshSource source;
          source.where.file = path->string();
          const std::optional<Mesh> loaded = LoadMesh(*path, 1.0, source, diagnostics);
          if (!loaded) {
            *error = "link '" + link->name + "': " + diagnostics.FormatAll();
            return std::nullopt;
          }
          // Collision meshes count as their convex hulls (as in every contact engine here).
          std::vector<Eigen::Vector3d> points;
          for (const Eigen::Vector3d& v : loaded->vertices) {
            points.push_back(v.cwiseProduct(Eigen::Vector3d(mesh.scale.x, mesh.scale.y, mesh.scale.z)));
          }
          Mesh hull = ConvexHull(points);
          if (hull.empty()) {
            *error = "link '" + link->name + "': mesh '" + path->string() + "' is flat";
            return std::nullopt;
          }
          geometry.convex_meshes.emplace_back(X_LC, std::move(hull));
          break;
        }
      }
    }
    // Its child joints.
    for (const urdf::JointSharedPtr& j : link->child_joints) {
      RecheckHand::Joint joint;
      joint.name = j->name;
      joint.parent = link->name;
      joint.child = j->child_link_name;
      joint.X_PJ = ToIsometry(j->parent_to_joint_origin_transform);
      switch (j->type) {
        case urdf::Joint::REVOLUTE: joint.type = RecheckHand::Joint::Type::kRevolute; break;
        case urdf::Joint::CONTINUOUS: joint.type = RecheckHand::Joint::Type::kContinuous; break;
        case urdf::Joint::PRISMATIC: joint.type = RecheckHand::Joint::Type::kPrismatic; break;
        case urdf::Joint::FIXED: joint.type = RecheckHand::Joint::Type::kFixed; break;
        default:
          *error = "joint '" + j->name + "' is neither revolute, continuous, prismatic nor fixed";
          return std::nullopt;
      }
      if (joint.type != RecheckHand::Joint::Type::kFixed) {
        const Eigen::Vector3d axis(j->axis.x, j->axis.y, j->axis.z);
        if (axis.norm() == 0) {
          *error = "joint '" + j->name + "' has a zero axis";
          return std::nullopt;
        }
        joint.axis = axis.normalized();
      }
      if (j->limits) {
        joint.lower = j->limits->lower;
        joint.upper = j->limits->upper;
      }
      hand.joints.push_back(joint);
      const urdf::LinkConstSharedPtr child = model->getLink(j->child_link_name);
      if (!child) {
        *error = "joint '" + j->name + "' has no child link '" + j->child_link_name + "'";
        return std::nullopt;
      }
      queue.push_back(child);
    }
  }
  return hand;
}

std::map<std::string, Eigen::Isometry3d> PoseRecheckHand(const RecheckHand& hand, const Eigen::Isometry3d& X_WR,
                                                         const std::map<std::string, double>& q) {
  std::map<std::string, Eigen::Isometry3d> X_WL{{hand.root, X_WR}};
  for (const RecheckHand::Joint& j : hand.joints) {
    const auto it = q.find(j.name);
    const double value = it == q.end() ? 0.0 : it->second;
    // X_PC = X_PJ · motion(value), the motion about (or along) the axis in the joint frame.
    Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
    switch (j.type) {
      case RecheckHand::Joint::Type::kRevolute:
      case RecheckHand::Joint::Type::kContinuous: motion.linear() = Eigen::AngleAxisd(value, j.axis).toRotationMatrix(); break;
      case RecheckHand::Joint::Type::kPrismatic: motion.translation() = value * j.axis; break;
      case RecheckHand::Joint::Type::kFixed: break;
    }
    X_WL[j.child] = X_WL.at(j.parent) * j.X_PJ * motion;
  }
  return X_WL;
}

RecheckReport RecheckGraspFile(const fs::path& grasp_json, const RecheckOptions& options) {
  RecheckReport report;
  auto fail = [&](const std::string& text) {
    report.problems.push_back(grasp_json.string() + ": " + text);
    return report;
  };
  YAML::Node root;
  try {
    root = YAML::LoadFile(grasp_json.string());
  } catch (const YAML::Exception& e) {
    return fail(std::string("cannot be read: ") + e.what());
  }

  try {
    // The inputs the file names: the scene (its world), the URDF (parsed here).
    const std::string scene_written = root["scene"] ? root["scene"].as<std::string>() : "";
    const std::string urdf_written = root["urdf"] ? root["urdf"].as<std::string>() : "";
    const std::optional<fs::path> scene_path = ResolveInput(scene_written);
    if (!scene_path) return fail("scene '" + scene_written + "' not found (here or under " GRASPSYNTH_SOURCE_DIR ")");
    const std::optional<fs::path> urdf_path = ResolveInput(urdf_written);
    if (!urdf_path) return fail("urdf '" + urdf_written + "' not found (here or under " GRASPSYNTH_SOURCE_DIR ")");
    Diagnostics diagnostics;
    const std::optional<Scene> scene = LoadScene(*scene_path, Params{}, diagnostics);
    if (!scene) return fail("scene '" + scene_path->string() + "' does not load:\n" + diagnostics.FormatAll());
    const std::unique_ptr<World> world = MakeWorld(*scene);
    ContactQuery query(*world);

    FileContext c;
    c.options = &options;
    c.scene = &*scene;
    c.world = world.get();
    c.query = &query;
    std::string error;
    std::optional<RecheckHand> hand = LoadRecheckHand(*urdf_path, &error);
    if (!hand) return fail(error);
    c.hand = std::move(*hand);
    for (const auto& [link, geometry] : c.hand.collision) {
      if (!geometry.empty()) c.shapes[link] = std::make_unique<CollisionShape>(geometry);
    }

    // The object: its surface in world coordinates, and the wrench scaling the file used.
    const SceneBody& object = scene->object;
    c.object.X_WB = object.X_WB;
    c.object.mesh_W = object.geometry->surface;
    for (Eigen::Vector3d& v : c.object.mesh_W.vertices) v = object.X_WB * v;
    const std::optional<Primitive>& primitive = object.geometry->primitive;
    if (primitive && (primitive->type == PrimitiveType::kBox || primitive->type == PrimitiveType::kCylinder ||
                      primitive->type == PrimitiveType::kSphere)) {
      c.object.primitive = primitive;
    }
    c.centroid = ReadVec3(root["object"]["centroid"], "object.centroid");
    c.max_radius = root["object"]["max_radius"].as<double>();
    if (!(c.max_radius > 0)) return fail("object.max_radius " + Num(c.max_radius) + " is not positive");

    // The parameters in force for the run.
    const Params defaults;
    const YAML::Node params = root["params"];
    c.penetration_tolerance = options.penetration_tolerance.value_or(ReadParam(
        params, "validation.penetration_tolerance", defaults.validation.penetration_tolerance, &report.problems));
    c.force_closure.friction = ReadParam(params, "force_closure.friction", defaults.force_closure.friction, &report.problems);
    c.force_closure.pyramid_edges = static_cast<int>(
        ReadParam(params, "force_closure.pyramid_edges", defaults.force_closure.pyramid_edges, &report.problems));

    const YAML::Node grasps = root["grasps"];
    if (!grasps || !grasps.IsSequence()) return fail("has no 'grasps' list");
    for (size_t i = 0; i < grasps.size(); ++i) {
      ++report.grasps;
      const YAML::Node g = grasps[i];
      const std::string label =
          "grasp rank " + (g["rank"] ? g["rank"].as<std::string>() : "?") + " (#" + std::to_string(i) + ")";
      if (!g["valid"]) {
        report.problems.push_back(label + ": has no 'valid'");
        continue;
      }
      if (!g["valid"].as<bool>()) continue;
      ++report.valid;
      try {
        CheckGrasp(c, g, label, &report.problems);
      } catch (const std::exception& e) {
        report.problems.push_back(label + ": malformed: " + e.what());
      }
    }
  } catch (const std::exception& e) {
    return fail(std::string("malformed: ") + e.what());
  }
  return report;
}

}  // namespace graspsynth::testing
