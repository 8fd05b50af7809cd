#include "planner/planner.h"

#include "core/content_hash.h"

#include <nanoflann.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <unordered_map>

namespace graspsynth {

Hpo Hpo::FromPose(const Eigen::Isometry3d& X_WH) {
  Hpo h;
  h.p = X_WH.translation();
  h.q = Eigen::Quaterniond(X_WH.rotation()).normalized();
  return h;
}

// ---- The kd-tree over (p, α·n) ----

struct CostModel::Index {
  // nanoflann's dataset adaptor over a flat array of 6-D points.
  struct Points {
    std::vector<std::array<double, 6>> data;
    size_t kdtree_get_point_count() const { return data.size(); }
    double kdtree_get_pt(size_t i, size_t dim) const { return data[i][dim]; }
    template <class Box>
    bool kdtree_get_bbox(Box&) const {
      return false;
    }
  };
  using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Points>, Points, 6, uint32_t>;
  Points points;
  std::unique_ptr<Tree> tree;

  /// ids[k]: the object sample the tree's point k is (empty: point k is sample k).
  std::vector<uint32_t> ids;

  Index(const DirectedPoints& samples, size_t count, double a) {
    for (size_t i = 0; i < count; ++i) Add(samples[i], a);
    Build();
  }
  /// Over the samples `chosen` only (ids keeps which they are).
  Index(const DirectedPoints& samples, std::vector<uint32_t> chosen, double a) : ids(std::move(chosen)) {
    for (uint32_t i : ids) Add(samples[i], a);
    Build();
  }
  void Add(const DirectedPoint& s, double a) {
    points.data.push_back({s.p.x(), s.p.y(), s.p.z(), a * s.n.x(), a * s.n.y(), a * s.n.z()});
  }
  void Build() {
    tree = std::make_unique<Tree>(6, points, nanoflann::KDTreeSingleIndexAdaptorParams(10));
    tree->buildIndex();
  }
  /// Appends to *out the object samples within `radius` (6-D metric) of a directed query point.
  void Within(const Eigen::Vector3d& p, const Eigen::Vector3d& d, double a, double radius,
              std::vector<std::pair<uint32_t, double>>* found, std::vector<uint32_t>* out) const {
    if (points.data.empty()) return;
    const double query[6] = {p.x(), p.y(), p.z(), a * d.x(), a * d.y(), a * d.z()};
    found->clear();
    nanoflann::SearchParams search;
    search.sorted = false;
    // L2_Simple's radius is squared, like its distances.
    tree->radiusSearch(query, radius * radius, *found, search);
    for (const auto& hit : *found) out->push_back(ids.empty() ? hit.first : ids[hit.first]);
  }
  /// The nearest point to a directed query point; *warm: a point of the tree likely to be near
  /// (the previous query's nearest; kNone for none), updated to the nearest. Starting the search
  /// with the warm point's distance as the bound prunes most of the tree and finds the same point:
  /// the search replaces its best only by a strictly nearer one, and the bound is the distance the
  /// search itself would compute for that point (nanoflann's L2_Simple sum, in its order).
  static constexpr uint32_t kNone = std::numeric_limits<uint32_t>::max();
  int Nearest(const Eigen::Vector3d& p, const Eigen::Vector3d& d, double a, double* distance, uint32_t* warm) const {
    const double query[6] = {p.x(), p.y(), p.z(), a * d.x(), a * d.y(), a * d.z()};
    Best best;
    if (*warm != kNone) {
      const std::array<double, 6>& w = points.data[*warm];
      double squared = 0;
      for (int k = 0; k < 6; ++k) {
        const double diff = query[k] - w[k];
        squared += diff * diff;
      }
      best.index = *warm;
      best.squared = squared;
    }
    tree->findNeighbors(best, query, nanoflann::SearchParams());
    *warm = best.index;
    // nanoflann gives squared distances; the cost uses distances.
    *distance = std::sqrt(best.squared);
    return static_cast<int>(best.index);
  }

 private:
  // A one-point result set for nanoflann's search (its KNNResultSet with capacity 1, which
  // cannot start from a bound).
  struct Best {
    uint32_t index{0};
    double squared{std::numeric_limits<double>::max()};
    double worstDist() const { return squared; }
    bool full() const { return true; }
    bool addPoint(double d, uint32_t i) {
      if (d < squared) squared = d, index = i;
      return true;
    }
  };
};

CostModel::CostModel(DirectedPoints object_samples, std::vector<char> unsafe, HandSamples hand_samples,
                     BoundingCylinder cylinder, const CostParams& params, size_t surface_count)
    : CostModel(std::move(object_samples), std::move(unsafe), std::move(hand_samples),
                std::vector<PlacedCylinder>{{Eigen::Isometry3d::Identity(), cylinder}}, params, surface_count) {}

CostModel::CostModel(DirectedPoints object_samples, std::vector<char> unsafe, HandSamples hand_samples,
                     std::vector<PlacedCylinder> cylinders, const CostParams& params, size_t surface_count)
    : object_samples_(std::move(object_samples)),
      unsafe_(std::move(unsafe)),
      hand_samples_(std::move(hand_samples)),
      cylinders_(std::move(cylinders)),
      params_(params) {
  if (cylinders_.empty()) throw std::invalid_argument("CostModel: needs at least one cylinder");
  if (object_samples_.empty() || unsafe_.size() != object_samples_.size() ||
      hand_samples_.distal.size() != hand_samples_.points.size() ||
      (!hand_samples_.fixed.empty() && hand_samples_.fixed.size() != hand_samples_.points.size())) {
    throw std::invalid_argument(
        "CostModel: needs object samples, one safety cost per sample, one distal (and fixed) flag per hand sample");
  }
  fingertip_fit_ = params_.fit_set == "min";
  distal_count_ = static_cast<int>(std::count(hand_samples_.distal.begin(), hand_samples_.distal.end(), true));
  check_backoff_ = params_.approach_check == "backoff";
  fit_at_backoff_ = params_.fit_at == "backoff";
  const double a = params_.direction_weight;
  index_ = std::make_unique<Index>(object_samples_, object_samples_.size(), a);
  surface_count = std::min(surface_count, object_samples_.size());
  surface_samples_ = surface_count > 0 ? surface_count : object_samples_.size();
  if (params_.hull_matches == "fixed_part" && surface_count < object_samples_.size() && surface_count > 0) {
    surface_index_ = std::make_unique<Index>(object_samples_, surface_count, a);
  }
  if (params_.safety_set == "radius") {
    std::vector<uint32_t> chosen;
    for (size_t i = 0; i < unsafe_.size(); ++i) {
      if (unsafe_[i]) chosen.push_back(static_cast<uint32_t>(i));
    }
    unsafe_index_ = std::make_unique<Index>(object_samples_, std::move(chosen), a);
  }
  // Each cylinder spans z in [-length, 0] of its frame C, placed in H; one shape holds them all.
  CollisionGeometry g;
  step_ = std::numeric_limits<double>::infinity();
  for (const PlacedCylinder& c : cylinders_) {
    Eigen::Isometry3d X_CP = Eigen::Isometry3d::Identity();
    X_CP.translation().z() = -0.5 * c.cylinder.length;
    g.primitives.push_back({Primitive::Cylinder(c.cylinder.radius, c.cylinder.length), c.X_HC * X_CP});
    // How far the cylinder reaches along H's z (the back-off direction): its length when its axis
    // is H's z (one hand), its diameter when across it (a pair's wrists), in between otherwise.
    const double along = std::abs(c.X_HC.linear()(2, 2));
    step_ = std::min(step_, along * c.cylinder.length + 2 * c.cylinder.radius * std::sqrt(std::max(0.0, 1 - along * along)));
  }
  cylinder_shape_ = std::make_unique<CollisionShape>(g);
}

CostModel::~CostModel() = default;

int CostModel::Nearest(const Eigen::Vector3d& p, const Eigen::Vector3d& d, double* distance) const {
  uint32_t warm = Index::kNone;
  return index_->Nearest(p, d, params_.direction_weight, distance, &warm);
}

int CostModel::Match(size_t i, const Eigen::Vector3d& p, const Eigen::Vector3d& d, double* distance) const {
  Warm warm;
  return Match(i, p, d, distance, &warm);
}

int CostModel::Match(size_t i, const Eigen::Vector3d& p, const Eigen::Vector3d& d, double* distance, Warm* warm) const {
  // The surface samples are the first of O_dp, so the surface tree's indices are O_dp's.
  const bool fixed = !hand_samples_.fixed.empty() && hand_samples_.fixed[i];
  if (surface_index_ && !fixed) return surface_index_->Nearest(p, d, params_.direction_weight, distance, &warm->surface);
  return index_->Nearest(p, d, params_.direction_weight, distance, &warm->all);
}

CostTerms CostModel::Fit(const Hpo& hpo, double cutoff) const {
  CostTerms terms = FitTerms(hpo, cutoff);
  AddPenetration(hpo, &terms);
  return terms;
}

void CostModel::AddPenetration(const Hpo& hpo, CostTerms* terms) const {
  if (terms->cut || !probe_index_ || params_.penetration_weight <= 0) return;
  terms->penetration = Penetration(hpo.Pose());
  if (terms->penetration > 0) terms->cost += params_.penetration_weight * terms->penetration;
}

CostTerms CostModel::FitTerms(const Hpo& hpo, double cutoff) const {
  const Eigen::Isometry3d X_WH = hpo.Pose();
  const Eigen::Matrix3d R = X_WH.linear();
  double sum_all = 0, sum_distal = 0;
  int n_all = 0, n_distal = 0;
  double unsafe_all = 0, unsafe_distal = 0;
  double depth = 0;
  const DirectedPoints& h = hand_samples_.points;
  // safety_set "radius": the unsafe object samples within γ of the set's hand samples, as ids
  // (duplicates removed below), for all samples and for the distal ones.
  std::vector<uint32_t> near_all, near_distal;
  std::vector<std::pair<uint32_t, double>> found;
  // Consecutive hand samples are neighbours on the hand: each search starts from the last match.
  Warm warm;
  for (size_t i = 0; i < h.size(); ++i) {
    // Hand directions are negated: a perfect fit has d_hand = -n_object.
    double distance = 0;
    const Eigen::Vector3d p_W = X_WH * h[i].p;
    const Eigen::Vector3d d_W = -(R * h[i].n);
    const int nn = Match(i, p_W, d_W, &distance, &warm);
    depth = std::max(depth, (object_samples_[nn].p - p_W).dot(object_samples_[nn].n));
    double unsafe = distance <= params_.match_radius ? unsafe_[nn] : 0.0;
    if (unsafe_index_) {
      unsafe = 0;  // counted once per object sample, after the loop
      const size_t before = near_all.size();
      unsafe_index_->Within(p_W, d_W, params_.direction_weight, params_.match_radius, &found, &near_all);
      // A hand sample that may match the true surface only is near its unsafe samples only.
      const bool fixed = !hand_samples_.fixed.empty() && hand_samples_.fixed[i];
      if (surface_index_ && !fixed) {
        near_all.erase(std::remove_if(near_all.begin() + before, near_all.end(),
                                      [&](uint32_t o) { return o >= surface_samples_; }),
                       near_all.end());
      }
      if (hand_samples_.distal[i]) near_distal.insert(near_distal.end(), near_all.begin() + before, near_all.end());
    }
    sum_all += distance;
    unsafe_all += unsafe;
    ++n_all;
    if (hand_samples_.distal[i]) {
      sum_distal += distance;
      unsafe_distal += unsafe;
      ++n_distal;
    }
    if (cutoff < std::numeric_limits<double>::infinity()) {
      // A lower bound of C from the partial sums: each is a sum of non-negative terms, and
      // rounding is monotone, so the final F and S of either set (and C from them, by the same
      // operations below) can only be larger. (S of safety_set "radius" is counted after the
      // loop: 0 here.)
      const double all = sum_all / static_cast<double>(h.size()) + params_.safety_weight * unsafe_all;
      const double distal = fingertip_fit_ && distal_count_ > 0
                                ? sum_distal / static_cast<double>(distal_count_) + params_.safety_weight * unsafe_distal
                                : std::numeric_limits<double>::infinity();
      const double bound = std::min(all, distal);
      if (bound >= cutoff) {
        CostTerms cut;
        cut.fit = cut.safety = cut.depth = std::numeric_limits<double>::quiet_NaN();
        cut.cost = bound;
        cut.cut = true;
        return cut;
      }
    }
  }
  if (unsafe_index_) {
    for (std::vector<uint32_t>* near : {&near_all, &near_distal}) {
      std::sort(near->begin(), near->end());
      near->erase(std::unique(near->begin(), near->end()), near->end());
    }
    unsafe_all = static_cast<double>(near_all.size());
    unsafe_distal = static_cast<double>(near_distal.size());
  }
  CostTerms terms;
  const double f_all = n_all ? sum_all / n_all : std::numeric_limits<double>::infinity();
  const double f_distal = n_distal ? sum_distal / n_distal : std::numeric_limits<double>::infinity();
  terms.distal_set = fingertip_fit_ && f_distal < f_all;
  terms.fit = terms.distal_set ? f_distal : f_all;
  terms.safety = terms.distal_set ? unsafe_distal : unsafe_all;
  terms.approach = 1;
  terms.cost = terms.fit + params_.safety_weight * terms.safety;
  terms.depth = depth;
  return terms;
}

void CostModel::SetPenetrationProbes(DirectedPoints probes) {
  probes_ = std::move(probes);
  probe_index_.reset();
  if (probes_.empty()) return;
  // Position only (no direction term): how deep a point is does not depend on which way it faces.
  probe_index_ = std::make_unique<Index>(object_samples_, surface_samples_, 0.0);
}

double CostModel::Penetration(const Eigen::Isometry3d& X_WH) const {
  double deepest = 0;
  uint32_t warm = Index::kNone;  // consecutive probes are neighbours on the hand
  for (const DirectedPoint& probe : probes_) {
    const Eigen::Vector3d p_W = X_WH * probe.p;
    double distance = 0;
    const DirectedPoint& o = object_samples_[probe_index_->Nearest(p_W, Eigen::Vector3d::Zero(), 0.0, &distance, &warm)];
    deepest = std::max(deepest, (o.p - p_W).dot(o.n));
  }
  return std::max(0.0, deepest - params_.penetration_tolerance);
}

CostTerms CostModel::Evaluate(const Hpo& hpo, ContactQuery& query, double cutoff) const {
  // X first: a blocked approach makes the rest irrelevant (F and S are left NaN, not computed).
  // Against the obstacles' collision pieces, an outer bound of their surfaces: a cylinder in the
  // hollow of a concave obstacle counts as blocked, and the test stays a few convex pairs.
  if (query.MaxPenetration(*cylinder_shape_, hpo.Pose(), BodyFilter::kObstacles, Against::kPieces) > 0) {
    return Blocked(0);
  }
  CostTerms terms = Fit(hpo, cutoff);
  if (!terms.cut && check_backoff_ && !PathClear(hpo, terms.depth, query)) return Blocked(terms.depth);
  return terms;
}

CostTerms CostModel::Blocked(double depth) {
  CostTerms blocked;
  blocked.approach = 0;
  blocked.fit = blocked.safety = std::numeric_limits<double>::quiet_NaN();
  blocked.cost = std::numeric_limits<double>::infinity();
  blocked.depth = depth;
  return blocked;
}

bool CostModel::PathClear(const Hpo& hpo, double distance, ContactQuery& query) const {
  // Placed back by at most its length at a time, the tested cylinders cover the swept path.
  if (distance <= 0) return true;
  const Eigen::Isometry3d X_WH = hpo.Pose();
  const Eigen::Vector3d back = -X_WH.linear().col(2);
  const double step = step_;
  for (double offset = std::min(step, distance);; offset = std::min(offset + step, distance)) {
    Eigen::Isometry3d X = X_WH;
    X.translation() += offset * back;
    if (query.MaxPenetration(*cylinder_shape_, X, BodyFilter::kObstacles, Against::kPieces) > 0) return false;
    if (offset >= distance) return true;
  }
}

Candidate CostModel::Assess(const Hpo& hpo, ContactQuery& query) const {
  return Assess(hpo, query, std::numeric_limits<double>::infinity());
}

Candidate CostModel::Assess(const Hpo& hpo, ContactQuery& query, double cutoff) const {
  if (!fit_at_backoff_) return {hpo, Evaluate(hpo, query, cutoff)};
  if (query.MaxPenetration(*cylinder_shape_, hpo.Pose(), BodyFilter::kObstacles, Against::kPieces) > 0) {
    return {hpo, Blocked(0)};
  }
  CostTerms at_pose = FitTerms(hpo);  // P only where the candidate ends up
  if (at_pose.depth <= 0) {
    AddPenetration(hpo, &at_pose);
    return {hpo, at_pose};
  }
  // Refinement (c) will back the hand out of the object: evaluate it where it will be.
  if (!PathClear(hpo, at_pose.depth, query)) return {hpo, Blocked(at_pose.depth)};
  Hpo moved = hpo;
  moved.p -= at_pose.depth * (hpo.q * Eigen::Vector3d::UnitZ());
  CostTerms terms = Fit(moved, cutoff);
  return {moved, terms};
}

std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> CostModel::Matches(const Hpo& hpo, bool distal_set) const {
  const Eigen::Isometry3d X_WH = hpo.Pose();
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> matches;
  const DirectedPoints& h = hand_samples_.points;
  Warm warm;
  for (size_t i = 0; i < h.size(); ++i) {
    if (distal_set && !hand_samples_.distal[i]) continue;
    double distance = 0;
    const Eigen::Vector3d p_W = X_WH * h[i].p;
    const int nn = Match(i, p_W, -(X_WH.linear() * h[i].n), &distance, &warm);
    matches.emplace_back(p_W, object_samples_[nn].p);
  }
  return matches;
}

std::vector<int> CostModel::MatchIndices(const Hpo& hpo, bool distal_set) const {
  const Eigen::Isometry3d X_WH = hpo.Pose();
  std::vector<int> indices;
  const DirectedPoints& h = hand_samples_.points;
  Warm warm;
  for (size_t i = 0; i < h.size(); ++i) {
    if (distal_set && !hand_samples_.distal[i]) continue;
    double distance = 0;
    indices.push_back(Match(i, X_WH * h[i].p, -(X_WH.linear() * h[i].n), &distance, &warm));
  }
  return indices;
}

// ---- Seeds ----

std::vector<Hpo> DrawSeeds(const DirectedPoints& samples, const std::vector<double>& cylcm, double cylinder_length,
                           double l_max, int count, Rng& rng, std::vector<int>* chosen) {
  // Cumulative CylCM over the samples that clear the fixed part.
  std::vector<int> eligible;
  std::vector<double> cumulative;
  double total = 0;
  for (size_t i = 0; i < samples.size(); ++i) {
    if (cylcm[i] <= cylinder_length) continue;
    total += cylcm[i];
    eligible.push_back(static_cast<int>(i));
    cumulative.push_back(total);
  }
  std::vector<Hpo> seeds;
  if (eligible.empty()) return seeds;
  for (int k = 0; k < count; ++k) {
    const double u = rng.Uniform() * total;
    const size_t j = std::min(eligible.size() - 1, static_cast<size_t>(std::upper_bound(cumulative.begin(), cumulative.end(), u) -
                                                                        cumulative.begin()));
    const DirectedPoint& s = samples[eligible[j]];
    const double h = rng.Uniform();
    const double roll = rng.Uniform(0, 2 * M_PI);
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = RotationZTo(-s.n) * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    X.translation() = s.p + h * l_max * s.n;
    seeds.push_back(Hpo::FromPose(X));
    if (chosen) chosen->push_back(eligible[j]);
  }
  return seeds;
}

std::vector<Hpo> DrawPairSeeds(const DirectedPoints& samples, const std::vector<double>& cylcm, double cylinder_length,
                               double width, double normal_angle, double width_tolerance, int count, Rng& rng,
                               long long* pairs) {
  std::vector<int> eligible;
  for (size_t i = 0; i < samples.size(); ++i)
    if (cylcm[i] > cylinder_length) eligible.push_back(static_cast<int>(i));
  const double opposing = -std::cos(normal_angle);
  const double shortest = width - width_tolerance;
  // Pairs are visited in one fixed order twice: once to total their weights, once to find the
  // sorted draws, so that no list of (possibly millions of) pairs is kept.
  auto for_each_pair = [&](const auto& visit) {
    for (size_t a = 0; a < eligible.size(); ++a) {
      const DirectedPoint& s = samples[eligible[a]];
      for (size_t b = a + 1; b < eligible.size(); ++b) {
        const DirectedPoint& t = samples[eligible[b]];
        if (s.n.dot(t.n) > opposing) continue;
        const double d = (s.p - t.p).norm();
        if (d < shortest || d > width || d <= 0) continue;
        if (!visit(eligible[a], eligible[b], std::min(cylcm[eligible[a]], cylcm[eligible[b]]))) return;
      }
    }
  };
  double total = 0;
  long long n = 0;
  for_each_pair([&](int, int, double w) {
    total += w;
    ++n;
    return true;
  });
  if (pairs) *pairs = n;
  std::vector<Hpo> seeds;
  if (n == 0 || count <= 0) return seeds;
  std::vector<std::pair<double, int>> draws;  // (u, draw index): sorted, then filled in pair order
  for (int k = 0; k < count; ++k) draws.emplace_back(rng.Uniform() * total, k);
  std::sort(draws.begin(), draws.end());
  std::vector<std::pair<int, int>> chosen(count, {-1, -1});
  size_t next = 0;
  double cumulative = 0;
  std::pair<int, int> last{-1, -1};
  for_each_pair([&](int i, int j, double w) {
    cumulative += w;
    last = {i, j};
    while (next < draws.size() && draws[next].first < cumulative) chosen[draws[next++].second] = {i, j};
    return next < draws.size();
  });
  for (; next < draws.size(); ++next) chosen[draws[next].second] = last;  // rounding at the very end
  // Then, in draw order, each pair's hands, orientation and sides.
  for (int k = 0; k < count; ++k) {
    auto [i, j] = chosen[k];
    if (rng.Uniform() < 0.5) std::swap(i, j);  // i: the left hand's point, j: the right's
    const Eigen::Vector3d x = (samples[j].p - samples[i].p).normalized();
    const double roll = rng.Uniform(0, 2 * M_PI);
    const Eigen::Vector3d u = x.unitOrthogonal(), v = x.cross(u);
    const Eigen::Vector3d z = std::cos(roll) * u + std::sin(roll) * v;
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() << x, z.cross(x), z;
    X.translation() = 0.5 * (samples[i].p + samples[j].p);
    seeds.push_back(Hpo::FromPose(X));
  }
  return seeds;
}

// ---- GA ----

std::pair<Hpo, Hpo> Crossover(const Hpo& a, const Hpo& b) {
  Hpo first, second;
  first.q = a.q;
  first.p = b.p;
  second.q = b.q;
  second.p = a.p;
  return {first, second};
}

Hpo Mutate(const Hpo& hpo, const GaParams& params, Rng& rng) {
  Hpo out = hpo;
  double* q[4] = {&out.q.w(), &out.q.x(), &out.q.y(), &out.q.z()};
  for (double* value : q) {
    if (rng.Uniform() < params.mutation_probability) *value += rng.Uniform(-params.quaternion_mutation, params.quaternion_mutation);
  }
  for (int a = 0; a < 3; ++a) {
    if (rng.Uniform() < params.mutation_probability) out.p[a] += rng.Uniform(-params.position_mutation, params.position_mutation);
  }
  if (out.q.norm() < 1e-12) out.q = hpo.q;  // a (measure-zero) collapse keeps the parent's
  out.q.normalize();
  return out;
}

bool Converged(const std::vector<double>& best, double tolerance, int generations) {
  if (static_cast<int>(best.size()) <= generations) return false;
  // The last `generations` changes must each be below tolerance (relative to the earlier best).
  for (size_t i = best.size() - generations; i < best.size(); ++i) {
    const double before = best[i - 1], now = best[i];
    if (std::isinf(before) && std::isinf(now)) continue;
    if (std::isinf(before) || std::isinf(now)) return false;
    if (std::abs(before - now) > tolerance * std::abs(before)) return false;
  }
  return true;
}

namespace {

// The quantity the stopping rule watches: the mean cost of the `top` best (sorted) individuals.
double Watched(const std::vector<Candidate>& sorted, int top) {
  const size_t k = std::min<size_t>(std::max(1, top), sorted.size());
  double sum = 0;
  for (size_t i = 0; i < k; ++i) sum += sorted[i].terms.cost;
  return sum / static_cast<double>(k);
}

void SortByCost(std::vector<Candidate>* population) {
  // Stable: equal costs keep their order, so the ranking is deterministic.
  std::stable_sort(population->begin(), population->end(),
                   [](const Candidate& a, const Candidate& b) { return a.terms.cost < b.terms.cost; });
}

}  // namespace

namespace {

// The seven values of an HPO, bit for bit: the key under which its assessment is remembered.
struct HpoBits {
  std::array<double, 7> v;
  explicit HpoBits(const Hpo& h) : v{h.p.x(), h.p.y(), h.p.z(), h.q.w(), h.q.x(), h.q.y(), h.q.z()} {}
  bool operator==(const HpoBits& o) const {
    return std::memcmp(v.data(), o.v.data(), sizeof(v)) == 0;
  }
};
struct HpoBitsHash {
  size_t operator()(const HpoBits& k) const {
    ContentHash h;
    h.Bytes(k.v.data(), sizeof(k.v));
    return static_cast<size_t>(h.Value());
  }
};

}  // namespace

GaResult RunGa(const CostModel& model, const std::vector<Hpo>& seeds, const GaParams& params, Rng& rng, ContactQuery& query) {
  GaResult result;
  // Assess is a function of the HPO alone: a child that is bit for bit an individual seen before
  // (a crossover of two individuals sharing a position or an orientation, left unmutated, late in a
  // converging run) gets that individual's assessment instead of a second evaluation.
  //
  // A child whose cost is at least the worst parent's cannot become a parent: the parents stay, and
  // the sort is stable with them first. Its evaluation may stop there (Assess's cutoff), with a
  // lower bound as its cost; it then sorts among the others that missed, never into the top
  // `parents` (nor the watched top, which is within them). The last generation is assessed in
  // full again where it was cut, and sorted from the same order: the final population is exactly
  // the one without cutoffs, and so is every generation's top.
  std::unordered_map<HpoBits, Candidate, HpoBitsHash> seen;
  auto assess = [&](const Hpo& h, double cutoff) {
    const HpoBits key(h);
    if (auto it = seen.find(key); it != seen.end() && (!it->second.terms.cut || it->second.terms.cost >= cutoff)) {
      ++result.repeats;
      return it->second;
    }
    ++result.evaluations;
    Candidate c = model.Assess(h, query, cutoff);
    result.cut += c.terms.cut;
    seen.insert_or_assign(key, c);
    return c;
  };
  const double none = std::numeric_limits<double>::infinity();
  for (const Hpo& s : seeds) result.population.push_back(assess(s, none));
  SortByCost(&result.population);
  if (result.population.empty()) return result;
  result.best_history.push_back(Watched(result.population, params.convergence_top));

  const size_t size = result.population.size();
  if (size < 2) return result;
  const size_t parents = std::clamp<size_t>(static_cast<size_t>(std::round(params.parent_fraction * size)), 2, size);
  const bool may_cut = params.convergence_top >= 1 && static_cast<size_t>(params.convergence_top) <= parents;
  std::vector<Candidate> last;  // the last generation before sorting,
  std::vector<Hpo> last_inputs;  // and the HPO each child was assessed at (fit_at "backoff" moves it)
  while (!Converged(result.best_history, params.convergence_tolerance, params.convergence_generations)) {
    if (result.generations >= params.max_generations) {
      result.hit_cap = true;
      break;
    }
    ++result.generations;
    // The best `parents` survive; random pairs of them fill the rest with mutated children.
    std::vector<Candidate> next(result.population.begin(), result.population.begin() + parents);
    const double cutoff = may_cut ? next.back().terms.cost : none;
    std::vector<Hpo> inputs(next.size());
    while (next.size() < size) {
      const size_t i = rng.UniformIndex(parents);
      size_t j = rng.UniformIndex(parents - 1);
      if (j >= i) ++j;
      auto [a, b] = Crossover(next[i].hpo, next[j].hpo);
      for (Hpo child : {a, b}) {
        if (next.size() >= size) break;
        child = Mutate(child, params, rng);
        next.push_back(assess(child, cutoff));
        inputs.push_back(child);
      }
    }
    last = next;
    last_inputs = std::move(inputs);
    result.population = std::move(next);
    SortByCost(&result.population);
    result.best_history.push_back(Watched(result.population, params.convergence_top));
  }
  if (std::any_of(result.population.begin(), result.population.end(), [](const Candidate& c) { return c.terms.cut; })) {
    for (size_t k = 0; k < last.size(); ++k) {
      if (last[k].terms.cut) last[k] = assess(last_inputs[k], none);
    }
    result.population = std::move(last);
    SortByCost(&result.population);
  }
  return result;
}

std::vector<Candidate> RankSeeds(const CostModel& model, const std::vector<Hpo>& seeds, ContactQuery& query) {
  std::vector<Candidate> ranked;
  ranked.reserve(seeds.size());
  for (const Hpo& s : seeds) ranked.push_back(model.Assess(s, query));
  SortByCost(&ranked);
  return ranked;
}

// ---- Snap ----

Eigen::Isometry3d RigidFit(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  if (a.empty() || a.size() != b.size()) return X;
  Eigen::Vector3d ca = Eigen::Vector3d::Zero(), cb = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < a.size(); ++i) {
    ca += a[i];
    cb += b[i];
  }
  ca /= static_cast<double>(a.size());
  cb /= static_cast<double>(b.size());
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  for (size_t i = 0; i < a.size(); ++i) H += (a[i] - ca) * (b[i] - cb).transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  // R = V diag(1, 1, det(V Uᵀ)) Uᵀ: the nearest rotation, never a reflection.
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1.0 : 1.0;
  const Eigen::Matrix3d R = svd.matrixV() * D * svd.matrixU().transpose();
  X.linear() = R;
  X.translation() = cb - R * ca;
  return X;
}

Hpo Snap(const CostModel& model, const Candidate& candidate) {
  const auto matches = model.Matches(candidate.hpo, candidate.terms.distal_set);
  std::vector<Eigen::Vector3d> from, to;
  for (const auto& [hand, object] : matches) {
    from.push_back(hand);
    to.push_back(object);
  }
  if (from.size() < 3) return candidate.hpo;
  return Hpo::FromPose(RigidFit(from, to) * candidate.hpo.Pose());
}

}  // namespace graspsynth
