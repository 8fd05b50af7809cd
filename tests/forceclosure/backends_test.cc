// The force-closure backends against each other and against the hull: Ipopt's LP, GLPK's LP and
// the qhull convex hull of the same wrenches decide alike on random contact sets, and the
// Ferrari–Canny ε matches hand-derived values.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

#include "core/pose.h"
#include "forceclosure/force_closure.h"
#include "util/test_util.h"

namespace graspsynth {
namespace {

using V = Eigen::Vector3d;

TEST(Epsilon, CrossPolytopeIsOneOverRootSix) {
  // The 12 wrenches ±e_i: the hull is the 6-D cross-polytope, whose facets lie 1/√6 from the origin.
  Eigen::MatrixXd W(6, 12);
  W << Eigen::MatrixXd::Identity(6, 6), -Eigen::MatrixXd::Identity(6, 6);
  const HullTest hull = WrenchHullTest(W);
  ASSERT_TRUE(hull.hull_built);
  EXPECT_NEAR(hull.epsilon, 1.0 / std::sqrt(6.0), 1e-12);
  // Scaling the wrenches scales ε; shifting them off the origin removes closure.
  EXPECT_NEAR(WrenchHullTest(2.5 * W).epsilon, 2.5 / std::sqrt(6.0), 1e-12);
  Eigen::MatrixXd shifted = W;
  shifted.row(0).array() += 1.5;
  EXPECT_EQ(WrenchHullTest(shifted).epsilon, 0.0);
}

TEST(Epsilon, HypercubeIsOne) {
  // The 64 vertices (±1, …, ±1): facets at distance 1.
  Eigen::MatrixXd W(6, 64);
  for (int j = 0; j < 64; ++j)
    for (int r = 0; r < 6; ++r) W(r, j) = (j >> r) & 1 ? 1.0 : -1.0;
  EXPECT_NEAR(WrenchHullTest(W).epsilon, 1.0, 1e-12);
}

// Two pads pressing opposite faces x = ±0.03 of a box, each an n × n grid of contacts over
// |y|, |z| ≤ 0.01, the faces bent by `bend` (x = ±(0.03 − bend·(y² + z²)), normals to match).
std::vector<ContactPoint> Pads(int n, double bend) {
  std::vector<ContactPoint> contacts;
  for (int s : {1, -1}) {
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        const double y = -0.01 + 0.02 * i / (n - 1), z = -0.01 + 0.02 * j / (n - 1);
        const V p(s * (0.03 - bend * (y * y + z * z)), y, z);
        const V outward = V(s, s * 2 * bend * y, s * 2 * bend * z).normalized();
        contacts.push_back({p, -outward});
      }
    }
  }
  return contacts;
}

TEST(Epsilon, NearlyFlatPadsKeepTheFlatPadsEpsilon) {
  // A pad's grid of contacts on a flat face adds nothing to the hull of its four corners (each
  // wrench is affine in the contact point), and bending the face by 1e-4..1e-3 m⁻¹ moves the
  // contacts by < 1e-6 m: ε must stay that of the flat corners. Such nearly coplanar wrench sets
  // make qhull's merging fail ("wide facet" errors), as on real meshes' flat patches; a hull test
  // that gives up on them would call these firm grasps not in force closure.
  const ForceClosureOptions options;
  const V centre(0.001, 0.0002, -0.0003);
  const double radius = 0.05;
  const HullTest corners = WrenchHullTest(WrenchMatrix(Pads(2, 0), centre, radius, options));
  ASSERT_TRUE(corners.hull_built);
  ASSERT_GT(corners.epsilon, 0.1);
  for (int n : {3, 4, 5}) {
    for (double bend : {0.0, 1e-4, 1e-3}) {
      const std::vector<ContactPoint> pads = Pads(n, bend);
      ASSERT_TRUE(TestForceClosure(pads, centre, radius, options).in_force_closure) << n << " " << bend;
      const HullTest hull = WrenchHullTest(WrenchMatrix(pads, centre, radius, options));
      EXPECT_TRUE(hull.hull_built) << n << " × " << n << " contacts per pad, bend " << bend;
      EXPECT_NEAR(hull.epsilon, corners.epsilon, 1e-5) << n << " × " << n << " contacts per pad, bend " << bend;
    }
  }
}

TEST(ForceClosureCases, KnownAnswersWithBothBackends) {
  for (LpSolver solver : {LpSolver::kIpopt, LpSolver::kGlpk}) {
    ForceClosureOptions o;
    o.solver = solver;
    // One contact.
    EXPECT_EQ(TestForceClosure({{V(0, 0, 1), V(0, 0, -1)}}, V::Zero(), 1.0, o).reason, "too_few_contacts");
    // Two antipodal: rank 5.
    const ForceClosureResult two = TestForceClosure({{V(1, 0, 0), V(-1, 0, 0)}, {V(-1, 0, 0), V(1, 0, 0)}}, V::Zero(), 1.0, o);
    EXPECT_FALSE(two.in_force_closure);
    EXPECT_EQ(two.reason, "rank_deficient");
    // Three at 120° on the equator with friction: closure.
    std::vector<ContactPoint> three;
    for (int k = 0; k < 3; ++k) {
      const V p(std::cos(2 * M_PI * k / 3), std::sin(2 * M_PI * k / 3), 0);
      three.push_back({p, -p});
    }
    EXPECT_TRUE(TestForceClosure(three, V::Zero(), 1.0, o).in_force_closure);
    // Frictionless contacts on a pair of box faces: never closure.
    ForceClosureOptions frictionless = o;
    frictionless.friction = 0;
    std::vector<ContactPoint> faces;
    for (double y : {-0.02, 0.02})
      for (double z : {-0.02, 0.02}) {
        faces.push_back({V(0.05, y, z), V(-1, 0, 0)});
        faces.push_back({V(-0.05, y, z), V(1, 0, 0)});
      }
    EXPECT_FALSE(TestForceClosure(faces, V::Zero(), 0.1, frictionless).in_force_closure);
    // With friction the same box pinch is in closure.
    EXPECT_TRUE(TestForceClosure(faces, V::Zero(), 0.1, o).in_force_closure);
  }
}

// A random convex shape (an ellipsoid or a box) with k contacts on it pushing inward.
std::vector<ContactPoint> RandomContacts(Rng& rng, int k, V* centre, double* radius) {
  const Eigen::Matrix3d R = rng.UniformRotation().toRotationMatrix();
  const V size(rng.Uniform(0.02, 0.1), rng.Uniform(0.02, 0.1), rng.Uniform(0.02, 0.1));
  const V c(rng.Uniform(-0.1, 0.1), rng.Uniform(-0.1, 0.1), rng.Uniform(-0.1, 0.1));
  const bool box = rng.Uniform() < 0.5;
  std::vector<ContactPoint> contacts;
  for (int i = 0; i < k; ++i) {
    V p, n;
    if (box) {
      const int axis = static_cast<int>(rng.UniformIndex(3));
      const double side = rng.Uniform() < 0.5 ? -1.0 : 1.0;
      p = V(rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(-1, 1)).cwiseProduct(size);
      p[axis] = side * size[axis];
      n = V::Zero();
      n[axis] = side;
    } else {
      const V u = rng.UniformRotation() * V::UnitZ();
      p = u.cwiseProduct(size);
      n = u.cwiseQuotient(size).normalized();
    }
    contacts.push_back({c + R * p, -(R * n)});
  }
  *centre = c;
  *radius = size.norm();
  return contacts;
}

// 10,000 sets in four shards of 2,500 (so that CTest can run them side by side).
class ForceClosureBackends : public ::testing::TestWithParam<int> {};

TEST_P(ForceClosureBackends, IpoptGlpkAndTheHullAgree) {
  Rng rng = Rng(testing::TestSeed(2008)).Child(static_cast<uint64_t>(GetParam()));
  ForceClosureOptions ipopt, glpk;
  glpk.solver = LpSolver::kGlpk;
  int compared = 0, borderline = 0, closures = 0, disagreements = 0;
  double ipopt_s = 0, glpk_s = 0, hull_s = 0;
  using Clock = std::chrono::steady_clock;
  const int trials = std::getenv("GRASPSYNTH_FC_TRIALS") ? std::atoi(std::getenv("GRASPSYNTH_FC_TRIALS")) : 2500;
  for (int trial = 0; trial < trials; ++trial) {
    V centre;
    double radius;
    const int k = 2 + static_cast<int>(rng.UniformIndex(7));  // 2..8 contacts
    const std::vector<ContactPoint> contacts = RandomContacts(rng, k, &centre, &radius);
    const Eigen::MatrixXd W = WrenchMatrix(contacts, centre, radius, glpk);
    auto t = Clock::now();
    const HullTest hull = WrenchHullTest(W);
    hull_s += std::chrono::duration<double>(Clock::now() - t).count();
    t = Clock::now();
    const ForceClosureResult a = TestForceClosure(contacts, centre, radius, ipopt);
    ipopt_s += std::chrono::duration<double>(Clock::now() - t).count();
    t = Clock::now();
    const ForceClosureResult b = TestForceClosure(contacts, centre, radius, glpk);
    glpk_s += std::chrono::duration<double>(Clock::now() - t).count();
    // Too close to the boundary to call: in closure by less than ε = 1e-6, or the LP's optimum is
    // positive but within its own margin (the origin on the hull's boundary).
    const bool near_boundary = (hull.epsilon > 0 && hull.epsilon < 1e-6) ||
                               (b.reason == "origin_not_interior" && b.lp_value > 0);
    if (near_boundary) {
      ++borderline;
      continue;
    }
    ++compared;
    closures += b.in_force_closure;
    const bool by_hull = hull.epsilon > 0;
    if (a.in_force_closure != b.in_force_closure || b.in_force_closure != by_hull) {
      ++disagreements;
      ADD_FAILURE() << "trial " << trial << " (k = " << k << "): ipopt " << a.in_force_closure << " (" << a.reason
                    << ", " << a.lp_value << "), glpk " << b.in_force_closure << " (" << b.reason << ", " << b.lp_value
                    << "), hull epsilon " << hull.epsilon << (hull.hull_built ? "" : " (hull failed)");
      if (disagreements > 10) break;
    }
  }
  std::printf("%d sets compared (%d left out as borderline), %d in force closure; mean per set: Ipopt %.3f ms, "
              "GLPK %.3f ms, qhull %.3f ms\n",
              compared, borderline, closures, 1e3 * ipopt_s / trials, 1e3 * glpk_s / trials, 1e3 * hull_s / trials);
  EXPECT_EQ(disagreements, 0);
  EXPECT_GT(compared, 0.99 * trials);
  EXPECT_GT(closures, trials / 10);
}

INSTANTIATE_TEST_SUITE_P(TenThousandRandomSets, ForceClosureBackends, ::testing::Range(0, 4));

}  // namespace
}  // namespace graspsynth
