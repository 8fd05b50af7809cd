#include "scene/scene.h"

#include <map>
#include <sstream>

#include "core/number.h"
#include "core/pose.h"
#include "core/yaml_reader.h"
#include "geometry/convex_hull.h"
#include "geometry/mesh_io.h"

namespace graspsynth {
namespace {

// Body geometries loaded in this pass, shared by bodies that use the same files.
struct GeometryCache {
  std::map<std::string, std::shared_ptr<const BodyGeometry>> entries;
  std::filesystem::path meshes = DefaultMeshCache();  ///< loaded meshes kept across runs (mesh_io.h)
};

std::shared_ptr<const BodyGeometry> LoadMeshBody(const std::filesystem::path& mesh_path, double scale,
                                                 const std::filesystem::path& pieces_path, const YamlValue& mesh_value,
                                                 const std::optional<YamlValue>& pieces_value, GeometryCache& cache) {
  const std::string key = mesh_path.string() + "|" + FormatDouble(scale) + "|" + pieces_path.string();
  if (auto it = cache.entries.find(key); it != cache.entries.end()) return it->second;
  Diagnostics& diagnostics = mesh_value.diagnostics();
  auto geometry = std::make_shared<BodyGeometry>();
  geometry->name = mesh_path.stem().string();
  auto surface = LoadMesh(mesh_path, scale, {mesh_value.location(), mesh_value.key_path()}, diagnostics, cache.meshes);
  if (!surface) return nullptr;
  geometry->surface = std::move(*surface);
  if (pieces_value) {
    auto parts = LoadMeshParts(pieces_path, scale, {pieces_value->location(), pieces_value->key_path()}, diagnostics, cache.meshes);
    if (!parts) return nullptr;
    for (const Mesh& part : *parts) {
      Mesh hull = ConvexHull(part.vertices);
      if (hull.empty()) {
        pieces_value->Error("a piece of '" + pieces_path.string() + "' is flat (expected solid convex pieces)");
        return nullptr;
      }
      geometry->convex_pieces.push_back(std::move(hull));
    }
  } else {
    mesh_value.Warning("no convex pieces given ('collision' key): contacts use the triangle mesh '" +
                       mesh_path.string() + "' (correct, about 50-100x slower)");
  }
  cache.entries[key] = geometry;
  return geometry;
}

std::optional<SceneBody> ReadBody(YamlMap& map, const std::string& default_name, bool name_required, GeometryCache& cache) {
  SceneBody body;
  body.name = default_name;
  bool ok = name_required ? map.Required("name", &body.name) : map.Optional("name", &body.name);
  ok = map.Optional("scale", &body.scale, Range::Positive()) && ok;
  if (auto pose = map.Get("pose", true)) ok = pose->AsPose(&body.X_WB) && ok;
  else ok = false;

  auto mesh_value = map.Get("mesh");
  auto primitive_value = map.Get("primitive");
  auto collision_value = map.Get("collision");
  auto decomposition_value = map.Get("decomposition");
  if (mesh_value.has_value() == primitive_value.has_value()) {
    map.value().Error(std::string(mesh_value ? "both 'mesh' and 'primitive' are given" : "neither 'mesh' nor 'primitive' is given") +
                      " (expected exactly one of them)");
    ok = false;
  }
  if (mesh_value && ok) {
    ok = mesh_value->AsExistingPath(&body.mesh);
    if (collision_value) ok = collision_value->AsExistingPath(&body.collision) && ok;
    if (ok) {
      body.geometry = LoadMeshBody(body.mesh, body.scale, body.collision, *mesh_value, collision_value, cache);
      ok = body.geometry != nullptr;
    }
  } else if (primitive_value && ok) {
    if (collision_value) collision_value->Error("a primitive body is its own collision shape (remove 'collision')");
    auto pmap = primitive_value->AsMap();
    std::optional<Primitive> primitive = pmap ? ReadPrimitive(*pmap) : std::nullopt;
    if (pmap) pmap->Finish();
    if (primitive) {
      primitive->size *= body.scale;
      primitive->radius *= body.scale;
      primitive->length *= body.scale;
      auto geometry = std::make_shared<BodyGeometry>();
      geometry->name = primitive->TypeName();
      geometry->primitive = *primitive;
      geometry->surface = Tessellate(*primitive);
      body.geometry = geometry;
      body.decomposition = {{*primitive, Eigen::Isometry3d::Identity()}};
    } else {
      ok = false;
    }
  }
  if (decomposition_value) {
    std::filesystem::path path;
    if (decomposition_value->AsExistingPath(&path)) {
      body.decomposition = LoadDecomposition(path, body.scale, decomposition_value->diagnostics());
    } else {
      ok = false;
    }
  }
  if (!ok) return std::nullopt;
  return body;
}

}  // namespace

std::optional<Primitive> ReadPrimitive(YamlMap& map) {
  std::string type;
  if (auto v = map.Get("type", true); !v || !v->AsEnum(&type, {"box", "cylinder", "sphere", "capsule", "cone"})) {
    return std::nullopt;
  }
  Primitive p;
  p.type = *PrimitiveTypeFromName(type);
  bool ok = true;
  const Range positive = Range::Positive();
  switch (p.type) {
    case PrimitiveType::kBox:
      if (auto v = map.Get("size", true)) {
        ok = v->As(&p.size, positive);
      } else {
        ok = false;
      }
      break;
    case PrimitiveType::kSphere: ok = map.Required("radius", &p.radius, positive); break;
    case PrimitiveType::kCylinder:
    case PrimitiveType::kCapsule:
    case PrimitiveType::kCone:
      ok = map.Required("radius", &p.radius, positive);
      ok = map.Required("length", &p.length, positive) && ok;
      break;
  }
  if (!ok) return std::nullopt;
  return p;
}

std::vector<PosedPrimitive> LoadDecomposition(const std::filesystem::path& path, double scale, Diagnostics& diagnostics) {
  std::vector<PosedPrimitive> out;
  auto file = YamlFile::Load(path, diagnostics);
  if (!file) return out;
  auto root = file->Root();
  if (!root) return out;
  if (auto list = root->GetSeq("primitives", true)) {
    for (size_t i = 0; i < list->size(); ++i) {
      auto entry = (*list)[i].AsMap();
      if (!entry) continue;
      Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
      auto pose = entry->Get("pose", true);
      const bool pose_ok = pose && pose->AsPose(&X);
      auto primitive = ReadPrimitive(*entry);
      entry->Finish();
      if (!primitive || !pose_ok) continue;
      primitive->size *= scale;
      primitive->radius *= scale;
      primitive->length *= scale;
      X.translation() *= scale;
      out.push_back({*primitive, X});
    }
  }
  root->Finish();
  return out;
}

std::optional<Scene> LoadScene(const std::filesystem::path& path, const Params& base, Diagnostics& diagnostics) {
  const int errors_before = diagnostics.error_count();
  auto file = YamlFile::Load(path, diagnostics);
  if (!file) return std::nullopt;
  auto root = file->Root();
  if (!root) return std::nullopt;

  Scene scene;
  scene.path = path;
  scene.params = base;
  GeometryCache cache;
  bool ok = true;
  if (auto object = root->GetMap("object", true)) {
    auto body = ReadBody(*object, "object", false, cache);
    object->Finish();
    if (body) scene.object = std::move(*body);
    else ok = false;
  } else {
    ok = false;
  }
  if (auto obstacles = root->GetSeq("obstacles")) {
    for (size_t i = 0; i < obstacles->size(); ++i) {
      auto entry = (*obstacles)[i].AsMap();
      if (!entry) continue;
      auto body = ReadBody(*entry, "", true, cache);
      entry->Finish();
      if (body) scene.obstacles.push_back(std::move(*body));
    }
  }
  if (auto plane = root->GetMap("support_plane")) {
    // The support plane becomes a thin wide box whose top face is the plane.
    Eigen::Vector3d point = Eigen::Vector3d::Zero(), normal = Eigen::Vector3d::UnitZ();
    plane->Required("point", &point);
    if (auto n = plane->Get("normal", true); n && n->As(&normal)) {
      if (normal.norm() < 1e-9) n->Error("expected a non-zero normal");
    }
    plane->Finish();
    if (normal.norm() >= 1e-9) {
      normal.normalize();
      SceneBody body;
      body.name = "support_plane";
      auto geometry = std::make_shared<BodyGeometry>();
      geometry->name = "support_plane";
      geometry->primitive = Primitive::Box({2.0, 2.0, 0.02});
      geometry->surface = Tessellate(*geometry->primitive);
      body.geometry = geometry;
      body.X_WB.linear() = RotationZTo(normal);
      body.X_WB.translation() = point - 0.01 * normal;
      scene.obstacles.push_back(std::move(body));
    }
  }
  if (auto params = root->GetMap("params")) {
    ReadParams(*params, &scene.params);
    params->Finish();
  }

  if (auto base = root->Get("robot_base")) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    if (base->AsPose(&X)) scene.X_W_base = X;
  }

  std::optional<YamlValue> preshape_value = root->Get("preshape", true);
  if (preshape_value) preshape_value->As(&scene.preshape);
  if (auto hand_value = root->Get("hand", true)) {
    std::filesystem::path hand_path;
    if (hand_value->AsExistingPath(&hand_path)) {
      scene.hand = Hand::Load(hand_path, diagnostics);
      if (!scene.hand) hand_value->Error("the hand '" + hand_path.string() + "' could not be loaded (see above)");
    }
  }
  root->Finish();

  // The preshape must exist and be admissible.
  if (scene.hand && preshape_value && !scene.preshape.empty()) {
    const Preshape* preshape = scene.hand->FindPreshape(scene.preshape);
    if (!preshape) {
      preshape_value->Error("preshape '" + scene.preshape + "' is not in '" + scene.hand->sidecar().preshapes.string() +
                            "' (it has: " + JoinNames(scene.hand->PreshapeNames()) + ")");
    } else {
      const Admissibility a = CheckAdmissible(*scene.hand, *preshape, scene.params);
      if (!a.admissible) preshape_value->Error("preshape '" + scene.preshape + "' is not admissible: " + a.explanation);
    }
  }
  if (!ok || diagnostics.error_count() != errors_before) return std::nullopt;
  return scene;
}

std::unique_ptr<World> MakeWorld(const Scene& scene, const WorldParams& params) {
  std::vector<WorldBody> bodies;
  bodies.push_back({scene.object.geometry, scene.object.X_WB, true});
  for (const SceneBody& b : scene.obstacles) bodies.push_back({b.geometry, b.X_WB, false});
  return std::make_unique<World>(std::move(bodies), params);
}

ObjectSamples SampleSceneObject(const Scene& scene) {
  const BodyGeometry& g = *scene.object.geometry;
  Rng rng(scene.params.sampling.sampling_seed);
  SurfaceProjector project;
  if (g.primitive) {
    const Primitive shape = *g.primitive;
    project = [shape](DirectedPoint* dp) { shape.ProjectToSurface(dp->p, &dp->p, &dp->n); };
  }
  ObjectSamples samples = SampleObject(g.surface, scene.params.sampling.object_spacing, rng, project);
  const Eigen::Isometry3d& X = scene.object.X_WB;
  for (DirectedPoints* set : {&samples.surface, &samples.hull, &samples.combined}) {
    for (DirectedPoint& dp : *set) dp = {X * dp.p, X.linear() * dp.n};
  }
  return samples;
}

std::string SceneDigest(const Scene& scene) {
  ContentHash hash;
  auto add = [&](const SceneBody& body) {
    hash.Text(body.name);
    hash.Bytes(body.X_WB.matrix().data(), 16 * sizeof(double));
    HashMesh(hash, body.geometry->surface);
  };
  add(scene.object);
  for (const SceneBody& obstacle : scene.obstacles) add(obstacle);
  return hash.Hex();
}

std::string SceneSummary(const Scene& scene) {
  std::ostringstream out;
  auto describe = [&](const SceneBody& b) {
    const BodyGeometry& g = *b.geometry;
    const Eigen::Vector3d p = b.X_WB.translation();
    out << "  " << b.name << ": ";
    if (g.primitive) {
      out << g.primitive->TypeName() << " primitive";
    } else {
      out << b.mesh.filename().string() << " (" << g.surface.triangles.size() << " triangles, "
          << g.convex_pieces.size() << " convex pieces)";
    }
    char buffer[96];
    std::snprintf(buffer, sizeof(buffer), " at (%.3f, %.3f, %.3f)", p.x(), p.y(), p.z());
    out << buffer;
    if (!b.decomposition.empty()) out << ", " << b.decomposition.size() << " primitives in its decomposition";
    out << "\n";
  };
  out << "scene " << scene.path.string() << "\n";
  out << "object:\n";
  describe(scene.object);
  const ObjectSamples samples = SampleSceneObject(scene);
  out << "  object samples O_dp: " << samples.combined.size() << " (" << samples.surface.size() << " on the surface, "
      << samples.hull.size() << " on the convex hull) at " << FormatDouble(scene.params.sampling.object_spacing) << " m\n";
  out << "obstacles (" << scene.obstacles.size() << "):\n";
  for (const SceneBody& b : scene.obstacles) describe(b);
  if (scene.hand) {
    const Hand& hand = *scene.hand;
    const HandSidecar& sc = hand.sidecar();
    out << "hand " << hand.name() << ": " << hand.model().links().size() << " links, " << hand.model().num_dofs()
        << " joints (" << hand.ActuatedJoints().size() << " actuated), fixed-part cylinder r=" << FormatDouble(sc.cylinder.radius)
        << " m, length " << FormatDouble(sc.cylinder.length) << " m, l_max " << FormatDouble(sc.l_max) << " m\n";
    if (const Preshape* preshape = hand.FindPreshape(scene.preshape)) {
      const HandSamples samples = SampleHandSurface(hand, hand.Configuration(*preshape), scene.params.sampling);
      int distal = 0;
      for (bool d : samples.distal) distal += d;
      out << "preshape " << scene.preshape << ": admissible; " << samples.points.size() << " hand contact samples ("
          << distal << " on fingertips) at " << FormatDouble(scene.params.sampling.hand_spacing) << " m\n";
    }
  }
  return out.str();
}

}  // namespace graspsynth
