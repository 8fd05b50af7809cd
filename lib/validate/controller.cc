#include "validate/controller.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace graspsynth {

HandShapes::HandShapes(const Hand& hand) {
  for (const LinkInfo& link : hand.model().links()) {
    shapes_.push_back(link.collision.empty() ? nullptr : std::make_unique<CollisionShape>(link.collision));
  }
}

namespace {

constexpr double kReach = 0.02;        // m; how far a probe looks for the nearest body
constexpr double kResolution = 1e-5;   // m; bisection to the first touch stops at this motion
constexpr int kMaxSteps = 100000;      // per motion; far above any real closing (a guard, not a limit)

// One closing joint of a finger, with what it moves.
struct Closer {
  int joint{-1};  // index into the model's joints
  int dof{-1};
  double sign{1};
  std::vector<int> links;                          // links this joint moves (its child and below)
  std::vector<std::pair<int, double>> followers;  // (dof, ratio) of rigidly coupled followers
  std::vector<std::pair<int, double>> breakaway;  // (dof, ratio) of followers that go on alone
  bool active{true};
};

struct Finger {
  std::vector<Closer> closers;  // proximal to distal
  std::vector<int> distal_links;
  std::vector<int> links;       // every link a closer of this finger moves
  bool done{false};
};

std::vector<Finger> MakeFingers(const Hand& hand) {
  const KinematicModel& m = hand.model();
  std::vector<Finger> fingers;
  for (const FingerSpec& spec : hand.sidecar().fingers) {
    Finger finger;
    for (const std::string& name : spec.distal_links) finger.distal_links.push_back(m.LinkIndex(name));
    for (const std::string& name : spec.joints) {
      const int sign = hand.ClosingSign(name);
      if (sign == 0) continue;
      const Coupling* own = hand.CouplingOf(name);
      // A rigid follower of a closing joint moves with its leader, not on its own.
      if (own && !own->breakaway && hand.ClosingSign(own->leader) != 0) continue;
      Closer c;
      c.joint = m.JointIndex(name);
      c.dof = m.joints()[c.joint].dof;
      c.sign = sign;
      c.links = m.LinksBelow(c.joint);
      for (const Coupling& k : hand.couplings()) {
        if (k.leader != name) continue;
        const int dof = m.joints()[m.JointIndex(k.joint)].dof;
        (k.breakaway ? c.breakaway : c.followers).emplace_back(dof, k.ratio);
      }
      for (int l : c.links)
        if (std::find(finger.links.begin(), finger.links.end(), l) == finger.links.end()) finger.links.push_back(l);
      finger.closers.push_back(c);
    }
    fingers.push_back(std::move(finger));
  }
  return fingers;
}

// What the step-size bound needs of the model, computed once per call rather than per step:
// the links below each joint and the joint of each dof.
struct Levers {
  explicit Levers(const KinematicModel& m) {
    for (size_t j = 0; j < m.joints().size(); ++j) below.push_back(m.LinksBelow(static_cast<int>(j)));
    for (int d = 0; d < m.num_dofs(); ++d) joint_of_dof.push_back(m.JointIndex(m.dof_joint(d).name));
  }
  std::vector<std::vector<int>> below;
  std::vector<int> joint_of_dof;
};

// A bound on how fast (m per unit of the joint's value) any collision point of the links below
// `joint` moves when the joint alone moves, at link poses X_RL: the farthest point's distance from
// a revolute axis, 1 for a prismatic joint.
double Lever(const KinematicModel& m, const Levers& levers, const std::vector<Eigen::Isometry3d>& X_RL, int joint_index) {
  const JointInfo& joint = m.joints()[joint_index];
  if (joint.type == JointInfo::Type::kPrismatic) return 1.0;
  const Eigen::Isometry3d& X_RC = X_RL[joint.child_link];
  const Eigen::Vector3d axis = X_RC.linear() * joint.axis, origin = X_RC.translation();
  double lever = 1e-3;
  auto extend = [&](const Eigen::Vector3d& p, double radius) {
    const Eigen::Vector3d r = p - origin;
    lever = std::max(lever, (r - r.dot(axis) * axis).norm() + radius);
  };
  for (int l : levers.below[joint_index]) {
    const CollisionGeometry& g = m.links()[l].collision;
    for (const PosedPrimitive& p : g.primitives) extend(X_RL[l] * p.X_BP.translation(), p.shape.BoundingRadius());
    for (const auto& [X_LM, mesh] : g.convex_meshes)
      for (const Eigen::Vector3d& v : mesh.vertices) extend(X_RL[l] * X_LM * v, 0.0);
  }
  return lever;
}

// Contact probes of hand links against the world at a configuration.
class Prober {
 public:
  Prober(const Hand& hand, const HandShapes& shapes, const World& world, const Eigen::Isometry3d& X_WR,
         ContactQuery& query)
      : m_(hand.model()), shapes_(shapes), world_(world), X_WR_(X_WR), query_(query) {}

  struct Seen {
    double distance{kReach};        // to the nearest body not ignored, capped at the reach
    std::vector<LinkTouch> touches;  // pairs in contact (signed distance <= 0), not ignored
    double obstacle_depth{0};        // deepest penetration into an obstacle among them
    std::vector<LinkTouch> ignored;  // ignored pairs that are still in contact
  };

  Seen Look(const Eigen::VectorXd& q, const std::vector<int>& links, const std::vector<LinkTouch>* ignore,
            double reach) {
    Seen seen;
    seen.distance = reach;
    const std::vector<Eigen::Isometry3d> X_RL = m_.LinkPoses(q);
    for (int l : links) {
      const CollisionShape* shape = shapes_.link(l);
      if (!shape) continue;
      ++queries;
      for (const Contact& c : query_.Contacts(*shape, X_WR_ * X_RL[l], BodyFilter::kAll, reach, Against::kSolid)) {
        const LinkTouch pair{l, c.body};
        if (ignore && std::find(ignore->begin(), ignore->end(), pair) != ignore->end()) {
          if (c.distance <= 0 && std::find(seen.ignored.begin(), seen.ignored.end(), pair) == seen.ignored.end())
            seen.ignored.push_back(pair);
          continue;
        }
        seen.distance = std::min(seen.distance, std::max(0.0, c.distance));
        if (c.distance > 0) continue;
        if (std::find(seen.touches.begin(), seen.touches.end(), pair) == seen.touches.end()) seen.touches.push_back(pair);
        if (!world_.body(c.body).is_object) seen.obstacle_depth = std::max(seen.obstacle_depth, -c.distance);
      }
    }
    return seen;
  }

  int queries{0};

 private:
  const KinematicModel& m_;
  const HandShapes& shapes_;
  const World& world_;
  Eigen::Isometry3d X_WR_;
  ContactQuery& query_;
};

struct Stop {
  double s{0};
  double s_clear{0};   // where the last ignored pair separated (0 when none was given)
  bool at_end{false};  // reached s_max without touching
  Prober::Seen seen;   // at s
};

// Conservative advancement along path(s), s ∈ [0, s_max]: each step moves the links by the
// larger of their distance to the nearest body and finger_step (speed(s) bounds the motion of
// any of their points per unit s); a step that ends touching is bisected to the first touch.
// Pairs in `ignore` (in contact at the start) are ignored until they separate; a later contact
// of the same pair counts.
Stop Advance(const std::function<Eigen::VectorXd(double)>& path, double s_max,
             const std::function<double(double)>& speed, const std::vector<int>& links,
             std::vector<LinkTouch>* ignore, double finger_step, Prober& prober, int* steps) {
  Stop stop;
  stop.seen = prober.Look(path(0), links, ignore, kReach);
  if (!stop.seen.touches.empty()) return stop;
  double s = 0;
  for (int k = 0; k < kMaxSteps; ++k) {
    if (s >= s_max) break;
    const double v = speed(s);
    const double next = std::min(s_max, s + std::max(stop.seen.distance, finger_step) / v);
    ++*steps;
    Prober::Seen ahead = prober.Look(path(next), links, ignore, kReach);
    if (ahead.touches.empty()) {
      s = next;
      if (ignore && !ignore->empty()) {
        *ignore = ahead.ignored;
        if (ignore->empty()) stop.s_clear = s;
      }
      stop.seen = std::move(ahead);
      continue;
    }
    // The first touch within the step; the touching end is kept.
    double lo = s, hi = next;
    while ((hi - lo) * v > kResolution) {
      const double mid = 0.5 * (lo + hi);
      Prober::Seen at = prober.Look(path(mid), links, ignore, 0.0);
      if (at.touches.empty()) {
        lo = mid;
      } else {
        hi = mid;
        ahead = std::move(at);
      }
    }
    stop.s = hi;
    stop.seen = std::move(ahead);
    return stop;
  }
  stop.s = s_max;
  stop.at_end = true;
  return stop;
}

}  // namespace

ControllerResult CloseHand(const Hand& hand, const HandShapes& shapes, const World& world, const Eigen::Isometry3d& X_WR,
                           const Eigen::VectorXd& q0, const ValidationParams& params, ContactQuery& query) {
  const KinematicModel& m = hand.model();
  ControllerResult result;
  result.q = q0;
  result.path.push_back(q0);
  std::vector<Finger> fingers = MakeFingers(hand);
  const Levers levers(m);
  Prober prober(hand, shapes, world, X_WR, query);

  // The fingers do not interact (self-collision is ignored and the world does not move), so each
  // closes to the end in turn.
  for (Finger& f : fingers) {
    auto closer_of_dof = [&](int dof) -> Closer* {
      for (Closer& c : f.closers)
        if (c.dof == dof) return &c;
      return nullptr;
    };
    while (!f.done) {
      Closer* driving = nullptr;
      for (Closer& c : f.closers) {
        if (c.active) {
          driving = &c;
          break;
        }
      }
      if (!driving) break;
      const Closer& c = *driving;
      const JointInfo& j = m.joints()[c.joint];
      const double value = result.q[c.dof];
      const double remaining = c.sign > 0 ? j.upper - value : value - j.lower;
      if (!(remaining > 0)) {
        driving->active = false;  // at its limit
        continue;
      }
      // The motion: the closer by s in its closing sense, its followers with it, clamped to limits.
      const Eigen::VectorXd from = result.q;
      std::vector<std::pair<int, double>> moving = c.followers;  // (dof, ratio), the closer's own moved below
      for (const auto& [dof, ratio] : c.breakaway) {
        const Closer* own = closer_of_dof(dof);
        if (own == nullptr || own->active) moving.emplace_back(dof, ratio);
      }
      auto path = [&](double s) {
        Eigen::VectorXd q = from;
        auto move = [&](int dof, double amount) {
          const JointInfo& dj = m.dof_joint(dof);
          q[dof] = std::clamp(from[dof] + amount, dj.lower, dj.upper);
        };
        move(c.dof, c.sign * s);
        for (const auto& [dof, ratio] : moving) move(dof, ratio * c.sign * s);
        return q;
      };
      auto speed = [&](double s) {
        const std::vector<Eigen::Isometry3d> X_RL = m.LinkPoses(path(s));
        double v = Lever(m, levers, X_RL, c.joint);
        for (const auto& [dof, ratio] : moving) v += std::abs(ratio) * Lever(m, levers, X_RL, levers.joint_of_dof[dof]);
        return v;
      };
      const Stop stop = Advance(path, remaining, speed, c.links, nullptr, params.finger_step, prober, &result.steps);
      result.q = path(stop.s);
      if (stop.s > 0) {
        // Knots where a moving dof meets its limit, so that the recorded path is linear between them.
        std::vector<double> knots;
        auto knot = [&](int dof, double rate) {
          const JointInfo& dj = m.dof_joint(dof);
          const double limit = rate > 0 ? dj.upper : dj.lower;
          if (rate == 0 || !std::isfinite(limit)) return;
          const double s = (limit - from[dof]) / rate;
          if (s > 0 && s < stop.s) knots.push_back(s);
        };
        knot(c.dof, c.sign);
        for (const auto& [dof, ratio] : moving) knot(dof, ratio * c.sign);
        std::sort(knots.begin(), knots.end());
        for (double s : knots) result.path.push_back(path(s));
        result.path.push_back(result.q);
      }
      if (stop.at_end) {
        driving->active = false;
        continue;
      }
      // A touching fingertip ends the finger; any other touching link stops every joint that moves it.
      for (const LinkTouch& t : stop.seen.touches) {
        if (!world.body(t.body).is_object &&
            std::find(result.obstacle_touches.begin(), result.obstacle_touches.end(), t) == result.obstacle_touches.end()) {
          result.obstacle_touches.push_back(t);
        }
        if (std::find(f.distal_links.begin(), f.distal_links.end(), t.link) != f.distal_links.end()) f.done = true;
        for (Closer& other : f.closers) {
          if (std::find(other.links.begin(), other.links.end(), t.link) != other.links.end()) other.active = false;
        }
      }
    }
  }

  // The final state: what touches, and the deepest obstacle penetration of any link.
  std::vector<int> all(m.links().size());
  for (size_t l = 0; l < all.size(); ++l) all[l] = static_cast<int>(l);
  const Prober::Seen end = prober.Look(result.q, all, nullptr, 0.0);
  for (const LinkTouch& t : end.touches) {
    if (std::find(result.touching_links.begin(), result.touching_links.end(), t.link) == result.touching_links.end())
      result.touching_links.push_back(t.link);
    if (!world.body(t.body).is_object &&
        std::find(result.obstacle_touches.begin(), result.obstacle_touches.end(), t) == result.obstacle_touches.end())
      result.obstacle_touches.push_back(t);
  }
  std::sort(result.touching_links.begin(), result.touching_links.end());
  result.max_obstacle_penetration = end.obstacle_depth;
  result.queries = prober.queries;
  return result;
}

Eigen::VectorXd OpenFingersHalfway(const Hand& hand, const HandShapes& shapes, const World& world,
                                   const Eigen::Isometry3d& X_WR, const Eigen::VectorXd& q0,
                                   const ValidationParams& params, ContactQuery& query, int* queries) {
  const KinematicModel& m = hand.model();
  Eigen::VectorXd q = q0;
  Prober prober(hand, shapes, world, X_WR, query);
  const Levers levers(m);
  int steps = 0;
  for (const Finger& f : MakeFingers(hand)) {
    // Every closing joint toward its opening limit, rigid followers with their leaders.
    Eigen::VectorXd open = q;
    for (const Closer& c : f.closers) {
      const JointInfo& j = m.joints()[c.joint];
      const double limit = c.sign > 0 ? j.lower : j.upper;
      if (!std::isfinite(limit)) continue;  // a continuous joint has no opening limit to go to
      open[c.dof] = limit;
      for (const auto& [dof, ratio] : c.followers) {
        const JointInfo& dj = m.dof_joint(dof);
        open[dof] = std::clamp(q[dof] + ratio * (limit - q[c.dof]), dj.lower, dj.upper);
      }
    }
    const Eigen::VectorXd delta = open - q;
    if (delta.cwiseAbs().maxCoeff() <= 0) continue;
    std::vector<LinkTouch> ignore = prober.Look(q, f.links, nullptr, 0.0).touches;
    const Eigen::VectorXd from = q;
    auto path = [&](double s) -> Eigen::VectorXd { return from + s * delta; };
    auto speed = [&](double s) {
      const std::vector<Eigen::Isometry3d> X_RL = m.LinkPoses(path(s));
      double v = 0;
      for (int dof = 0; dof < m.num_dofs(); ++dof)
        if (delta[dof] != 0) v += std::abs(delta[dof]) * Lever(m, levers, X_RL, levers.joint_of_dof[dof]);
      return v;
    };
    const bool started_in_contact = !ignore.empty();
    const Stop stop = Advance(path, 1.0, speed, f.links, &ignore, params.finger_step, prober, &steps);
    // Halfway between the start and the first touch; a finger that started in contact counts
    // from where it came free (the paper's start is collision-free: halfway from inside the
    // object would leave it there), and one that never came free stays at the end of its travel
    // (stuck_fingers "open") or at its start ("stay": it was in collision from the start).
    if (started_in_contact && !ignore.empty() && params.stuck_fingers == "stay") continue;
    const double from_s = !started_in_contact ? 0.0 : ignore.empty() ? stop.s_clear : stop.s;
    q = path(from_s + 0.5 * (stop.s - from_s));
  }
  if (queries) *queries += prober.queries;
  return q;
}

}  // namespace graspsynth
