#include "validate/validate.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace graspsynth {
namespace {

using Clock = std::chrono::steady_clock;
double Since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

constexpr double kResolution = 1e-5;  // m; bisection of the back-off stops at this motion
constexpr double kNormalProbe = 1e-3;  // m; how far out the edge-normal probe looks

// The deepest penetration of any link into the bodies of the filter, and whether any link
// touches one (signed distance <= 0); the touching pairs when `touches` is given. With `any`,
// only whether: it stops at the first touching link.
struct HandContact {
  bool touching{false};
  double depth{0};
};
HandContact HandAgainst(const KinematicModel& m, const HandShapes& shapes, const Eigen::Isometry3d& X_WR,
                        const Eigen::VectorXd& q, BodyFilter filter, ContactQuery& query, int* queries,
                        std::vector<LinkTouch>* touches = nullptr, bool any = false) {
  HandContact result;
  const std::vector<Eigen::Isometry3d> X_RL = m.LinkPoses(q);
  for (int l = 0; l < shapes.size(); ++l) {
    const CollisionShape* shape = shapes.link(l);
    if (!shape) continue;
    ++*queries;
    for (const Contact& c : query.Contacts(*shape, X_WR * X_RL[l], filter, 0.0, Against::kSolid)) {
      if (c.distance > 0) continue;
      result.touching = true;
      result.depth = std::max(result.depth, -c.distance);
      if (touches && std::find(touches->begin(), touches->end(), LinkTouch{l, c.body}) == touches->end()) {
        touches->push_back({l, c.body});
      }
    }
    if (any && result.touching) break;
  }
  return result;
}

// One link's contacts that share a normal (to `kSameNormal`) and lie on its plane, as a knuckle's
// edge along a flat face gives (one per triangle, every 2 mm), reduced to the corners of their
// convex hull in that plane. A contact's wrenches are linear in its position for a given force, so
// those of a point inside the hull are convex combinations of the corners': the wrench hull, and
// so force closure and ε, are the same, with a fraction of the LP's and qhull's work.
constexpr double kSameNormal = 1e-3;  // rad
void ReduceFlatPatches(std::vector<GraspContact>* contacts, size_t first) {
  std::vector<GraspContact> kept(contacts->begin(), contacts->begin() + first);
  std::vector<bool> done(contacts->size(), false);
  for (size_t i = first; i < contacts->size(); ++i) {
    if (done[i]) continue;
    const GraspContact& lead = (*contacts)[i];
    std::vector<size_t> group;
    for (size_t k = i; k < contacts->size(); ++k) {
      const GraspContact& c = (*contacts)[k];
      if (!done[k] && c.normal.dot(lead.normal) >= std::cos(kSameNormal) &&
          std::abs((c.position - lead.position).dot(lead.normal)) < 1e-5) {
        group.push_back(k);
        done[k] = true;
      }
    }
    if (group.size() < 3) {
      for (size_t k : group) kept.push_back((*contacts)[k]);
      continue;
    }
    // Monotone-chain hull in the plane, collinear points dropped; corners kept in index order.
    const Eigen::Vector3d u = lead.normal.unitOrthogonal(), v = lead.normal.cross(u);
    std::vector<std::pair<Eigen::Vector2d, size_t>> pts;
    for (size_t k : group) {
      const Eigen::Vector3d d = (*contacts)[k].position - lead.position;
      pts.push_back({Eigen::Vector2d(d.dot(u), d.dot(v)), k});
    }
    std::sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) {
      return a.first.x() < b.first.x() || (a.first.x() == b.first.x() && a.first.y() < b.first.y());
    });
    auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
      return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
    };
    constexpr double kCollinear = 1e-10;  // m²: twice the area of a triangle this thin is a line
    std::vector<size_t> hull(2 * pts.size());
    size_t n = 0;
    for (size_t pass = 0; pass < 2; ++pass) {
      const size_t start = n;
      for (size_t j = 0; j < pts.size(); ++j) {
        const auto& p = pts[pass == 0 ? j : pts.size() - 1 - j];
        while (n >= start + 2 && cross(pts[hull[n - 2]].first, pts[hull[n - 1]].first, p.first) <= kCollinear) --n;
        hull[n++] = pass == 0 ? j : pts.size() - 1 - j;
      }
      --n;  // the last point starts the other chain
    }
    std::vector<size_t> corners;
    for (size_t j = 0; j < n; ++j) corners.push_back(pts[hull[j]].second);
    std::sort(corners.begin(), corners.end());
    corners.erase(std::unique(corners.begin(), corners.end()), corners.end());
    for (size_t k : corners) kept.push_back((*contacts)[k]);
  }
  *contacts = std::move(kept);
}

Eigen::Isometry3d Shifted(const Eigen::Isometry3d& X, const Eigen::Vector3d& offset) {
  Eigen::Isometry3d out = X;
  out.translation() += offset;
  return out;
}

}  // namespace

Validator::Validator(const Hand& hand, const World& world, const Params& params, const Eigen::Vector3d& centroid,
                     double max_radius)
    : hand_(hand), world_(world), params_(params), shapes_(hand), object_(world.object_index()),
      centroid_(centroid), max_radius_(max_radius) {
  if (object_ < 0) throw std::invalid_argument("Validator: the world has no object");
  if (!(max_radius > 0)) throw std::invalid_argument("Validator: the object's max radius must be positive");
  const BodyGeometry& g = *world.body(object_).geometry;
  if (!g.primitive) surface_ = std::make_unique<MeshIndex>(g.surface);
}

GraspContact Validator::ProjectToObject(const Eigen::Vector3d& p_W) const {
  const WorldBody& body = world_.body(object_);
  const Eigen::Vector3d p_B = body.X_WB.inverse() * p_W;
  GraspContact c;
  Eigen::Vector3d point_B, normal_B;
  if (body.geometry->primitive) {
    body.geometry->primitive->ProjectToSurface(p_B, &point_B, &normal_B);
  } else {
    const MeshIndex::Closest closest = surface_->ClosestPoint(p_B);
    point_B = closest.point;
    normal_B = surface_->mesh().TriangleNormal(closest.triangle);
  }
  c.position = body.X_WB * point_B;
  c.normal = (body.X_WB.linear() * normal_B).normalized();
  return c;
}

std::vector<GraspContact> Validator::ObjectContacts(const Eigen::Isometry3d& X_WR, const Eigen::VectorXd& q,
                                                    const std::vector<int>& links, ContactQuery& query) const {
  const std::vector<Eigen::Isometry3d> X_RL = hand_.model().LinkPoses(q);
  // A link the controller stopped on the object touches it to within this: the first touch is
  // found to 10 µm of motion, by an inside test of the link's deepest point or by its triangles,
  // and the two agree to Bullet's collision margin.
  const double slack = world_.params().collision_margin;
  std::vector<GraspContact> contacts;
  for (int l : links) {
    const CollisionShape* shape = shapes_.link(l);
    if (!shape) continue;
    const size_t first = contacts.size();
    for (const Contact& c : query.Contacts(*shape, X_WR * X_RL[l], BodyFilter::kObject, slack)) {
      if (c.distance > slack) continue;
      // The point of the link that touches, taken to the object's true surface (the collision
      // pieces are convex hulls, slightly outside a concave surface).
      GraspContact contact = ProjectToObject(c.p_shape_W);
      contact.link = l;
      // The normal: inside a face, the face's; at an edge or a vertex, where the faces' normals
      // span a cone, the direction of that cone toward the link — the gradient of the distance
      // to the surface at a point 1 mm out along the contact direction. (Taking one adjacent
      // face's normal there would make a fingertip on a box's edge push along the wrong face.)
      const Eigen::Vector3d out = contact.position + kNormalProbe * c.n_W;
      const GraspContact beyond = ProjectToObject(out);
      const Eigen::Vector3d gradient = out - beyond.position;
      if (gradient.norm() > 0.5 * kNormalProbe && gradient.dot(beyond.normal) > 0) contact.normal = gradient.normalized();
      bool duplicate = false;
      for (size_t k = first; k < contacts.size(); ++k) {
        duplicate |= (contacts[k].position - contact.position).norm() < params_.validation.contact_merge_distance;
      }
      if (!duplicate) contacts.push_back(contact);
    }
    ReduceFlatPatches(&contacts, first);
  }
  return contacts;
}

std::optional<double> Validator::ApproachDistance(const Eigen::Isometry3d& X_WH, const Eigen::VectorXd& q,
                                                 double max_travel, ContactQuery& query) const {
  const KinematicModel& m = hand_.model();
  const Eigen::Isometry3d X_WR = X_WH * hand_.ApproachFrame(q).inverse();
  const Eigen::Vector3d forward = X_WH.linear().col(2);
  const std::vector<Eigen::Isometry3d> X_RL = m.LinkPoses(q);
  constexpr double kReach = 0.05;
  // The distance of the hand to the object (capped at the reach), or <= 0 when touching.
  auto gap = [&](double travel) {
    double nearest = kReach;
    const Eigen::Isometry3d X = Shifted(X_WR, travel * forward);
    for (int l = 0; l < shapes_.size(); ++l) {
      if (!shapes_.link(l)) continue;
      for (const Contact& c : query.Contacts(*shapes_.link(l), X * X_RL[l], BodyFilter::kObject, kReach, Against::kSolid))
        nearest = std::min(nearest, c.distance);
    }
    return nearest;
  };
  // A pure translation moves every point of the hand by the travel: steps of the gap are safe.
  double at = 0, g = gap(0);
  if (g <= 0) return std::nullopt;
  while (at < max_travel) {
    const double next = std::min(max_travel, at + std::max(g, params_.validation.approach_step));
    const double ahead = gap(next);
    if (ahead > 0) {
      at = next;
      g = ahead;
      continue;
    }
    double lo = at, hi = next;
    while (hi - lo > kResolution) {
      const double mid = 0.5 * (lo + hi);
      (gap(mid) > 0 ? lo : hi) = mid;
    }
    return hi;
  }
  return std::nullopt;
}

Validation Validator::Validate(const Eigen::Isometry3d& X_WH, const Eigen::VectorXd& q0, bool refine,
                               ContactQuery& query) const {
  const auto start = Clock::now();
  const KinematicModel& m = hand_.model();
  const ValidationParams& vp = params_.validation;
  Validation v;
  v.X_WH = X_WH;
  const Eigen::Isometry3d X_HR = hand_.ApproachFrame(q0).inverse();
  v.X_WR = X_WH * X_HR;
  v.q = q0;

  if (refine) {
    // (b) The fingers uncurled to their first touch (or limit) and set halfway back.
    v.q = OpenFingersHalfway(hand_, shapes_, world_, v.X_WR, q0, vp, query, &v.queries);
    // (c) If the hand is in the object, back along -approach until free, then forward to the
    // first touch again: barely touching, which keeps palm contact.
    const Eigen::Vector3d back = -X_WH.linear().col(2);
    HandContact in_object = HandAgainst(m, shapes_, v.X_WR, v.q, BodyFilter::kObject, query, &v.queries);
    if (in_object.touching) {
      const double max_backoff = hand_.sidecar().l_max + hand_.sidecar().cylinder.length;
      double inside = 0, offset = 0;
      bool free = false;
      while (offset <= max_backoff) {
        inside = offset;
        offset += std::max(in_object.depth, vp.approach_step);
        in_object = HandAgainst(m, shapes_, Shifted(v.X_WR, offset * back), v.q, BodyFilter::kObject, query, &v.queries);
        if (!in_object.touching) {
          free = true;
          break;
        }
      }
      if (!free) {
        v.reason = "start_in_collision";
        v.reason_detail = "cannot_back_out";
        v.backoff = inside;  // as far as it went
        v.timings.refine_s = v.timings.total_s = Since(start);
        return v;
      }
      double lo = inside, hi = offset;  // lo touches, hi is free
      while (hi - lo > kResolution) {
        const double mid = 0.5 * (lo + hi);
        const HandContact at =
            HandAgainst(m, shapes_, Shifted(v.X_WR, mid * back), v.q, BodyFilter::kObject, query, &v.queries, nullptr, true);
        (at.touching ? lo : hi) = mid;
      }
      v.backoff = lo;
      v.X_WR = Shifted(v.X_WR, lo * back);
      v.X_WH = Shifted(v.X_WH, lo * back);
    }
  }
  v.timings.refine_s = Since(start);

  // The refined hand must not touch clutter.
  if (HandAgainst(m, shapes_, v.X_WR, v.q, BodyFilter::kObstacles, query, &v.queries, &v.obstacle_touches).touching) {
    v.reason = "start_in_collision";
    v.reason_detail = "clutter_at_start";
    v.timings.total_s = Since(start);
    return v;
  }

  // (d) The controller.
  auto t = Clock::now();
  const ControllerResult closed = CloseHand(hand_, shapes_, world_, v.X_WR, v.q, vp, query);
  v.q = closed.q;
  v.controller_steps = closed.steps;
  v.path = closed.path;
  v.queries += closed.queries;
  v.timings.controller_s = Since(t);
  if (!closed.obstacle_touches.empty() || closed.max_obstacle_penetration > 0) {
    v.obstacle_touches = closed.obstacle_touches;
    v.reason = "obstacle_collision";
    v.reason_detail = "clutter_while_closing";
    v.timings.total_s = Since(start);
    return v;
  }

  // Contacts on the object, then force closure and its quality.
  t = Clock::now();
  v.contacts = ObjectContacts(v.X_WR, v.q, closed.touching_links, query);
  v.timings.contacts_s = Since(t);
  std::vector<ContactPoint> points;
  for (const GraspContact& c : v.contacts) points.push_back({c.position, -c.normal});
  t = Clock::now();
  const ForceClosureOptions options = ForceClosureOptionsFrom(params_.force_closure);
  const ForceClosureResult fc = TestForceClosure(points, centroid_, max_radius_, options);
  v.timings.lp_s = Since(t);
  if (fc.reason == "too_few_contacts") {
    v.reason = "too_few_contacts";
    v.reason_detail = "contacts_" + std::to_string(v.contacts.size());
  } else if (!fc.in_force_closure) {
    v.reason = "not_force_closure";
    v.reason_detail = fc.reason;
  } else {
    t = Clock::now();
    v.epsilon = WrenchHullTest(WrenchMatrix(points, centroid_, max_radius_, options)).epsilon;
    v.timings.hull_s = Since(t);
    // Valid only when the hull confirms the LP: on a set this close to the boundary (or one qhull
    // cannot build) the two may disagree, and a grasp called valid must be in force closure.
    v.valid = v.epsilon > 0;
    v.reason = v.valid ? "ok" : "not_force_closure";
    if (!v.valid) v.reason_detail = "hull_disagrees";
  }
  v.timings.total_s = Since(start);
  return v;
}

ApproachCheck CheckStraightApproach(const Hand& hand, const World& world, const Eigen::Isometry3d& X_WR_from,
                                    const Eigen::Isometry3d& X_WR_to, const Eigen::VectorXd& q, double step,
                                    double object_tolerance) {
  const HandShapes shapes(hand);
  ContactQuery query(world);
  const KinematicModel& model = hand.model();
  const std::vector<Eigen::Isometry3d> X_RL = model.LinkPoses(q);
  const Eigen::Vector3d a = X_WR_from.translation(), b = X_WR_to.translation();
  const double length = (b - a).norm();
  const int n = std::max(1, static_cast<int>(std::ceil(length / std::max(step, 1e-6))));
  ApproachCheck result;
  for (int k = 0; k <= n && result.clear; ++k) {
    Eigen::Isometry3d X = X_WR_to;
    X.translation() = a + (b - a) * (static_cast<double>(k) / n);
    ++result.steps;
    for (int l = 0; l < shapes.size() && result.clear; ++l) {
      const CollisionShape* shape = shapes.link(l);
      if (!shape) continue;
      for (const Contact& c : query.Contacts(*shape, X * X_RL[l], BodyFilter::kAll, 0.0, Against::kSolid)) {
        const bool blocked = world.body(c.body).is_object ? -c.distance > object_tolerance : c.distance <= 0;
        if (!blocked) continue;
        result.clear = false;
        result.blocked_at = length * static_cast<double>(k) / n;
        result.link = l, result.body = c.body;
        break;
      }
    }
  }
  return result;
}

}  // namespace graspsynth
