// Force closure: analytic grasps on a unit sphere, and the LP against a 6-D convex hull oracle.
#include "forceclosure/force_closure.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/pose.h"

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

namespace graspsynth {
namespace {

using V = Eigen::Vector3d;

// μ = 0.75, ρ = 8: the paper's values.
ForceClosureOptions Paper() { return ForceClosureOptions{}; }

// Contacts at unit-sphere points p_i, each pushing towards the centre.
std::vector<ContactPoint> Inward(const std::vector<V>& points) {
  std::vector<ContactPoint> contacts;
  for (const V& p : points) contacts.push_back({p.normalized(), -p.normalized()});
  return contacts;
}

TEST(ForceClosureTest, OptionsMatchTheParamsDefaults) {
  const ForceClosureOptions o;
  EXPECT_EQ(o.friction, 0.75);
  EXPECT_EQ(o.pyramid_edges, 8);
}

TEST(ForceClosureTest, WrenchMatrixColumns) {
  const auto contacts = Inward({V(1, 0, 0)});
  const Eigen::MatrixXd W = WrenchMatrix(contacts, V::Zero(), 2.0, Paper());
  ASSERT_EQ(W.rows(), 6);
  ASSERT_EQ(W.cols(), 8);
  for (int e = 0; e < 8; ++e) {
    const V f = W.col(e).head<3>(), tau = W.col(e).tail<3>();
    EXPECT_NEAR(f.norm(), 1.0, 1e-12);
    // On the friction cone's boundary: angle atan(μ) from the normal.
    EXPECT_NEAR(f.dot(V(-1, 0, 0)), 1.0 / std::sqrt(1 + 0.75 * 0.75), 1e-12);
    // Torque (p - centre) × f / radius.
    EXPECT_TRUE(tau.isApprox(V(1, 0, 0).cross(f) / 2.0, 1e-12));
  }
  // The pyramid edges are spread evenly: they sum to a multiple of the normal.
  const V sum = W.topRows<3>().rowwise().sum();
  EXPECT_NEAR(sum.y(), 0, 1e-12);
  EXPECT_NEAR(sum.z(), 0, 1e-12);
}

TEST(ForceClosureTest, TooFewContacts) {
  const auto r = TestForceClosure(Inward({V(1, 0, 0)}), V::Zero(), 1.0, Paper());
  EXPECT_FALSE(r.in_force_closure);
  EXPECT_EQ(r.reason, "too_few_contacts");
}

// Two antipodal contacts: every force passes through the line joining them, so no combination
// gives a torque about that line; the wrenches span only 5 dimensions. Inside that 5-D subspace the
// origin is in the relative interior (the uniform combination is already balanced: each pyramid's
// edges sum to a multiple of its normal, and the two normals cancel), so the LP alone, which only
// asks for W λ = 0 with every λ_i ≥ t, reaches its maximum m·t = 1. That is why the rank test must
// come first.
TEST(ForceClosureTest, AntipodalPairIsRankDeficient) {
  const auto contacts = Inward({V(1, 0, 0), V(-1, 0, 0)});
  const auto r = TestForceClosure(contacts, V::Zero(), 1.0, Paper());
  EXPECT_FALSE(r.in_force_closure);
  EXPECT_EQ(r.rank, 5);
  EXPECT_EQ(r.reason, "rank_deficient");
  const Eigen::MatrixXd W = WrenchMatrix(contacts, V::Zero(), 1.0, Paper());
  EXPECT_EQ(WrenchRank(W, 1e-9), 5);
  // No wrench has a torque about x.
  EXPECT_LT(W.row(3).cwiseAbs().maxCoeff(), 1e-15);
  const InteriorLp lp = InteriorLpGlpk(W);
  EXPECT_EQ(lp.status, InteriorLp::Status::kOptimal);
  EXPECT_NEAR(lp.value, 1.0, 1e-9);
}

// Three contacts 120° apart on the equator, pushing at the centre. Forces along z at three
// non-collinear points give any (f_z, τ_x, τ_y); normal and in-plane tangential forces give any
// (f_x, f_y, τ_z) — the tangential friction forces at distance R from the axis are what resist a
// torque about the plane's normal, up to μ·N·R per contact, and N can be made as large as needed
// by squeezing (the three normal forces balance each other). So the grasp matrix has rank 6 and
// there is an internal force strictly inside every friction cone: force closure (for any μ > 0;
// frictionless, three in-plane forces through the centre give no torque and no f_z at all).
TEST(ForceClosureTest, ThreeContactsOnTheEquatorAreInForceClosure) {
  std::vector<V> points;
  for (int i = 0; i < 3; ++i) points.emplace_back(std::cos(2 * M_PI * i / 3), std::sin(2 * M_PI * i / 3), 0);
  const auto r = TestForceClosure(Inward(points), V::Zero(), 1.0, Paper());
  EXPECT_TRUE(r.in_force_closure) << r.reason;
  EXPECT_EQ(r.rank, 6);
  EXPECT_EQ(r.reason, "ok");
  EXPECT_GT(r.lp_value, 0.1);
  // Small friction still closes; none does not (rank 2: three in-plane forces through the
  // centre span only f_x, f_y).
  ForceClosureOptions low = Paper();
  low.friction = 0.05;
  EXPECT_TRUE(TestForceClosure(Inward(points), V::Zero(), 1.0, low).in_force_closure);
  ForceClosureOptions none = Paper();
  none.friction = 0;
  const auto r0 = TestForceClosure(Inward(points), V::Zero(), 1.0, none);
  EXPECT_FALSE(r0.in_force_closure);
  EXPECT_EQ(r0.rank, 2);
}

TEST(ForceClosureTest, RegularTetrahedronIsInForceClosure) {
  const auto contacts = Inward({V(1, 1, 1), V(1, -1, -1), V(-1, 1, -1), V(-1, -1, 1)});
  const auto r = TestForceClosure(contacts, V::Zero(), 1.0, Paper());
  EXPECT_TRUE(r.in_force_closure) << r.reason;
  EXPECT_EQ(r.rank, 6);
  EXPECT_GT(r.lp_value, 0.1);
  // The answer does not depend on where the object is or how big it is.
  std::vector<ContactPoint> moved = contacts;
  for (ContactPoint& c : moved) c.p = V(3, -1, 2) + 0.04 * c.p;
  EXPECT_TRUE(TestForceClosure(moved, V(3, -1, 2), 0.04, Paper()).in_force_closure);
}

TEST(ForceClosureTest, CubeFaceCentresAreInForceClosure) {
  const auto contacts = Inward({V(1, 0, 0), V(-1, 0, 0), V(0, 1, 0), V(0, -1, 0), V(0, 0, 1), V(0, 0, -1)});
  const auto r = TestForceClosure(contacts, V::Zero(), 1.0, Paper());
  EXPECT_TRUE(r.in_force_closure) << r.reason;
  EXPECT_EQ(r.rank, 6);
  // Frictionless, all six forces pass through the centre: no torque.
  ForceClosureOptions none = Paper();
  none.friction = 0;
  EXPECT_EQ(TestForceClosure(contacts, V::Zero(), 1.0, none).rank, 3);
}

// Contacts on the upper hemisphere all pushing down (-z): every force has a negative z
// component, so no combination balances, and no upward force can be resisted. The wrenches span
// all six dimensions, so this is "origin_not_interior", not a rank problem and not a solver
// failure.
TEST(ForceClosureTest, ContactsAllPushingOneWayAreNot) {
  std::vector<ContactPoint> contacts;
  for (const V& p : {V(0.3, 0.2, 0.9), V(-0.5, 0.1, 0.8), V(0.1, -0.6, 0.7), V(-0.2, -0.3, 0.9)}) {
    contacts.push_back({p.normalized(), V(0, 0, -1)});
  }
  const auto r = TestForceClosure(contacts, V::Zero(), 1.0, Paper());
  EXPECT_FALSE(r.in_force_closure);
  EXPECT_EQ(r.rank, 6);
  EXPECT_EQ(r.reason, "origin_not_interior");
}

// The oracle: the origin is strictly inside the convex hull of the wrench columns (qhull in 6-D,
// every facet's offset negative). qhull fails on a degenerate (rank < 6) input: not inside.
struct HullAnswer {
  bool inside{false};
  double margin{0};  ///< the smallest distance of the origin to a facet (negative: outside)
  bool ok{false};    ///< qhull succeeded
};

HullAnswer OriginInsideHull(const Eigen::MatrixXd& W) {
  std::vector<coordT> coords(W.data(), W.data() + W.size());  // column-major: one point per column
  qhT qh_storage;
  qhT* qh = &qh_storage;
  FILE* errfile = std::fopen("/dev/null", "w");
  qh_zero(qh, errfile);
  char options[] = "qhull";
  const int exitcode = qh_new_qhull(qh, 6, static_cast<int>(W.cols()), coords.data(), False, options, nullptr, errfile);
  HullAnswer answer;
  if (exitcode == 0) {
    answer.ok = true;
    double margin = std::numeric_limits<double>::infinity();
    facetT* facet;
    FORALLfacets { margin = std::min(margin, -facet->offset); }
    answer.margin = margin;
    answer.inside = margin > 0;
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong, totlong;
  qh_memfreeshort(qh, &curlong, &totlong);
  std::fclose(errfile);
  return answer;
}

TEST(ForceClosureOracleTest, HullOracleOnTheAnalyticCases) {
  const auto tet = Inward({V(1, 1, 1), V(1, -1, -1), V(-1, 1, -1), V(-1, -1, 1)});
  EXPECT_TRUE(OriginInsideHull(WrenchMatrix(tet, V::Zero(), 1, Paper())).inside);
  const auto pair = Inward({V(1, 0, 0), V(-1, 0, 0)});
  EXPECT_FALSE(OriginInsideHull(WrenchMatrix(pair, V::Zero(), 1, Paper())).inside);
}

TEST(ForceClosureOracleTest, LpAgreesWithTheHullOnRandomContactSets) {
  Rng rng(20240601);
  int agree = 0, borderline = 0, in_closure = 0;
  const int trials = 200;
  for (int trial = 0; trial < trials; ++trial) {
    // k = 3..6 contacts in a spherical cap of random size around a random axis, each pushing
    // roughly inward (tilted up to 25° off the inward normal): a mix of closing and open grasps.
    const int k = 3 + trial % 4;
    const V axis = rng.UniformRotation() * V::UnitZ();
    const double cap = std::vector<double>{0.5, 1.0, 1.6, M_PI}[(trial / 4) % 4];
    std::vector<ContactPoint> contacts;
    while (static_cast<int>(contacts.size()) < k) {
      const V p = rng.UniformRotation() * V::UnitZ();
      if (std::acos(std::clamp(p.dot(axis), -1.0, 1.0)) > cap) continue;
      const V tilt = rng.UniformRotation() * V::UnitZ();
      const V d = (-p + std::tan(rng.Uniform(0, 25 * M_PI / 180)) * (tilt - tilt.dot(p) * p).normalized()).normalized();
      contacts.push_back({p, d});
    }
    const ForceClosureResult r = TestForceClosure(contacts, V::Zero(), 1.0, Paper());
    const HullAnswer hull = OriginInsideHull(WrenchMatrix(contacts, V::Zero(), 1.0, Paper()));
    in_closure += hull.inside;
    if (r.in_force_closure == hull.inside) {
      ++agree;
      continue;
    }
    // Borderline: the LP value or the hull margin is at the level of the tolerances.
    const bool near_boundary = std::abs(r.lp_value) < 1e-6 || (hull.ok && std::abs(hull.margin) < 1e-9);
    borderline += near_boundary;
    EXPECT_TRUE(near_boundary) << "trial " << trial << " k=" << k << ": LP says " << r.in_force_closure << " ("
                               << r.reason << ", rank " << r.rank << ", m·t " << r.lp_value << "), hull says "
                               << hull.inside << " (qhull ok " << hull.ok << ", margin " << hull.margin << ")";
  }
  // Both outcomes must occur, or the comparison proves little.
  EXPECT_GT(in_closure, trials / 5);
  EXPECT_LT(in_closure, trials - trials / 5);
  std::printf("[ oracle   ] %d of %d agree (%d borderline), %d in force closure\n", agree, trials, borderline,
              in_closure);
  EXPECT_EQ(agree + borderline, trials);
}

}  // namespace
}  // namespace graspsynth
