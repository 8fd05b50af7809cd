#include "io/grasp_file.h"

#include <cmath>
#include <cstdlib>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "core/number.h"
#include "core/pose.h"

namespace graspsynth {
namespace {

using Json = nlohmann::ordered_json;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A number, or null when it is not finite.
Json Num(double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); }

Json Vec(const Eigen::Vector3d& v) { return Json::array({Num(v.x()), Num(v.y()), Num(v.z())}); }

Json PoseJson(const FilePose& X) {
  const Eigen::Quaterniond& q = X.orientation;
  return Json{{"position", Vec(X.position)}, {"orientation", Json::array({Num(q.w()), Num(q.x()), Num(q.y()), Num(q.z())})}};
}

// A parameter's text as JSON: an integer or a number when it is one, else a string.
Json ParamJson(const std::string& value) {
  if (value.empty()) return value;
  char* end = nullptr;
  const long long integer = std::strtoll(value.c_str(), &end, 10);
  if (end == value.c_str() + value.size()) return integer;
  const double number = std::strtod(value.c_str(), &end);
  const bool plain = value.find_first_of("xXnNiI") == std::string::npos;  // no hex, nan or inf
  if (end == value.c_str() + value.size() && plain) return number;
  return value;
}

Json JointsJson(const std::vector<std::pair<std::string, double>>& joints) {
  Json j = Json::object();
  for (const auto& [name, value] : joints) j[name] = Num(value);
  return j;
}

Json EntryJson(const GraspFileEntry& g) {
  Json j;
  j["rank"] = g.rank;
  if (!g.has_candidate) {
    j["cost"] = nullptr, j["cost_terms"] = nullptr, j["planner_hpo"] = nullptr, j["hpo"] = nullptr, j["root_pose"] = nullptr;
    j["joints"] = JointsJson(g.joints);
    j["validated"] = g.validated, j["valid"] = false, j["reason"] = g.reason, j["epsilon"] = Num(g.epsilon);
    j["contacts"] = Json::array();
    return j;
  }
  j["cost"] = Num(g.cost);
  j["cost_terms"] = Json{{"F", Num(g.F)}, {"S", Num(g.S)}, {"X", Num(g.X)}, {"set", g.fit_set}};
  j["planner_hpo"] = PoseJson(g.planner_hpo);
  j["snapped_hpo"] = PoseJson(g.snapped_hpo);
  j["preshape"] = g.preshape;
  if (!g.rule.empty()) j["rule"] = g.rule;
  if (g.cylcm_score) j["cylcm_score"] = Num(*g.cylcm_score);
  j["hpo"] = PoseJson(g.X_WH);
  j["root_pose"] = PoseJson(g.X_WR);
  j["joints"] = JointsJson(g.joints);
  j["validated"] = g.validated, j["valid"] = g.valid, j["reason"] = g.reason, j["epsilon"] = Num(g.epsilon);
  if (g.backoff) j["backoff"] = Num(*g.backoff);
  if (g.controller_steps) j["controller_steps"] = *g.controller_steps;
  if (!g.path.empty()) {
    // Self-describing: the joint names of each configuration's values, in their order (a
    // reader whose JSON objects lose key order keeps the pairing).
    Json names = Json::array(), steps = Json::array();
    for (const auto& joint : g.joints) names.push_back(joint.first);
    for (const std::vector<double>& q : g.path) {
      Json values = Json::array();
      for (double v : q) values.push_back(Num(v));
      steps.push_back(values);
    }
    j["path"] = Json{{"joints", names}, {"configurations", steps}};
  }
  if (g.validation_s) j["validation_s"] = Num(*g.validation_s);
  if (g.validated) j["reason_detail"] = g.reason_detail;
  j["diagnostics"] = Json{{"hull_share", Num(g.hull_share)}, {"snap_mm", Num(g.snap_mm)}, {"snap_deg", Num(g.snap_deg)}};
  if (g.validated) {
    Json touches = Json::array();
    for (const GraspFileTouch& t : g.obstacle_touches) touches.push_back({{"link", t.link}, {"body", t.body}});
    j["obstacle_touches"] = touches;
  }
  Json contacts = Json::array();
  for (const GraspFileContact& c : g.contacts) contacts.push_back({{"position", Vec(c.p_W)}, {"normal", Vec(c.n_W)}, {"link", c.link}});
  j["contacts"] = contacts;
  return j;
}

// --- Reading: each accessor names the path of what it reads, so a message says where. ---

[[noreturn]] void Fail(const std::string& origin, const std::string& path, const std::string& what) {
  throw std::runtime_error(origin + ": " + path + ": " + what);
}

const Json& Get(const Json& j, const char* key, const std::string& origin, const std::string& path) {
  if (!j.is_object()) Fail(origin, path, "expected an object");
  const auto it = j.find(key);
  if (it == j.end()) Fail(origin, path, std::string("missing key '") + key + "'");
  return *it;
}

std::string Sub(const std::string& path, const char* key) { return path.empty() ? key : path + "." + key; }

double GetNum(const Json& j, const char* key, const std::string& origin, const std::string& path) {
  const Json& v = Get(j, key, origin, path);
  if (v.is_null()) return kNaN;
  if (!v.is_number()) Fail(origin, Sub(path, key), "expected a number or null");
  return v.get<double>();
}

long long GetInt(const Json& j, const char* key, const std::string& origin, const std::string& path) {
  const Json& v = Get(j, key, origin, path);
  if (!v.is_number_integer()) Fail(origin, Sub(path, key), "expected an integer");
  return v.get<long long>();
}

bool GetBool(const Json& j, const char* key, const std::string& origin, const std::string& path) {
  const Json& v = Get(j, key, origin, path);
  if (!v.is_boolean()) Fail(origin, Sub(path, key), "expected true or false");
  return v.get<bool>();
}

std::string GetString(const Json& j, const char* key, const std::string& origin, const std::string& path) {
  const Json& v = Get(j, key, origin, path);
  if (!v.is_string()) Fail(origin, Sub(path, key), "expected a string");
  return v.get<std::string>();
}

Eigen::Vector3d ToVec(const Json& v, const std::string& origin, const std::string& path) {
  if (!v.is_array() || v.size() != 3) Fail(origin, path, "expected 3 numbers");
  Eigen::Vector3d out;
  for (int i = 0; i < 3; ++i) {
    if (!v[i].is_number()) Fail(origin, path, "expected 3 numbers");
    out[i] = v[i].get<double>();
  }
  return out;
}

FilePose ToPose(const Json& v, const std::string& origin, const std::string& path) {
  const Eigen::Vector3d p = ToVec(Get(v, "position", origin, path), origin, path + ".position");
  const Json& q = Get(v, "orientation", origin, path);
  if (!q.is_array() || q.size() != 4) Fail(origin, path + ".orientation", "expected 4 numbers (w, x, y, z)");
  double c[4];
  for (int i = 0; i < 4; ++i) {
    if (!q[i].is_number()) Fail(origin, path + ".orientation", "expected 4 numbers (w, x, y, z)");
    c[i] = q[i].get<double>();
  }
  const Eigen::Quaterniond quat(c[0], c[1], c[2], c[3]);
  if (std::abs(quat.norm() - 1) > 1e-6) Fail(origin, path + ".orientation", "expected a unit quaternion");
  return {p, quat};
}

std::vector<std::pair<std::string, double>> ToJoints(const Json& v, const std::string& origin, const std::string& path) {
  if (!v.is_object()) Fail(origin, path, "expected an object of joint name: value");
  std::vector<std::pair<std::string, double>> joints;
  for (const auto& [name, value] : v.items()) {
    if (!value.is_number()) Fail(origin, path + "." + name, "expected a number");
    joints.emplace_back(name, value.get<double>());
  }
  return joints;
}

GraspFileEntry ReadEntry(const Json& j, const std::string& origin, const std::string& path) {
  GraspFileEntry g;
  g.rank = static_cast<int>(GetInt(j, "rank", origin, path));
  g.joints = ToJoints(Get(j, "joints", origin, path), origin, path + ".joints");
  g.validated = GetBool(j, "validated", origin, path);
  g.valid = GetBool(j, "valid", origin, path);
  g.reason = GetString(j, "reason", origin, path);
  g.epsilon = GetNum(j, "epsilon", origin, path);
  if (Get(j, "hpo", origin, path).is_null()) {
    g.has_candidate = false;
    g.cost = g.F = g.S = g.X = kNaN;
    return g;
  }
  g.cost = GetNum(j, "cost", origin, path);
  const Json& terms = Get(j, "cost_terms", origin, path);
  const std::string terms_path = path + ".cost_terms";
  g.F = GetNum(terms, "F", origin, terms_path), g.S = GetNum(terms, "S", origin, terms_path);
  g.X = GetNum(terms, "X", origin, terms_path);
  g.fit_set = GetString(terms, "set", origin, terms_path);
  g.planner_hpo = ToPose(Get(j, "planner_hpo", origin, path), origin, path + ".planner_hpo");
  g.snapped_hpo = ToPose(Get(j, "snapped_hpo", origin, path), origin, path + ".snapped_hpo");
  g.preshape = GetString(j, "preshape", origin, path);
  if (j.contains("rule")) g.rule = GetString(j, "rule", origin, path);
  if (j.contains("cylcm_score")) g.cylcm_score = GetNum(j, "cylcm_score", origin, path);
  g.X_WH = ToPose(Get(j, "hpo", origin, path), origin, path + ".hpo");
  g.X_WR = ToPose(Get(j, "root_pose", origin, path), origin, path + ".root_pose");
  if (j.contains("backoff")) g.backoff = GetNum(j, "backoff", origin, path);
  if (j.contains("controller_steps")) g.controller_steps = static_cast<int>(GetInt(j, "controller_steps", origin, path));
  if (j.contains("path")) {
    // Read into the order of `joints`, whatever order the path names its joints in.
    const Json& p = Get(j, "path", origin, path);
    const std::string where = path + ".path";
    const Json& names = Get(p, "joints", origin, where);
    const Json& steps = Get(p, "configurations", origin, where);
    if (!names.is_array() || names.size() != g.joints.size())
      Fail(origin, where + ".joints", "expected the " + std::to_string(g.joints.size()) + " names of joints");
    std::vector<size_t> slot;
    for (const Json& name : names) {
      size_t k = 0;
      while (k < g.joints.size() && !(name.is_string() && g.joints[k].first == name.get<std::string>())) ++k;
      if (k == g.joints.size()) Fail(origin, where + ".joints", "names a joint that is not in joints");
      slot.push_back(k);
    }
    if (!steps.is_array()) Fail(origin, where + ".configurations", "expected an array of configurations");
    for (size_t i = 0; i < steps.size(); ++i) {
      const std::string at = where + ".configurations[" + std::to_string(i) + "]";
      if (!steps[i].is_array() || steps[i].size() != slot.size()) Fail(origin, at, "expected " + std::to_string(slot.size()) + " numbers");
      std::vector<double> q(slot.size());
      for (size_t k = 0; k < slot.size(); ++k) {
        if (!steps[i][k].is_number()) Fail(origin, at, "expected numbers");
        q[slot[k]] = steps[i][k].get<double>();
      }
      g.path.push_back(std::move(q));
    }
  }
  if (j.contains("validation_s")) g.validation_s = GetNum(j, "validation_s", origin, path);
  if (j.contains("reason_detail")) g.reason_detail = GetString(j, "reason_detail", origin, path);
  if (j.contains("diagnostics")) {
    const Json& d = Get(j, "diagnostics", origin, path);
    const std::string p = path + ".diagnostics";
    g.hull_share = GetNum(d, "hull_share", origin, p), g.snap_mm = GetNum(d, "snap_mm", origin, p);
    g.snap_deg = GetNum(d, "snap_deg", origin, p);
  }
  if (j.contains("obstacle_touches")) {
    const Json& touches = Get(j, "obstacle_touches", origin, path);
    if (!touches.is_array()) Fail(origin, path + ".obstacle_touches", "expected an array");
    for (size_t i = 0; i < touches.size(); ++i) {
      const std::string p = path + ".obstacle_touches[" + std::to_string(i) + "]";
      g.obstacle_touches.push_back({GetString(touches[i], "link", origin, p), GetString(touches[i], "body", origin, p)});
    }
  }
  const Json& contacts = Get(j, "contacts", origin, path);
  if (!contacts.is_array()) Fail(origin, path + ".contacts", "expected an array");
  for (size_t i = 0; i < contacts.size(); ++i) {
    const std::string p = path + ".contacts[" + std::to_string(i) + "]";
    GraspFileContact c;
    c.p_W = ToVec(Get(contacts[i], "position", origin, p), origin, p + ".position");
    c.n_W = ToVec(Get(contacts[i], "normal", origin, p), origin, p + ".normal");
    c.link = GetString(contacts[i], "link", origin, p);
    g.contacts.push_back(c);
  }
  return g;
}

}  // namespace

int NearCopyOf(const std::vector<GraspFileEntry>& grasps, size_t k) {
  const GraspFileEntry& g = grasps[k];
  if (!g.has_candidate) return 0;
  const Eigen::Isometry3d X = g.X_WR.Isometry();
  for (size_t i = 0; i < k; ++i) {
    const GraspFileEntry& h = grasps[i];
    if (!h.has_candidate || h.joints.size() != g.joints.size()) continue;
    const Eigen::Isometry3d Y = h.X_WR.Isometry();
    if ((X.translation() - Y.translation()).norm() > kNearCopyDistance) continue;
    if (Eigen::AngleAxisd(X.linear().transpose() * Y.linear()).angle() > kNearCopyAngle) continue;
    bool same_joints = true;
    for (size_t d = 0; d < g.joints.size() && same_joints; ++d)
      same_joints = g.joints[d].first == h.joints[d].first && std::abs(g.joints[d].second - h.joints[d].second) <= kNearCopyAngle;
    if (same_joints) return h.rank;
  }
  return 0;
}

FilePose FilePose::Of(const Eigen::Isometry3d& X) { return {X.translation(), CanonicalQuat(X)}; }

Eigen::Isometry3d FilePose::Isometry() const { return MakePose(position, orientation.normalized()); }

std::string WriteGraspJson(const GraspFile& f) {
  Json top;
  top["schema"] = f.schema;
  top["validated"] = f.validated;
  top["scene"] = f.scene, top["scene_digest"] = f.scene_digest, top["hand"] = f.hand, top["urdf"] = f.urdf;
  top["preshape"] = f.preshape, top["method"] = f.method, top["seed"] = f.seed;
  Json params = Json::object();
  for (const auto& [key, value] : f.params) params[key] = ParamJson(value);
  top["params"] = params;
  top["object"] = Json{{"mesh", f.object.mesh},
                       {"pose", PoseJson(f.object.X_WO)},
                       {"centroid", Vec(f.object.centroid_W)},
                       {"max_radius", Num(f.object.max_radius)}};
  const GraspFile::Planner& p = f.planner;
  top["planner"] = Json{{"seeds", p.seeds},
                        {"eligible_samples", p.eligible_samples},
                        {"object_samples", p.object_samples},
                        {"hand_samples", p.hand_samples},
                        {"generations", p.generations},
                        {"hit_generation_cap", p.hit_generation_cap},
                        {"evaluations", p.evaluations},
                        {"rays", p.rays},
                        {"best_cost", Num(p.best_cost)},
                        {"median_cost", Num(p.median_cost)},
                        {"to_validate", p.to_validate}};
  const GraspFile::Timings& t = f.timings;
  top["timings"] = Json{{"sampling_s", Num(t.sampling_s)}, {"cylcm_s", Num(t.cylcm_s)}, {"concm_s", Num(t.concm_s)},
                        {"cost_s", Num(t.cost_s)},         {"snap_s", Num(t.snap_s)},   {"total_s", Num(t.total_s)},
                        {"validation_s", Num(t.validation_s)}};
  // What the numbers are, for a reader without the docs.
  top["units"] = "metres, radians, seconds; quaternions [w, x, y, z] with w >= 0";
  top["frames"] = Json{{"poses", "every pose, point and normal is in the scene's world frame"},
                       {"hpo", "the hand's approach frame H: z the approach direction (out of the palm)"},
                       {"root_pose", "the URDF root link's frame"},
                       {"contacts", "points on the object's surface, normals pointing out of the object"}};
  // The best valid grasp (the valid one of lowest rank), and near-copies marked: the GA's grasps
  // often converge to a few poses, so a file's 16 grasps are not 16 different grasps.
  const GraspFileEntry* best = nullptr;
  for (const GraspFileEntry& g : f.grasps)
    if (g.has_candidate && g.valid && (!best || g.rank < best->rank)) best = &g;
  top["best_valid"] = best ? Json(best->rank) : Json(nullptr);
  std::vector<Json> entries;
  for (size_t k = 0; k < f.grasps.size(); ++k) {
    Json j = EntryJson(f.grasps[k]);
    const int copy = NearCopyOf(f.grasps, k);
    if (copy > 0) j["duplicate_of"] = copy;
    entries.push_back(j);
  }
  // One top-level key per line and one grasp per line: readable, and diffable line by line.
  std::string out = "{\n";
  for (const auto& [key, value] : top.items()) out += "  " + Json(key).dump() + ": " + value.dump() + ",\n";
  out += "  \"grasps\": [";
  for (size_t k = 0; k < entries.size(); ++k) out += (k ? ",\n    " : "\n    ") + entries[k].dump();
  out += f.grasps.empty() ? "]\n}\n" : "\n  ]\n}\n";
  return out;
}

GraspFile ReadGraspJson(const std::string& text, const std::string& origin) {
  Json j;
  try {
    j = Json::parse(text);
  } catch (const nlohmann::json::exception& e) {  // a parse error, or a number beyond a double (1e999)
    throw std::runtime_error(origin + ": not JSON (" + std::string(e.what()) + ")");
  }
  GraspFile f;
  f.schema = GetString(j, "schema", origin, "");
  if (f.schema.rfind("graspsynth.grasps/", 0) != 0) Fail(origin, "schema", "expected graspsynth.grasps/1, found '" + f.schema + "'");
  f.validated = GetBool(j, "validated", origin, "");
  f.scene = GetString(j, "scene", origin, ""), f.hand = GetString(j, "hand", origin, "");
  if (j.contains("scene_digest")) f.scene_digest = GetString(j, "scene_digest", origin, "");
  f.urdf = GetString(j, "urdf", origin, ""), f.preshape = GetString(j, "preshape", origin, "");
  f.method = GetString(j, "method", origin, "");
  const Json& seed = Get(j, "seed", origin, "");
  if (!seed.is_number_unsigned()) Fail(origin, "seed", "expected a non-negative integer");
  f.seed = seed.get<uint64_t>();
  const Json& params = Get(j, "params", origin, "");
  if (!params.is_object()) Fail(origin, "params", "expected an object");
  for (const auto& [key, value] : params.items()) {
    if (value.is_string()) f.params.emplace_back(key, value.get<std::string>());
    else if (value.is_number_integer()) f.params.emplace_back(key, std::to_string(value.get<long long>()));
    else if (value.is_number()) f.params.emplace_back(key, FormatDouble(value.get<double>()));
    else if (value.is_boolean()) f.params.emplace_back(key, value.get<bool>() ? "true" : "false");
    else Fail(origin, "params." + key, "expected a number or a string");
  }
  const Json& object = Get(j, "object", origin, "");
  f.object.mesh = GetString(object, "mesh", origin, "object");
  f.object.X_WO = ToPose(Get(object, "pose", origin, "object"), origin, "object.pose");
  f.object.centroid_W = ToVec(Get(object, "centroid", origin, "object"), origin, "object.centroid");
  f.object.max_radius = GetNum(object, "max_radius", origin, "object");
  const Json& planner = Get(j, "planner", origin, "");
  GraspFile::Planner& p = f.planner;
  p.seeds = static_cast<int>(GetInt(planner, "seeds", origin, "planner"));
  p.eligible_samples = static_cast<int>(GetInt(planner, "eligible_samples", origin, "planner"));
  p.object_samples = static_cast<int>(GetInt(planner, "object_samples", origin, "planner"));
  p.hand_samples = static_cast<int>(GetInt(planner, "hand_samples", origin, "planner"));
  p.generations = static_cast<int>(GetInt(planner, "generations", origin, "planner"));
  p.hit_generation_cap = GetBool(planner, "hit_generation_cap", origin, "planner");
  p.evaluations = GetInt(planner, "evaluations", origin, "planner");
  p.rays = GetInt(planner, "rays", origin, "planner");
  p.best_cost = GetNum(planner, "best_cost", origin, "planner");
  p.median_cost = GetNum(planner, "median_cost", origin, "planner");
  p.to_validate = static_cast<int>(GetInt(planner, "to_validate", origin, "planner"));
  const Json& timings = Get(j, "timings", origin, "");
  GraspFile::Timings& t = f.timings;
  t.sampling_s = GetNum(timings, "sampling_s", origin, "timings"), t.cylcm_s = GetNum(timings, "cylcm_s", origin, "timings");
  t.concm_s = GetNum(timings, "concm_s", origin, "timings"), t.cost_s = GetNum(timings, "cost_s", origin, "timings");
  t.snap_s = GetNum(timings, "snap_s", origin, "timings"), t.total_s = GetNum(timings, "total_s", origin, "timings");
  t.validation_s = GetNum(timings, "validation_s", origin, "timings");
  const Json& grasps = Get(j, "grasps", origin, "");
  if (!grasps.is_array()) Fail(origin, "grasps", "expected an array");
  for (size_t k = 0; k < grasps.size(); ++k) f.grasps.push_back(ReadEntry(grasps[k], origin, "grasps[" + std::to_string(k) + "]"));
  return f;
}

namespace {

constexpr char kCsvHeader[] =
    "rank,cost,F,S,X,set,px,py,pz,qw,qx,qy,qz,planner_px,planner_py,planner_pz,planner_qw,planner_qx,planner_qy,"
    "planner_qz,valid,reason,epsilon,contacts,preshape,root_px,root_py,root_pz,root_qw,root_qx,root_qy,root_qz,joints,"
    "duplicate_of";
constexpr size_t kCsvFields = 34;

// A CSV number: null when not finite, as in the JSON form.
std::string CsvNum(double x) { return std::isfinite(x) ? FormatDouble(x) : "null"; }

std::string CsvPose(const FilePose& X) {
  const Eigen::Quaterniond& q = X.orientation;
  const Eigen::Vector3d& p = X.position;
  return CsvNum(p.x()) + "," + CsvNum(p.y()) + "," + CsvNum(p.z()) + "," + CsvNum(q.w()) + "," + CsvNum(q.x()) + "," +
         CsvNum(q.y()) + "," + CsvNum(q.z());
}

}  // namespace

std::string WriteGraspCsv(const GraspFile& f) {
  std::ostringstream out;
  out << kCsvHeader << "\n";
  auto joints = [](const GraspFileEntry& g) {
    std::string text;
    for (const auto& [name, value] : g.joints) text += (text.empty() ? "" : ";") + name + "=" + CsvNum(value);
    return text;
  };
  for (size_t k = 0; k < f.grasps.size(); ++k) {
    const GraspFileEntry& g = f.grasps[k];
    if (!g.has_candidate) {
      out << g.rank << ",,,,,,,,,,,,,,,,,,,," << (g.valid ? "true" : "false") << "," << g.reason << "," << CsvNum(g.epsilon) << ","
          << g.contacts.size() << "," << g.preshape << ",,,,,,,," << joints(g) << ",\n";
      continue;
    }
    const int copy = NearCopyOf(f.grasps, k);
    out << g.rank << "," << CsvNum(g.cost) << "," << CsvNum(g.F) << "," << CsvNum(g.S) << "," << CsvNum(g.X) << "," << g.fit_set
        << "," << CsvPose(g.X_WH) << "," << CsvPose(g.planner_hpo) << "," << (g.valid ? "true" : "false") << "," << g.reason << ","
        << CsvNum(g.epsilon) << "," << g.contacts.size() << "," << g.preshape << "," << CsvPose(g.X_WR) << "," << joints(g) << ","
        << (copy > 0 ? std::to_string(copy) : "") << "\n";
  }
  return out.str();
}

std::vector<GraspCsvRow> ReadGraspCsv(const std::string& text, const std::string& origin) {
  std::istringstream in(text);
  std::string line;
  std::vector<GraspCsvRow> rows;
  int number = 0;
  auto fail = [&](const std::string& what) -> void {
    throw std::runtime_error(origin + ":" + std::to_string(number) + ": " + what);
  };
  while (std::getline(in, line)) {
    ++number;
    if (number == 1) {
      if (line != kCsvHeader) fail("expected the grasp CSV header '" + std::string(kCsvHeader) + "'");
      continue;
    }
    std::vector<std::string> c;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) c.push_back(cell);
    if (!line.empty() && line.back() == ',') c.push_back("");
    if (c.size() != kCsvFields) fail("expected " + std::to_string(kCsvFields) + " fields, found " + std::to_string(c.size()));
    GraspCsvRow r;
    try {
      auto num = [](const std::string& s) { return s == "null" ? kNaN : ParseDouble(s); };
      auto pose = [&](size_t at) {
        return FilePose{{num(c[at]), num(c[at + 1]), num(c[at + 2])},
                        Eigen::Quaterniond(num(c[at + 3]), num(c[at + 4]), num(c[at + 5]), num(c[at + 6]))};
      };
      r.rank = std::stoi(c[0]);
      r.has_candidate = !c[1].empty();
      if (r.has_candidate) {
        r.cost = num(c[1]), r.F = num(c[2]), r.S = num(c[3]), r.X = num(c[4]);
        r.fit_set = c[5];
        r.X_WH = pose(6);
        r.planner_hpo = pose(13);
      }
      if (c[20] != "true" && c[20] != "false") fail("valid: expected true or false, found '" + c[20] + "'");
      r.valid = c[20] == "true";
      r.reason = c[21];
      r.epsilon = num(c[22]);
      r.contacts = std::stoi(c[23]);
      r.preshape = c[24];
      if (r.has_candidate) r.X_WR = pose(25);
      std::stringstream joints(c[32]);
      for (std::string item; std::getline(joints, item, ';');) {
        const size_t eq = item.find('=');
        if (eq == std::string::npos) fail("joints: expected name=value;..., found '" + item + "'");
        r.joints.emplace_back(item.substr(0, eq), num(item.substr(eq + 1)));
      }
      r.duplicate_of = c[33].empty() ? 0 : std::stoi(c[33]);
    } catch (const std::runtime_error&) {
      throw;
    } catch (const std::exception&) {
      fail("a field is not a number where one is expected");
    }
    rows.push_back(r);
  }
  return rows;
}

}  // namespace graspsynth
