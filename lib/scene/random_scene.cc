#include "scene/random_scene.h"

#include <cmath>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "core/number.h"
#include "core/pose.h"
#include "geometry/convex_hull.h"
#include "geometry/mesh_io.h"
#include "hand/hand.h"
#include "world/world.h"

namespace graspsynth {
namespace {

const char* const kLibrary[] = {"t_shape", "mug_small", "mug_large", "dog_statue", "box_big_1",
                                "box_big_2", "pitcher", "ketchup"};
const char* const kObstacles[] = {"mug_small", "mug_small", "mug_large", "mug_large", "box_big_1",
                                  "box_big_2", "pitcher", "ketchup", "dog_statue"};

// The collision pieces of a library object as a shape.
std::unique_ptr<CollisionShape> LoadPieces(const std::filesystem::path& objects_dir, const std::string& name) {
  const std::filesystem::path path = objects_dir / (name + "_pieces.obj");
  Diagnostics diagnostics;
  auto parts = LoadMeshParts(path, 1.0, {{path.string(), 0, 0}, ""}, diagnostics);
  if (!parts) throw std::runtime_error(diagnostics.HasErrors() ? diagnostics.items().front().Format() : path.string());
  CollisionGeometry geometry;
  for (const Mesh& part : *parts) geometry.convex_meshes.emplace_back(Eigen::Isometry3d::Identity(), ConvexHull(part.vertices));
  return std::make_unique<CollisionShape>(geometry);
}

// x rounded to a multiple of 1/scale, as the double nearest to that decimal (so it prints short).
double Round(double x, double scale) {
  const double r = std::round(x * scale) / scale;
  return r == 0.0 ? 0.0 : r;
}

std::string Vec(const std::vector<double>& v) {
  std::string out = "[";
  for (size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + FormatDouble(v[i]);
  return out + "]";
}

}  // namespace

uint64_t DerivedSceneSeed(uint64_t base, const std::string& object, int index) {
  auto mix = [](uint64_t z) {
    z += 0x9e3779b97f4a7c15ull;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  };
  uint64_t h = mix(base);
  for (unsigned char c : object) h = mix(h ^ c);
  return mix(h ^ static_cast<uint64_t>(index)) % 1000000007ull;  // short enough to type in `scene --seed`
}

std::string LibraryObjectName(const std::string& object) {
  if (object == "A") return "t_shape";
  if (object == "B") return "mug_small";
  if (object == "C") return "mug_large";
  if (object == "D") return "dog_statue";
  for (const char* name : kLibrary)
    if (object == name) return name;
  return "";
}

std::string DefaultPreshapeFor(const std::string& name) {
  if (name == "t_shape") return "t_shape";
  if (name == "mug_small" || name == "mug_large") return "mug";
  if (name == "dog_statue") return "statue";
  if (name == "box_big_1" || name == "box_big_2") return "box";
  return "bottle";
}

std::string RandomSceneYaml(const RandomSceneOptions& options) {
  const bool own_mesh = !options.object_mesh.empty();
  const std::string object = own_mesh ? options.object_mesh.stem().string() : LibraryObjectName(options.object);
  if (own_mesh && options.preshape.empty()) {
    throw std::invalid_argument("an object mesh of one's own needs a preshape (the hand has no class default for it)");
  }
  if (object.empty()) {
    throw std::invalid_argument("unknown object '" + options.object +
                                "' (expected A, B, C, D or one of: t_shape, mug_small, mug_large, dog_statue, "
                                "box_big_1, box_big_2, pitcher, ketchup)");
  }
  // The preshape the scene will name must be one of the hand's: say so now, not at the scene's
  // first load.
  const std::string preshape = options.preshape.empty() ? DefaultPreshapeFor(object) : options.preshape;
  {
    Diagnostics diagnostics;
    const std::optional<Hand> hand = Hand::Load(options.hand, diagnostics);
    if (!hand) throw std::invalid_argument(diagnostics.FormatAll() + "the hand '" + options.hand.string() + "' could not be loaded");
    if (!hand->FindPreshape(preshape)) {
      throw std::invalid_argument("preshape '" + preshape + "' is not in '" + hand->sidecar().preshapes.string() +
                                  "' (it has: " + JoinNames(hand->PreshapeNames()) + ")");
    }
  }
  const std::filesystem::path objects_rel = options.objects_dir.lexically_proximate(options.scene_dir);
  const std::filesystem::path hand_rel = options.hand.lexically_proximate(options.scene_dir);

  // Place each obstacle in turn; a candidate pose is kept when its pieces stay clear of the
  // object and of every obstacle placed before it. Poses are rounded before the test, so the
  // file holds exactly what was tested.
  struct Placed {
    std::string name;     // in the scene
    std::string library;  // the library object
    std::shared_ptr<const CollisionShape> shape;
    Eigen::Isometry3d X_WB;
    std::vector<double> position, orientation;
  };
  std::vector<Placed> placed;
  std::map<std::string, std::shared_ptr<const CollisionShape>> shapes;
  auto shape_of = [&](const std::string& name) {
    auto& shape = shapes[name];
    if (!shape) shape = LoadPieces(options.objects_dir, name);
    return shape;
  };
  std::shared_ptr<const CollisionShape> object_shape;
  if (own_mesh) {
    // Obstacles are kept clear of the mesh's convex hull (an outer bound of it).
    Diagnostics diagnostics;
    const std::optional<Mesh> mesh = LoadMesh(options.object_mesh, 1.0, {{options.object_mesh.string(), 0, 0}, ""}, diagnostics);
    if (!mesh) {  // bad input, not a failed job
      throw std::invalid_argument(diagnostics.HasErrors() ? diagnostics.items().front().Format() : options.object_mesh.string());
    }
    Mesh hull = ConvexHull(mesh->vertices);
    if (hull.vertices.empty()) {
      throw std::invalid_argument(options.object_mesh.string() + ": the mesh is flat or degenerate (no convex hull to keep obstacles out of)");
    }
    CollisionGeometry geometry;
    geometry.convex_meshes.emplace_back(Eigen::Isometry3d::Identity(), std::move(hull));
    object_shape = std::make_shared<CollisionShape>(geometry);
  } else {
    object_shape = shape_of(object);
  }
  placed.push_back({object, object, object_shape, Eigen::Isometry3d::Identity(), {0, 0, 0}, {1, 0, 0, 0}});
  // Obstacles of a kind that occurs more than once are numbered (mug_small_1, mug_small_2).
  std::map<std::string, int> kind_count;
  for (const char* obstacle : kObstacles) ++kind_count[obstacle];

  World empty_world({});
  ContactQuery query(empty_world);
  Rng rng(options.seed);
  std::map<std::string, int> counts;
  for (const char* obstacle : kObstacles) {
    const std::string name = obstacle;
    const auto shape = shape_of(name);
    bool done = false;
    for (int attempt = 0; attempt < options.max_attempts && !done; ++attempt) {
      const double h = 0.5 * options.cube_size;
      std::vector<double> p{Round(rng.Uniform(-h, h), 1e5), Round(rng.Uniform(-h, h), 1e5), Round(rng.Uniform(-h, h), 1e5)};
      const Eigen::Quaterniond q0 = rng.UniformRotation();
      std::vector<double> q{Round(q0.w(), 1e9), Round(q0.x(), 1e9), Round(q0.y(), 1e9), Round(q0.z(), 1e9)};
      const Eigen::Isometry3d X = MakePose({p[0], p[1], p[2]}, Eigen::Quaterniond(q[0], q[1], q[2], q[3]));
      bool clear = true;
      for (const Placed& other : placed) {
        if (!query.PairContacts(*shape, X, *other.shape, other.X_WB, options.clearance).empty()) {
          clear = false;
          break;
        }
      }
      if (!clear) continue;
      const std::string label = kind_count[name] > 1 ? name + "_" + std::to_string(++counts[name]) : name;
      placed.push_back({label, name, shape, X, p, q});
      done = true;
    }
    if (!done) {
      throw std::runtime_error("could not place obstacle '" + name + "' in " + std::to_string(options.max_attempts) +
                               " attempts (seed " + std::to_string(options.seed) + ")");
    }
  }

  auto body_files = [&](std::ostringstream& out, const std::string& name, const std::string& indent) {
    out << indent << "mesh: " << (objects_rel / (name + ".obj")).generic_string() << "\n"
        << indent << "collision: " << (objects_rel / (name + "_pieces.obj")).generic_string() << "\n"
        << indent << "decomposition: " << (objects_rel / (name + "_primitives.yaml")).generic_string() << "\n";
  };
  std::ostringstream out;
  out << "# Random clutter scene (SPEC section 6): object '" << object << "' at the origin and nine obstacles at\n"
      << "# random poses with centres in a " << FormatDouble(options.cube_size)
      << " m cube, rejection-sampled until no two bodies are closer than " << FormatDouble(options.clearance) << " m.\n"
      << "# Made by: graspsynth scene "
      << (own_mesh ? "--object-mesh " + options.object_mesh.filename().string() + " --preshape " + options.preshape
                   : "--object " + options.object)
      << " --seed " << options.seed << "\n";
  out << "object:\n";
  if (own_mesh) {
    out << "  mesh: " << std::filesystem::absolute(options.object_mesh).lexically_normal().lexically_proximate(options.scene_dir).generic_string()
        << "\n";
  } else {
    body_files(out, object, "  ");
  }
  out << "  pose: {position: [0, 0, 0], orientation: [1, 0, 0, 0]}\n";
  out << "obstacles:\n";
  for (size_t i = 1; i < placed.size(); ++i) {
    const Placed& b = placed[i];
    out << "  - name: " << b.name << "\n";
    body_files(out, b.library, "    ");
    out << "    pose: {position: " << Vec(b.position) << ", orientation: " << Vec(b.orientation) << "}\n";
  }
  out << "hand: " << hand_rel.generic_string() << "\n";
  out << "preshape: " << preshape << "\n";
  return out.str();
}

}  // namespace graspsynth
