#include "validate/controller.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace graspsynth {

HandShapes::HandShapes(const Hand& hand) {
  for (const LinkInfo& link : hand.model().links()) {
    shapes_.push_back(link.collision.empty() ? nullptr : std::make_unique<CollisionShape>(link.collision));
  }
}

namespace {

// One closing joint of a finger, with what it moves.
struct Closer {
  int joint{-1};                 // index into the model's joints
  int dof{-1};
  double sign{1};
  std::vector<int> links;        // links this joint moves (its child and below)
  double step{0.01};             // rad (or m) per step: no point of `links` moves more than finger_step
  std::vector<std::pair<int, double>> followers;  // (dof, ratio) of rigidly coupled followers
  std::vector<std::pair<int, double>> breakaway;  // (dof, ratio) of followers that go on alone
  bool active{true};
};

struct Finger {
  std::vector<Closer> closers;   // proximal to distal
  std::vector<int> distal_links;
  bool done{false};
};

// A bound on the distance of any collision point of `links` from the joint's axis, at q.
double LeverArm(const KinematicModel& m, const std::vector<Eigen::Isometry3d>& X_RL, const JointInfo& joint,
                const std::vector<int>& links) {
  const Eigen::Isometry3d& X_RC = X_RL[joint.child_link];
  const Eigen::Vector3d axis = X_RC.linear() * joint.axis, origin = X_RC.translation();
  double lever = 1e-3;
  for (int l : links) {
    const CollisionGeometry& g = m.links()[l].collision;
    auto extend = [&](const Eigen::Vector3d& p) {
      const Eigen::Vector3d r = p - origin;
      lever = std::max(lever, (r - r.dot(axis) * axis).norm());
    };
    for (const PosedPrimitive& p : g.primitives) {
      const Eigen::Vector3d r = X_RL[l] * p.X_BP.translation() - origin;
      lever = std::max(lever, (r - r.dot(axis) * axis).norm() + p.shape.BoundingRadius());
    }
    for (const auto& [X_LM, mesh] : g.convex_meshes)
      for (const Eigen::Vector3d& v : mesh.vertices) extend(X_RL[l] * X_LM * v);
  }
  return lever;
}

}  // namespace

ControllerResult CloseHand(const Hand& hand, const HandShapes& shapes, const World& world, const Eigen::Isometry3d& X_WR,
                           const Eigen::VectorXd& q0, const ValidationParams& params, ContactQuery& query) {
  const KinematicModel& m = hand.model();
  const HandSidecar& sc = hand.sidecar();
  ControllerResult result;
  result.q = q0;

  // The fingers' closing joints, proximal to distal, with their followers and step sizes.
  const std::vector<Eigen::Isometry3d> X_RL0 = m.LinkPoses(q0);
  std::vector<Finger> fingers;
  for (const FingerSpec& spec : sc.fingers) {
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
      c.step = params.finger_step / LeverArm(m, X_RL0, m.joints()[c.joint], c.links);
      finger.closers.push_back(c);
    }
    fingers.push_back(std::move(finger));
  }
  auto closer_of_dof = [&](Finger& f, int dof) -> Closer* {
    for (Closer& c : f.closers)
      if (c.dof == dof) return &c;
    return nullptr;
  };

  // Moves closer c by `delta` (in its closing sense) with its followers, clamped to the limits.
  auto apply = [&](Finger& f, const Closer& c, double delta, Eigen::VectorXd config) {
    auto move = [&](int dof, double amount) {
      const JointInfo& j = m.dof_joint(dof);
      config[dof] = std::clamp(config[dof] + amount, j.lower, j.upper);
    };
    move(c.dof, c.sign * delta);
    for (const auto& [dof, ratio] : c.followers) move(dof, ratio * c.sign * delta);
    for (const auto& [dof, ratio] : c.breakaway) {
      const Closer* own = closer_of_dof(f, dof);
      if (own == nullptr || own->active) move(dof, ratio * c.sign * delta);
    }
    return config;
  };
  // The links of `links` touching any body at config, and the deepest obstacle penetration.
  auto touching = [&](const Eigen::VectorXd& config, const std::vector<int>& links, double* obstacle_depth) {
    std::vector<int> out;
    const std::vector<Eigen::Isometry3d> X_RL = m.LinkPoses(config);
    for (int l : links) {
      const CollisionShape* shape = shapes.link(l);
      if (!shape) continue;
      bool touches = false;
      for (const Contact& contact : query.Contacts(*shape, X_WR * X_RL[l], BodyFilter::kAll, 0.0)) {
        if (contact.distance > 0) continue;
        touches = true;
        if (obstacle_depth && !world.body(contact.body).is_object) *obstacle_depth = std::max(*obstacle_depth, -contact.distance);
      }
      if (touches) out.push_back(l);
    }
    return out;
  };

  // Step the fingers in turn until each is done.
  bool any = true;
  const int kMaxSteps = 1000000;
  while (any && result.steps < kMaxSteps) {
    any = false;
    for (Finger& f : fingers) {
      if (f.done) continue;
      Closer* driving = nullptr;
      for (Closer& c : f.closers) {
        if (c.active) {
          driving = &c;
          break;
        }
      }
      if (!driving) {
        f.done = true;
        continue;
      }
      const JointInfo& j = m.joints()[driving->joint];
      const double value = result.q[driving->dof];
      if ((driving->sign > 0 && value >= j.upper) || (driving->sign < 0 && value <= j.lower)) {
        driving->active = false;  // at its limit
        any = true;
        continue;
      }
      any = true;
      ++result.steps;
      const Eigen::VectorXd next = apply(f, *driving, driving->step, result.q);
      std::vector<int> hit = touching(next, driving->links, nullptr);
      if (hit.empty()) {
        result.q = next;
        continue;
      }
      // The first touch within the step, by bisection: the touching configuration is kept.
      double lo = 0, hi = 1;
      for (int it = 0; it < 10; ++it) {
        const double mid = 0.5 * (lo + hi);
        (touching(apply(f, *driving, mid * driving->step, result.q), driving->links, nullptr).empty() ? lo : hi) = mid;
      }
      result.q = apply(f, *driving, hi * driving->step, result.q);
      hit = touching(result.q, driving->links, nullptr);
      // A touching fingertip ends the finger; any other touching link stops every joint that moves it.
      for (int l : hit) {
        if (std::find(f.distal_links.begin(), f.distal_links.end(), l) != f.distal_links.end()) f.done = true;
        for (Closer& c : f.closers) {
          if (std::find(c.links.begin(), c.links.end(), l) != c.links.end()) c.active = false;
        }
      }
    }
  }

  // The final state: what touches, and the deepest obstacle penetration of any link.
  std::vector<int> all(m.links().size());
  for (size_t l = 0; l < all.size(); ++l) all[l] = static_cast<int>(l);
  result.touching_links = touching(result.q, all, &result.max_obstacle_penetration);
  return result;
}

}  // namespace graspsynth
