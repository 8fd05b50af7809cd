#include "methods/grasp_table.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "core/files.h"
#include "core/number.h"
#include "core/parallel.h"
#include "core/pose.h"

namespace graspsynth {
namespace {

using internal::Fraction;
using internal::HandFrame;
using internal::StartDistance;
using internal::SubsampleInOrder;

// Part of the cache key: bump it when a change to validation changes which grasps a build keeps,
// so that tables cached by an older build are rebuilt, not reused.
constexpr char kTableBuildRevision[] = "build 2: hulls of nearly coplanar wrenches retried joggled";

// The object in its own frame: its centroid (area-weighted over the surface) and max radius.
void ObjectFrameStats(const Mesh& mesh, Eigen::Vector3d* centroid, double* radius) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double area = 0;
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Eigen::Vector3i& tri = mesh.triangles[t];
    const double a = mesh.TriangleArea(t);
    sum += a * (mesh.vertices[tri[0]] + mesh.vertices[tri[1]] + mesh.vertices[tri[2]]) / 3.0;
    area += a;
  }
  *centroid = area > 0 ? Eigen::Vector3d(sum / area) : Eigen::Vector3d::Zero();
  *radius = 0;
  for (const Eigen::Vector3d& v : mesh.vertices) *radius = std::max(*radius, (v - *centroid).norm());
}

}  // namespace

std::string GraspTableKey(const Scene& scene, const Params& params, const std::string& only_preshape) {
  ContentHash f;
  f.Text(GraspTableFileVersion());
  f.Text(kTableBuildRevision);
  const BodyGeometry& g = *scene.object.geometry;
  HashMesh(f, g.surface);
  for (const graspsynth::Mesh& piece : g.convex_pieces) HashMesh(f, piece);
  if (g.primitive) f.Text(g.primitive->TypeName() + FormatDouble(g.primitive->radius) + FormatDouble(g.primitive->length) +
                          FormatDouble(g.primitive->size.x()) + FormatDouble(g.primitive->size.y()) + FormatDouble(g.primitive->size.z()));
  const Hand& hand = *scene.hand;
  f.File(hand.sidecar_path().string());
  f.File(hand.sidecar().urdf.string());
  f.File(hand.sidecar().preshapes.string());
  if (!only_preshape.empty()) f.Text("only preshape " + only_preshape);
  for (const auto& [key, value] : FlattenParams(params)) {
    if (key.rfind("force_closure.", 0) == 0 || key.rfind("validation.", 0) == 0 || key.rfind("baselines.table_", 0) == 0) {
      f.Text(key + "=" + value);
    }
  }
  return f.Hex();
}

GraspTable BuildGraspTable(const Scene& scene, const Params& params, int threads, const std::string& only_preshape,
                           const Progress& progress) {
  const Hand& hand = *scene.hand;
  if (!only_preshape.empty() && !hand.FindPreshape(only_preshape)) {
    throw std::invalid_argument("BuildGraspTable: the hand has no preshape '" + only_preshape + "'");
  }
  const BaselineParams& bp = params.baselines;
  const World world({{scene.object.geometry, Eigen::Isometry3d::Identity(), true}});
  Eigen::Vector3d centroid;
  double radius = 0;
  ObjectFrameStats(scene.object.geometry->surface, &centroid, &radius);
  const Validator validator(hand, world, params, centroid, radius);
  const double start = StartDistance(hand, radius);

  // One unit of work per (direction, roll, preshape): an approach, then each standoff closed.
  struct Unit {
    Eigen::Isometry3d X_start;
    const Preshape* preshape;
    std::string rule;
  };
  std::vector<Unit> units;
  // Approach rays on a grid over each face of the object's bounding box, pointing inward (as
  // OpenRAVE's box approach rays, which Berenson et al. 2007 used); a ray that meets the object
  // aims the hand at where it does.
  Eigen::AlignedBox3d box = scene.object.geometry->surface.Bounds();
  const Eigen::Vector3d extent = box.sizes();
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign : {1, -1}) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      const int nu = std::max(1, static_cast<int>(std::lround(extent[u] / bp.table_ray_spacing)));
      const int nv = std::max(1, static_cast<int>(std::lround(extent[v] / bp.table_ray_spacing)));
      Eigen::Vector3d inward = Eigen::Vector3d::Zero();
      inward[axis] = -sign;
      for (int i = 0; i < nu; ++i) {
        for (int j = 0; j < nv; ++j) {
          Eigen::Vector3d origin;
          origin[axis] = sign > 0 ? box.max()[axis] + 0.01 : box.min()[axis] - 0.01;
          origin[u] = box.min()[u] + extent[u] * (i + 0.5) / nu;
          origin[v] = box.min()[v] + extent[v] * (j + 0.5) / nv;
          const RayHit hit = world.CastRay(origin, inward, extent[axis] + 0.02, BodyFilter::kObject);
          if (!hit.hit) continue;
          const Eigen::Vector3d reference = Eigen::Vector3d::Unit(u);
          for (int k = 0; k < bp.table_rolls; ++k) {
            const Eigen::Vector3d spread = Eigen::AngleAxisd(2 * M_PI * k / bp.table_rolls, inward) * reference;
            for (const Preshape& preshape : hand.preshapes()) {
              if (!only_preshape.empty() && preshape.name != only_preshape) continue;
              units.push_back({HandFrame(hit.p_W - start * inward, inward, spread), &preshape,
                               std::string("face ") + (sign > 0 ? "+" : "-") + "xyz"[axis] + " ray " + Fraction(i, nu) +
                                   "," + Fraction(j, nv) + " roll " + Fraction(k, bp.table_rolls) + " preshape " +
                                   preshape.name});
            }
          }
        }
      }
    }
  }
  std::vector<std::vector<BaselineGrasp>> found(units.size());
  const int n = static_cast<int>(units.size());
  const int workers = std::max(1, std::min(threads, n));
  std::atomic<long> done{0};
  RunWorkers(workers, [&](int w) {
    ContactQuery query(world);
    for (int u = w; u < n; u += workers) {
      if (progress) progress("building the grasp table", ++done, n);
      const Eigen::VectorXd q = hand.Configuration(*units[u].preshape);
      const std::optional<double> travel = validator.ApproachDistance(units[u].X_start, q, start + 2 * radius, query);
      if (!travel) continue;
      const Eigen::Vector3d forward = units[u].X_start.linear().col(2);
      for (int s = 0; s < bp.table_standoffs; ++s) {
        const double standoff = s * bp.table_standoff_step;
        Eigen::Isometry3d X_WH = units[u].X_start;
        X_WH.translation() += (*travel - standoff) * forward;
        const Validation v = validator.Validate(X_WH, q, /*refine=*/false, query);
        if (!v.valid) continue;
        BaselineGrasp g;
        SetPose(&g, X_WH);  // the object sits at the identity here
        g.preshape = units[u].preshape->name;
        g.rule = units[u].rule + " standoff " + FormatDouble(standoff);
        g.epsilon = v.epsilon;
        g.contacts = v.contacts;
        found[u].push_back(std::move(g));
      }
    }
  });
  GraspTable table;
  table.key = GraspTableKey(scene, params, only_preshape);
  table.tried = n * bp.table_standoffs;
  std::vector<BaselineGrasp> all;
  for (auto& list : found)
    for (BaselineGrasp& g : list) all.push_back(std::move(g));
  // The paper's table holds "roughly 600" grasps from sampled preshapes and poses: a seeded uniform
  // subsample of every one found, kept in the order found (deterministic for a given build).
  if (bp.table_size > 0 && static_cast<int>(all.size()) > bp.table_size) {
    for (size_t i : SubsampleInOrder(all.size(), bp.table_size, Rng(params.sampling.sampling_seed).Child(0x7ab1e))) {
      table.grasps.push_back(std::move(all[i]));
    }
  } else {
    table.grasps = std::move(all);
  }
  return table;
}

std::filesystem::path DefaultTableCache() { return CacheDir(); }

GraspTableFile ToTableFile(const GraspTable& table, const Hand& hand) {
  GraspTableFile file;
  file.key = table.key;
  file.tried = table.tried;
  for (const BaselineGrasp& g : table.grasps) {
    GraspTableFileEntry e;
    e.p_OH = g.X_OH.translation();
    e.q_OH = g.q_OH;
    e.preshape = g.preshape;
    e.epsilon = g.epsilon;
    for (const GraspContact& c : g.contacts) e.contacts.push_back({c.position, c.normal, hand.model().links()[c.link].name});
    e.rule = g.rule;
    file.grasps.push_back(std::move(e));
  }
  return file;
}

std::optional<GraspTable> FromTableFile(const GraspTableFile& file, const Hand& hand) {
  GraspTable table;
  table.key = file.key;
  table.tried = file.tried;
  for (const GraspTableFileEntry& e : file.grasps) {
    if (!hand.FindPreshape(e.preshape)) return std::nullopt;
    BaselineGrasp g;
    g.q_OH = e.q_OH;
    g.X_OH = MakePose(e.p_OH, e.q_OH);
    g.preshape = e.preshape;
    g.epsilon = e.epsilon;
    for (const GraspTableFileEntry::Contact& c : e.contacts) {
      GraspContact contact;
      contact.position = c.p_O;
      contact.normal = c.n_O;
      contact.link = hand.model().LinkIndex(c.link);
      if (contact.link < 0) return std::nullopt;
      g.contacts.push_back(contact);
    }
    g.rule = e.rule;
    table.grasps.push_back(std::move(g));
  }
  return table;
}

GraspTable CachedGraspTable(const Scene& scene, const Params& params, const std::filesystem::path& cache_dir, int threads,
                            bool* rebuilt, const std::string& only_preshape, const Progress& progress) {
  const std::string key = GraspTableKey(scene, params, only_preshape);
  const std::string object = scene.object.mesh.empty() ? scene.object.geometry->name : scene.object.mesh.stem().string();
  const std::filesystem::path file = cache_dir / (object + "-" + scene.hand->name() + "-" + key + ".table");
  if (std::filesystem::exists(file)) {
    // A file that does not read as this version's table of this hand is stale: rebuilt below.
    const std::optional<GraspTableFile> read = ReadGraspTableFile(ReadFile(file));
    const std::optional<GraspTable> table = read ? FromTableFile(*read, *scene.hand) : std::nullopt;
    if (table && table->key == key) {
      if (rebuilt) *rebuilt = false;
      return *table;
    }
  }
  GraspTable table = BuildGraspTable(scene, params, threads, only_preshape, progress);
  std::filesystem::create_directories(cache_dir);
  WriteFileAtomically(file, WriteGraspTableFile(ToTableFile(table, *scene.hand)));
  if (rebuilt) *rebuilt = true;
  return table;
}

std::vector<std::pair<int, double>> RankTable(const GraspTable& table, const World& world, const Eigen::Isometry3d& X_WO,
                                              const DirectedPoints& samples, const std::vector<double>& cylinder) {
  std::vector<std::pair<int, double>> ranked;
  for (size_t i = 0; i < table.grasps.size(); ++i) {
    const Eigen::Isometry3d X_WH = X_WO * table.grasps[i].X_OH;
    const RayHit hit = world.CastRay(X_WH.translation(), X_WH.linear().col(2), 10.0, BodyFilter::kObject);
    double score = 0;
    if (hit.hit) {
      const int best = NearestSample(samples, hit.p_W);
      if (best >= 0) score = cylinder[best];
    }
    ranked.emplace_back(static_cast<int>(i), score);
  }
  std::stable_sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  return ranked;
}

namespace {

class GraspTableMethod final : public GraspMethod {
 public:
  /// own_preshape: the like-for-like table, restricted to the scene's preshape (the one the GA uses).
  explicit GraspTableMethod(bool own_preshape) : own_preshape_(own_preshape) {}
  std::string name() const override { return own_preshape_ ? "table_own" : "table"; }
  std::string description() const override {
    return own_preshape_ ? "grasp tables of the scene's preshape only (the GA's): like for like, not the paper's"
                         : "grasp tables: built once per object and hand, cached, the best by CylCM replayed";
  }
  Proposal Propose(const Scene& scene, const SceneModels& models, const RunOptions& options, Rng&) const override {
    const auto start = std::chrono::steady_clock::now();
    bool rebuilt = false;
    const GraspTable table = CachedGraspTable(scene, scene.params, options.table_cache.empty() ? DefaultTableCache() : options.table_cache,
                                              options.threads, &rebuilt, own_preshape_ ? scene.preshape : "", options.progress);
    const double build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const auto ranked = RankTable(table, *models.world, scene.object.X_WB, models.samples.combined, models.maps.cylinder);
    const int to_validate = options.validate > 0 ? options.validate : scene.params.baselines.table_replay;
    std::vector<BaselineGrasp> placed;
    std::vector<double> scores;
    for (const auto& [index, score] : ranked) {
      if (static_cast<int>(placed.size()) >= to_validate) break;
      placed.push_back(table.grasps[index]);
      scores.push_back(score);
    }
    Proposal p = internal::PlacedProposal(scene, placed, scores, /*with_scores=*/true);
    p.to_validate = to_validate;
    char line[256];
    std::snprintf(line, sizeof(line), "grasp table %s: %zu force-closure grasps of %d tried (%s, %.2f s)", table.key.c_str(),
                  table.grasps.size(), table.tried, rebuilt ? "built" : "from the cache", build_s);
    p.stats.summary = line;
    p.stats.search_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return p;
  }

 private:
  bool own_preshape_;
};

}  // namespace

std::unique_ptr<GraspMethod> MakeGraspTableMethod() { return std::make_unique<GraspTableMethod>(false); }
std::unique_ptr<GraspMethod> MakeOwnPreshapeTableMethod() { return std::make_unique<GraspTableMethod>(true); }

}  // namespace graspsynth
