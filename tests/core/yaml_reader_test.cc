// Strict YAML reading: every problem is reported with file:line:col, the key path and what was
// expected; the messages are part of the interface, so the tests assert on their text.
#include "core/yaml_reader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "util/test_util.h"

namespace graspsynth {
namespace {

using ::testing::HasSubstr;

// Parses text as "t.yaml" and returns its root (the test fails when either step fails).
YamlMap ParseRoot(const std::string& text, Diagnostics& diag, const std::string& path = "t.yaml") {
  auto file = YamlFile::Parse(text, path, diag);
  EXPECT_TRUE(file.has_value()) << diag.FormatAll();
  auto root = file->Root();
  EXPECT_TRUE(root.has_value()) << diag.FormatAll();
  return *root;
}

TEST(RangeTest, DescribeAndContains) {
  EXPECT_EQ(Range::Closed(0, 1).Describe(), "[0, 1]");
  EXPECT_EQ(Range::OpenClosed(0, 0.5).Describe(), "(0, 0.5]");
  EXPECT_EQ((Range{0.0, M_PI / 2, true, true}.Describe()), "(0, 1.5707963267948966)");
  EXPECT_FALSE(Range::Positive().Contains(0.0));
  EXPECT_TRUE(Range::Positive().Contains(1e300));
  EXPECT_TRUE(Range::NonNegative().Contains(0.0));
  EXPECT_TRUE(Range::Closed(0, 1).Contains(1.0));
  EXPECT_FALSE(Range::Closed(0, 1).Contains(std::nextafter(1.0, 2.0)));
  EXPECT_FALSE(Range::OpenClosed(0, 1).Contains(0.0));
  EXPECT_FALSE(Range::Any().Contains(std::nan("")));
}

// An infinite bound is never attained, so it is written open: the header documents "(0, inf)".
TEST(RangeTest, InfiniteBoundsAreDescribedOpen) {
  EXPECT_EQ(Range::Positive().Describe(), "(0, inf)");
  EXPECT_EQ(Range::NonNegative().Describe(), "[0, inf)");
}

TEST(YamlReaderTest, UnknownKeyNamesLocationPathAndAllowedKeys) {
  Diagnostics diag;
  YamlMap root = ParseRoot("a:\n  b: 1\n  c: 2\n  x: 3\n", diag);
  auto a = root.GetMap("a");
  ASSERT_TRUE(a);
  double b = 0, c = 0;
  a->Optional("b", &b);
  a->Optional("c", &c);
  a->Finish();
  root.Finish();
  EXPECT_EQ(b, 1.0);
  EXPECT_EQ(c, 2.0);
  ASSERT_EQ(diag.items().size(), 1u) << diag.FormatAll();
  // 'x' is on line 4, column 3 (after two spaces of indentation).
  EXPECT_EQ(diag.items()[0].Format(), "t.yaml:4:3: error: at 'a.x': unknown key 'x' (expected one of: b, c)");
  EXPECT_EQ(diag.error_count(), 1);
}

TEST(YamlReaderTest, UnknownTopLevelKey) {
  Diagnostics diag;
  YamlMap root = ParseRoot("scale: 2\nmesh: m.obj\nscael: 3\n", diag);
  double scale = 0;
  std::string mesh;
  root.Optional("scale", &scale, Range::Positive());
  root.Optional("mesh", &mesh);
  root.Finish();
  ASSERT_EQ(diag.items().size(), 1u) << diag.FormatAll();
  EXPECT_EQ(diag.items()[0].Format(),
            "t.yaml:3:1: error: at 'scael': unknown key 'scael' (did you mean 'scale'? expected one of: mesh, scale)");
}

TEST(YamlReaderTest, DidYouMeanOnlyForANearMiss) {
  Diagnostics diag;
  YamlMap root = ParseRoot("preshap: mug\nobstacle: []\nzzz: 1\nposition: 1\n", diag);
  std::string preshape;
  root.Optional("preshape", &preshape);
  double x = 0;
  root.Optional("obstacles", &x);
  root.Optional("orientation", &x);
  root.Finish();
  const std::string all = diag.FormatAll();
  EXPECT_THAT(all, HasSubstr("unknown key 'preshap' (did you mean 'preshape'?"));
  EXPECT_THAT(all, HasSubstr("unknown key 'obstacle' (did you mean 'obstacles'?"));
  EXPECT_THAT(all, HasSubstr("unknown key 'zzz' (expected one of"));
  EXPECT_THAT(all, HasSubstr("unknown key 'position' (expected one of"));  // 'orientation' is far
}

TEST(YamlReaderTest, ProblemsAreListedInLineOrder) {
  Diagnostics diag;
  YamlMap root = ParseRoot("b: x\na: y\n", diag);
  double a = 0, b = 0;
  root.Optional("a", &a);  // line 2 is read first
  root.Optional("b", &b);
  root.Finish();
  const std::string all = diag.FormatAll();
  EXPECT_LT(all.find("t.yaml:1:"), all.find("t.yaml:2:")) << all;
}

TEST(YamlReaderTest, WrongTypeIsReported) {
  Diagnostics diag;
  YamlMap root = ParseRoot("scale: abc\ncount: 1.5\nflag: maybe\nv: [1, 2]\nname: [a]\n", diag);
  double scale = 7;
  int count = 7;
  bool flag = true;
  Eigen::Vector3d v(9, 9, 9);
  std::string name = "keep";
  EXPECT_FALSE(root.Optional("scale", &scale));
  EXPECT_FALSE(root.Optional("count", &count));
  EXPECT_FALSE(root.Optional("flag", &flag));
  EXPECT_FALSE(root.Optional("v", &v));
  EXPECT_FALSE(root.Optional("name", &name));
  root.Finish();
  // Values are left unchanged on error.
  EXPECT_EQ(scale, 7);
  EXPECT_EQ(count, 7);
  EXPECT_TRUE(flag);
  EXPECT_EQ(v, Eigen::Vector3d(9, 9, 9));
  EXPECT_EQ(name, "keep");
  ASSERT_EQ(diag.error_count(), 5) << diag.FormatAll();
  EXPECT_EQ(diag.items()[0].Format(), "t.yaml:1:8: error: at 'scale': expected a number, got 'abc'");
  EXPECT_EQ(diag.items()[1].Format(), "t.yaml:2:8: error: at 'count': expected an integer, got '1.5'");
  EXPECT_EQ(diag.items()[2].Format(), "t.yaml:3:7: error: at 'flag': expected true or false, got 'maybe'");
  EXPECT_EQ(diag.items()[3].Format(), "t.yaml:4:4: error: at 'v': expected 3 numbers [x, y, z], got 2");
  EXPECT_EQ(diag.items()[4].Format(), "t.yaml:5:7: error: at 'name': expected a non-empty string, got a sequence");
}

TEST(YamlReaderTest, OutOfRangeNamesTheRange) {
  Diagnostics diag;
  YamlMap root = ParseRoot("p: 1.5\nq: 0\nn: 11\nu: -3\nv: [1, -2, 3]\n", diag);
  double p = 0, q = 1;
  int n = 0;
  uint64_t u = 0;
  Eigen::Vector3d v;
  EXPECT_FALSE(root.Optional("p", &p, Range::Closed(0, 1)));
  EXPECT_FALSE(root.Optional("q", &q, Range::OpenClosed(0, 0.5)));
  EXPECT_FALSE(root.Optional("n", &n, 1, 10));
  EXPECT_FALSE(root.Optional("u", &u));
  EXPECT_FALSE(root.Optional("v", &v, Range::Closed(0, 10)));
  root.Finish();
  ASSERT_EQ(diag.error_count(), 5) << diag.FormatAll();
  EXPECT_EQ(diag.items()[0].Format(), "t.yaml:1:4: error: at 'p': expected a number in [0, 1], got 1.5");
  EXPECT_EQ(diag.items()[1].Format(), "t.yaml:2:4: error: at 'q': expected a number in (0, 0.5], got 0");
  EXPECT_EQ(diag.items()[2].Format(), "t.yaml:3:4: error: at 'n': expected an integer in [1, 10], got 11");
  EXPECT_EQ(diag.items()[3].Format(), "t.yaml:4:4: error: at 'u': expected a non-negative integer, got '-3'");
  // An element of a sequence is located at the element and named with its index.
  EXPECT_EQ(diag.items()[4].Format(), "t.yaml:5:8: error: at 'v[1]': expected a number in [0, 10], got -2");
}

TEST(YamlReaderTest, PositiveRangeMessage) {
  Diagnostics diag;
  YamlMap root = ParseRoot("scale: -1\n", diag);
  double scale = 1;
  EXPECT_FALSE(root.Optional("scale", &scale, Range::Positive()));
  ASSERT_EQ(diag.error_count(), 1);
  EXPECT_EQ(diag.items()[0].Format(), "t.yaml:1:8: error: at 'scale': expected a number in (0, inf), got -1");
}

TEST(YamlReaderTest, NanAndInfinityAreRejected) {
  Diagnostics diag;
  YamlMap root = ParseRoot("a: .nan\nb: .inf\nc: -.inf\nd: [0, .nan, 0]\ne: nan\nf: -Infinity\n", diag);
  double a = 1, b = 1, c = 1;
  Eigen::Vector3d d(1, 1, 1);
  EXPECT_FALSE(root.Optional("a", &a));
  EXPECT_FALSE(root.Optional("b", &b));
  EXPECT_FALSE(root.Optional("c", &c));
  EXPECT_FALSE(root.Optional("d", &d));
  double e = 1, f = 1;
  EXPECT_FALSE(root.Optional("e", &e));  // every spelling gets the same message
  EXPECT_FALSE(root.Optional("f", &f));
  root.Finish();
  EXPECT_EQ(a, 1);
  EXPECT_EQ(b, 1);
  EXPECT_EQ(c, 1);
  ASSERT_EQ(diag.error_count(), 6) << diag.FormatAll();
  EXPECT_EQ(diag.items()[4].Format(), "t.yaml:5:4: error: at 'e': expected a finite number, got 'nan'");
  EXPECT_EQ(diag.items()[5].Format(), "t.yaml:6:4: error: at 'f': expected a finite number, got '-Infinity'");
  EXPECT_EQ(diag.items()[0].Format(), "t.yaml:1:4: error: at 'a': expected a finite number, got '.nan'");
  EXPECT_EQ(diag.items()[1].Format(), "t.yaml:2:4: error: at 'b': expected a finite number, got '.inf'");
  EXPECT_EQ(diag.items()[2].Format(), "t.yaml:3:4: error: at 'c': expected a finite number, got '-.inf'");
  EXPECT_EQ(diag.items()[3].Format(), "t.yaml:4:8: error: at 'd[1]': expected a finite number, got '.nan'");
}

TEST(YamlReaderTest, MissingRequiredKey) {
  Diagnostics diag;
  YamlMap root = ParseRoot("pose:\n  orientation: [1, 0, 0, 0]\n", diag);
  auto pose = root.Get("pose", true);
  ASSERT_TRUE(pose);
  Eigen::Isometry3d X;
  EXPECT_FALSE(pose->AsPose(&X));
  double scale = 0;
  EXPECT_FALSE(root.Required("scale", &scale));
  root.Finish();
  ASSERT_EQ(diag.error_count(), 2) << diag.FormatAll();
  EXPECT_EQ(diag.items()[0].Format(), "t.yaml:2:3: error: at 'pose': missing required key 'position'");
  EXPECT_EQ(diag.items()[1].Format(), "t.yaml:1:1: error: missing required key 'scale'");
}

TEST(YamlReaderTest, DuplicateKeyIsReported) {
  Diagnostics diag;
  YamlMap root = ParseRoot("scale: 1\nmesh: m.obj\nscale: 2\n", diag);
  double scale = 0;
  std::string mesh;
  root.Optional("scale", &scale);
  root.Optional("mesh", &mesh);
  root.Finish();
  ASSERT_EQ(diag.error_count(), 1) << diag.FormatAll();
  EXPECT_EQ(diag.items()[0].Format(), "t.yaml:3:1: error: at 'scale': duplicate key 'scale' (each key may appear once)");
}

TEST(YamlReaderTest, SyntaxErrorCarriesItsLine) {
  Diagnostics diag;
  auto file = YamlFile::Parse("a: 1\nb: [1, 2\nc: 3\n", "bad.yaml", diag);
  EXPECT_FALSE(file.has_value());
  ASSERT_EQ(diag.error_count(), 1);
  const Diagnostic& d = diag.items()[0];
  EXPECT_EQ(d.where.file, "bad.yaml");
  // yaml-cpp reports the unclosed flow sequence where it gives up; it must be past line 1.
  EXPECT_GE(d.where.line, 2) << d.Format();
  EXPECT_LE(d.where.line, 4) << d.Format();
  EXPECT_THAT(d.Format(), HasSubstr("bad.yaml:" + std::to_string(d.where.line) + ":"));
  EXPECT_THAT(d.Format(), HasSubstr("error: YAML syntax error: "));
}

TEST(YamlReaderTest, SyntaxErrorOnABadIndentLine) {
  Diagnostics diag;
  auto file = YamlFile::Parse("a: 1\nb: 2\n  c: 3\n", "bad.yaml", diag);
  EXPECT_FALSE(file.has_value());
  ASSERT_EQ(diag.error_count(), 1);
  EXPECT_EQ(diag.items()[0].where.line, 3) << diag.items()[0].Format();
}

TEST(YamlReaderTest, RootMustBeAMapping) {
  Diagnostics diag;
  auto file = YamlFile::Parse("- 1\n- 2\n", "list.yaml", diag);
  ASSERT_TRUE(file);
  EXPECT_FALSE(file->Root().has_value());
  ASSERT_EQ(diag.error_count(), 1);
  EXPECT_EQ(diag.items()[0].Format(), "list.yaml:1:1: error: expected a YAML mapping at the top level, got a sequence");
}

TEST(YamlReaderTest, QuaternionNormalisedWithWarning) {
  Diagnostics diag;
  YamlMap root = ParseRoot("q: [2, 0, 0, 0]\nr: [0, 0, 0, 3]\n", diag);
  Eigen::Quaterniond q, r;
  ASSERT_TRUE(root.Get("q")->AsQuaternion(&q));
  ASSERT_TRUE(root.Get("r")->AsQuaternion(&r));
  root.Finish();
  EXPECT_FALSE(diag.HasErrors());
  EXPECT_EQ(q.w(), 1.0);
  EXPECT_EQ(q.vec(), Eigen::Vector3d::Zero());
  EXPECT_EQ(r.z(), 1.0);
  ASSERT_EQ(diag.items().size(), 2u);
  EXPECT_EQ(diag.items()[0].severity, Severity::kWarning);
  EXPECT_EQ(diag.items()[0].Format(), "t.yaml:1:4: warning: at 'q': quaternion has norm 2, not 1; normalised");
  EXPECT_EQ(diag.FormatWarnings(),
            "t.yaml:1:4: warning: at 'q': quaternion has norm 2, not 1; normalised\n"
            "t.yaml:2:4: warning: at 'r': quaternion has norm 3, not 1; normalised\n");
  // Warnings alone do not throw.
  EXPECT_NO_THROW(diag.ThrowIfErrors());
}

TEST(YamlReaderTest, UnitQuaternionNeedsNoWarning) {
  Diagnostics diag;
  YamlMap root = ParseRoot("q: [0.7071067811865476, 0, 0.7071067811865476, 0]\n", diag);
  Eigen::Quaterniond q;
  ASSERT_TRUE(root.Get("q")->AsQuaternion(&q));
  EXPECT_TRUE(diag.items().empty()) << diag.FormatAll();
  EXPECT_NEAR(q.norm(), 1.0, 1e-15);
}

TEST(YamlReaderTest, ZeroQuaternionAndWrongCountAreErrors) {
  Diagnostics diag;
  YamlMap root = ParseRoot("zero: [0, 0, 0, 0]\nthree: [1, 0, 0]\n", diag);
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  EXPECT_FALSE(root.Get("zero")->AsQuaternion(&q));
  EXPECT_FALSE(root.Get("three")->AsQuaternion(&q));
  ASSERT_EQ(diag.error_count(), 2) << diag.FormatAll();
  EXPECT_EQ(diag.items()[0].Format(),
            "t.yaml:1:7: error: at 'zero': expected a unit quaternion [w, x, y, z], got the zero quaternion");
  EXPECT_EQ(diag.items()[1].Format(),
            "t.yaml:2:8: error: at 'three': expected a quaternion of 4 numbers [w, x, y, z], got 3");
}

TEST(YamlReaderTest, PoseReadsPositionAndOrientation) {
  Diagnostics diag;
  YamlMap root = ParseRoot("pose: {position: [1, 2, 3], orientation: [0, 0, 0, 1]}\n", diag);
  Eigen::Isometry3d X;
  ASSERT_TRUE(root.Get("pose")->AsPose(&X)) << diag.FormatAll();
  EXPECT_TRUE(diag.items().empty()) << diag.FormatAll();
  // A half turn about z: (1, 0, 0) goes to (-1, 0, 0), then the translation.
  EXPECT_TRUE((X * Eigen::Vector3d(1, 0, 0)).isApprox(Eigen::Vector3d(0, 2, 3), 1e-12));
}

TEST(YamlReaderTest, ExistingPathIsRelativeToTheYamlFolder) {
  const auto dir = testing::FreshTempDir("yaml_path");
  testing::WriteText(dir / "meshes" / "cup.obj", "v 0 0 0\n");
  const auto yaml = testing::WriteText(dir / "scenes" / "s.yaml", "mesh: ../meshes/cup.obj\nother: nope.obj\n");
  Diagnostics diag;
  auto file = YamlFile::Load(yaml, diag);
  ASSERT_TRUE(file);
  auto root = file->Root();
  ASSERT_TRUE(root);
  std::filesystem::path mesh, other;
  EXPECT_TRUE(root->Get("mesh")->AsExistingPath(&mesh)) << diag.FormatAll();
  EXPECT_TRUE(std::filesystem::equivalent(mesh, dir / "meshes" / "cup.obj"));
  EXPECT_EQ(mesh, (dir / "meshes" / "cup.obj").lexically_normal());
  EXPECT_FALSE(root->Get("other")->AsExistingPath(&other));
  EXPECT_TRUE(other.empty());
  ASSERT_EQ(diag.error_count(), 1);
  EXPECT_EQ(diag.items()[0].Format(), yaml.string() + ":2:8: error: at 'other': file '" +
                                          (dir / "scenes" / "nope.obj").string() +
                                          "' does not exist (paths are relative to the folder of '" + yaml.string() +
                                          "'; a scene from 'graspsynth scene' saved in another folder needs --out FILE or "
                                          "--relative-to DIR)");
}

TEST(YamlReaderTest, MissingYamlFile) {
  const auto dir = testing::FreshTempDir("yaml_missing");
  Diagnostics diag;
  EXPECT_FALSE(YamlFile::Load(dir / "absent.yaml", diag).has_value());
  ASSERT_EQ(diag.error_count(), 1);
  EXPECT_EQ(diag.items()[0].Format(),
            (dir / "absent.yaml").string() + ": error: cannot open file (expected a readable YAML file)");
}

TEST(YamlReaderTest, EnumNamesTheChoices) {
  Diagnostics diag;
  YamlMap root = ParseRoot("solver: cplex\n", diag);
  std::string solver = "ipopt";
  EXPECT_FALSE(root.Get("solver")->AsEnum(&solver, {"ipopt", "glpk"}));
  EXPECT_EQ(solver, "ipopt");
  ASSERT_EQ(diag.error_count(), 1);
  EXPECT_EQ(diag.items()[0].Format(), "t.yaml:1:9: error: at 'solver': expected one of: ipopt, glpk; got 'cplex'");
}

TEST(YamlReaderTest, EveryErrorInAFileIsReported) {
  // Five independent problems: a wrong type, an out-of-range number, a NaN, a missing key and an
  // unknown key (nested); all must be collected in one pass.
  const std::string text =
      "scale: big\n"
      "fraction: 2\n"
      "pose:\n"
      "  position: [0, .nan, 0]\n"
      "  colour: red\n"
      "extra: 1\n";
  Diagnostics diag;
  YamlMap root = ParseRoot(text, diag);
  double scale = 1, fraction = 0.5, needed = 0;
  root.Optional("scale", &scale, Range::Positive());
  root.Optional("fraction", &fraction, Range::Closed(0, 1));
  Eigen::Isometry3d X;
  root.Get("pose")->AsPose(&X);
  root.Required("needed", &needed);
  root.Finish();
  EXPECT_EQ(diag.error_count(), 6) << diag.FormatAll();
  EXPECT_THAT(diag.FormatAll(), HasSubstr("t.yaml:1:8: error: at 'scale': expected a number, got 'big'"));
  EXPECT_THAT(diag.FormatAll(), HasSubstr("t.yaml:2:11: error: at 'fraction': expected a number in [0, 1], got 2"));
  EXPECT_THAT(diag.FormatAll(), HasSubstr("t.yaml:4:17: error: at 'pose.position[1]': expected a finite number"));
  EXPECT_THAT(diag.FormatAll(), HasSubstr("t.yaml:5:3: error: at 'pose.colour': unknown key 'colour' (expected one of: "
                                       "orientation, position)"));
  EXPECT_THAT(diag.FormatAll(), HasSubstr("t.yaml:1:1: error: missing required key 'needed'"));
  EXPECT_THAT(diag.FormatAll(), HasSubstr("t.yaml:6:1: error: at 'extra': unknown key 'extra'"));
  // ThrowIfErrors carries every error, one per line.
  try {
    diag.ThrowIfErrors();
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostics().size(), 6u);
    const std::string what = e.what();
    EXPECT_EQ(std::count(what.begin(), what.end(), '\n'), 5);
  }
}

}  // namespace
}  // namespace graspsynth
