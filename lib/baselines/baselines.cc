#include "baselines/baselines.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "core/files.h"
#include "core/parallel.h"
#include "core/pose.h"

namespace graspsynth {
namespace {

constexpr char kTableVersion[] = "graspsynth grasp table v1";
// Part of the cache key: bump it when a change to validation changes which grasps a build keeps,
// so that tables cached by an older build are rebuilt, not reused.
constexpr char kTableBuildRevision[] = "build 2: hulls of nearly coplanar wrenches retried joggled";

// A unit vector perpendicular to the unit vector v (deterministic).
Eigen::Vector3d Perpendicular(const Eigen::Vector3d& v) {
  const Eigen::Vector3d other = std::abs(v.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return v.cross(other).normalized();
}

// The hand frame with +z along `approach` and +y along `spread` (made ⊥ approach), at `origin`.
Eigen::Isometry3d HandFrame(const Eigen::Vector3d& origin, const Eigen::Vector3d& approach, const Eigen::Vector3d& spread) {
  const Eigen::Vector3d z = approach.normalized();
  const Eigen::Vector3d y = (spread - spread.dot(z) * z).normalized();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear().col(0) = y.cross(z);
  X.linear().col(1) = y;
  X.linear().col(2) = z;
  X.translation() = origin;
  return X;
}

// How far from its target along the approach a placed grasp starts: far enough that no part of
// the hand (l_max ahead of H, ~0.12 m across) can reach an object of this radius.
double StartDistance(const Hand& hand, double object_radius) { return 2 * object_radius + hand.sidecar().l_max + 0.12; }

std::string Fraction(int k, int n) { return std::to_string(k) + "/" + std::to_string(n); }

}  // namespace

void SetPose(BaselineGrasp* g, const Eigen::Isometry3d& X) {
  g->q_OH = CanonicalQuat(X);
  g->X_OH = MakePose(X.translation(), g->q_OH);
}

std::vector<PrimitiveRule> PrimitiveRules(const std::vector<PosedPrimitive>& decomposition, const BaselineParams& params) {
  std::vector<PrimitiveRule> rules;
  const int A = params.primitive_side_angles, H = params.primitive_heights, R = params.primitive_cap_rolls;
  const int S = params.primitive_standoffs;
  for (size_t index = 0; index < decomposition.size(); ++index) {
    const Primitive& shape = decomposition[index].shape;
    const Eigen::Isometry3d& X_OP = decomposition[index].X_BP;
    const std::string name = shape.TypeName() + " " + std::to_string(index);
    // Adds the rule (in P) once per standoff.
    auto add = [&](const Eigen::Vector3d& target, const Eigen::Vector3d& approach, const Eigen::Vector3d& spread,
                   const std::string& preshape, const std::string& what) {
      for (int s = 0; s < S; ++s) {
        PrimitiveRule r;
        r.target_O = X_OP * target;
        r.approach_O = (X_OP.linear() * approach).normalized();
        const Eigen::Vector3d spread_O = X_OP.linear() * spread;
        r.spread_O = (spread_O - spread_O.dot(r.approach_O) * r.approach_O).normalized();
        r.preshape = preshape;
        r.standoff = s * params.primitive_standoff_step;
        r.rule = name + " " + what + " standoff " + FormatDouble(r.standoff);
        rules.push_back(r);
      }
    };
    // Approaches onto an end along -outward, the spread turned through R rolls.
    auto caps = [&](const Eigen::Vector3d& target, const Eigen::Vector3d& outward, const std::string& what) {
      const Eigen::Vector3d reference = Perpendicular(outward);
      for (int k = 0; k < R; ++k) {
        const Eigen::Vector3d spread = Eigen::AngleAxisd(2 * M_PI * k / R, outward) * reference;
        add(target, -outward, spread, "statue", what + " roll " + Fraction(k, R));
      }
    };
    // Side approaches around the z axis at height z, onto a side whose outward normal is `normal(a)`.
    auto side = [&](double radius_at, double z, const Eigen::Vector3d& normal_tilt, const std::string& what) {
      for (int k = 0; k < A; ++k) {
        const double a = 2 * M_PI * k / A;
        const Eigen::Vector3d radial(std::cos(a), std::sin(a), 0);
        const Eigen::Vector3d normal = (radial * normal_tilt.x() + Eigen::Vector3d::UnitZ() * normal_tilt.z()).normalized();
        const Eigen::Vector3d target = radius_at * radial + z * Eigen::Vector3d::UnitZ();
        const Eigen::Vector3d wrap = Eigen::Vector3d::UnitZ().cross(radial);  // fingers either side of the axis
        add(target, -normal, wrap, "bottle", what + " side " + Fraction(k, A) + " wrap");
        add(target, -normal, Eigen::Vector3d::UnitZ(), "box", what + " side " + Fraction(k, A) + " along");
      }
    };
    switch (shape.type) {
      case PrimitiveType::kBox:
        for (int axis = 0; axis < 3; ++axis) {
          for (int sign : {1, -1}) {
            Eigen::Vector3d n = Eigen::Vector3d::Zero();
            n[axis] = sign;
            const Eigen::Vector3d target = 0.5 * shape.size[axis] * n;
            for (int edge : {(axis + 1) % 3, (axis + 2) % 3}) {
              add(target, -n, Eigen::Vector3d::Unit(edge), "box",
                  std::string("face ") + (sign > 0 ? "+" : "-") + "xyz"[axis] + " spread " + "xyz"[edge]);
            }
          }
        }
        break;
      case PrimitiveType::kCylinder:
      case PrimitiveType::kCapsule: {
        const double L = shape.length;
        for (int h = 0; h < H; ++h) {
          side(shape.radius, -L / 2 + L * (h + 0.5) / H, Eigen::Vector3d(1, 0, 0), "height " + Fraction(h, H));
        }
        const double end = shape.type == PrimitiveType::kCylinder ? L / 2 : L / 2 + shape.radius;
        caps(end * Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitZ(), "top");
        caps(-end * Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitZ(), "bottom");
        break;
      }
      case PrimitiveType::kSphere:
        for (int i = -1; i <= 1; ++i) {
          for (int j = -1; j <= 1; ++j) {
            for (int k = -1; k <= 1; ++k) {
              if (i == 0 && j == 0 && k == 0) continue;
              const Eigen::Vector3d d = Eigen::Vector3d(i, j, k).normalized();
              const Eigen::Vector3d p = Perpendicular(d);
              const std::string what = "direction (" + std::to_string(i) + "," + std::to_string(j) + "," + std::to_string(k) + ")";
              add(shape.radius * d, -d, p, "statue", what + " roll 0");
              add(shape.radius * d, -d, d.cross(p), "statue", what + " roll 1");
            }
          }
        }
        break;
      case PrimitiveType::kCone:
        // The side's outward normal leans toward the apex: (L, r) in the (radial, z) plane.
        side(shape.radius / 2, 0.0, Eigen::Vector3d(shape.length, 0, shape.radius), "mid-height");
        caps(-shape.length / 2 * Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitZ(), "base");
        break;
    }
  }
  return rules;
}

std::vector<BaselineGrasp> PlaceRules(const std::vector<PrimitiveRule>& rules, const Hand& hand, const Validator& validator,
                                      const Eigen::Isometry3d& X_WO, const std::string& fallback_preshape,
                                      ContactQuery& query, int* dropped) {
  std::vector<BaselineGrasp> placed;
  const double start = StartDistance(hand, validator.max_radius());
  int missed = 0;
  for (const PrimitiveRule& r : rules) {
    const Preshape* preshape = hand.FindPreshape(r.preshape);
    if (!preshape) preshape = hand.FindPreshape(fallback_preshape);
    if (!preshape) throw std::invalid_argument("PlaceRules: the hand has neither preshape '" + r.preshape + "' nor '" + fallback_preshape + "'");
    const Eigen::VectorXd q = hand.Configuration(*preshape);
    const Eigen::Vector3d approach_W = X_WO.linear() * r.approach_O;
    const Eigen::Isometry3d X_start = HandFrame(X_WO * r.target_O - start * approach_W, approach_W, X_WO.linear() * r.spread_O);
    const std::optional<double> travel = validator.ApproachDistance(X_start, q, start + 2 * validator.max_radius(), query);
    if (!travel) {
      ++missed;
      continue;
    }
    BaselineGrasp g;
    Eigen::Isometry3d X_WH = X_start;
    X_WH.translation() += (*travel - r.standoff) * approach_W;
    SetPose(&g, X_WO.inverse() * X_WH);
    g.preshape = preshape->name;
    g.rule = r.rule;
    placed.push_back(g);
  }
  if (dropped) *dropped = missed;
  return placed;
}

namespace {

// FNV-1a, 64 bits.
struct Fnv {
  uint64_t h{1469598103934665603ull};
  void Bytes(const void* data, size_t n) {
    const unsigned char* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < n; ++i) {
      h ^= p[i];
      h *= 1099511628211ull;
    }
  }
  void Text(const std::string& s) {
    Bytes(s.data(), s.size());
    Bytes("\0", 1);
  }
  void Mesh(const graspsynth::Mesh& m) {
    for (const Eigen::Vector3d& v : m.vertices) Bytes(v.data(), 3 * sizeof(double));
    for (const Eigen::Vector3i& t : m.triangles) Bytes(t.data(), 3 * sizeof(int));
  }
  void File(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    Text(std::string(std::istreambuf_iterator<char>(in), {}));
  }
};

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

std::string GraspTableKey(const Scene& scene, const Params& params) {
  Fnv f;
  f.Text(kTableVersion);
  f.Text(kTableBuildRevision);
  const BodyGeometry& g = *scene.object.geometry;
  f.Mesh(g.surface);
  for (const graspsynth::Mesh& piece : g.convex_pieces) f.Mesh(piece);
  if (g.primitive) f.Text(g.primitive->TypeName() + FormatDouble(g.primitive->radius) + FormatDouble(g.primitive->length) +
                          FormatDouble(g.primitive->size.x()) + FormatDouble(g.primitive->size.y()) + FormatDouble(g.primitive->size.z()));
  const Hand& hand = *scene.hand;
  f.File(hand.sidecar_path());
  f.File(hand.sidecar().urdf);
  f.File(hand.sidecar().preshapes);
  for (const auto& [key, value] : FlattenParams(params)) {
    if (key.rfind("force_closure.", 0) == 0 || key.rfind("validation.", 0) == 0 || key.rfind("baselines.table_", 0) == 0) {
      f.Text(key + "=" + value);
    }
  }
  char hex[17];
  std::snprintf(hex, sizeof(hex), "%016llx", static_cast<unsigned long long>(f.h));
  return hex;
}

GraspTable BuildGraspTable(const Scene& scene, const Params& params, int threads) {
  const Hand& hand = *scene.hand;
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
  RunWorkers(workers, [&](int w) {
    ContactQuery query(world);
    for (int u = w; u < n; u += workers) {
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
  table.key = GraspTableKey(scene, params);
  table.tried = n * bp.table_standoffs;
  for (auto& list : found)
    for (BaselineGrasp& g : list) table.grasps.push_back(std::move(g));
  return table;
}

std::string FormatGraspTable(const GraspTable& table, const Hand& hand) {
  std::ostringstream out;
  out << "# " << kTableVersion << ": the force-closure grasps of one object and hand (graspsynth run --method table)\n";
  out << "key " << table.key << "\n" << "tried " << table.tried << "\n" << "grasps " << table.grasps.size() << "\n";
  auto num = [](double x) { return FormatDouble(x); };
  for (const BaselineGrasp& g : table.grasps) {
    const Eigen::Quaterniond& q = g.q_OH;
    const Eigen::Vector3d& p = g.X_OH.translation();
    out << "grasp " << num(p.x()) << " " << num(p.y()) << " " << num(p.z()) << " " << num(q.w()) << " " << num(q.x()) << " "
        << num(q.y()) << " " << num(q.z()) << " " << g.preshape << " " << num(g.epsilon) << " " << g.contacts.size();
    for (const GraspContact& c : g.contacts) {
      out << " " << num(c.position.x()) << " " << num(c.position.y()) << " " << num(c.position.z()) << " " << num(c.normal.x())
          << " " << num(c.normal.y()) << " " << num(c.normal.z()) << " " << hand.model().links()[c.link].name;
    }
    out << " | " << g.rule << "\n";
  }
  return out.str();
}

std::optional<GraspTable> ParseGraspTable(const std::string& text, const Hand& hand) {
  std::istringstream in(text);
  std::string line, word;
  GraspTable table;
  size_t expected = 0;
  bool header = false;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') {
      header |= line.find(kTableVersion) != std::string::npos;
      continue;
    }
    std::istringstream row(line);
    row >> word;
    if (word == "key") {
      row >> table.key;
    } else if (word == "tried") {
      row >> table.tried;
    } else if (word == "grasps") {
      row >> expected;
    } else if (word == "grasp") {
      BaselineGrasp g;
      double p[3], q[4];
      size_t contacts = 0;
      row >> p[0] >> p[1] >> p[2] >> q[0] >> q[1] >> q[2] >> q[3] >> g.preshape >> g.epsilon >> contacts;
      if (!row || !hand.FindPreshape(g.preshape)) return std::nullopt;
      g.q_OH = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
      if (std::abs(g.q_OH.norm() - 1) > 1e-9) return std::nullopt;
      g.X_OH = MakePose(Eigen::Vector3d(p[0], p[1], p[2]), g.q_OH);
      for (size_t k = 0; k < contacts; ++k) {
        GraspContact c;
        std::string link;
        row >> c.position.x() >> c.position.y() >> c.position.z() >> c.normal.x() >> c.normal.y() >> c.normal.z() >> link;
        c.link = hand.model().LinkIndex(link);
        if (!row || c.link < 0) return std::nullopt;
        g.contacts.push_back(c);
      }
      row >> word;
      if (word != "|") return std::nullopt;
      std::getline(row, g.rule);
      if (!g.rule.empty() && g.rule[0] == ' ') g.rule.erase(0, 1);
      table.grasps.push_back(std::move(g));
    } else {
      return std::nullopt;
    }
  }
  if (!header || table.key.empty() || table.grasps.size() != expected) return std::nullopt;
  return table;
}

GraspTable CachedGraspTable(const Scene& scene, const Params& params, const std::filesystem::path& cache_dir, int threads,
                            bool* rebuilt) {
  const std::string key = GraspTableKey(scene, params);
  const std::string object = scene.object.mesh.empty() ? scene.object.geometry->name : scene.object.mesh.stem().string();
  const std::filesystem::path file = cache_dir / (object + "-" + scene.hand->name() + "-" + key + ".table");
  if (std::filesystem::exists(file)) {
    std::ifstream in(file, std::ios::binary);
    const std::optional<GraspTable> table = ParseGraspTable(std::string(std::istreambuf_iterator<char>(in), {}), *scene.hand);
    if (table && table->key == key) {
      if (rebuilt) *rebuilt = false;
      return *table;
    }
  }
  GraspTable table = BuildGraspTable(scene, params, threads);
  std::filesystem::create_directories(cache_dir);
  WriteFileAtomically(file, FormatGraspTable(table, *scene.hand));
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

}  // namespace graspsynth
