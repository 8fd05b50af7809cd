#include "io/raw_rows.h"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <stdexcept>

#include "core/number.h"

namespace graspsynth {
namespace {

constexpr char kHeaderV1[] =
    "hand,experiment,scene,object,method,scene_seed,run,rows_in_run,rank,cost,valid,reason,epsilon,contacts,"
    "contacts_unsafe,cylcm_s,concm_s,cost_s,validation_s,error";
constexpr char kHeaderV2Tail[] =
    ",split,F,S,X,fit_set,hull_share,snap_mm,snap_deg,backoff_mm,reason_detail,touch_link,touch_body,"
    "px,py,pz,qw,qx,qy,qz,joints";
constexpr char kHeaderV3Tail[] = ",path";
constexpr size_t kFieldsV1 = 20, kFieldsV2 = 40, kFieldsV3 = 41;

// The path field: configurations separated by '|'; the first has every value (';'-separated),
// each later one only the values that changed from the one before, as index:value.
std::string FormatPath(const std::vector<std::vector<double>>& path) {
  std::string out;
  for (size_t w = 0; w < path.size(); ++w) {
    if (w) out += "|";
    bool first = true;
    for (size_t k = 0; k < path[w].size(); ++k) {
      if (w && path[w][k] == path[w - 1][k]) continue;
      if (!first) out += ";";
      first = false;
      out += w ? std::to_string(k) + ":" + FormatDouble(path[w][k]) : FormatDouble(path[w][k]);
    }
  }
  return out;
}

// Throws std::invalid_argument on a malformed field.
std::vector<std::vector<double>> ParsePath(const std::string& field) {
  std::vector<std::vector<double>> path;
  if (field.empty()) return path;
  std::stringstream steps(field);
  for (std::string step; std::getline(steps, step, '|');) {
    std::vector<double> q = path.empty() ? std::vector<double>{} : path.back();
    std::stringstream values(step);
    for (std::string value; std::getline(values, value, ';');) {
      if (path.empty()) {
        q.push_back(ParseDouble(value));
        continue;
      }
      const size_t colon = value.find(':');
      if (colon == std::string::npos) throw std::invalid_argument("path: expected index:value");
      const size_t k = std::stoul(value.substr(0, colon));
      if (k >= q.size()) throw std::invalid_argument("path: joint index out of range");
      q[k] = ParseDouble(value.substr(colon + 1));
    }
    path.push_back(std::move(q));
  }
  return path;
}

// The name of column k of the raw-row header (every version's columns are a prefix of it).
std::string ColumnName(int k) {
  std::stringstream header(RawHeader());
  std::string name;
  for (int i = 0; i <= k && std::getline(header, name, ',');) ++i;
  return name;
}

// Error messages go in one CSV field: no commas, quotes or newlines.
std::string Field(std::string s) {
  for (char& c : s)
    if (c == ',' || c == '"' || c == '\n' || c == '\r') c = ' ';
  return s;
}

}  // namespace

std::string RawHeader() { return std::string(kHeaderV1) + kHeaderV2Tail + kHeaderV3Tail; }

std::string FormatRawRow(const RawRow& r) {
  std::ostringstream out;
  out << r.hand << "," << r.experiment << "," << r.scene << "," << r.object << "," << r.method << "," << r.scene_seed << ","
      << r.run << "," << r.rows_in_run << "," << r.rank << "," << FormatDouble(r.cost) << "," << (r.valid ? 1 : 0) << ","
      << r.reason << "," << FormatDouble(r.epsilon) << "," << r.contacts << "," << r.contacts_unsafe << ","
      << FormatDouble(r.cylcm_s) << "," << FormatDouble(r.concm_s) << "," << FormatDouble(r.cost_s) << ","
      << FormatDouble(r.validation_s) << "," << Field(r.error);
  out << "," << Field(r.split) << "," << FormatDouble(r.F) << "," << FormatDouble(r.S) << "," << FormatDouble(r.X) << "," << r.fit_set
      << "," << FormatDouble(r.hull_share) << "," << FormatDouble(r.snap_mm) << "," << FormatDouble(r.snap_deg) << ","
      << FormatDouble(r.backoff_mm) << "," << Field(r.reason_detail) << "," << Field(r.touch_link) << "," << Field(r.touch_body);
  for (double x : r.pose) out << "," << FormatDouble(x);
  out << ",";
  for (size_t k = 0; k < r.joints.size(); ++k) out << (k ? ";" : "") << FormatDouble(r.joints[k]);
  out << "," << FormatPath(r.path);
  return out.str();
}

std::vector<RawRow> ReadRawRows(const std::filesystem::path& file, int* version, CutTail cut_tail) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": cannot be read");
  std::vector<RawRow> rows;
  std::string line;
  int number = 0;
  size_t fields = 0;
  const std::string v2 = std::string(kHeaderV1) + kHeaderV2Tail, v3 = RawHeader();
  while (std::getline(in, line)) {
    ++number;
    if (number == 1) {
      if (line == kHeaderV1) fields = kFieldsV1;
      else if (line == v2) fields = kFieldsV2;
      else if (line == v3) fields = kFieldsV3;
      else throw std::runtime_error(file.string() + ":1: expected the raw-row header '" + v3 + "' (or an earlier version's)");
      if (version) *version = fields == kFieldsV3 ? 3 : fields == kFieldsV2 ? 2 : 1;
      continue;
    }
    if (in.eof() && !line.empty()) {  // a last line without its newline: cut off by a kill
      if (cut_tail == CutTail::kDrop) break;
      throw std::runtime_error(file.string() + ":" + std::to_string(number) +
                               ": the last line is cut off (no newline at its end: the bench writing it was stopped); "
                               "finish the bench with --resume first");
    }
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) f.push_back(cell);
    if (!line.empty() && line.back() == ',') f.push_back("");
    if (f.size() != fields) {
      throw std::runtime_error(file.string() + ":" + std::to_string(number) + ": expected " + std::to_string(fields) +
                               " fields, found " + std::to_string(f.size()));
    }
    // What a row says must be one of the things a row can say: a truncated or edited file is
    // reported here with its line, not counted.
    const auto where = [&] { return file.string() + ":" + std::to_string(number) + ": "; };
    if (f[10] != "0" && f[10] != "1") throw std::runtime_error(where() + "valid: expected 0 or 1, found '" + f[10] + "'");
    static const char* const kReasons[] = {"ok", "obstacle_collision", "not_force_closure", "too_few_contacts",
                                           "start_in_collision", "no_candidate", "error"};
    if (std::find(std::begin(kReasons), std::end(kReasons), f[11]) == std::end(kReasons))
      throw std::runtime_error(where() + "reason: '" + f[11] +
                               "' is not one of ok, obstacle_collision, not_force_closure, too_few_contacts, start_in_collision, "
                               "no_candidate, error");
    if ((f[10] == "1") != (f[11] == "ok"))
      throw std::runtime_error(where() + "valid " + f[10] + " with reason '" + f[11] + "': a row is valid exactly when its reason is ok");
    // Each number is read whole (no trailing text) and named by its column when it is not one.
    const auto fail = [&](int k, const std::string& what) {
      return std::runtime_error(where() + ColumnName(k) + ": expected " + what + ", found '" + f[k] + "'");
    };
    const auto integer = [&](int k) {
      size_t used = 0;
      int x = 0;
      try {
        x = std::stoi(f[k], &used);
      } catch (const std::exception&) {
        throw fail(k, "an integer");
      }
      if (used != f[k].size()) throw fail(k, "an integer");
      return x;
    };
    const auto number = [&](int k) {
      try {
        return ParseDouble(f[k]);
      } catch (const std::exception&) {
        throw fail(k, "a number");
      }
    };
    RawRow r;
    r.hand = f[0], r.experiment = f[1], r.scene = f[2], r.object = f[3], r.method = f[4];
    try {
      size_t used = 0;
      r.scene_seed = std::stoull(f[5], &used);
      if (used != f[5].size() || f[5][0] == '-') throw std::invalid_argument("seed");
    } catch (const std::exception&) {
      throw fail(5, "an unsigned integer");
    }
    r.run = integer(6), r.rows_in_run = integer(7), r.rank = integer(8);
    r.cost = number(9);
    r.valid = f[10] == "1";
    r.reason = f[11];
    r.epsilon = number(12);
    r.contacts = integer(13), r.contacts_unsafe = integer(14);
    r.cylcm_s = number(15), r.concm_s = number(16), r.cost_s = number(17);
    r.validation_s = number(18);
    r.error = f[19];
    if (fields >= kFieldsV2) {
      r.split = f[20];
      r.F = number(21), r.S = number(22), r.X = number(23);
      r.fit_set = f[24];
      r.hull_share = number(25), r.snap_mm = number(26), r.snap_deg = number(27);
      r.backoff_mm = number(28);
      r.reason_detail = f[29], r.touch_link = f[30], r.touch_body = f[31];
      for (int k = 0; k < 7; ++k) r.pose[k] = number(32 + k);
      try {
        std::stringstream joints(f[39]);
        for (std::string value; std::getline(joints, value, ';');) r.joints.push_back(ParseDouble(value));
      } catch (const std::exception&) {
        throw fail(39, "joint values separated by ';'");
      }
    }
    if (fields >= kFieldsV3) {
      try {
        r.path = ParsePath(f[40]);
      } catch (const std::exception&) {
        throw fail(40, "a controller path (configurations separated by '|')");
      }
      for (const std::vector<double>& q : r.path)
        if (q.size() != r.joints.size()) throw fail(40, "a path whose every configuration has one value per joint");
    }
    rows.push_back(std::move(r));
  }
  return rows;
}

std::string JobKey(const std::string& hand, const std::string& experiment, const std::string& scene, const std::string& method,
                   int run) {
  return hand + "|" + experiment + "|" + scene + "|" + method + "|" + std::to_string(run);
}

std::string JobKey(const RawRow& r) { return JobKey(r.hand, r.experiment, r.scene, r.method, r.run); }

std::vector<RawRow> CompleteJobs(std::vector<RawRow> rows, std::set<std::string>* seen) {
  std::map<std::string, int> count;
  for (const RawRow& r : rows) ++count[JobKey(r)];
  std::vector<RawRow> kept;
  std::set<std::string> here;
  for (RawRow& r : rows) {
    const std::string key = JobKey(r);
    if (count[key] != r.rows_in_run || seen->count(key)) continue;
    here.insert(key);
    kept.push_back(std::move(r));
  }
  seen->insert(here.begin(), here.end());
  return kept;
}

}  // namespace graspsynth
