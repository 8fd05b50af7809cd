// The file formats of lib/io, each against a committed golden file (tests/data/io/): the writer's
// text is the golden text byte for byte, the reader gets every value back, and a broken file gets
// a message that says where. GRASPSYNTH_UPDATE_GOLDEN=1 rewrites the golden files (review the diff).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <cstdlib>
#include <limits>

#include "core/number.h"
#include "core/pose.h"
#include "io/bench_context.h"
#include "io/grasp_file.h"
#include "io/grasp_table_file.h"
#include "io/protocol_file.h"
#include "io/raw_rows.h"
#include "util/test_util.h"

namespace graspsynth {
namespace {

using ::testing::HasSubstr;

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();
const std::vector<std::string> kMethods{"ga", "random", "table", "table_own", "primitives", "seed"};

std::filesystem::path Golden(const std::string& name) { return testing::SourceDir() / "tests/data/io" / name; }

// The golden text, or (with GRASPSYNTH_UPDATE_GOLDEN=1) `text` written as the new golden text.
std::string GoldenText(const std::string& name, const std::string& text) {
  if (const char* update = std::getenv("GRASPSYNTH_UPDATE_GOLDEN"); update && std::string(update) == "1") {
    testing::WriteText(Golden(name), text);
  }
  return testing::ReadText(Golden(name));
}

void ExpectSameDouble(double a, double b, const std::string& what) {
  if (std::isnan(a)) EXPECT_TRUE(std::isnan(b)) << what;
  else EXPECT_EQ(a, b) << what;
}

void ExpectSamePose(const FilePose& a, const FilePose& b, const std::string& what) {
  EXPECT_TRUE(a.position == b.position) << what;
  EXPECT_TRUE(a.orientation.coeffs() == b.orientation.coeffs()) << what;
}

TEST(Number, FormatsRoundTripAndSpellNonFiniteValues) {
  for (double x : {0.1, 1e-5, -2.5e300, 123456.789, 1.0 / 3.0, 5e-324}) EXPECT_EQ(ParseDouble(FormatDouble(x)), x) << x;
  EXPECT_EQ(FormatDouble(-0.0), "0");
  EXPECT_EQ(FormatDouble(kNaN), "nan");
  EXPECT_EQ(FormatDouble(kInf), "inf");
  EXPECT_EQ(FormatDouble(-kInf), "-inf");
  EXPECT_TRUE(std::isnan(ParseDouble("nan")));
  EXPECT_EQ(ParseDouble("-inf"), -kInf);
  EXPECT_EQ(FormatFixed(33.125, 2), "33.12");  // round half to even on the binary value
  EXPECT_EQ(FormatFixed(kInf, 2), "inf");
  EXPECT_THROW(ParseDouble("1.5x"), std::invalid_argument);
  EXPECT_THROW(ParseDouble(""), std::invalid_argument);
}

std::vector<RawRow> SomeRows() {
  RawRow a;
  a.hand = "barrett", a.experiment = "table2", a.scene = "4A-003", a.object = "A", a.method = "ga";
  a.scene_seed = 12345678901234567890ull, a.run = 2, a.rows_in_run = 2, a.rank = 1;
  a.cost = 0.0123456789, a.valid = true, a.reason = "ok", a.epsilon = 0.1697, a.contacts = 7, a.contacts_unsafe = 2;
  a.cylcm_s = 0.25, a.concm_s = 0.5, a.cost_s = 0.75, a.validation_s = 1e-3;
  a.split = "dev", a.F = 0.0123456789, a.S = 0, a.X = 1, a.fit_set = "distal", a.hull_share = 0.375, a.snap_mm = 4.25;
  a.snap_deg = 3.5, a.backoff_mm = 12.5, a.pose = {0.1, -0.2, 0.3, 0.5, 0.5, -0.5, 0.5}, a.joints = {0, 1.25, 0.5, 1.0 / 3.0};
  a.path = {{0, 0.5, 0.5, 0}, {0, 1.25, 0.75, 0}, {0, 1.25, 0.5, 1.0 / 3.0}};
  RawRow b = a;
  b.path.clear();
  b.rank = 2, b.cost = kInf, b.valid = false, b.reason = "start_in_collision", b.epsilon = 0, b.contacts = 0, b.contacts_unsafe = 0;
  b.F = b.S = kNaN, b.X = 0, b.fit_set = "", b.hull_share = kNaN, b.reason_detail = "clutter_at_start";
  b.touch_link = "f3_prox", b.touch_body = "big_box_1";
  RawRow c = a;
  c.method = "table", c.run = 1, c.rows_in_run = 1, c.rank = 0, c.cost = kNaN, c.valid = false, c.reason = "error";
  c.error = "scene.yaml:3: bad, \"quoted\"\nline";
  c.F = c.S = c.X = c.hull_share = c.snap_mm = c.snap_deg = c.backoff_mm = kNaN, c.fit_set = "";
  c.pose.fill(kNaN), c.joints.clear(), c.path.clear();
  return {a, b, c};
}

TEST(RawRows, TheGoldenFileIsWhatTheWriterWritesAndReadsBackExactly) {
  const std::vector<RawRow> rows = SomeRows();
  std::string text = RawHeader() + "\n";
  for (const RawRow& r : rows) text += FormatRawRow(r) + "\n";
  EXPECT_EQ(text, GoldenText("raw-rows.csv", text));
  const std::vector<RawRow> read = ReadRawRows(Golden("raw-rows.csv"));
  ASSERT_EQ(read.size(), rows.size());
  for (size_t k = 0; k < rows.size(); ++k) {
    EXPECT_EQ(FormatRawRow(read[k]), FormatRawRow(rows[k]));
    EXPECT_EQ(read[k].scene_seed, rows[k].scene_seed);
    ExpectSameDouble(read[k].cost, rows[k].cost, "cost");
  }
  EXPECT_EQ(read[2].error, "scene.yaml:3: bad   quoted  line");  // one CSV field
  EXPECT_EQ(read[0].joints, rows[0].joints);
  EXPECT_EQ(read[0].pose, rows[0].pose);
  EXPECT_EQ(read[0].path, rows[0].path);
  EXPECT_TRUE(read[1].path.empty());
  EXPECT_EQ(read[1].touch_body, "big_box_1");
  EXPECT_EQ(read[1].reason_detail, "clutter_at_start");
  EXPECT_TRUE(std::isnan(read[2].pose[3]) && read[2].joints.empty());
}

TEST(RawRows, TheFirstVersionStillReads) {
  // results/full's raw rows are version 1: 20 columns, no diagnostics.
  int version = 0;
  const std::vector<RawRow> read = ReadRawRows(Golden("raw-rows-v1.csv"), &version);
  EXPECT_EQ(version, 1);
  ReadRawRows(Golden("raw-rows.csv"), &version);
  EXPECT_EQ(version, kRawRowsVersion);
  // Version 2 (results/test-reduced's): the diagnostics, no path.
  const std::vector<RawRow> v2 = ReadRawRows(Golden("raw-rows-v2.csv"), &version);
  EXPECT_EQ(version, 2);
  ASSERT_EQ(v2.size(), 3u);
  EXPECT_EQ(v2[0].joints, SomeRows()[0].joints);
  EXPECT_TRUE(v2[0].path.empty());
  ASSERT_EQ(read.size(), 3u);
  EXPECT_EQ(read[0].reason, "ok");
  EXPECT_EQ(read[0].cost, 0.0123456789);
  EXPECT_TRUE(read[0].split.empty() && std::isnan(read[0].F) && read[0].joints.empty());
  EXPECT_EQ(read[2].error, "scene.yaml:3: bad   quoted  line");
}

TEST(RawRows, ACutOffLastLineIsDroppedOrReportedAndBrokenFilesSayWhere) {
  const auto dir = testing::FreshTempDir("raw_rows");
  const std::string good = testing::ReadText(Golden("raw-rows.csv"));
  const auto cut = testing::WriteText(dir / "cut.csv", good + "barrett,table2,4A-003,A,ga,1,3,16");  // no newline
  EXPECT_EQ(ReadRawRows(cut).size(), 3u);
  EXPECT_THAT([&] { ReadRawRows(cut, nullptr, CutTail::kReport); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("cut.csv:5: the last line is cut off")));
  const auto header = testing::WriteText(dir / "header.csv", "hand,experiment\n");
  EXPECT_THAT([&] { ReadRawRows(header); }, ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("header.csv:1: expected the raw-row header")));
  const auto fields = testing::WriteText(dir / "fields.csv", RawHeader() + "\nbarrett,table2\n");
  EXPECT_THAT([&] { ReadRawRows(fields); }, ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("fields.csv:2: expected 41 fields, found 2")));
  std::string bad = FormatRawRow(SomeRows()[0]);
  bad.replace(bad.find("0.0123456789"), 12, "zero");
  const auto number = testing::WriteText(dir / "number.csv", RawHeader() + "\n" + bad + "\n");
  EXPECT_THAT([&] { ReadRawRows(number); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("number.csv:2: cost: expected a number, found 'zero'")));
  // An integer with text after it is no integer.
  std::string trailing = FormatRawRow(SomeRows()[0]);
  const size_t comma = [&] {
    size_t at = 0;
    for (int k = 0; k < 13; ++k) at = trailing.find(',', at) + 1;
    return at;
  }();  // the start of `contacts`, column 13
  trailing.insert(trailing.find(',', comma), "x");
  const auto integer = testing::WriteText(dir / "integer.csv", RawHeader() + "\n" + trailing + "\n");
  EXPECT_THAT([&] { ReadRawRows(integer); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("integer.csv:2: contacts: expected an integer, found '")));
  // A reason no row can have, a valid flag that is neither 0 nor 1, and a valid row whose reason is
  // not ok: each reported with its line, not counted.
  const RawRow row = SomeRows()[0];
  const std::string line = FormatRawRow(row);
  const std::string flag = row.valid ? ",1," + row.reason + "," : ",0," + row.reason + ",";
  ASSERT_NE(line.find(flag), std::string::npos) << line;
  auto with = [&](const std::string& replacement) {
    std::string text = line;
    text.replace(text.find(flag), flag.size(), replacement);
    return RawHeader() + "\n" + text + "\n";
  };
  const auto reason = testing::WriteText(dir / "reason.csv", with(row.valid ? ",1,okk," : ",0,okk,"));
  EXPECT_THAT([&] { ReadRawRows(reason); }, ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("reason.csv:2: reason: 'okk' is not one of")));
  const auto valid = testing::WriteText(dir / "valid.csv", with(",yes," + row.reason + ","));
  EXPECT_THAT([&] { ReadRawRows(valid); }, ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("valid.csv:2: valid: expected 0 or 1, found 'yes'")));
  const auto mismatch = testing::WriteText(dir / "mismatch.csv", with(",1,not_force_closure,"));
  EXPECT_THAT([&] { ReadRawRows(mismatch); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("mismatch.csv:2: valid 1 with reason 'not_force_closure'")));
  std::filesystem::remove_all(dir);
}

TEST(RawRows, CompleteJobsKeepsWholeJobsOnceAcrossFiles) {
  std::vector<RawRow> rows = SomeRows();  // ga run 2 (2 rows), table run 1 (1 row)
  std::set<std::string> seen;
  std::vector<RawRow> cut(rows.begin() + 1, rows.end());  // ga run 2 lost a row
  const std::vector<RawRow> kept = CompleteJobs(cut, &seen);
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_EQ(kept[0].method, "table");
  EXPECT_EQ(CompleteJobs(rows, &seen).size(), 2u);  // the table job was already seen
  EXPECT_EQ(seen.size(), 2u);
  EXPECT_EQ(JobKey(rows[0]), "barrett|table2|4A-003|ga|2");
}

GraspFile SomeGraspFile() {
  GraspFile f;
  f.validated = true;
  f.scene = "scenes/4B-seed7.yaml", f.hand = "barrett", f.urdf = "hands/barrett/barrett.urdf", f.preshape = "mug";
  f.scene_digest = "3ca0234fb8332cee";
  f.method = "ga", f.seed = 7;
  f.params = {{"cost.zeta", "0.02"}, {"force_closure.rho", "8"}, {"force_closure.solver", "glpk"}, {"ga.population", "160"}};
  f.object.mesh = "objects/mug_small.obj";
  f.object.X_WO = FilePose::Of(MakePose({0.01, -0.02, 0.03}, Eigen::Quaterniond(0.92, 0, 0, 0.39).normalized()));
  f.object.centroid_W = {0.01, -0.02, 0.07};
  f.object.max_radius = 0.0625;
  f.planner = {160, 1200, 4321, 98, 14, false, 2400, 567890, 0.0125, 0.03, 3};
  f.timings = {0.01, 0.2, 0.3, 0.9, 0.004, 1.6, 0.2};
  const std::vector<std::pair<std::string, double>> joints{{"j_spread", 0.1}, {"j_f1_prox", 1.25}, {"j_f1_dist", 0.5}};
  GraspFileEntry valid;
  valid.rank = 1, valid.cost = 0.0125, valid.F = 0.01, valid.S = 2, valid.X = 1, valid.fit_set = "distal";
  valid.planner_hpo = FilePose::Of(MakePose({0.1, 0.2, 0.3}, Eigen::Quaterniond(0.5, 0.5, -0.5, 0.5)));
  valid.snapped_hpo = FilePose::Of(MakePose({0.1, 0.2, 0.31}, Eigen::Quaterniond(0.5, 0.5, -0.5, 0.5)));
  valid.preshape = "mug";
  valid.X_WH = FilePose::Of(MakePose({0.1, 0.2, 0.305}, Eigen::Quaterniond(0.5, 0.5, -0.5, 0.5)));
  valid.X_WR = FilePose::Of(MakePose({0.1, 0.2, 0.225}, Eigen::Quaterniond(0.5, 0.5, -0.5, 0.5)));
  valid.joints = joints;
  valid.validated = true, valid.valid = true, valid.reason = "ok", valid.epsilon = 0.083;
  valid.backoff = 0.004, valid.controller_steps = 61, valid.validation_s = 0.021;
  valid.hull_share = 0.25, valid.snap_mm = 1.5, valid.snap_deg = 2.0;
  valid.contacts = {{{0.02, 0.03, 0.05}, {0, 1, 0}, "f1_dist"}, {{0.02, -0.03, 0.05}, {0, -1, 0}, "f2_dist"}};
  valid.path = {{0.1, 0.75, 0.25}, {0.1, 1.25, 0.5}};
  GraspFileEntry touching = valid;
  touching.rank = 2, touching.valid = false, touching.reason = "obstacle_collision", touching.epsilon = 0, touching.cost = 0.02;
  touching.obstacle_touches = {{"f3_prox", "big_box_1"}};
  touching.reason_detail = "clutter_while_closing";
  GraspFileEntry baseline = valid;
  baseline.rank = 3, baseline.cost = kNaN, baseline.F = baseline.S = kNaN, baseline.fit_set = "all";
  baseline.hull_share = kNaN, baseline.snap_mm = baseline.snap_deg = 0;
  baseline.rule = "face +x ray 1/3,2/3 roll 0/8 preshape box standoff 0.02", baseline.cylcm_score = 0.21;
  GraspFileEntry missing;
  missing.rank = 4, missing.has_candidate = false, missing.joints = joints, missing.path.clear();
  missing.validated = true, missing.reason = "no_candidate";
  f.grasps = {valid, touching, baseline, missing};
  f.planner.to_validate = 4;
  return f;
}

TEST(GraspFile, TheJsonGoldenFileIsWhatTheWriterWritesAndReadsBackExactly) {
  const GraspFile f = SomeGraspFile();
  const std::string text = WriteGraspJson(f);
  EXPECT_EQ(text, GoldenText("grasps.json", text));
  const GraspFile read = ReadGraspJson(testing::ReadText(Golden("grasps.json")), "grasps.json");
  EXPECT_EQ(WriteGraspJson(read), text);  // every value came back
  EXPECT_EQ(read.params, f.params);
  ASSERT_EQ(read.grasps.size(), 4u);
  ExpectSamePose(read.grasps[0].X_WH, f.grasps[0].X_WH, "hpo");
  ExpectSamePose(read.object.X_WO, f.object.X_WO, "object pose");
  EXPECT_EQ(read.grasps[0].joints, f.grasps[0].joints);
  EXPECT_EQ(read.grasps[0].path, f.grasps[0].path);
  EXPECT_EQ(read.grasps[0].contacts[1].n_W, Eigen::Vector3d(0, -1, 0));
  EXPECT_EQ(read.grasps[1].obstacle_touches[0].body, "big_box_1");
  EXPECT_EQ(read.grasps[1].reason_detail, "clutter_while_closing");
  EXPECT_EQ(read.grasps[0].hull_share, 0.25);
  EXPECT_TRUE(std::isnan(read.grasps[2].hull_share));
  EXPECT_TRUE(std::isnan(read.grasps[2].cost));
  EXPECT_EQ(*read.grasps[2].cylcm_score, 0.21);
  EXPECT_FALSE(read.grasps[3].has_candidate);
  EXPECT_EQ(read.grasps[3].reason, "no_candidate");
  // What a reader needs without the docs: units, frames, the best valid grasp, near-copies marked
  // (ranks 2 and 3 are rank 1's pose and joints).
  EXPECT_NE(text.find("\"units\": \"metres, radians, seconds"), std::string::npos);
  EXPECT_NE(text.find("\"frames\": {"), std::string::npos);
  EXPECT_NE(text.find("\"best_valid\": 1,"), std::string::npos);
  size_t copies = 0;
  for (size_t at = text.find("\"duplicate_of\":1"); at != std::string::npos; at = text.find("\"duplicate_of\":1", at + 1)) ++copies;
  EXPECT_EQ(copies, 2u);
}

TEST(GraspFile, NearCopiesAreWithinAMillimetreAndADegree) {
  GraspFile f = SomeGraspFile();
  EXPECT_EQ(NearCopyOf(f.grasps, 0), 0);
  EXPECT_EQ(NearCopyOf(f.grasps, 1), 1);
  EXPECT_EQ(NearCopyOf(f.grasps, 3), 0);  // no candidate
  const Eigen::Isometry3d X = f.grasps[1].X_WR.Isometry();
  f.grasps[1].X_WR = FilePose::Of(MakePose(X.translation() + Eigen::Vector3d(0, 0, 0.0009), Eigen::Quaterniond(X.linear())));
  EXPECT_EQ(NearCopyOf(f.grasps, 1), 1);
  f.grasps[1].X_WR = FilePose::Of(MakePose(X.translation() + Eigen::Vector3d(0, 0, 0.0011), Eigen::Quaterniond(X.linear())));
  EXPECT_EQ(NearCopyOf(f.grasps, 1), 0);
  f.grasps[1].X_WR = f.grasps[0].X_WR;
  f.grasps[1].joints[1].second += 0.02;  // more than a degree
  EXPECT_EQ(NearCopyOf(f.grasps, 1), 0);
  // Rank 3 copies rank 1 still; a file without a valid grasp has best_valid null.
  EXPECT_EQ(NearCopyOf(f.grasps, 2), 1);
  for (GraspFileEntry& g : f.grasps) g.valid = false;
  EXPECT_NE(WriteGraspJson(f).find("\"best_valid\": null,"), std::string::npos);
}

TEST(GraspFile, ThePathIsReadByItsJointNamesInAnyOrder) {
  const GraspFile f = SomeGraspFile();
  std::string text = WriteGraspJson(f);
  // The writer's order is that of joints; swap the first two names and their columns.
  const std::string written = "\"joints\":[\"j_spread\",\"j_f1_prox\",\"j_f1_dist\"],\"configurations\":[[0.1,0.75,0.25],[0.1,1.25,0.5]]";
  ASSERT_NE(text.find(written), std::string::npos) << text;
  text.replace(text.find(written), written.size(),
               "\"joints\":[\"j_f1_prox\",\"j_spread\",\"j_f1_dist\"],\"configurations\":[[0.75,0.1,0.25],[1.25,0.1,0.5]]");
  EXPECT_EQ(ReadGraspJson(text, "g.json").grasps[0].path, f.grasps[0].path);
  std::string bad = WriteGraspJson(f);
  bad.replace(bad.find("\"j_f1_dist\"],\"configurations\""), 11, "\"j_other\"");
  EXPECT_THAT([&] { ReadGraspJson(bad, "g.json"); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("g.json: grasps[0].path.joints: names a joint that is not in joints")));
}

TEST(GraspFile, ABrokenJsonFileSaysWhatWasExpectedWhere) {
  std::string text = testing::ReadText(Golden("grasps.json"));
  auto expect_error = [](const std::string& broken, const std::string& message) {
    EXPECT_THAT([&] { ReadGraspJson(broken, "g.json"); }, ::testing::ThrowsMessage<std::runtime_error>(HasSubstr(message)));
  };
  std::string normal = text;
  normal.replace(normal.find("\"normal\":[0.0,1.0,0.0]"), 22, "\"normal\":[0.0,1.0]");
  expect_error(normal, "g.json: grasps[0].contacts[0].normal: expected 3 numbers");
  std::string missing = text;
  missing.replace(missing.find("\"reason\":\"ok\""), 13, "\"reasons\":\"ok\"");
  expect_error(missing, "g.json: grasps[0]: missing key 'reason'");
  expect_error("{\"schema\": ", "g.json: not JSON");
  expect_error("{\"schema\": \"other/1\"}", "g.json: schema: expected graspsynth.grasps/1");
}

TEST(GraspFile, TheCsvGoldenFileIsWhatTheWriterWritesAndReadsBack) {
  const GraspFile f = SomeGraspFile();
  const std::string text = WriteGraspCsv(f);
  EXPECT_EQ(text, GoldenText("grasps.csv", text));
  const std::vector<GraspCsvRow> rows = ReadGraspCsv(text, "grasps.csv");
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].cost, 0.0125);
  EXPECT_EQ(rows[0].contacts, 2);
  ExpectSamePose(rows[0].X_WH, f.grasps[0].X_WH, "csv pose");
  EXPECT_TRUE(std::isnan(rows[2].cost));
  EXPECT_FALSE(rows[3].has_candidate);
  EXPECT_EQ(rows[3].reason, "no_candidate");
  // Enough to rebuild a grasp: preshape, the URDF root pose and every joint; near-copies marked.
  EXPECT_EQ(rows[0].preshape, "mug");
  ExpectSamePose(rows[0].X_WR, f.grasps[0].X_WR, "csv root pose");
  EXPECT_EQ(rows[0].joints, f.grasps[0].joints);
  EXPECT_EQ(rows[3].joints, f.grasps[3].joints);
  EXPECT_EQ(rows[0].duplicate_of, 0);
  EXPECT_EQ(rows[1].duplicate_of, 1);
  EXPECT_THAT([&] { ReadGraspCsv(text + "5,1\n", "g.csv"); }, ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("g.csv:6: expected 34 fields")));
}

TEST(GraspTableFile, TheGoldenFileIsWhatTheWriterWritesAndReadsBackExactly) {
  GraspTableFile t;
  t.key = "0123456789abcdef", t.tried = 4096;
  GraspTableFileEntry g;
  g.p_OH = {0.1, -0.2, 1.0 / 3.0};
  g.q_OH = Eigen::Quaterniond(0.5, 0.5, -0.5, 0.5);
  g.preshape = "box", g.epsilon = 0.1697;
  g.contacts = {{{0.025, 0, 0.01}, {1, 0, 0}, "f1_dist"}, {{-0.025, 0, 0.01}, {-1, 0, 0}, "f2_dist"}};
  g.rule = "face +z ray 0/2,1/2 roll 3/8 preshape box standoff 0.02";
  t.grasps = {g, g};
  t.grasps[1].contacts.clear();
  const std::string text = WriteGraspTableFile(t);
  EXPECT_EQ(text, GoldenText("grasp-table.table", text));
  const std::optional<GraspTableFile> read = ReadGraspTableFile(testing::ReadText(Golden("grasp-table.table")));
  ASSERT_TRUE(read);
  EXPECT_EQ(WriteGraspTableFile(*read), text);
  EXPECT_EQ(read->grasps[0].p_OH.z(), 1.0 / 3.0);
  EXPECT_EQ(read->grasps[0].rule, g.rule);
  // A file cut short, or of another version, is not a table (a cache rebuilds it).
  EXPECT_FALSE(ReadGraspTableFile(text.substr(0, text.rfind("grasp "))));
  std::string other = text;
  other.replace(other.find("v1"), 2, "v0");
  EXPECT_FALSE(ReadGraspTableFile(other));
}

TEST(ContentHash, IsFnv1a64) {
  ContentHash empty;
  EXPECT_EQ(empty.Hex(), "cbf29ce484222325");  // FNV-1a's published test vectors
  ContentHash a;
  a.Bytes("a", 1);
  EXPECT_EQ(a.Hex(), "af63dc4c8601ec8c");
  ContentHash ab, a_b;
  ab.Text("ab"), ab.Text("c");
  a_b.Text("a"), a_b.Text("bc");
  EXPECT_NE(ab.Hex(), a_b.Hex());
}

TEST(Protocol, ThePapersProtocolFileSaysThePapersProtocol) {
  Diagnostics d;
  const std::optional<Protocol> p = LoadProtocol(testing::SourceDir() / "configs/protocol.yaml", kMethods, d);
  ASSERT_TRUE(p) << d.FormatAll();
  EXPECT_EQ(p->hands, std::vector<std::string>{"barrett"});
  EXPECT_EQ(p->objects, (std::vector<std::string>{"A", "B", "C", "D"}));
  EXPECT_EQ(p->table1_methods, (MethodRuns{{"ga", 63}, {"random", 10}}));
  ASSERT_EQ(p->handmade.size(), 3u);
  EXPECT_EQ(p->handmade[2].file, "scenes/3-shelf.yaml");
  EXPECT_EQ(p->generated, 100);
  EXPECT_EQ(p->table2_methods, (MethodRuns{{"ga", 30}, {"table", 1}, {"table_own", 1}, {"primitives", 1}}));
  EXPECT_EQ(p->fig9_seeds, 20000);
  EXPECT_EQ(p->fig8_grasps, 1000);
  ASSERT_TRUE(p->FindSplit("dev") && p->FindSplit("test"));
  EXPECT_EQ(p->SplitOfSeed(1)->name, "dev");
  EXPECT_EQ(p->FindSplit("dev")->tune_scenes, 20);
  EXPECT_EQ(p->SplitOfSeed(2)->table1_scene, "generated");
  EXPECT_EQ(p->SplitOfSeed(3)->name, "final");
  EXPECT_EQ(p->SplitOfSeed(4), nullptr);
  // The preshapes frozen on the dev split, and the parameter file chosen with them.
  EXPECT_EQ(p->PreshapeFor("barrett", "A"), "t_shape");
  EXPECT_EQ(p->PreshapeFor("barrett", "D"), "statue");
  EXPECT_EQ(p->PreshapeFor("barrett", "E"), "");
  EXPECT_EQ(p->PreshapeFor("shadow", "A"), "");
  EXPECT_EQ(p->params, "configs/frozen.yaml");
  // Written and read back, it is the same protocol.
  const std::optional<Protocol> again = ParseProtocol(ProtocolYaml(*p), "written.yaml", kMethods, d);
  ASSERT_TRUE(again) << d.FormatAll();
  EXPECT_EQ(ProtocolYaml(*again), ProtocolYaml(*p));
}

TEST(Protocol, ABrokenProtocolSaysWhereAndWhatWasExpected) {
  std::string text = testing::ReadText(testing::SourceDir() / "configs/protocol.yaml");
  text.replace(text.find("{ga: 30,"), 8, "{gaa: 30,");
  text.replace(text.find("  seeds: 20000"), 14, "  seed: 20000");
  Diagnostics d;
  EXPECT_FALSE(ParseProtocol(text, "p.yaml", kMethods, d));
  const std::string all = d.FormatAll();
  EXPECT_THAT(all, HasSubstr("p.yaml:28:18:"));
  EXPECT_THAT(all, HasSubstr("unknown method 'gaa' (expected one of: ga, random, table, table_own, primitives, seed)"));
  EXPECT_THAT(all, HasSubstr("seeds"));
}

TEST(Protocol, FrozenPreshapesAndParamsReadBackAndNameOnlyTheProtocolsHands) {
  std::string text = testing::ReadText(testing::SourceDir() / "configs/protocol.yaml");
  text.replace(text.find("params: configs/frozen.yaml"), 27, "params: configs/glpk.yaml");
  Diagnostics d;
  const std::optional<Protocol> p = ParseProtocol(text, "p.yaml", kMethods, d);
  ASSERT_TRUE(p) << d.FormatAll();
  EXPECT_EQ(p->params, "configs/glpk.yaml");
  const std::optional<Protocol> again = ParseProtocol(ProtocolYaml(*p), "written.yaml", kMethods, d);
  ASSERT_TRUE(again) << d.FormatAll();
  EXPECT_EQ(again->params, "configs/glpk.yaml");
  EXPECT_EQ(again->preshapes, p->preshapes);
  // Preshapes for a hand the protocol does not run are a located error.
  std::string bad = testing::ReadText(testing::SourceDir() / "configs/protocol.yaml");
  bad.replace(bad.find("  barrett: {A: t_shape"), 10, "  shadow: ");
  EXPECT_FALSE(ParseProtocol(bad, "p.yaml", kMethods, d));
  EXPECT_THAT(d.FormatAll(), HasSubstr("preshapes for hand 'shadow', which is not one of the protocol's hands"));

}

TEST(BenchContext, ReadsWhatItWritesAndTheFirstVersionAsThePapersProtocol) {
  const auto dir = testing::FreshTempDir("context");
  Diagnostics d;
  const std::optional<Protocol> p = LoadProtocol(testing::SourceDir() / "configs/protocol.yaml", kMethods, d);
  ASSERT_TRUE(p) << d.FormatAll();
  BenchContext c;
  c.tool = "graspsynth 0.1.0", c.git = "abc123", c.build_type = "Release", c.dependencies = "Eigen 3.4.0, Bullet 3.24";
  c.seed = 2, c.split = "test", c.protocol = *p;
  c.params = {{"cost.zeta", "0.02"}, {"force_closure.solver", "glpk"}};
  const std::string text = WriteBenchContext(c);
  EXPECT_EQ(text, GoldenText("bench.yaml", text));
  const std::optional<BenchContext> read = ReadBenchContext(Golden("bench.yaml"), kMethods, d);
  ASSERT_TRUE(read) << d.FormatAll();
  EXPECT_EQ(WriteBenchContext(*read), text);
  // The committed full run's context is the paper's protocol file as it stands, on the final split.
  const std::optional<BenchContext> full =
      ReadBenchContext(testing::SourceDir() / "results/full/bench/1-of-2/bench.yaml", kMethods, d);
  ASSERT_TRUE(full) << d.FormatAll();
  EXPECT_EQ(full->seed, 3u);
  EXPECT_EQ(full->split, "final");
  EXPECT_EQ(ProtocolYaml(full->protocol), ProtocolYaml(*p));
  // The first version of the context (an earlier full run's, kept as a golden file) reads as the
  // paper's protocol of then.
  const std::optional<BenchContext> legacy = ReadBenchContext(Golden("bench-v1.yaml"), kMethods, d);
  ASSERT_TRUE(legacy) << d.FormatAll();
  EXPECT_EQ(legacy->seed, 1u);
  EXPECT_EQ(ProtocolYaml(legacy->protocol), ProtocolYaml([&] {
              Protocol paper = *p;
              paper.splits.clear();
              paper.preshapes.clear();  // the first version had no frozen choices,
              paper.params.clear();
              paper.table1_methods = {{"ga", 63}, {"random", 1}};  // ran random sampling once
              paper.table2_methods.erase(std::remove_if(paper.table2_methods.begin(), paper.table2_methods.end(),
                                                        [](const auto& m) { return m.first == "table_own"; }),
                                         paper.table2_methods.end());  // and had no like-for-like table
              return paper;
            }()));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace graspsynth
