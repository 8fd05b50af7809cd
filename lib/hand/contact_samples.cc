// Hand contact samples and preshape admissibility.
#include <algorithm>
#include <cmath>

#include "forceclosure/force_closure.h"
#include "geometry/convex_hull.h"
#include "hand/hand.h"

namespace graspsynth {
namespace {

// One collision part of the hand, posed in H, with an "is p buried inside me" test.
struct Part {
  int link;
  bool is_primitive;
  Primitive primitive;
  Mesh hull;  // convex mesh parts
  HalfSpaces planes;
  Eigen::Isometry3d X_HP;

  bool Buries(const Eigen::Vector3d& p_H, double depth) const {
    const Eigen::Vector3d p = X_HP.inverse() * p_H;
    if (!is_primitive) return planes.Contains(p, -depth);
    if (!primitive.Contains(p)) return false;
    Eigen::Vector3d surface, normal;
    primitive.ProjectToSurface(p, &surface, &normal);
    return (surface - p).norm() > depth;
  }
};

}  // namespace

DirectedPoints HandSamples::DistalPoints() const {
  DirectedPoints out;
  for (size_t i = 0; i < points.size(); ++i)
    if (distal[i]) out.push_back(points[i]);
  return out;
}

HandSamples SampleHandSurface(const Hand& hand, const Eigen::VectorXd& q, const SamplingParams& params, HandSide side) {
  const KinematicModel& m = hand.model();
  const std::vector<Eigen::Isometry3d> X_HL = hand.LinkPosesInHand(q);
  const std::vector<int> distal_links = hand.DistalLinks();
  auto is_distal = [&](int link) { return std::find(distal_links.begin(), distal_links.end(), link) != distal_links.end(); };
  std::vector<int> fixed_links;  // the sidecar's fixed part (the palm), not every link no closing joint moves
  for (const std::string& name : hand.sidecar().fixed_links) fixed_links.push_back(hand.model().LinkIndex(name));

  // Every collision part in H.
  std::vector<Part> parts;
  for (size_t l = 0; l < m.links().size(); ++l) {
    const CollisionGeometry& g = m.links()[l].collision;
    for (const PosedPrimitive& p : g.primitives) {
      parts.push_back({static_cast<int>(l), true, p.shape, {}, {}, X_HL[l] * p.X_BP});
    }
    for (const auto& [X_LM, mesh] : g.convex_meshes) {
      Mesh hull = ConvexHull(mesh.vertices);
      HalfSpaces planes = HullPlanes(hull);
      parts.push_back({static_cast<int>(l), false, {}, std::move(hull), std::move(planes), X_HL[l] * X_LM});
    }
  }

  // The closing motion of every link: how a point on it moves when each closing joint turns in
  // its closing sense (followers of a closing leader at their coupling ratio). Links no closing
  // joint moves (the fixed part) "close" along the approach direction.
  struct Twist {
    Eigen::Vector3d omega{0, 0, 0}, origin{0, 0, 0}, linear{0, 0, 0};
  };
  std::vector<std::vector<Twist>> closing(m.links().size());
  const HandSidecar& sc = hand.sidecar();
  for (const auto& [name, sign] : sc.closing) {
    const int j = m.JointIndex(name);
    const JointInfo& joint = m.joints()[j];
    double rate = sign;
    if (const Coupling* c = hand.CouplingOf(name); c && hand.ClosingSign(c->leader) != 0) {
      rate = sign * std::abs(c->ratio);
    }
    const Eigen::Isometry3d& X_HC = X_HL[joint.child_link];
    const Eigen::Vector3d axis = X_HC.linear() * joint.axis;
    Twist t;
    if (joint.type == JointInfo::Type::kPrismatic) {
      t.linear = rate * axis;
    } else {
      t.omega = rate * axis;
      t.origin = X_HC.translation();
    }
    for (int link : m.LinksBelow(j)) closing[link].push_back(t);
  }
  auto closing_direction = [&](int link, const Eigen::Vector3d& p_H) -> Eigen::Vector3d {
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    for (const Twist& t : closing[link]) v += t.linear + t.omega.cross(p_H - t.origin);
    if (closing[link].empty() || v.norm() < 1e-12) return Eigen::Vector3d::UnitZ();
    return v.normalized();
  };
  const double cos_facing = std::cos(params.hand_facing_angle);

  HandSamples samples;
  const Rng base(params.sampling_seed);
  for (size_t k = 0; k < parts.size(); ++k) {
    const Part& part = parts[k];
    Rng rng = base.Child(k);
    DirectedPoints local;
    if (part.is_primitive) {
      const Primitive shape = part.primitive;
      local = SampleSurface(Tessellate(shape, 0.25 * params.hand_spacing), params.hand_spacing, rng,
                            [&shape](DirectedPoint* dp) { shape.ProjectToSurface(dp->p, &dp->p, &dp->n); });
    } else {
      local = SampleSurface(part.hull, params.hand_spacing, rng);
    }
    for (const DirectedPoint& dp : local) {
      DirectedPoint h{part.X_HP * dp.p, part.X_HP.linear() * dp.n};
      // On the grasping side: facing the way this point moves as the hand closes?
      if (side == HandSide::kGrasping && h.n.dot(closing_direction(part.link, h.p)) < cos_facing) continue;
      // Buried inside another part of the hand (where parts overlap)?
      bool buried = false;
      for (size_t o = 0; o < parts.size() && !buried; ++o) buried = o != k && parts[o].Buries(h.p, 5e-4);
      if (buried) continue;
      samples.points.push_back(h);
      samples.link.push_back(part.link);
      samples.distal.push_back(is_distal(part.link));
      samples.fixed.push_back(std::find(fixed_links.begin(), fixed_links.end(), part.link) != fixed_links.end());
    }
  }
  return samples;
}

ForceClosureOptions ForceClosureOptionsFrom(const ForceClosureParams& params) {
  ForceClosureOptions options;
  options.solver = params.solver == "glpk" ? LpSolver::kGlpk : LpSolver::kIpopt;
  options.friction = params.friction;
  options.pyramid_edges = params.pyramid_edges;
  options.interior_margin = params.interior_margin;
  options.rank_tolerance = params.rank_tolerance;
  return options;
}

Admissibility CheckAdmissible(const Hand& hand, const Preshape& preshape, const Params& params) {
  Admissibility result;
  const HandSamples samples = SampleHandSurface(hand, hand.Configuration(preshape), params.sampling);
  const DirectedPoints tips = samples.DistalPoints();
  result.fingertip_points = static_cast<int>(tips.size());
  if (tips.size() < 2) {
    result.explanation = "only " + std::to_string(tips.size()) + " fingertip sample(s) face the grasp";
    return result;
  }
  std::vector<ContactPoint> contacts;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const DirectedPoint& dp : tips) {
    contacts.push_back({dp.p, dp.n});
    centre += dp.p;
  }
  centre /= static_cast<double>(tips.size());
  double radius = 0;
  for (const DirectedPoint& dp : tips) radius = std::max(radius, (dp.p - centre).norm());
  const ForceClosureOptions options = ForceClosureOptionsFrom(params.force_closure);
  const ForceClosureResult fc = TestForceClosure(contacts, centre, std::max(radius, 1e-3), options);
  result.admissible = fc.in_force_closure;
  result.explanation = std::to_string(tips.size()) + " fingertip points: " +
                       (fc.in_force_closure ? std::string("in force closure")
                                            : "not in force closure (" + fc.reason + ", wrench rank " +
                                                  std::to_string(fc.rank) + ")");
  return result;
}

}  // namespace graspsynth
