#include "export/scene_export.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <sstream>
#include <stdexcept>

#include "core/number.h"
#include "geometry/convex_hull.h"
#include "geometry/primitive.h"
#include "validate/validate.h"

namespace graspsynth {
namespace {

using tinygltf::Value;

constexpr double kContactRadius = 0.002;  // m
constexpr double kNormalLength = 0.01;    // m

Value Num(double x) { return Value(x); }
Value Text(const std::string& s) { return Value(s); }
Value Vec(const Eigen::Vector3d& v) { return Value(Value::Array{Value(v.x()), Value(v.y()), Value(v.z())}); }

// The glTF document under construction: one buffer, a view per accessor.
class Builder {
 public:
  Builder() {
    model_.asset.version = "2.0";
    model_.asset.generator = "graspsynth export";
    model_.buffers.emplace_back();
    model_.scenes.emplace_back();
    model_.defaultScene = 0;
  }

  int AddMaterial(const std::string& name, double r, double g, double b, double alpha = 1.0) {
    tinygltf::Material m;
    m.name = name;
    m.pbrMetallicRoughness.baseColorFactor = {r, g, b, alpha};
    m.pbrMetallicRoughness.metallicFactor = 0.0;
    m.pbrMetallicRoughness.roughnessFactor = 0.8;
    if (alpha < 1.0) m.alphaMode = "BLEND";
    m.doubleSided = true;
    model_.materials.push_back(m);
    return static_cast<int>(model_.materials.size()) - 1;
  }

  // A triangle mesh (in its own frame); its triangles are counted for every node that draws it.
  int AddTriangleMesh(const std::string& name, const Mesh& mesh, int material) {
    std::vector<Eigen::Vector3d> points = mesh.vertices;
    std::vector<uint32_t> indices;
    indices.reserve(3 * mesh.triangles.size());
    for (const Eigen::Vector3i& t : mesh.triangles)
      for (int k = 0; k < 3; ++k) indices.push_back(static_cast<uint32_t>(t[k]));
    return AddMesh(name, points, indices, TINYGLTF_MODE_TRIANGLES, {material}, static_cast<int>(mesh.triangles.size()));
  }

  // The same accessors drawn with another material: a second mesh, no second copy of the data.
  int AddMaterialVariant(const std::string& name, int mesh, int material) {
    tinygltf::Mesh m = model_.meshes[mesh];
    m.name = name;
    for (tinygltf::Primitive& p : m.primitives) p.material = material;
    model_.meshes.push_back(m);
    triangles_.push_back(triangles_[mesh]);
    return static_cast<int>(model_.meshes.size()) - 1;
  }

  int AddLines(const std::string& name, const std::vector<Eigen::Vector3d>& ends, int material) {
    std::vector<uint32_t> indices(ends.size());
    for (size_t k = 0; k < ends.size(); ++k) indices[k] = static_cast<uint32_t>(k);
    return AddMesh(name, ends, indices, TINYGLTF_MODE_LINE, {material}, 0);
  }

  // Points with a colour each (linear RGB in [0, 1]), drawn as POINTS.
  int AddPoints(const std::string& name, const std::vector<Eigen::Vector3d>& points, const std::vector<Eigen::Vector3f>& colours,
                int material) {
    std::vector<uint32_t> indices(points.size());
    for (size_t k = 0; k < points.size(); ++k) indices[k] = static_cast<uint32_t>(k);
    const int mesh = AddMesh(name, points, indices, TINYGLTF_MODE_POINTS, {material}, 0);
    std::vector<float> rgb;
    rgb.reserve(3 * colours.size());
    for (const Eigen::Vector3f& c : colours)
      for (int k = 0; k < 3; ++k) rgb.push_back(c[k]);
    tinygltf::Accessor colour;
    colour.bufferView = AddView(rgb.data(), rgb.size() * sizeof(float), TINYGLTF_TARGET_ARRAY_BUFFER);
    colour.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    colour.count = colours.size();
    colour.type = TINYGLTF_TYPE_VEC3;
    model_.accessors.push_back(colour);
    model_.meshes[mesh].primitives[0].attributes["COLOR_0"] = static_cast<int>(model_.accessors.size()) - 1;
    return mesh;
  }

  // A node under `parent` (-1: a root of the scene); X is its pose in the parent.
  int AddNode(const std::string& name, int parent, int mesh = -1, const Eigen::Isometry3d& X = Eigen::Isometry3d::Identity(),
              Value extras = Value()) {
    tinygltf::Node n;
    n.name = name;
    n.mesh = mesh;
    if (!X.isApprox(Eigen::Isometry3d::Identity(), 0.0)) {
      const Eigen::Matrix4d M = X.matrix();
      n.matrix.assign(M.data(), M.data() + 16);
    }
    n.extras = std::move(extras);
    model_.nodes.push_back(n);
    const int index = static_cast<int>(model_.nodes.size()) - 1;
    if (parent < 0) model_.scenes[0].nodes.push_back(index);
    else model_.nodes[parent].children.push_back(index);
    if (mesh >= 0) triangle_total_ += triangles_[mesh];
    return index;
  }

  tinygltf::Node& node(int i) { return model_.nodes[i]; }
  int nodes() const { return static_cast<int>(model_.nodes.size()); }
  int meshes() const { return static_cast<int>(model_.meshes.size()); }
  int triangles() const { return triangle_total_; }

  std::string Glb() {
    tinygltf::TinyGLTF writer;
    std::ostringstream out;
    if (!writer.WriteGltfSceneToStream(&model_, out, false, true)) throw std::runtime_error("tinygltf could not write the model");
    return out.str();
  }

 private:
  int AddView(const void* data, size_t bytes, int target) {
    std::vector<unsigned char>& buffer = model_.buffers[0].data;
    while (buffer.size() % 4) buffer.push_back(0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = buffer.size();
    view.byteLength = bytes;
    view.target = target;
    const unsigned char* p = static_cast<const unsigned char*>(data);
    buffer.insert(buffer.end(), p, p + bytes);
    model_.bufferViews.push_back(view);
    return static_cast<int>(model_.bufferViews.size()) - 1;
  }

  int AddMesh(const std::string& name, const std::vector<Eigen::Vector3d>& points, const std::vector<uint32_t>& indices, int mode,
              const std::vector<int>& materials, int triangles) {
    std::vector<float> xyz;
    xyz.reserve(3 * points.size());
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
    for (const Eigen::Vector3d& p : points) {
      const Eigen::Vector3f f = p.cast<float>();
      for (int k = 0; k < 3; ++k) xyz.push_back(f[k]);
      lo = lo.cwiseMin(f.cast<double>()), hi = hi.cwiseMax(f.cast<double>());
    }
    tinygltf::Accessor position;
    position.bufferView = AddView(xyz.data(), xyz.size() * sizeof(float), TINYGLTF_TARGET_ARRAY_BUFFER);
    position.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    position.count = points.size();
    position.type = TINYGLTF_TYPE_VEC3;
    position.minValues = {lo.x(), lo.y(), lo.z()};
    position.maxValues = {hi.x(), hi.y(), hi.z()};
    model_.accessors.push_back(position);
    const int position_index = static_cast<int>(model_.accessors.size()) - 1;
    tinygltf::Accessor index;
    index.bufferView = AddView(indices.data(), indices.size() * sizeof(uint32_t), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    index.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    index.count = indices.size();
    index.type = TINYGLTF_TYPE_SCALAR;
    model_.accessors.push_back(index);
    tinygltf::Mesh mesh;
    mesh.name = name;
    for (int material : materials) {
      tinygltf::Primitive p;
      p.attributes["POSITION"] = position_index;
      p.indices = static_cast<int>(model_.accessors.size()) - 1;
      p.mode = mode;
      p.material = material;
      mesh.primitives.push_back(p);
    }
    model_.meshes.push_back(mesh);
    triangles_.push_back(triangles);
    return static_cast<int>(model_.meshes.size()) - 1;
  }

  tinygltf::Model model_;
  std::vector<int> triangles_;  // per mesh
  int triangle_total_{0};
};

// A link's collision geometry as the validator sees it, in the link frame.
Mesh LinkMesh(const LinkInfo& link) {
  Mesh mesh;
  for (const PosedPrimitive& p : link.collision.primitives) {
    Mesh t = Tessellate(p.shape);
    t.Transform(p.X_BP);
    mesh.Append(t);
  }
  for (const auto& [X_LM, piece] : link.collision.convex_meshes) {
    Mesh hull = ConvexHull(piece.vertices);
    hull.Transform(X_LM);
    mesh.Append(hull);
  }
  return mesh;
}

// A configuration from a grasp's named joint values (every URDF dof must be named).
Eigen::VectorXd ConfigurationOf(const KinematicModel& model, const std::vector<std::pair<std::string, double>>& joints,
                                const std::vector<double>* values = nullptr) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.num_dofs());
  for (int d = 0; d < model.num_dofs(); ++d) {
    const std::string& name = model.dof_joint(d).name;
    for (size_t k = 0; k < joints.size(); ++k)
      if (joints[k].first == name) q[d] = values ? (*values)[k] : joints[k].second;
  }
  return q;
}

std::string RankList(const GraspFile& file) {
  std::vector<int> ranks;
  for (const GraspFileEntry& g : file.grasps)
    if (g.has_candidate) ranks.push_back(g.rank);
  if (ranks.empty()) return "none";
  std::sort(ranks.begin(), ranks.end());
  return std::to_string(ranks.front()) + (ranks.size() > 1 ? " to " + std::to_string(ranks.back()) : "");
}

std::string Base64(const std::string& bytes) {
  static const char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const uint32_t v = (uint8_t(bytes[i]) << 16) | (uint8_t(bytes[i + 1]) << 8) | uint8_t(bytes[i + 2]);
    for (int s = 18; s >= 0; s -= 6) out += kAlphabet[(v >> s) & 63];
  }
  if (i < bytes.size()) {
    const bool two = i + 1 < bytes.size();
    const uint32_t v = (uint8_t(bytes[i]) << 16) | (two ? uint8_t(bytes[i + 1]) << 8 : 0);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += two ? kAlphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

// Linear interpolation between two colours, t clamped to [0, 1].
Eigen::Vector3f Blend(const Eigen::Vector3f& a, const Eigen::Vector3f& b, double t) {
  const float s = static_cast<float>(std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0));
  return (1 - s) * a + s * b;
}

void ReplaceAll(std::string* text, const std::string& from, const std::string& to) {
  for (size_t at = text->find(from); at != std::string::npos; at = text->find(from, at + to.size())) text->replace(at, from.size(), to);
}

}  // namespace

std::vector<size_t> SelectGrasps(const GraspFile& file, GraspSelection selection, const std::vector<int>& ranks,
                                 const std::string& origin) {
  std::vector<size_t> chosen;
  int candidates = 0, validated = 0;
  for (size_t k = 0; k < file.grasps.size(); ++k) {
    const GraspFileEntry& g = file.grasps[k];
    if (!g.has_candidate) continue;
    ++candidates;
    validated += g.validated;
    if (selection == GraspSelection::kAll || (selection == GraspSelection::kValid && g.validated && g.valid) ||
        (selection == GraspSelection::kRank && std::find(ranks.begin(), ranks.end(), g.rank) != ranks.end()))
      chosen.push_back(k);
  }
  if (candidates == 0) throw std::invalid_argument(origin + ": the file has no grasps (the run proposed no candidate)");
  if (selection == GraspSelection::kRank)
    for (int rank : ranks)
      if (std::none_of(chosen.begin(), chosen.end(), [&](size_t k) { return file.grasps[k].rank == rank; }))
        throw std::invalid_argument(origin + ": no grasp of rank " + std::to_string(rank) + " (the file has ranks " + RankList(file) + ")");
  if (chosen.empty()) {
    if (validated == 0)
      throw std::invalid_argument(origin + ": no grasp was validated (run --validate 0), so none is known to be valid; use --all or --rank N");
    throw std::invalid_argument(origin + ": none of its " + std::to_string(validated) +
                                " validated grasps is valid; use --all or --rank N to export invalid ones");
  }
  std::sort(chosen.begin(), chosen.end(), [&](size_t a, size_t b) { return file.grasps[a].rank < file.grasps[b].rank; });
  return chosen;
}

void CheckGraspFileScene(const GraspFile& file, const Scene& scene, const std::string& origin) {
  const std::string scene_name = scene.path.string();
  if (!scene.hand || file.hand != scene.hand->name())
    throw std::invalid_argument(origin + ": planned with hand '" + file.hand + "', but " + scene_name + "'s hand is '" +
                                (scene.hand ? scene.hand->name() : std::string()) + "' (give the scene the run used)");
  if (!file.scene_digest.empty()) {
    const std::string digest = SceneDigest(scene);
    if (digest != file.scene_digest)
      throw std::invalid_argument(origin + ": planned in scene '" + file.scene + "' (digest " + file.scene_digest + "), not in " +
                                  scene_name + " (digest " + digest + "): its bodies, poses or meshes differ; give the scene the run used");
  } else {
    const Eigen::Isometry3d X = file.object.X_WO.Isometry();
    if (!X.isApprox(scene.object.X_WB, 1e-9) ||
        std::filesystem::path(file.object.mesh).filename() != scene.object.mesh.filename())
      throw std::invalid_argument(origin + ": its object (" + file.object.mesh + ") is not " + scene_name +
                                  "'s object or not at its pose; give the scene the run used");
  }
  const KinematicModel& model = scene.hand->model();
  for (const GraspFileEntry& g : file.grasps) {
    if (!g.has_candidate) continue;
    for (const std::string& name : model.DofNames()) {
      const bool found = std::any_of(g.joints.begin(), g.joints.end(), [&](const auto& j) { return j.first == name; });
      if (!found)
        throw std::invalid_argument(origin + ": grasp of rank " + std::to_string(g.rank) + " gives no value for joint '" + name +
                                    "' of hand '" + scene.hand->name() + "'");
    }
    for (const std::vector<double>& c : g.path)
      if (c.size() != g.joints.size())
        throw std::invalid_argument(origin + ": grasp of rank " + std::to_string(g.rank) + ": a path configuration has " +
                                    std::to_string(c.size()) + " values for " + std::to_string(g.joints.size()) + " joints");
  }
}

std::string ExportGlb(const Scene& scene, const GraspFile& file, const std::vector<size_t>& chosen, ExportCounts* counts,
                      const SampleLayer* samples) {
  Builder b;
  const int object_material = b.AddMaterial("object", 0.90, 0.55, 0.15);
  const int clutter_material = b.AddMaterial("clutter", 0.62, 0.64, 0.68);
  const int hand_material = b.AddMaterial("hand", 0.25, 0.45, 0.85);
  const int open_material = b.AddMaterial("hand_open", 0.25, 0.45, 0.85, 0.3);
  const int contact_material = b.AddMaterial("contact", 0.85, 0.1, 0.1);

  // glTF is Y-up: the world's z turns to y.
  Eigen::Isometry3d X_GW = Eigen::Isometry3d::Identity();
  X_GW.linear() = Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  Value::Object world_extras{{"frame", Text("world, z up, metres")},
                             {"object_centroid", Vec(file.object.centroid_W)},
                             {"object_radius", Num(file.object.max_radius)},
                             {"scene", Text(scene.path.string())},
                             {"hand", Text(file.hand)},
                             {"method", Text(file.method)}};
  const int world = b.AddNode("world", -1, -1, X_GW);

  const SceneBody& object = scene.object;
  b.AddNode(object.name, world, b.AddTriangleMesh(object.name, object.geometry->surface, object_material), object.X_WB,
            Value(Value::Object{{"role", Text("object")}}));
  const int clutter = b.AddNode("clutter", world);
  for (const SceneBody& o : scene.obstacles)
    b.AddNode(o.name, clutter, b.AddTriangleMesh(o.name, o.geometry->surface, clutter_material), o.X_WB,
              Value(Value::Object{{"role", Text("clutter")}}));

  int sample_count = 0;
  if (samples && !samples->points.empty()) {
    const size_t n = samples->points.size();
    if (samples->cone.size() != n || samples->cylinder.size() != n || samples->unsafe.size() != n)
      throw std::invalid_argument("ExportGlb: the sample layer's maps are not index-aligned with its points");
    const int sample_material = b.AddMaterial("samples", 1.0, 1.0, 1.0);
    const Eigen::Vector3f red(0.85f, 0.10f, 0.10f), yellow(0.95f, 0.85f, 0.15f), green(0.10f, 0.60f, 0.25f);
    const Eigen::Vector3f dark(0.20f, 0.10f, 0.45f);
    std::vector<Eigen::Vector3f> safety(n), cylinder(n);
    int unsafe = 0;
    for (size_t k = 0; k < n; ++k) {
      unsafe += samples->unsafe[k] != 0;
      safety[k] = samples->unsafe[k] ? red
                                     : Blend(yellow, green, (samples->cone[k] - samples->beta) /
                                                                std::max(1e-9, samples->cone_cap - samples->beta));
      cylinder[k] = Blend(dark, yellow, samples->cylinder[k] / std::max(1e-9, samples->cylinder_cap));
    }
    const int group = b.AddNode("samples", world, -1, Eigen::Isometry3d::Identity(),
                                Value(Value::Object{{"count", Value(static_cast<int>(n))}}));
    b.AddNode("samples/concm", group, b.AddPoints("samples/concm", samples->points, safety, sample_material),
              Eigen::Isometry3d::Identity(),
              Value(Value::Object{{"map", Text("ConCM")}, {"beta", Num(samples->beta)}, {"cap", Num(samples->cone_cap)},
                                  {"unsafe", Value(unsafe)}}));
    b.AddNode("samples/cylcm", group, b.AddPoints("samples/cylcm", samples->points, cylinder, sample_material),
              Eigen::Isometry3d::Identity(),
              Value(Value::Object{{"map", Text("CylCM")}, {"cap", Num(samples->cylinder_cap)}}));
    sample_count = static_cast<int>(n);
  }

  const KinematicModel& model = scene.hand->model();
  std::vector<int> link_mesh(model.links().size(), -1), open_mesh(model.links().size(), -1);
  for (size_t l = 0; l < model.links().size(); ++l) {
    const Mesh m = LinkMesh(model.links()[l]);
    if (m.empty()) continue;
    link_mesh[l] = b.AddTriangleMesh(model.links()[l].name, m, hand_material);
    open_mesh[l] = b.AddMaterialVariant(model.links()[l].name + " (open)", link_mesh[l], open_material);
  }
  Mesh sphere = Tessellate(Primitive::Sphere(kContactRadius), kContactRadius);
  const int contact_mesh = b.AddTriangleMesh("contact", sphere, contact_material);

  const int grasps = b.AddNode("grasps", world);
  int contacts = 0;
  for (size_t k : chosen) {
    const GraspFileEntry& g = file.grasps[k];
    const std::string id = "grasp-" + std::to_string(g.rank);
    const Eigen::Isometry3d X_WH = g.X_WH.Isometry();
    Value::Object extras{{"rank", Value(g.rank)},
                         {"validated", Value(g.validated)},
                         {"valid", Value(g.valid)},
                         {"reason", Text(g.reason)},
                         {"detail", Text(g.reason_detail)},
                         {"epsilon", Num(g.epsilon)},
                         {"contacts", Value(static_cast<int>(g.contacts.size()))},
                         {"preshape", Text(g.preshape)},
                         {"approach_position", Vec(X_WH.translation())},
                         {"approach_direction", Vec(X_WH.linear().col(2))},
                         {"has_open", Value(!g.path.empty())}};
    for (const auto& [key, value] : {std::pair<const char*, double>{"cost", g.cost}, {"F", g.F}, {"S", g.S}, {"X", g.X}})
      if (std::isfinite(value)) extras[key] = Num(value);
    if (!g.rule.empty()) extras["rule"] = Text(g.rule);
    const int grasp = b.AddNode(id, grasps, -1, Eigen::Isometry3d::Identity(), Value(extras));

    const Eigen::Isometry3d X_WR = g.X_WR.Isometry();
    auto pose_hand = [&](const Eigen::VectorXd& q, const std::string& group, const std::string& prefix, const std::vector<int>& meshes) {
      const int parent = b.AddNode(group, grasp);
      const std::vector<Eigen::Isometry3d> X_RL = model.LinkPoses(q);
      for (size_t l = 0; l < model.links().size(); ++l)
        if (meshes[l] >= 0) b.AddNode(prefix + model.links()[l].name, parent, meshes[l], X_WR * X_RL[l]);
    };
    pose_hand(ConfigurationOf(model, g.joints), id + "/closed", id + "/", link_mesh);
    if (!g.path.empty()) pose_hand(ConfigurationOf(model, g.joints, &g.path.front()), id + "/open", id + "/open/", open_mesh);

    const int contact_group = b.AddNode(id + "/contacts", grasp);
    std::vector<Eigen::Vector3d> ends;
    for (size_t c = 0; c < g.contacts.size(); ++c) {
      Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
      X.translation() = g.contacts[c].p_W;
      b.AddNode(id + "/contact-" + std::to_string(c + 1), contact_group, contact_mesh, X,
                Value(Value::Object{{"link", Text(g.contacts[c].link)}, {"normal", Vec(g.contacts[c].n_W)}}));
      ends.push_back(g.contacts[c].p_W);
      ends.push_back(g.contacts[c].p_W + kNormalLength * g.contacts[c].n_W);
    }
    if (!ends.empty()) b.AddNode(id + "/normals", contact_group, b.AddLines(id + "/normals", ends, contact_material));
    contacts += static_cast<int>(g.contacts.size());
  }

  ExportCounts c;
  c.nodes = b.nodes();
  c.meshes = b.meshes();
  c.triangles = b.triangles();
  c.grasps = static_cast<int>(chosen.size());
  c.contacts = contacts;
  c.samples = sample_count;
  world_extras["counts"] = Value(Value::Object{{"nodes", Value(c.nodes)},
                                               {"meshes", Value(c.meshes)},
                                               {"triangles", Value(c.triangles)},
                                               {"grasps", Value(c.grasps)},
                                               {"contacts", Value(c.contacts)},
                                               {"samples", Value(c.samples)}});
  b.node(world).extras = Value(world_extras);
  if (counts) *counts = c;
  return b.Glb();
}

std::string MotionPlannerYaml(const Scene& scene, const GraspFile& file, const std::vector<size_t>& chosen, double standoff,
                              int* clear_approaches) {
  const KinematicModel& model = scene.hand->model();
  const Eigen::Isometry3d X_WF = scene.X_W_base.value_or(Eigen::Isometry3d::Identity());
  const Eigen::Isometry3d X_FW = X_WF.inverse();
  const std::unique_ptr<World> world = MakeWorld(scene);
  const double tolerance = scene.params.validation.penetration_tolerance;
  auto num = [](double x) { return std::isfinite(x) ? FormatDouble(x) : std::string(".nan"); };
  auto vec = [&](const Eigen::Vector3d& v) { return "[" + num(v.x()) + ", " + num(v.y()) + ", " + num(v.z()) + "]"; };
  auto pose = [&](const Eigen::Isometry3d& X) {
    const FilePose p = FilePose::Of(X);
    const Eigen::Quaterniond& q = p.orientation;
    return "{position: " + vec(p.position) + ", orientation: [" + num(q.w()) + ", " + num(q.x()) + ", " + num(q.y()) + ", " +
           num(q.z()) + "]}";
  };
  auto joints = [&](const std::vector<std::string>& names, const Eigen::VectorXd& q) {
    std::string text = "{";
    for (size_t d = 0; d < names.size(); ++d) text += (d ? ", " : "") + names[d] + ": " + num(q[d]);
    return text + "}";
  };
  auto body_name = [&](int body) {
    if (body < 0) return std::string("none");
    if (body == world->object_index()) return scene.object.name;
    const int obstacle = body - (body > world->object_index() ? 1 : 0);
    return obstacle >= 0 && obstacle < static_cast<int>(scene.obstacles.size()) ? scene.obstacles[obstacle].name : "body " + std::to_string(body);
  };
  const std::vector<std::string> names = model.DofNames();
  std::ostringstream out;
  out << "# Grasps for a motion planner, written by graspsynth export --planner-yaml.\n"
      << "# Units: metres, radians; orientations are quaternions [w, x, y, z].\n"
      << "# frame: the frame every pose and direction is given in (robot_base: the scene's robot_base pose,\n"
      << "#   given below in the world; world: the scene's world frame).\n"
      << "# Per grasp: grasp_pose is the URDF root link (" << model.links()[model.root_link()].name << ") where the fingers close;\n"
      << "#   pregrasp_pose the same orientation, standoff metres back against approach_direction (the\n"
      << "#   hand's approach axis, out of the palm); pregrasp_joints the configuration the grasping\n"
      << "#   controller starts from (open), grasp_joints where it stopped. approach.clear: the straight\n"
      << "#   motion from pregrasp_pose to grasp_pose with the open hand touches no obstacle and sinks no\n"
      << "#   deeper than " << FormatDouble(1000 * tolerance) << " mm into the object, checked every millimetre; else blocked_at (m from\n"
      << "#   the pre-grasp pose) and the first (link, body) pair. valid / reason / epsilon: the validator's.\n";
  out << "frame: " << (scene.X_W_base ? "robot_base" : "world") << "\n";
  out << "robot_base_in_world: " << pose(X_WF) << "\n";
  out << "scene: " << file.scene << "\n";
  out << "hand: " << file.hand << "\n";
  out << "urdf: " << file.urdf << "\n";
  out << "standoff: " << num(standoff) << "\n";
  out << "grasps:\n";
  if (clear_approaches) *clear_approaches = 0;
  for (size_t k : chosen) {
    const GraspFileEntry& g = file.grasps[k];
    const Eigen::Isometry3d X_WR = g.X_WR.Isometry();
    const Eigen::Vector3d approach = g.X_WH.Isometry().linear().col(2).normalized();
    Eigen::Isometry3d X_pre = X_WR;
    X_pre.translation() -= standoff * approach;
    const Eigen::VectorXd q_open = ConfigurationOf(model, g.joints, g.path.empty() ? nullptr : &g.path.front());
    const Eigen::VectorXd q_closed = ConfigurationOf(model, g.joints);
    const ApproachCheck check = CheckStraightApproach(*scene.hand, *world, X_pre, X_WR, q_open, 0.001, tolerance);
    if (clear_approaches) *clear_approaches += check.clear;
    out << "  - rank: " << g.rank << "\n"
        << "    valid: " << (g.valid ? "true" : "false") << "\n"
        << "    reason: " << g.reason << "\n"
        << "    epsilon: " << num(g.epsilon) << "\n"
        << "    preshape: " << g.preshape << "\n"
        << "    grasp_pose: " << pose(X_FW * X_WR) << "\n"
        << "    pregrasp_pose: " << pose(X_FW * X_pre) << "\n"
        << "    approach_direction: " << vec(X_FW.linear() * approach) << "\n"
        << "    pregrasp_joints: " << joints(names, q_open) << "\n"
        << "    grasp_joints: " << joints(names, q_closed) << "\n"
        << "    approach: {clear: " << (check.clear ? "true" : "false");
    if (!check.clear)
      out << ", blocked_at: " << num(check.blocked_at) << ", link: " << model.links()[check.link].name << ", body: " << body_name(check.body);
    out << "}\n";
  }
  return out.str();
}

std::string ViewerPage(const std::string& page_template, const std::vector<std::string>& scripts, const std::string& glb,
                       const ExportCounts& counts, const std::string& title) {
  std::string inlined;
  for (const std::string& s : scripts) {
    std::string text = s;
    ReplaceAll(&text, "</script", "<\\/script");
    inlined += "<script>\n" + text + "\n</script>\n";
  }
  std::string escaped_title;
  for (char ch : title) {
    if (ch == '<') escaped_title += "&lt;";
    else if (ch == '>') escaped_title += "&gt;";
    else if (ch == '&') escaped_title += "&amp;";
    else escaped_title += ch;
  }
  const std::string counts_json = "{\"nodes\": " + std::to_string(counts.nodes) + ", \"meshes\": " + std::to_string(counts.meshes) +
                                  ", \"triangles\": " + std::to_string(counts.triangles) + ", \"grasps\": " +
                                  std::to_string(counts.grasps) + ", \"contacts\": " + std::to_string(counts.contacts) +
                                  ", \"samples\": " + std::to_string(counts.samples) + "}";
  for (const char* key : {"@TITLE@", "@SCRIPTS@", "@MODEL@", "@COUNTS@"})
    if (page_template.find(key) == std::string::npos) throw std::runtime_error(std::string("the viewer template has no ") + key);
  // Placeholders are replaced in an order that keeps inserted text from being searched again.
  std::string page = page_template;
  ReplaceAll(&page, "@TITLE@", escaped_title);
  ReplaceAll(&page, "@COUNTS@", counts_json);
  const size_t model_at = page.find("@MODEL@");
  page.replace(model_at, 7, Base64(glb));
  const size_t scripts_at = page.find("@SCRIPTS@");
  page.replace(scripts_at, 9, inlined);
  return page;
}

}  // namespace graspsynth
