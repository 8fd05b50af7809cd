// The selection of the candidates to validate: the top by cost, or best first among those far
// enough apart, filled up by rank; against a brute-force restatement of the rule.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "methods/snap_top.h"
#include "util/test_util.h"

namespace graspsynth::internal {
namespace {

Candidate At(double x, double cost, double angle = 0) {
  Candidate c;
  c.hpo.p = Eigen::Vector3d(x, 0, 0);
  c.hpo.q = Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()));
  c.terms.cost = cost;
  return c;
}

TEST(Selection, PoseDistanceIsTheLargerOfPositionAndScaledAngle) {
  EXPECT_NEAR(PoseDistance(At(0, 0).hpo, At(0.03, 0).hpo), 0.03, 1e-15);
  EXPECT_NEAR(PoseDistance(At(0, 0).hpo, At(0.001, 0, 0.5).hpo), 0.05, 1e-12);
}

TEST(Selection, ZeroSeparationIsTheTopByCostAndInfiniteCostsAreNeverChosen) {
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<Candidate> ranked{At(0, 1), At(0.001, 2), At(0.002, 3), At(0.5, inf)};
  EXPECT_EQ(SelectDistinct(ranked, 2, 0), (std::vector<size_t>{0, 1}));
  EXPECT_EQ(SelectDistinct(ranked, 10, 0), (std::vector<size_t>{0, 1, 2}));
}

TEST(Selection, SeparatedBestFirstThenFilledByRank) {
  // x = 0, 0.005, 0.02, 0.021, 0.05: with 0.01 m, 0, 0.02 and 0.05 are far enough apart.
  const std::vector<Candidate> ranked{At(0, 1), At(0.005, 2), At(0.02, 3), At(0.021, 4), At(0.05, 5)};
  EXPECT_EQ(SelectDistinct(ranked, 3, 0.01), (std::vector<size_t>{0, 2, 4}));
  EXPECT_EQ(SelectDistinct(ranked, 4, 0.01), (std::vector<size_t>{0, 2, 4, 1}));
  EXPECT_EQ(SelectDistinct(ranked, 2, 0.01), (std::vector<size_t>{0, 2}));
}

TEST(Selection, EveryChosenPairIsSeparatedWhileEnoughAreFar) {
  Rng rng(testing::TestSeed(11));
  std::vector<Candidate> ranked;
  for (int i = 0; i < 300; ++i) ranked.push_back(At(rng.Uniform(0, 0.3), i, rng.Uniform(0, 1)));
  const double d = 0.02;
  const std::vector<size_t> chosen = SelectDistinct(ranked, 8, d);
  ASSERT_EQ(chosen.size(), 8u);
  // Every pair apart, in rank order, and every candidate skipped before the last pick is within
  // d of a pick ranked before it (the picks are the best far-apart ones, not any far-apart ones).
  for (size_t a = 0; a < chosen.size(); ++a) {
    if (a > 0) EXPECT_LT(chosen[a - 1], chosen[a]);
    for (size_t b = a + 1; b < chosen.size(); ++b) EXPECT_GE(PoseDistance(ranked[chosen[a]].hpo, ranked[chosen[b]].hpo), d);
  }
  for (size_t i = 0; i < chosen.back(); ++i) {
    if (std::find(chosen.begin(), chosen.end(), i) != chosen.end()) continue;
    bool near = false;
    for (size_t j : chosen) near = near || (j < i && PoseDistance(ranked[i].hpo, ranked[j].hpo) < d);
    EXPECT_TRUE(near) << i;
  }
}

TEST(Selection, InfiniteCostsAreNeverChosenWhenSeparating) {
  const double inf = std::numeric_limits<double>::infinity();
  // Only two finite candidates, both close: the second fills up; the far infinite ones never come in.
  const std::vector<Candidate> ranked{At(0, 1), At(0.001, 2), At(0.5, inf), At(0.9, inf)};
  EXPECT_EQ(SelectDistinct(ranked, 4, 0.01), (std::vector<size_t>{0, 1}));
}

}  // namespace
}  // namespace graspsynth::internal
