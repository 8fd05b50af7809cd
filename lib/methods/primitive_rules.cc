#include "methods/primitive_rules.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "core/number.h"

namespace graspsynth {
namespace {

using internal::Fraction;
using internal::HandFrame;

// A unit vector perpendicular to the unit vector v (deterministic).
Eigen::Vector3d Perpendicular(const Eigen::Vector3d& v) {
  const Eigen::Vector3d other = std::abs(v.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return v.cross(other).normalized();
}

}  // namespace

namespace {

// The rules with SPEC §5's fixed counts (spacing <= 0), or with counts from one target spacing
// over the primitives' surfaces (spacing > 0): a box face of edges a, b gets round(a / d) ×
// round(b / d) targets, a side of circumference c and length L gets round(c / d) angles ×
// round(L / d) heights, a cap of radius r round(2πr / d) rolls, a sphere round(4πr² / d²)
// directions (a Fibonacci lattice), each at least the few that cover the shape at all.
std::vector<PrimitiveRule> RulesAt(const std::vector<PosedPrimitive>& decomposition, const BaselineParams& params,
                                   double spacing) {
  std::vector<PrimitiveRule> rules;
  const bool spaced = spacing > 0;
  const auto by_spacing = [&](double extent, int least) {
    return std::max(least, static_cast<int>(std::lround(extent / spacing)));
  };
  const int S = params.primitive_standoffs;
  for (size_t index = 0; index < decomposition.size(); ++index) {
    const Primitive& shape = decomposition[index].shape;
    const Eigen::Isometry3d& X_OP = decomposition[index].X_BP;
    const std::string name = shape.TypeName() + " " + std::to_string(index);
    const int A = spaced ? by_spacing(2 * M_PI * (shape.type == PrimitiveType::kCone ? shape.radius / 2 : shape.radius), 4)
                         : params.primitive_side_angles;
    const int H = spaced ? by_spacing(shape.length, 1) : params.primitive_heights;
    const int R = spaced ? by_spacing(2 * M_PI * shape.radius, 4) : params.primitive_cap_rolls;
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
            // The face's centre, or with a spacing a grid of cell centres over it.
            const int u = (axis + 1) % 3, v = (axis + 2) % 3;
            const int nu = spaced ? by_spacing(shape.size[u], 1) : 1, nv = spaced ? by_spacing(shape.size[v], 1) : 1;
            for (int i = 0; i < nu; ++i) {
              for (int j = 0; j < nv; ++j) {
                Eigen::Vector3d target = 0.5 * shape.size[axis] * n;
                target[u] = shape.size[u] * ((i + 0.5) / nu - 0.5);
                target[v] = shape.size[v] * ((j + 0.5) / nv - 0.5);
                const std::string cell = spaced ? " cell " + Fraction(i, nu) + " " + Fraction(j, nv) : "";
                for (int edge : {u, v}) {
                  add(target, -n, Eigen::Vector3d::Unit(edge), "box",
                      std::string("face ") + (sign > 0 ? "+" : "-") + "xyz"[axis] + cell + " spread " + "xyz"[edge]);
                }
              }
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
        if (spaced) {
          // Directions of a Fibonacci lattice, about one per spacing² of the sphere's surface.
          const int n = by_spacing(4 * M_PI * shape.radius * shape.radius / spacing, 6);
          const double golden = M_PI * (3 - std::sqrt(5.0));
          for (int k = 0; k < n; ++k) {
            const double z = 1 - (2 * k + 1.0) / n, r = std::sqrt(std::max(0.0, 1 - z * z));
            const Eigen::Vector3d d(r * std::cos(golden * k), r * std::sin(golden * k), z);
            const Eigen::Vector3d p = Perpendicular(d);
            const std::string what = "direction " + Fraction(k, n);
            add(shape.radius * d, -d, p, "statue", what + " roll 0");
            add(shape.radius * d, -d, d.cross(p), "statue", what + " roll 1");
          }
          break;
        }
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

}  // namespace

std::vector<PrimitiveRule> PrimitiveRules(const std::vector<PosedPrimitive>& decomposition, const BaselineParams& params,
                                          uint64_t seed) {
  const int wanted = params.primitive_grasps;
  if (wanted <= 0) return RulesAt(decomposition, params, 0);
  // The largest spacing that gives at least `wanted` rules (the count never grows with the
  // spacing): halved from 1 m until enough (so no rule set is built much larger than needed),
  // then bisected; then a seeded uniform subsample of exactly `wanted`, kept in order.
  const auto enough = [&](double d) { return RulesAt(decomposition, params, d).size() >= static_cast<size_t>(wanted); };
  double lo = 1.0, hi = 2.0;
  while (!enough(lo)) {
    if (lo < 1e-3) return RulesAt(decomposition, params, lo);  // a decomposition too small for the count
    hi = lo;
    lo /= 2;
  }
  for (int k = 0; k < 40; ++k) {
    const double mid = 0.5 * (lo + hi);
    (enough(mid) ? lo : hi) = mid;
  }
  std::vector<PrimitiveRule> all = RulesAt(decomposition, params, lo);
  if (all.size() == static_cast<size_t>(wanted)) return all;
  std::vector<PrimitiveRule> rules;
  for (size_t i : internal::SubsampleInOrder(all.size(), wanted, Rng(seed).Child(0x9121))) rules.push_back(std::move(all[i]));
  return rules;
}

std::vector<BaselineGrasp> PlaceRules(const std::vector<PrimitiveRule>& rules, const Hand& hand, const Validator& validator,
                                      const Eigen::Isometry3d& X_WO, const std::string& fallback_preshape,
                                      ContactQuery& query, int* dropped) {
  std::vector<BaselineGrasp> placed;
  const double start = internal::StartDistance(hand, validator.max_radius());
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

class PrimitivesMethod final : public GraspMethod {
 public:
  std::string name() const override { return "primitives"; }
  std::string description() const override {
    return "shape primitives: the object decomposition's rule grasps, all tested";
  }
  std::string UnsupportedScene(const Scene& scene) const override {
    return scene.object.decomposition.empty() ? "the object has no primitive decomposition (give 'decomposition:' in the scene)"
                                              : std::string();
  }
  Proposal Propose(const Scene& scene, const SceneModels& models, const RunOptions& options, Rng&) const override {
    const auto start = std::chrono::steady_clock::now();
    if (const std::string why = Unsupported(scene); !why.empty()) throw std::invalid_argument(why);
    const std::vector<PrimitiveRule> rules = PrimitiveRules(scene.object.decomposition, scene.params.baselines, scene.params.sampling.sampling_seed);
    int dropped = 0;
    ContactQuery query(*models.world);
    std::vector<BaselineGrasp> placed =
        PlaceRules(rules, *scene.hand, *models.validator, scene.object.X_WB, scene.preshape, query, &dropped);
    int to_validate = static_cast<int>(placed.size());
    if (options.validate > 0) to_validate = std::min(to_validate, options.validate);
    placed.resize(to_validate);
    Proposal p = internal::PlacedProposal(scene, placed, {}, /*with_scores=*/false);
    p.to_validate = to_validate;
    p.stats.summary = std::to_string(rules.size()) + " primitive rule grasps of " + std::to_string(scene.object.decomposition.size()) +
                      " primitives, " + std::to_string(rules.size() - dropped) + " placed (" + std::to_string(dropped) +
                      " never met the object)";
    if (scene.params.baselines.primitive_grasps > 0 && static_cast<int>(rules.size()) < scene.params.baselines.primitive_grasps) {
      p.stats.summary += "; fewer than the " + std::to_string(scene.params.baselines.primitive_grasps) +
                         " asked: the decomposition gives no more at 1 mm spacing";
    }
    p.stats.search_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return p;
  }
};

}  // namespace

std::unique_ptr<GraspMethod> MakePrimitivesMethod() { return std::make_unique<PrimitivesMethod>(); }

}  // namespace graspsynth
