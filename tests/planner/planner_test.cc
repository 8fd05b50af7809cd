// The planner's parts against brute force and constructed cases: nearest neighbours, F, S, X,
// seeds (Eq. 1, proportional choice, uniform h and roll), the GA operators and stopping rule,
// and snap.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "planner/planner.h"
#include "util/test_util.h"

namespace graspsynth {
namespace {

DirectedPoint Dp(const Eigen::Vector3d& p, const Eigen::Vector3d& n) { return {p, n.normalized()}; }

DirectedPoints RandomPoints(int n, Rng& rng, double extent = 0.1) {
  DirectedPoints points;
  for (int i = 0; i < n; ++i) {
    points.push_back(Dp({rng.Uniform(-extent, extent), rng.Uniform(-extent, extent), rng.Uniform(-extent, extent)},
                        rng.UniformRotation() * Eigen::Vector3d::UnitZ()));
  }
  return points;
}

HandSamples MakeHand(const DirectedPoints& points, const std::vector<bool>& distal) {
  HandSamples h;
  h.points = points;
  h.distal = distal;
  h.link.assign(points.size(), 0);
  return h;
}

// The 6-D metric of SPEC §2, directly.
double Distance6(const Eigen::Vector3d& p, const Eigen::Vector3d& d, const DirectedPoint& o, double alpha) {
  Eigen::Matrix<double, 6, 1> v;
  v << p - o.p, alpha * (d - o.n);
  return v.norm();
}

const BoundingCylinder kCylinder{0.067, 0.080};

TEST(CostModel, NearestNeighbourEqualsBruteForce) {
  Rng rng(testing::TestSeed(1));
  const DirectedPoints object = RandomPoints(3000, rng);
  const CostModel model(object, std::vector<char>(object.size(), 0), MakeHand({}, {}), kCylinder, CostParams{});
  for (int q = 0; q < 500; ++q) {
    const DirectedPoint query = RandomPoints(1, rng, 0.12)[0];
    double distance = 0;
    const int nn = model.Nearest(query.p, query.n, &distance);
    double best = std::numeric_limits<double>::infinity();
    for (const DirectedPoint& o : object) best = std::min(best, Distance6(query.p, query.n, o, 0.01));
    EXPECT_NEAR(distance, best, 1e-12);
    EXPECT_NEAR(Distance6(query.p, query.n, object[nn], 0.01), best, 1e-12);
  }
}

TEST(CostModel, FitIsTheMeanOfUnsquaredSixDimensionalDistances) {
  Rng rng(testing::TestSeed(2));
  const DirectedPoints object = RandomPoints(800, rng);
  const DirectedPoints hand = RandomPoints(60, rng, 0.05);
  std::vector<bool> distal(hand.size());
  for (size_t i = 0; i < hand.size(); ++i) distal[i] = i % 3 == 0;
  const CostModel model(object, std::vector<char>(object.size(), 0), MakeHand(hand, distal), kCylinder, CostParams{});
  CostParams all_params;
  all_params.fit_set = "all";
  const CostModel all_only(object, std::vector<char>(object.size(), 0), MakeHand(hand, distal), kCylinder, all_params);
  int tips_were_better = 0;
  for (int k = 0; k < 20; ++k) {
    Hpo hpo;
    hpo.p = Eigen::Vector3d(rng.Uniform(-0.05, 0.05), rng.Uniform(-0.05, 0.05), rng.Uniform(-0.05, 0.05));
    hpo.q = rng.UniformRotation();
    const Eigen::Isometry3d X = hpo.Pose();
    double all = 0, tips = 0;
    int n_tips = 0;
    for (size_t i = 0; i < hand.size(); ++i) {
      double best = std::numeric_limits<double>::infinity();
      for (const DirectedPoint& o : object) best = std::min(best, Distance6(X * hand[i].p, -(X.linear() * hand[i].n), o, 0.01));
      all += best;
      if (distal[i]) {
        tips += best;
        ++n_tips;
      }
    }
    all /= hand.size();
    tips /= n_tips;
    const CostTerms t = model.Fit(hpo);
    EXPECT_NEAR(t.fit, std::min(all, tips), 1e-12);
    EXPECT_EQ(t.distal_set, tips < all);
    EXPECT_NEAR(t.cost, t.fit, 1e-15);  // S = 0: nothing unsafe
    // fit_set "all": the all-samples mean, whichever is smaller.
    const CostTerms a = all_only.Fit(hpo);
    EXPECT_NEAR(a.fit, all, 1e-12);
    EXPECT_FALSE(a.distal_set);
    tips_were_better += tips < all;
  }
  EXPECT_GT(tips_were_better, 0);  // the case where the two rules differ was met
}

TEST(CostModel, PerfectFitIsZeroAndTheBetterSetIsUsed) {
  Rng rng(3);
  const DirectedPoints hand = RandomPoints(20, rng, 0.03);
  // Object samples on the fingertip samples with opposite normals; the others far away.
  std::vector<bool> distal(hand.size(), false);
  DirectedPoints object;
  for (size_t i = 0; i < hand.size(); ++i) {
    distal[i] = i < 5;
    if (distal[i]) object.push_back(Dp(hand[i].p, -hand[i].n));
  }
  object.push_back(Dp({1, 1, 1}, {0, 0, 1}));
  const CostModel model(object, std::vector<char>(object.size(), 0), MakeHand(hand, distal), kCylinder, CostParams{});
  const CostTerms t = model.Fit(Hpo{});
  EXPECT_NEAR(t.fit, 0.0, 1e-15);
  EXPECT_TRUE(t.distal_set);
  // With every sample matched the all-points mean is 0 as well and is not worse.
  DirectedPoints all_object;
  for (const DirectedPoint& h : hand) all_object.push_back(Dp(h.p, -h.n));
  const CostModel all_model(all_object, std::vector<char>(all_object.size(), 0), MakeHand(hand, distal), kCylinder, CostParams{});
  EXPECT_NEAR(all_model.Fit(Hpo{}).fit, 0.0, 1e-15);
}

TEST(CostModel, SafetyCountsExactlyTheUnsafeMatchesWithinGamma) {
  // Five hand samples, each with an object sample straight below it at a chosen gap.
  DirectedPoints hand, object;
  std::vector<char> unsafe;
  const double gaps[5] = {0.001, 0.005, 0.019, 0.021, 0.010};
  const char flags[5] = {1, 0, 1, 1, 1};
  for (int i = 0; i < 5; ++i) {
    hand.push_back(Dp({0.1 * i, 0, 0}, {0, 0, -1}));         // pointing at the object below
    object.push_back(Dp({0.1 * i, 0, -gaps[i]}, {0, 0, 1}));  // opposite normal: only distance counts
    unsafe.push_back(flags[i]);
  }
  const CostModel model(object, unsafe, MakeHand(hand, std::vector<bool>(5, false)), kCylinder, CostParams{});
  const CostTerms t = model.Fit(Hpo{});
  // Matched within gamma = 0.02: samples 0, 1, 2, 4; unsafe among them: 0, 2, 4.
  EXPECT_EQ(t.safety, 3.0);
  EXPECT_NEAR(t.cost, t.fit + 0.02 * 3, 1e-15);
  EXPECT_NEAR(t.fit, (0.001 + 0.005 + 0.019 + 0.021 + 0.010) / 5, 1e-15);
}

TEST(CostModel, RadiusSafetyCountsEachUnsafeSampleWithinGammaOnceAgainstBruteForce) {
  // safety_set "radius": S is the number of unsafe object samples within γ (6-D metric) of any
  // hand sample of the chosen set, each counted once, however many hand samples are near it.
  Rng rng(testing::TestSeed(41));
  const DirectedPoints object = RandomPoints(600, rng, 0.05);
  std::vector<char> unsafe;
  for (size_t i = 0; i < object.size(); ++i) unsafe.push_back(rng.Uniform(0, 1) < 0.4);
  const DirectedPoints hand_points = RandomPoints(40, rng, 0.05);
  std::vector<bool> distal;
  for (int i = 0; i < 40; ++i) distal.push_back(i < 12);
  CostParams params;
  params.safety_set = "radius";
  const HandSamples hand = MakeHand(hand_points, distal);
  const CostModel model(object, unsafe, hand, kCylinder, params);
  const CostModel nearest(object, unsafe, hand, kCylinder, CostParams{});
  int checked_both_sets = 0;
  for (int trial = 0; trial < 20; ++trial) {
    Hpo hpo;
    hpo.p = Eigen::Vector3d(rng.Uniform(-0.02, 0.02), rng.Uniform(-0.02, 0.02), rng.Uniform(-0.02, 0.02));
    hpo.q = Eigen::Quaterniond(rng.UniformRotation());
    const CostTerms t = model.Fit(hpo);
    // F and the chosen set do not depend on how S is counted.
    const CostTerms n = nearest.Fit(hpo);
    EXPECT_EQ(t.fit, n.fit);
    EXPECT_EQ(t.distal_set, n.distal_set);
    const Eigen::Isometry3d X = hpo.Pose();
    int count = 0, count_nearest = 0;
    for (size_t o = 0; o < object.size(); ++o) {
      if (!unsafe[o]) continue;
      for (size_t i = 0; i < hand_points.size(); ++i) {
        if (t.distal_set && !distal[i]) continue;
        if (Distance6(X * hand_points[i].p, -(X.linear() * hand_points[i].n), object[o], params.direction_weight) <=
            params.match_radius) {
          ++count;
          break;
        }
      }
    }
    for (size_t i = 0; i < hand_points.size(); ++i) {
      if (t.distal_set && !distal[i]) continue;
      double best = 1e9;
      size_t best_o = 0;
      for (size_t o = 0; o < object.size(); ++o) {
        const double d = Distance6(X * hand_points[i].p, -(X.linear() * hand_points[i].n), object[o], params.direction_weight);
        if (d < best) best = d, best_o = o;
      }
      count_nearest += best <= params.match_radius && unsafe[best_o];
    }
    EXPECT_EQ(t.safety, count) << "trial " << trial;
    EXPECT_EQ(n.safety, count_nearest) << "trial " << trial;
    EXPECT_NEAR(t.cost, t.fit + params.safety_weight * count, 1e-12);
    checked_both_sets += t.distal_set ? 1 : 2;
    if (trial == 0) EXPECT_GT(count, count_nearest);  // the literal reading counts more here
  }
  EXPECT_GT(checked_both_sets, 20);  // some trials used all samples
}

TEST(CostModel, RadiusSafetyCountsOnlyTrueSurfaceSamplesForFingersWhenTheHullIsThePalms) {
  // With hull_matches "fixed_part" the object's hull samples (index >= surface_count) are near
  // the fixed part's hand samples only: an unsafe hull sample within γ of a finger sample does
  // not count, one within γ of a palm sample does.
  // Object: surface samples 0, 1 (unsafe), hull samples 2, 3 (unsafe).
  const DirectedPoints object{Dp({0, 0, 0}, {0, 0, 1}), Dp({0.5, 0, 0}, {0, 0, 1}), Dp({0, 0, 0.005}, {0, 0, 1}),
                              Dp({0.5, 0, 0.005}, {0, 0, 1})};
  const std::vector<char> unsafe{1, 1, 1, 1};
  // A finger sample over the first pair, a palm sample over the second.
  HandSamples hand = MakeHand({Dp({0, 0, 0.004}, {0, 0, -1}), Dp({0.5, 0, 0.004}, {0, 0, -1})}, {false, false});
  hand.fixed = {false, true};
  CostParams params;
  params.safety_set = "radius";
  params.hull_matches = "fixed_part";
  const CostModel palm_hull(object, unsafe, hand, kCylinder, params, 2);
  EXPECT_EQ(palm_hull.Fit(Hpo{}).safety, 3.0);  // the finger: sample 0 only; the palm: 1 and 3
  params.hull_matches = "any";
  const CostModel any(object, unsafe, hand, kCylinder, params, 2);
  EXPECT_EQ(any.Fit(Hpo{}).safety, 4.0);
}

TEST(CostModel, SafetyIsCountedOverTheSetThatGaveTheFit) {
  // Three fingertip samples sit on unsafe object samples; five other samples sit 1.5 cm above
  // safe ones (within γ, so they would count if their set were chosen) — the distal set fits
  // better, so S counts the three unsafe matches only.
  DirectedPoints hand, object;
  std::vector<char> unsafe;
  std::vector<bool> distal;
  for (int i = 0; i < 3; ++i) {
    hand.push_back(Dp({0.05 * i, 0, 0}, {0, 0, -1}));
    distal.push_back(true);
    object.push_back(Dp({0.05 * i, 0, 0}, {0, 0, 1}));
    unsafe.push_back(1);
  }
  for (int i = 0; i < 5; ++i) {
    hand.push_back(Dp({0.05 * i, 0.5, 0.015}, {0, 0, -1}));
    distal.push_back(false);
    object.push_back(Dp({0.05 * i, 0.5, 0}, {0, 0, 1}));
    unsafe.push_back(i < 4);  // would add 4 if all samples were used
  }
  const CostModel model(object, unsafe, MakeHand(hand, distal), kCylinder, CostParams{});
  const CostTerms t = model.Fit(Hpo{});
  ASSERT_TRUE(t.distal_set);
  EXPECT_EQ(t.fit, 0.0);
  EXPECT_EQ(t.safety, 3.0);
  EXPECT_NEAR(t.cost, 0.02 * 3, 1e-15);
}

TEST(CostModel, ApproachIsBlockedByObstaclesButNotByTheObject) {
  auto box = [](const Eigen::Vector3d& centre, bool is_object) {
    auto g = std::make_shared<BodyGeometry>();
    g->primitive = Primitive::Box({0.1, 0.1, 0.1});
    g->surface = Tessellate(*g->primitive);
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = centre;
    return WorldBody{g, X, is_object};
  };
  const DirectedPoints object{Dp({0, 0, 0}, {0, 0, 1})};
  const CostModel model(object, {0}, MakeHand({Dp({0, 0, 0.01}, {0, 0, 1})}, {true}), kCylinder, CostParams{});
  // H at the origin looking down -z? H's +z is the approach; the cylinder spans z_H in [-0.08, 0].
  Hpo hpo;
  hpo.p = Eigen::Vector3d(0, 0, 0.2);
  // The cylinder (z from 0.12 to 0.2) overlaps a box centred at z = 0.15 ...
  World with_obstacle({box({0, 0, 0.15}, false)});
  ContactQuery q1(with_obstacle);
  EXPECT_EQ(model.Evaluate(hpo, q1).approach, 0.0);
  EXPECT_TRUE(std::isinf(model.Evaluate(hpo, q1).cost));
  // ... but the same box as the object does not block the approach.
  World with_object({box({0, 0, 0.15}, true)});
  ContactQuery q2(with_object);
  EXPECT_EQ(model.Evaluate(hpo, q2).approach, 1.0);
  EXPECT_TRUE(std::isfinite(model.Evaluate(hpo, q2).cost));
  // And an obstacle beside the cylinder's radius does not either.
  World beside({box({0.067 + 0.05 + 0.002, 0, 0.15}, false)});
  ContactQuery q3(beside);
  EXPECT_EQ(model.Evaluate(hpo, q3).approach, 1.0);
}

// A plane of object samples z = 0 (normal +z) on a 1 cm grid, and a hand whose one sample sits
// `below` under it at H's origin (H's +z = approach = -z of the world, looking down).
struct PlaneCase {
  DirectedPoints object;
  Hpo hpo;
  PlaneCase() {
    for (int i = -5; i <= 5; ++i)
      for (int j = -5; j <= 5; ++j) object.push_back(Dp({0.01 * i, 0.01 * j, 0}, {0, 0, 1}));
    hpo.q = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()));
  }
};

TEST(CostModel, DepthIsTheDeepestHandSampleBelowItsMatchedSurface) {
  PlaneCase c;
  // Hand samples (in H, whose +z is world -z) 3 mm and 12 mm in front of H: with H 5 mm above the
  // plane, one is 2 mm above it and one 7 mm below.
  const HandSamples hand = MakeHand({Dp({0, 0, 0.003}, {0, 0, 1}), Dp({0.02, 0, 0.012}, {0, 0, 1})}, {false, false});
  const CostModel model(c.object, std::vector<char>(c.object.size(), 0), hand, kCylinder, CostParams{});
  c.hpo.p = Eigen::Vector3d(0, 0, 0.005);
  EXPECT_NEAR(model.Fit(c.hpo).depth, 0.007, 1e-12);
  c.hpo.p.z() = 0.05;  // both above: no depth
  EXPECT_LE(model.Fit(c.hpo).depth, 0.0);
}

TEST(CostModel, PenetrationIsTheDeepestProbeBelowTheTrueSurfaceBeyondTheTolerance) {
  PlaneCase c;
  const size_t surface = c.object.size();
  // Convex-hull samples 30 mm above the plane's x >= 20 mm half: probes below them are not in the
  // object, which is below the plane.
  for (int i = 2; i <= 5; ++i) c.object.push_back(Dp({0.01 * i, 0, 0.03}, {0, 0, 1}));
  const HandSamples hand = MakeHand({Dp({0, 0, 0.005}, {0, 0, 1})}, {false});
  // Probes in H (whose +z is world -z): with H 5 mm above the plane, 7 mm and 3 mm below it, and
  // one 20 mm above it, 10 mm under the hull samples (counted, 9 mm, if they were the object's).
  const DirectedPoints probes{Dp({0.01, 0, 0.012}, {1, 0, 0}), Dp({-0.02, 0, 0.008}, {0, 1, 0}),
                              Dp({0.03, 0, -0.015}, {0, 0, -1})};
  CostParams params;
  params.penetration_weight = 2;
  params.penetration_tolerance = 0.001;
  CostModel model(c.object, std::vector<char>(c.object.size(), 0), hand, kCylinder, params, surface);
  c.hpo.p = Eigen::Vector3d(0, 0, 0.005);
  const CostTerms without = model.Fit(c.hpo);  // no probes yet: not counted
  EXPECT_EQ(without.penetration, 0.0);
  EXPECT_EQ(without.cost, without.fit);
  model.SetPenetrationProbes(probes);
  const CostTerms with = model.Fit(c.hpo);
  EXPECT_NEAR(with.penetration, 0.007 - 0.001, 1e-12);
  EXPECT_NEAR(with.cost, with.fit + 2 * 0.006, 1e-12);
  EXPECT_EQ(with.fit, without.fit);  // F is the grasping side's alone
  c.hpo.p.z() = 0.0115;  // the deepest probe 0.5 mm below the plane: within the tolerance
  EXPECT_EQ(model.Fit(c.hpo).penetration, 0.0);
  c.hpo.p.z() = 0.0095;  // 2.5 mm below: 1.5 mm beyond it
  EXPECT_NEAR(model.Fit(c.hpo).penetration, 0.0015, 1e-12);
  // A weight of 0 (the paper's) counts nothing, probes or not.
  params.penetration_weight = 0;
  CostModel off(c.object, std::vector<char>(c.object.size(), 0), hand, kCylinder, params, surface);
  off.SetPenetrationProbes(probes);
  c.hpo.p.z() = 0.005;
  EXPECT_EQ(off.Fit(c.hpo).penetration, 0.0);
  EXPECT_EQ(off.Fit(c.hpo).cost, off.Fit(c.hpo).fit);
}

TEST(CostModel, FitAtBackoffMovesTheCandidateWhereRefinementWillPutIt) {
  PlaneCase c;
  const HandSamples hand = MakeHand({Dp({0, 0, 0.012}, {0, 0, 1})}, {false});
  CostParams params;
  World empty({});
  ContactQuery query(empty);
  c.hpo.p = Eigen::Vector3d(0, 0, 0.005);  // the sample 7 mm below the plane
  const CostModel paper(c.object, std::vector<char>(c.object.size(), 0), hand, kCylinder, params);
  const Candidate same = paper.Assess(c.hpo, query);
  EXPECT_EQ(same.hpo.p, c.hpo.p);
  EXPECT_NEAR(same.terms.fit, 0.007, 1e-12);
  params.fit_at = "backoff";
  const CostModel moved(c.object, std::vector<char>(c.object.size(), 0), hand, kCylinder, params);
  const Candidate out = moved.Assess(c.hpo, query);
  // Backed off along -approach (world +z) by 7 mm: the sample now lies on the plane.
  EXPECT_NEAR((out.hpo.p - Eigen::Vector3d(0, 0, 0.012)).norm(), 0, 1e-12);
  EXPECT_NEAR(out.terms.fit, 0.0, 1e-12);
  EXPECT_TRUE(out.hpo.q.isApprox(c.hpo.q));
}

TEST(CostModel, ApproachAtBackoffIsBlockedByWhatLiesBehindTheHand) {
  PlaneCase c;
  // The sample 120 mm in front of H with H 20 mm above the plane: 100 mm deep, more than the
  // cylinder's 80 mm, so the path is tested in two placements (backed off 80, then 100 mm). An
  // obstacle 185-195 mm above the plane is beyond the cylinder at the pose (z 20-100 mm) and at
  // the first placement (z 100-180 mm), inside it only at the last (z 120-200 mm).
  const HandSamples hand = MakeHand({Dp({0, 0, 0.120}, {0, 0, 1})}, {false});
  auto g = std::make_shared<BodyGeometry>();
  g->primitive = Primitive::Box({0.05, 0.05, 0.01});
  g->surface = Tessellate(*g->primitive);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(0, 0, 0.190);
  World world({WorldBody{g, X, false}});
  ContactQuery query(world);
  c.hpo.p = Eigen::Vector3d(0, 0, 0.020);
  CostParams params;
  const CostModel paper(c.object, std::vector<char>(c.object.size(), 0), hand, kCylinder, params);
  EXPECT_EQ(paper.Evaluate(c.hpo, query).approach, 1.0);
  params.approach_check = "backoff";
  const CostModel backoff(c.object, std::vector<char>(c.object.size(), 0), hand, kCylinder, params);
  const CostTerms t = backoff.Evaluate(c.hpo, query);
  EXPECT_EQ(t.approach, 0.0);
  EXPECT_TRUE(std::isinf(t.cost));
  // Higher up, out of reach of the backed-off cylinder too, nothing blocks.
  X.translation().z() = 0.207;
  World higher({WorldBody{g, X, false}});
  ContactQuery q2(higher);
  EXPECT_EQ(backoff.Evaluate(c.hpo, q2).approach, 1.0);
}

TEST(CostModel, HullSamplesAreMatchedByTheFixedPartOnlyWhenAsked) {
  // Object: one surface sample at the origin and one hull sample 1 cm above it (same normal).
  const DirectedPoints object{Dp({0, 0, 0}, {0, 0, 1}), Dp({0, 0, 0.01}, {0, 0, 1})};
  // Two hand samples at the hull sample: a finger's and the palm's.
  HandSamples hand = MakeHand({Dp({0, 0, 0}, {0, 0, -1}), Dp({0, 0, 0}, {0, 0, -1})}, {false, false});
  hand.fixed = {false, true};
  Hpo hpo;
  hpo.p = Eigen::Vector3d(0, 0, 0.01);
  CostParams params;
  const CostModel any(object, {0, 0}, hand, kCylinder, params, 1);
  EXPECT_EQ(any.MatchIndices(hpo, false), (std::vector<int>{1, 1}));
  EXPECT_NEAR(any.Fit(hpo).fit, 0.0, 1e-12);
  params.hull_matches = "fixed_part";
  const CostModel palm_only(object, {0, 0}, hand, kCylinder, params, 1);
  EXPECT_EQ(palm_only.MatchIndices(hpo, false), (std::vector<int>{0, 1}));
  EXPECT_NEAR(palm_only.Fit(hpo).fit, 0.005, 1e-12);  // (1 cm + 0) / 2
}

// Kolmogorov–Smirnov statistic of samples against U[0, 1].
double KsUniform(std::vector<double> u) {
  std::sort(u.begin(), u.end());
  double d = 0;
  const double n = static_cast<double>(u.size());
  for (size_t i = 0; i < u.size(); ++i) d = std::max({d, (i + 1) / n - u[i], u[i] - i / n});
  return d;
}

TEST(Seeds, EquationOneProportionalChoiceUniformHeightAndRoll) {
  Rng rng(testing::TestSeed(5));
  // Ten samples, CylCM from 0.05 to 0.2; those at or below the cylinder's length are never drawn.
  DirectedPoints samples;
  std::vector<double> cylcm;
  for (int i = 0; i < 10; ++i) {
    samples.push_back(Dp({0.01 * i, 0.02 * i, 0}, rng.UniformRotation() * Eigen::Vector3d::UnitZ()));
    cylcm.push_back(0.05 + 0.15 * i / 9);
  }
  const double l_max = 0.12;
  const int n = 40000;
  std::vector<int> chosen;
  const std::vector<Hpo> seeds = DrawSeeds(samples, cylcm, kCylinder.length, l_max, n, rng, &chosen);
  ASSERT_EQ(seeds.size(), static_cast<size_t>(n));
  std::vector<int> counts(10, 0);
  std::vector<double> heights, rolls;
  for (int k = 0; k < n; ++k) {
    const DirectedPoint& s = samples[chosen[k]];
    ASSERT_GT(cylcm[chosen[k]], kCylinder.length);
    ++counts[chosen[k]];
    const Eigen::Isometry3d X = seeds[k].Pose();
    // Approach (H's +z) = -n; HPO_p = p + h l_max n with h in [0, 1].
    EXPECT_LT((X.linear().col(2) + s.n).norm(), 1e-9);
    const Eigen::Vector3d offset = X.translation() - s.p;
    const double h = offset.dot(s.n) / l_max;
    EXPECT_LT((offset - h * l_max * s.n).norm(), 1e-12);
    ASSERT_GE(h, 0.0);
    ASSERT_LE(h, 1.0);
    heights.push_back(h);
    const Eigen::Matrix3d roll = RotationZTo(-s.n).transpose() * X.linear();
    rolls.push_back((std::atan2(roll(1, 0), roll(0, 0)) + M_PI) / (2 * M_PI));
  }
  // Chi-square of the counts against CylCM-proportional probabilities (eligible samples only).
  double total = 0;
  for (int i = 0; i < 10; ++i)
    if (cylcm[i] > kCylinder.length) total += cylcm[i];
  double chi2 = 0;
  int dof = -1;
  for (int i = 0; i < 10; ++i) {
    if (cylcm[i] <= kCylinder.length) {
      EXPECT_EQ(counts[i], 0);
      continue;
    }
    const double expected = n * cylcm[i] / total;
    chi2 += (counts[i] - expected) * (counts[i] - expected) / expected;
    ++dof;
  }
  // 99.9 % quantile of chi-square with 7 degrees of freedom is 24.3.
  ASSERT_EQ(dof, 7);
  EXPECT_LT(chi2, 24.3);
  // KS at 99.9 %: 1.95 / sqrt(n).
  EXPECT_LT(KsUniform(heights), 1.95 / std::sqrt(n));
  EXPECT_LT(KsUniform(rolls), 1.95 / std::sqrt(n));
}

TEST(Seeds, NoEligibleSampleNoSeed) {
  Rng rng(1);
  EXPECT_TRUE(DrawSeeds({Dp({0, 0, 0}, {0, 0, 1})}, {0.05}, 0.08, 0.12, 10, rng).empty());
}

// Two-handed seeds (paper §VI): only pairs with opposing normals, both CylCM above the cylinder's
// length and a distance in [width - tolerance, width] are drawn, in proportion to the smaller
// CylCM; H at the midpoint with +x along the line (sides at random), a uniform roll about it.
TEST(Seeds, PairsOpposeFitTheWidthAndAreDrawnInProportionToTheSmallerCylcm) {
  Rng rng(testing::TestSeed(9));
  const double width = 0.32, tolerance = 0.10, angle = M_PI / 6, length = 0.03;
  DirectedPoints samples;
  std::vector<double> cylcm;
  auto add = [&](const Eigen::Vector3d& p, const Eigen::Vector3d& n, double c) {
    samples.push_back(Dp(p, n));
    cylcm.push_back(c);
  };
  // Left face x = -0.13 (normal -x) and right face x = +0.13 (normal +x): 0.26 apart, in range.
  for (int i = 0; i < 4; ++i) add({-0.13, 0.03 * i, 0}, {-1, 0, 0}, 0.05 + 0.02 * i);
  for (int i = 0; i < 3; ++i) add({0.13, 0.04 * i, 0.01}, {1, 0, 0}, 0.06 + 0.03 * i);
  add({0.13, 0.2, 0}, {1, 0, 0}, 0.02);                                          // CylCM below the length
  add({0.13, -0.05, 0}, Eigen::Vector3d(1, 1.2, 0).normalized(), 0.2);            // normal 50 deg off
  add({0.30, 0, 0}, {1, 0, 0}, 0.2);                                             // too far (d >= 0.43)
  add({-0.02, 0, 0.05}, {1, 0, 0}, 0.2);                                          // too close to the left face
  // Brute force: the eligible pairs and their weights.
  std::map<std::pair<int, int>, double> weight;
  double total = 0;
  for (size_t a = 0; a < samples.size(); ++a) {
    for (size_t b = a + 1; b < samples.size(); ++b) {
      const double d = (samples[a].p - samples[b].p).norm();
      const bool ok = cylcm[a] > length && cylcm[b] > length && samples[a].n.dot(samples[b].n) <= -std::cos(angle) &&
                      d >= width - tolerance && d <= width;
      if (!ok) continue;
      weight[{static_cast<int>(a), static_cast<int>(b)}] = std::min(cylcm[a], cylcm[b]);
      total += std::min(cylcm[a], cylcm[b]);
    }
  }
  ASSERT_EQ(weight.size(), 12u);  // the 4 x 3 face pairs, nothing else
  const int n = 40000;
  long long pairs = 0;
  const std::vector<Hpo> seeds = DrawPairSeeds(samples, cylcm, length, width, angle, tolerance, n, rng, &pairs);
  EXPECT_EQ(pairs, 12);
  ASSERT_EQ(seeds.size(), static_cast<size_t>(n));
  std::map<std::pair<int, int>, int> counts;
  int left_on_the_left_face = 0;
  std::vector<double> rolls;
  for (const Hpo& seed : seeds) {
    const Eigen::Isometry3d X = seed.Pose();
    ASSERT_LT((X.linear().transpose() * X.linear() - Eigen::Matrix3d::Identity()).norm(), 1e-9);
    ASSERT_NEAR(X.linear().determinant(), 1.0, 1e-9);
    const Eigen::Vector3d x = X.linear().col(0), c = X.translation();
    // Which pair: the two samples at the ends of the line through c along x.
    int found_left = -1, found_right = -1;
    for (size_t i = 0; i < samples.size(); ++i) {
      const Eigen::Vector3d r = samples[i].p - c;
      if ((r - r.dot(x) * x).norm() > 1e-9) continue;
      (r.dot(x) < 0 ? found_left : found_right) = static_cast<int>(i);
    }
    ASSERT_GE(found_left, 0);
    ASSERT_GE(found_right, 0);
    const double d = (samples[found_left].p - samples[found_right].p).norm();
    ASSERT_LT((c - 0.5 * (samples[found_left].p + samples[found_right].p)).norm(), 1e-12);
    // The hands, width apart along x about c, sit (width - d) / 2 outside their points.
    EXPECT_NEAR((c - 0.5 * width * x - samples[found_left].p).norm(), 0.5 * (width - d), 1e-12);
    ++counts[{std::min(found_left, found_right), std::max(found_left, found_right)}];
    left_on_the_left_face += samples[found_left].p.x() < 0;
    const Eigen::Vector3d u = x.unitOrthogonal(), v = x.cross(u), z = X.linear().col(2);
    rolls.push_back((std::atan2(z.dot(v), z.dot(u)) + M_PI) / (2 * M_PI));
  }
  double chi2 = 0;
  for (const auto& [pair, w] : weight) {
    const double expected = n * w / total;
    chi2 += (counts[pair] - expected) * (counts[pair] - expected) / expected;
  }
  EXPECT_EQ(counts.size(), weight.size());  // no other pair was ever drawn
  EXPECT_LT(chi2, 31.3);                    // 99.9 % quantile of chi-square, 11 degrees of freedom
  // Left and right assigned at random: a binomial(n, 1/2), within 4 standard deviations.
  EXPECT_NEAR(left_on_the_left_face, n / 2, 4 * std::sqrt(n / 4.0));
  EXPECT_LT(KsUniform(rolls), 1.95 / std::sqrt(n));
}

TEST(Seeds, NoEligiblePairNoSeed) {
  Rng rng(1);
  long long pairs = -1;
  // Opposing normals but 0.5 m apart, beyond a 0.32 m width.
  EXPECT_TRUE(DrawPairSeeds({Dp({-0.25, 0, 0}, {-1, 0, 0}), Dp({0.25, 0, 0}, {1, 0, 0})}, {0.1, 0.1}, 0.03, 0.32, 0.5, 0.1,
                            10, rng, &pairs)
                  .empty());
  EXPECT_EQ(pairs, 0);
}

// X with a pair's two wrist cylinders: blocked when either meets an obstacle, not by what lies
// between the hands (where one hand's single cylinder at H would be).
TEST(CostModel, ApproachWithTwoCylindersIsBlockedBehindEitherHandOnly) {
  auto box = [](const Eigen::Vector3d& centre) {
    auto g = std::make_shared<BodyGeometry>();
    g->primitive = Primitive::Box({0.02, 0.02, 0.02});
    g->surface = Tessellate(*g->primitive);
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = centre;
    return WorldBody{g, X, false};
  };
  // The hands 0.40 apart along H's x, each cylinder's +z facing the other hand.
  const BoundingCylinder wrist{0.061, 0.030};
  PlacedCylinder left{Eigen::Isometry3d::Identity(), wrist}, right{Eigen::Isometry3d::Identity(), wrist};
  left.X_HC.linear() = RotationZTo(Eigen::Vector3d::UnitX());
  left.X_HC.translation() = Eigen::Vector3d(-0.2, 0, 0);
  right.X_HC.linear() = RotationZTo(-Eigen::Vector3d::UnitX());
  right.X_HC.translation() = Eigen::Vector3d(0.2, 0, 0);
  const DirectedPoints object{Dp({0, 0, 0}, {0, 0, 1})};
  const HandSamples hand = MakeHand({Dp({0, 0, 0.01}, {0, 0, 1})}, {true});
  const CostModel pair(object, {0}, hand, std::vector<PlacedCylinder>{left, right}, CostParams{});
  const CostModel one(object, {0}, hand, wrist, CostParams{});
  const Hpo at_origin;
  auto approach = [&](const CostModel& model, const Eigen::Vector3d& obstacle) {
    World world({box(obstacle)});
    ContactQuery query(world);
    return model.Evaluate(at_origin, query).approach;
  };
  EXPECT_EQ(approach(pair, {0.215, 0, 0}), 0.0);   // behind the right hand
  EXPECT_EQ(approach(pair, {-0.215, 0, 0}), 0.0);  // behind the left hand
  EXPECT_EQ(approach(pair, {0.27, 0, 0}), 1.0);    // beyond the right cylinder's far end (x 0.2 .. 0.23)
  EXPECT_EQ(approach(pair, {0.238, 0, 0}), 0.0);   // its last 2 mm (a cylinder placed off its own axis would end at 0.215)
  EXPECT_EQ(approach(pair, {0.185, 0, 0}), 1.0);   // in front of the right hand (the same misplaced one would start at 0.185)
  EXPECT_EQ(approach(pair, {0, 0, -0.02}), 1.0);   // between the hands: no cylinder there ...
  EXPECT_EQ(approach(one, {0, 0, -0.02}), 0.0);    // ... where one hand's would be
  EXPECT_EQ(approach(pair, {0.2, 0.05, 0}), 0.0);  // within the right cylinder's radius
  EXPECT_EQ(approach(pair, {0.2, 0.08, 0}), 1.0);  // outside it (0.061 + 0.01)
}

TEST(Ga, CrossoverSwapsOrientationAndPosition) {
  Hpo a, b;
  a.p = Eigen::Vector3d(1, 2, 3);
  a.q = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()));
  b.p = Eigen::Vector3d(-1, -2, -3);
  b.q = Eigen::Quaterniond(Eigen::AngleAxisd(1.1, Eigen::Vector3d::UnitY()));
  const auto [c, d] = Crossover(a, b);
  EXPECT_EQ(c.q.coeffs(), a.q.coeffs());
  EXPECT_EQ(c.p, b.p);
  EXPECT_EQ(d.q.coeffs(), b.q.coeffs());
  EXPECT_EQ(d.p, a.p);
}

TEST(Ga, MutationRatesBoundsAndUnitQuaternions) {
  Rng rng(testing::TestSeed(6));
  const GaParams params;
  Hpo base;
  base.p = Eigen::Vector3d(0.1, -0.2, 0.3);
  base.q = Eigen::Quaterniond(0.5, 0.5, 0.5, 0.5);
  const int n = 40000;
  int position_changed = 0, quaternion_untouched = 0;
  for (int k = 0; k < n; ++k) {
    const Hpo m = Mutate(base, params, rng);
    EXPECT_NEAR(m.q.norm(), 1.0, 1e-12);
    for (int a = 0; a < 3; ++a) {
      const double delta = m.p[a] - base.p[a];
      EXPECT_LE(std::abs(delta), params.position_mutation + 1e-15);
      position_changed += delta != 0;
    }
    quaternion_untouched += (m.q.coeffs() - base.q.coeffs()).norm() < 1e-15;
    // A perturbed component moves by at most 0.1 before renormalisation: the result stays close.
    EXPECT_LT((m.q.coeffs() - base.q.coeffs()).norm(), 0.45);
  }
  // Per-value probability 0.25: position values, and all four quaternion values untouched 0.75^4.
  const double p_hat = position_changed / (3.0 * n);
  EXPECT_NEAR(p_hat, 0.25, 4 * std::sqrt(0.25 * 0.75 / (3.0 * n)));
  const double untouched = quaternion_untouched / static_cast<double>(n);
  EXPECT_NEAR(untouched, std::pow(0.75, 4), 4 * std::sqrt(0.316 * 0.684 / n));
}

TEST(Ga, ConvergenceRuleStopsExactlyAsDefined) {
  // Four generations in a row with a relative change below 1e-4.
  EXPECT_FALSE(Converged({1.0, 0.5, 0.5, 0.5, 0.5}, 1e-4, 4));       // three unchanged steps
  EXPECT_TRUE(Converged({1.0, 0.5, 0.5, 0.5, 0.5, 0.5}, 1e-4, 4));   // four
  EXPECT_TRUE(Converged({1.0, 0.5, 0.49997, 0.49995, 0.49993, 0.49991}, 1e-4, 4));  // each below 1e-4
  EXPECT_FALSE(Converged({1.0, 0.5, 0.5, 0.4999, 0.4999, 0.4999}, 1e-4, 4));        // 2e-4 breaks it
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(Converged({inf, inf, inf, inf, inf}, 1e-4, 4));
  EXPECT_FALSE(Converged({inf, inf, inf, inf, 0.5}, 1e-4, 4));
}

// The searches of F start from the previous hand sample's match; they must find the very sample
// a search from nothing finds.
TEST(CostModel, WarmStartedMatchesAreTheColdNearest) {
  Rng rng(testing::TestSeed(11));
  const DirectedPoints object = RandomPoints(2000, rng);
  const DirectedPoints hand = RandomPoints(80, rng, 0.05);
  const CostModel model(object, std::vector<char>(object.size(), 0), MakeHand(hand, std::vector<bool>(hand.size(), true)),
                        kCylinder, CostParams{});
  for (int k = 0; k < 30; ++k) {
    Hpo hpo;
    hpo.p = Eigen::Vector3d(rng.Uniform(-0.1, 0.1), rng.Uniform(-0.1, 0.1), rng.Uniform(-0.1, 0.1));
    hpo.q = rng.UniformRotation();
    const Eigen::Isometry3d X = hpo.Pose();
    const std::vector<int> warm = model.MatchIndices(hpo, false);
    ASSERT_EQ(warm.size(), hand.size());
    double sum = 0;
    for (size_t i = 0; i < hand.size(); ++i) {
      double distance = 0;
      EXPECT_EQ(warm[i], model.Nearest(X * hand[i].p, -(X.linear() * hand[i].n), &distance));
      sum += distance;
    }
    EXPECT_EQ(model.Fit(hpo).fit, sum / hand.size());  // bit for bit: same matches, same order
  }
}

// Below the cutoff the terms are exactly Fit's; at or above it either those or a cut whose cost
// is a lower bound of the true cost that reaches the cutoff.
TEST(CostModel, FitWithACutoffIsExactBelowItAndALowerBoundAtOrAboveIt) {
  Rng rng(testing::TestSeed(12));
  const DirectedPoints object = RandomPoints(1500, rng);
  std::vector<char> unsafe(object.size());
  for (size_t i = 0; i < unsafe.size(); ++i) unsafe[i] = rng.Uniform() < 0.3;
  const DirectedPoints hand = RandomPoints(60, rng, 0.05);
  std::vector<bool> distal(hand.size());
  for (size_t i = 0; i < hand.size(); ++i) distal[i] = i % 4 == 0;
  CostParams params;
  params.match_radius = 0.03;  // some matches count in S
  int cuts = 0, exact_above = 0;
  for (const std::string safety_set : {"nearest", "radius"}) {
    for (const std::string fit_set : {"min", "all"}) {
      params.safety_set = safety_set;
      params.fit_set = fit_set;
      const CostModel model(object, unsafe, MakeHand(hand, distal), kCylinder, params);
      for (int k = 0; k < 40; ++k) {
        Hpo hpo;
        hpo.p = Eigen::Vector3d(rng.Uniform(-0.08, 0.08), rng.Uniform(-0.08, 0.08), rng.Uniform(-0.08, 0.08));
        hpo.q = rng.UniformRotation();
        const CostTerms exact = model.Fit(hpo);
        ASSERT_FALSE(exact.cut);
        for (double factor : {0.3, 0.7, 0.95, 1.0, 1.05, 2.0}) {
          const double cutoff = factor * exact.cost;
          const CostTerms t = model.Fit(hpo, cutoff);
          if (exact.cost < cutoff || !t.cut) {
            EXPECT_FALSE(t.cut);
            EXPECT_EQ(t.cost, exact.cost);
            EXPECT_EQ(t.fit, exact.fit);
            EXPECT_EQ(t.safety, exact.safety);
            EXPECT_EQ(t.distal_set, exact.distal_set);
            EXPECT_EQ(t.depth, exact.depth);
            exact_above += exact.cost >= cutoff;
          } else {
            ++cuts;
            EXPECT_GE(t.cost, cutoff);
            EXPECT_LE(t.cost, exact.cost);
            EXPECT_TRUE(std::isnan(t.fit));
          }
        }
      }
    }
  }
  EXPECT_GT(cuts, 100);  // the cut was taken, often
  EXPECT_GT(exact_above, 0);  // and at the cutoff itself a full sum may be needed
}

// RunGa remembers repeated children and cuts hopeless ones short; every generation's ranking, the
// stopping point and the final population must be those of the plain algorithm (SPEC §3.5),
// written out here with the same operators and draws.
TEST(Ga, RepeatsAndCutoffsLeaveTheRunExactlyThePlainAlgorithms) {
  Rng rng(testing::TestSeed(13));
  const DirectedPoints object = RandomPoints(1200, rng, 0.06);
  std::vector<char> unsafe(object.size());
  for (size_t i = 0; i < unsafe.size(); ++i) unsafe[i] = rng.Uniform() < 0.2;
  const DirectedPoints hand = RandomPoints(40, rng, 0.04);
  std::vector<bool> distal(hand.size());
  for (size_t i = 0; i < hand.size(); ++i) distal[i] = i % 3 == 0;
  auto g = std::make_shared<BodyGeometry>();
  g->primitive = Primitive::Box({0.05, 0.05, 0.05});
  g->surface = Tessellate(*g->primitive);
  Eigen::Isometry3d X_obstacle = Eigen::Isometry3d::Identity();
  X_obstacle.translation() = Eigen::Vector3d(0, 0, 0.15);
  const World world({WorldBody{g, X_obstacle, false}});
  for (const std::string fit_at : {"pose", "backoff"}) {
    CostParams params;
    params.fit_at = fit_at;
    const CostModel model(object, unsafe, MakeHand(hand, distal), kCylinder, params);
    GaParams ga;
    ga.population = 40;
    ga.convergence_top = 8;
    ga.position_mutation = 0.002;  // small steps: a converging run, where repeats and cuts happen
    ga.quaternion_mutation = 0.01;
    std::vector<Hpo> seeds;
    for (int i = 0; i < ga.population; ++i) {
      Hpo h;
      h.p = Eigen::Vector3d(rng.Uniform(-0.08, 0.08), rng.Uniform(-0.08, 0.08), rng.Uniform(-0.08, 0.08));
      h.q = rng.UniformRotation();
      seeds.push_back(h);
    }
    ContactQuery query(world);
    Rng a(5), b(5);
    const GaResult fast = RunGa(model, seeds, ga, a, query);

    // The plain algorithm.
    auto sort = [](std::vector<Candidate>* p) {
      std::stable_sort(p->begin(), p->end(), [](const Candidate& x, const Candidate& y) { return x.terms.cost < y.terms.cost; });
    };
    auto watched = [&](const std::vector<Candidate>& p) {
      double sum = 0;
      for (int i = 0; i < ga.convergence_top; ++i) sum += p[i].terms.cost;
      return sum / ga.convergence_top;
    };
    std::vector<Candidate> population;
    for (const Hpo& s : seeds) population.push_back(model.Assess(s, query));
    sort(&population);
    std::vector<double> history{watched(population)};
    const size_t parents = population.size() / 2;
    int generations = 0;
    while (!Converged(history, ga.convergence_tolerance, ga.convergence_generations) && generations < ga.max_generations) {
      ++generations;
      std::vector<Candidate> next(population.begin(), population.begin() + parents);
      while (next.size() < population.size()) {
        const size_t i = b.UniformIndex(parents);
        size_t j = b.UniformIndex(parents - 1);
        if (j >= i) ++j;
        auto [c, d] = Crossover(next[i].hpo, next[j].hpo);
        for (Hpo child : {c, d}) {
          if (next.size() >= population.size()) break;
          next.push_back(model.Assess(Mutate(child, ga, b), query));
        }
      }
      population = std::move(next);
      sort(&population);
      history.push_back(watched(population));
    }

    EXPECT_EQ(fast.generations, generations) << fit_at;
    EXPECT_EQ(fast.best_history, history) << fit_at;
    ASSERT_EQ(fast.population.size(), population.size());
    for (size_t k = 0; k < population.size(); ++k) {
      EXPECT_EQ(fast.population[k].terms.cost, population[k].terms.cost) << fit_at << " rank " << k;
      EXPECT_EQ(fast.population[k].hpo.p, population[k].hpo.p) << fit_at << " rank " << k;
      EXPECT_EQ(fast.population[k].hpo.q.coeffs(), population[k].hpo.q.coeffs()) << fit_at << " rank " << k;
      EXPECT_FALSE(fast.population[k].terms.cut);
    }
    EXPECT_GT(fast.cut, 0) << fit_at;  // the cutoff was exercised
    EXPECT_GT(generations, 5) << fit_at;
  }
}

TEST(Snap, RigidFitRecoversAKnownTransformAndNeverReflects) {
  Rng rng(testing::TestSeed(7));
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = rng.UniformRotation().toRotationMatrix();
    X.translation() = Eigen::Vector3d(rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(-1, 1));
    std::vector<Eigen::Vector3d> a, b;
    // Every other trial uses coplanar points: the SVD's third direction is then free, and the
    // naive V·Uᵀ is a reflection half of the time.
    for (int i = 0; i < 12; ++i) {
      const Eigen::Vector3d p(rng.Uniform(-0.1, 0.1), rng.Uniform(-0.1, 0.1), trial % 2 ? 0.0 : rng.Uniform(-0.1, 0.1));
      a.push_back(p);
      b.push_back(X * p);
    }
    const Eigen::Isometry3d fit = RigidFit(a, b);
    EXPECT_NEAR(fit.linear().determinant(), 1.0, 1e-12);
    EXPECT_LT((fit.linear() - X.linear()).norm(), 1e-9) << "trial " << trial;
    EXPECT_LT((fit.translation() - X.translation()).norm(), 1e-9) << "trial " << trial;
  }
}

TEST(Snap, UsesTheSampleSetThatGaveTheFit) {
  // Fingertip samples match object samples after a known 5 mm shift; the other samples' nearest
  // object samples would pull elsewhere. Snap must move the hand by exactly the shift.
  DirectedPoints hand, object;
  std::vector<bool> distal;
  const Eigen::Vector3d shift(0.005, -0.002, 0.001);
  for (int i = 0; i < 6; ++i) {
    const Eigen::Vector3d p(0.02 * std::cos(i), 0.02 * std::sin(i), 0.01 * i);
    hand.push_back(Dp(p, {0, 0, 1}));
    distal.push_back(true);
    object.push_back(Dp(p + shift, {0, 0, -1}));
  }
  for (int i = 0; i < 30; ++i) {
    hand.push_back(Dp({0.5 + 0.01 * i, 0, 0}, {0, 0, 1}));  // far from everything
    distal.push_back(false);
  }
  const CostModel model(object, std::vector<char>(object.size(), 0), MakeHand(hand, distal), kCylinder, CostParams{});
  Candidate c{Hpo{}, model.Fit(Hpo{})};
  ASSERT_TRUE(c.terms.distal_set);
  const Hpo snapped = Snap(model, c);
  EXPECT_LT((snapped.p - shift).norm(), 1e-9);
  EXPECT_LT(Eigen::AngleAxisd(snapped.q).angle(), 1e-9);
  EXPECT_NEAR(model.Fit(snapped).fit, 0.0, 1e-9);
}

}  // namespace
}  // namespace graspsynth
