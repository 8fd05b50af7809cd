// Poses, quaternions, number formatting and the seeded generator.
#include "core/number.h"
#include "core/pose.h"

#include <gtest/gtest.h>

#include <array>
#include <charconv>
#include <cmath>
#include <cstring>
#include <vector>

namespace graspsynth {
namespace {

std::vector<uint64_t> Draw(Rng& rng, int n) {
  std::vector<uint64_t> out;
  for (int i = 0; i < n; ++i) out.push_back(rng.NextU64());
  return out;
}

TEST(RngTest, SameSeedSameSequence) {
  Rng a(12345), b(12345), c(12346);
  const auto sa = Draw(a, 100), sb = Draw(b, 100), sc = Draw(c, 100);
  EXPECT_EQ(sa, sb);
  EXPECT_NE(sa, sc);
}

TEST(RngTest, ChildIsIndependentOfEarlierDraws) {
  Rng fresh(7);
  Rng used(7);
  Draw(used, 1000);
  Rng child_fresh = fresh.Child(3), child_used = used.Child(3);
  EXPECT_EQ(Draw(child_fresh, 50), Draw(child_used, 50));
  // Different streams, and the parent's own stream, all differ.
  Rng c3 = fresh.Child(3), c4 = fresh.Child(4), c0 = fresh.Child(0), parent(7);
  const auto s3 = Draw(c3, 20), s4 = Draw(c4, 20), s0 = Draw(c0, 20), sp = Draw(parent, 20);
  EXPECT_NE(s3, s4);
  EXPECT_NE(s3, s0);
  EXPECT_NE(s0, sp);
  EXPECT_NE(s3, sp);
  // Same seed and stream in a new generator: same child.
  Rng again = Rng(7).Child(4);
  EXPECT_EQ(Draw(again, 20), s4);
}

TEST(RngTest, UniformIsInUnitInterval) {
  Rng rng(1);
  double lo = 1, hi = 0, sum = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double u = rng.Uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    lo = std::min(lo, u);
    hi = std::max(hi, u);
    sum += u;
  }
  EXPECT_LT(lo, 1e-3);
  EXPECT_GT(hi, 1 - 1e-3);
  // Mean 1/2 with standard error sqrt(1/12/n) ≈ 9e-4.
  EXPECT_NEAR(sum / n, 0.5, 5e-3);
  for (int i = 0; i < 1000; ++i) {
    const double x = rng.Uniform(-2.0, 3.0);
    ASSERT_GE(x, -2.0);
    ASSERT_LT(x, 3.0);
  }
}

TEST(RngTest, UniformIndexInRangeAndUniform) {
  Rng rng(2024);
  const int bins = 10, n = 100000;
  std::array<int, bins> count{};
  for (int i = 0; i < n; ++i) {
    const uint64_t k = rng.UniformIndex(bins);
    ASSERT_LT(k, static_cast<uint64_t>(bins));
    ++count[k];
  }
  double chi2 = 0;
  const double expected = static_cast<double>(n) / bins;
  for (int c : count) chi2 += (c - expected) * (c - expected) / expected;
  // 9 degrees of freedom: P(chi2 > 27.88) = 0.001.
  EXPECT_LT(chi2, 27.88);
  EXPECT_EQ(Rng(5).UniformIndex(1), 0u);
}

TEST(RngTest, UniformIndexLargeNonPowerOfTwoRange) {
  // With n = 3·2^62 a biased `x % n` would put half the mass below 2^62; rejection must not.
  Rng rng(99);
  const uint64_t n = 3ULL << 62;
  int below = 0;
  const int trials = 30000;
  for (int i = 0; i < trials; ++i) {
    const uint64_t k = rng.UniformIndex(n);
    ASSERT_LT(k, n);
    below += k < (1ULL << 62);
  }
  // Unbiased: 1/3 below 2^62 (standard error ≈ 0.0027).
  EXPECT_NEAR(static_cast<double>(below) / trials, 1.0 / 3.0, 0.015);
}

TEST(RngTest, UniformRotationIsUnitAndIsotropic) {
  Rng rng(31);
  const int n = 20000;
  Eigen::Vector3d mean_z = Eigen::Vector3d::Zero();
  double mean_trace = 0, mean_trace2 = 0;
  for (int i = 0; i < n; ++i) {
    const Eigen::Quaterniond q = rng.UniformRotation();
    ASSERT_NEAR(q.norm(), 1.0, 1e-12);
    ASSERT_GE(q.w(), 0.0);
    const Eigen::Matrix3d R = q.toRotationMatrix();
    mean_z += R.col(2);
    mean_trace += R.trace();
    mean_trace2 += R.trace() * R.trace();
  }
  mean_z /= n;
  mean_trace /= n;
  mean_trace2 /= n;
  // Each component of R·z has variance 1/3: standard error 0.004.
  EXPECT_LT(mean_z.norm(), 0.02);
  // For Haar-distributed rotations E[tr R] = 0 and E[(tr R)^2] = 1 (standard error ≈ 0.007).
  EXPECT_NEAR(mean_trace, 0.0, 0.03);
  EXPECT_NEAR(mean_trace2, 1.0, 0.05);
}

uint64_t Bits(double x) {
  uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

double Parse(const std::string& s) {
  double x = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), x);
  EXPECT_EQ(r.ptr, s.data() + s.size()) << s;
  return x;
}

TEST(FormatDoubleTest, RoundTripsBitExactly) {
  Rng rng(77);
  int tested = 0;
  while (tested < 20000) {
    // Random bit patterns cover every exponent, subnormals included.
    uint64_t b = rng.NextU64();
    double x;
    std::memcpy(&x, &b, sizeof x);
    if (!std::isfinite(x) || x == 0) continue;
    const std::string s = FormatDouble(x);
    ASSERT_EQ(Bits(Parse(s)), b) << s;
    // strtod must agree too (YAML readers do not use from_chars).
    ASSERT_EQ(Bits(std::strtod(s.c_str(), nullptr)), b) << s;
    ++tested;
  }
  for (int i = 0; i < 1000; ++i) {
    const double x = rng.Uniform(-1, 1);
    ASSERT_EQ(Bits(Parse(FormatDouble(x))), Bits(x));
  }
}

TEST(FormatDoubleTest, ShortestFormAndZero) {
  EXPECT_EQ(FormatDouble(0.0), "0");
  EXPECT_EQ(FormatDouble(-0.0), "0");
  EXPECT_EQ(FormatDouble(0.1), "0.1");
  EXPECT_EQ(FormatDouble(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(FormatDouble(-2.5), "-2.5");
  EXPECT_EQ(FormatDouble(160), "160");
  EXPECT_EQ(FormatDouble(1e-6), "1e-06");
}

TEST(PoseTest, MakePoseAppliesRotationThenTranslation) {
  const Eigen::Quaterniond q(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  const Eigen::Isometry3d X = MakePose(Eigen::Vector3d(1, 2, 3), q);
  EXPECT_TRUE((X * Eigen::Vector3d(1, 0, 0)).isApprox(Eigen::Vector3d(1, 3, 3), 1e-12));
  // A non-unit quaternion is normalised: the linear part stays a rotation.
  const Eigen::Isometry3d Y = MakePose(Eigen::Vector3d::Zero(), Eigen::Quaterniond(2, 0, 0, 0));
  EXPECT_TRUE(Y.linear().isApprox(Eigen::Matrix3d::Identity(), 1e-15));
  const auto wxyz = QuatToWxyz(Eigen::Quaterniond(0.1, 0.2, 0.3, 0.4));
  EXPECT_EQ(wxyz, (std::array<double, 4>{0.1, 0.2, 0.3, 0.4}));
}

TEST(PoseTest, CanonicalQuatHasNonNegativeW) {
  Rng rng(3);
  for (int i = 0; i < 1000; ++i) {
    Eigen::Quaterniond q = rng.UniformRotation();
    if (i % 2) q.coeffs() = -q.coeffs();  // the same rotation, w < 0
    const Eigen::Isometry3d X = MakePose(Eigen::Vector3d(0.1, 0.2, 0.3), q);
    const Eigen::Quaterniond c = CanonicalQuat(X);
    ASSERT_GE(c.w(), 0.0);
    ASSERT_NEAR(c.norm(), 1.0, 1e-12);
    ASSERT_TRUE(c.toRotationMatrix().isApprox(X.linear(), 1e-12));
    // Equal to q up to sign.
    ASSERT_NEAR(std::abs(c.dot(q)), 1.0, 1e-12);
  }
}

TEST(PoseTest, RotationZToMapsZAndIsARotation) {
  Rng rng(4);
  std::vector<Eigen::Vector3d> zs{Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ(),
                                  -Eigen::Vector3d::UnitZ(), Eigen::Vector3d(0.95, 0.1, 0.0), Eigen::Vector3d(3, 0, 0)};
  for (int i = 0; i < 200; ++i) zs.push_back(rng.UniformRotation() * Eigen::Vector3d::UnitZ());
  for (const Eigen::Vector3d& z : zs) {
    const Eigen::Matrix3d R = RotationZTo(z);
    ASSERT_TRUE((R * Eigen::Vector3d::UnitZ()).isApprox(z.normalized(), 1e-12)) << z.transpose();
    ASSERT_TRUE((R.transpose() * R).isApprox(Eigen::Matrix3d::Identity(), 1e-12));
    ASSERT_NEAR(R.determinant(), 1.0, 1e-12);
  }
}

}  // namespace
}  // namespace graspsynth
