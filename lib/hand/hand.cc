#include "hand/hand.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <functional>
#include <set>
#include <sstream>

#include "core/number.h"
#include "core/pose.h"
#include "core/yaml_reader.h"

namespace graspsynth {
namespace {

std::vector<std::string> LinkNames(const KinematicModel& model) {
  std::vector<std::string> names;
  for (const LinkInfo& l : model.links()) names.push_back(l.name);
  return names;
}

// Checks that a joint name exists and has a value; records an error at `where` otherwise.
bool CheckDofJoint(const KinematicModel& model, const std::string& name, const YamlValue& where) {
  const int j = model.JointIndex(name);
  if (j < 0) {
    where.Error("joint '" + name + "' does not exist in the URDF (it has: " + JoinNames(model.DofNames()) + ")");
    return false;
  }
  if (model.joints()[j].dof < 0) {
    where.Error("joint '" + name + "' is a fixed joint (expected one of: " + JoinNames(model.DofNames()) + ")");
    return false;
  }
  return true;
}

bool CheckLink(const KinematicModel& model, const std::string& name, const YamlValue& where) {
  if (model.LinkIndex(name) >= 0) return true;
  where.Error("link '" + name + "' does not exist in the URDF (it has: " + JoinNames(LinkNames(model)) + ")");
  return false;
}

std::string Number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.4f", x);
  return buffer;
}

// Every collision vertex of `links` at configuration q, in the root frame (defined below).
std::vector<Eigen::Vector3d> CollisionPoints(const KinematicModel& m, const std::vector<std::string>& links,
                                             const Eigen::VectorXd& q);
// The cylinder about frame X_RH's −z that holds the points (defined below).
BoundingCylinder CylinderAbout(const std::vector<Eigen::Vector3d>& points_R, const Eigen::Isometry3d& X_RH, double* protrusion);

}  // namespace

std::optional<Hand> Hand::LoadUrdfOnly(const std::filesystem::path& urdf, Diagnostics& diagnostics) {
  auto model = KinematicModel::Load(urdf, diagnostics);
  if (!model) return std::nullopt;
  Hand hand;
  hand.model_ = std::move(*model);
  hand.sidecar_.name = hand.model_.robot_name();
  hand.sidecar_.urdf = urdf;
  for (const JointInfo& j : hand.model_.joints()) {
    if (j.mimic) hand.couplings_.push_back({j.name, j.mimic->leader, j.mimic->multiplier, j.mimic->offset, false});
  }
  return hand;
}

std::optional<Hand> Hand::Load(const std::filesystem::path& path, Diagnostics& diagnostics) {
  const int errors_before = diagnostics.error_count();
  auto file = YamlFile::Load(path, diagnostics);
  if (!file) return std::nullopt;
  auto root = file->Root();
  if (!root) return std::nullopt;

  if (root->Has("pair")) return LoadPair(path, *root, diagnostics);

  Hand hand;
  hand.has_sidecar_ = true;
  hand.sidecar_path_ = path;
  HandSidecar& sc = hand.sidecar_;
  root->Required("name", &sc.name);

  // The URDF first: every other key refers to its links and joints.
  std::optional<KinematicModel> model;
  if (auto v = root->Get("urdf", true); v && v->AsExistingPath(&sc.urdf)) {
    model = KinematicModel::Load(sc.urdf, diagnostics);
    if (!model) v->Error("the URDF '" + sc.urdf.string() + "' could not be loaded (see the messages above)");
  }
  const bool have_model = model.has_value();
  if (have_model) hand.model_ = std::move(*model);
  const KinematicModel& m = hand.model_;

  std::optional<YamlValue> approach_link_value;
  if (auto approach = root->GetMap("approach_frame", true)) {
    approach_link_value = approach->Get("link", true);
    if (approach_link_value && approach_link_value->As(&sc.approach_link) && have_model) {
      CheckLink(m, sc.approach_link, *approach_link_value);
    }
    if (auto pose = approach->Get("pose", true)) pose->AsPose(&sc.X_LH);
    approach->Finish();
  }

  std::optional<YamlValue> fixed_links_value, cylinder_value;
  std::vector<YamlValue> held_values;  // each fixed_part.held entry, for messages
  if (auto fixed = root->GetMap("fixed_part", true)) {
    fixed_links_value = fixed->Get("links", true);
    if (fixed_links_value && fixed_links_value->As(&sc.fixed_links) && have_model) {
      for (size_t i = 0; i < sc.fixed_links.size(); ++i) {
        CheckLink(m, sc.fixed_links[i], fixed_links_value->Child((*fixed_links_value).node()[i],
                                                                 fixed_links_value->key_path() + "[" + std::to_string(i) + "]"));
      }
    }
    cylinder_value = fixed->Get("cylinder", true);
    if (cylinder_value) {
      if (auto cylinder = cylinder_value->AsMap()) {
        cylinder->Required("radius", &sc.cylinder.radius, Range::Positive());
        cylinder->Required("length", &sc.cylinder.length, Range::Positive());
        cylinder->Finish();
      }
    }
    if (auto held = fixed->GetSeq("held", false)) {
      for (size_t i = 0; i < held->size(); ++i) {
        auto entry = (*held)[i].AsMap();
        if (!entry) continue;
        HeldCylinder h;
        if (auto link = entry->Get("link", true); link && link->As(&h.link) && have_model) CheckLink(m, h.link, *link);
        entry->Required("radius", &h.cylinder.radius, Range::Positive());
        entry->Required("length", &h.cylinder.length, Range::Positive());
        if (auto pose = entry->Get("pose", true)) pose->AsPose(&h.X_LC);
        held_values.push_back((*held)[i]);
        entry->Finish();
        sc.held.push_back(h);
      }
    }
    fixed->Finish();
  }

  if (auto fingers = root->GetSeq("fingers", true)) {
    for (size_t i = 0; i < fingers->size(); ++i) {
      auto finger = (*fingers)[i].AsMap();
      if (!finger) continue;
      FingerSpec spec;
      finger->Required("name", &spec.name);
      if (auto joints = finger->Get("joints", true); joints && joints->As(&spec.joints) && have_model) {
        for (const std::string& j : spec.joints) CheckDofJoint(m, j, *joints);
      }
      if (auto links = finger->Get("distal_links", true); links && links->As(&spec.distal_links) && have_model) {
        for (const std::string& l : spec.distal_links) CheckLink(m, l, *links);
      }
      finger->Finish();
      sc.fingers.push_back(std::move(spec));
    }
  }

  if (auto closing = root->GetMap("closing", true)) {
    for (const std::string& joint : closing->Keys()) {
      auto v = closing->Get(joint);
      int sign = 0;
      if (!v->As(&sign, -1, 1) || sign == 0) {
        if (sign == 0 && v->node().IsScalar() && v->node().Scalar() == "0") {
          v->Error("expected the closing direction 1 or -1, got 0");
        }
        continue;
      }
      if (have_model) CheckDofJoint(m, joint, *v);
      sc.closing.emplace_back(joint, sign);
    }
    closing->Finish();  // every name was read: this reports keys that are no names
  }

  if (auto couplings = root->GetSeq("couplings")) {
    for (size_t i = 0; i < couplings->size(); ++i) {
      auto c = (*couplings)[i].AsMap();
      if (!c) continue;
      Coupling coupling;
      auto jv = c->Get("joint", true);
      auto lv = c->Get("leader", true);
      bool ok = jv && jv->As(&coupling.joint);
      ok = lv && lv->As(&coupling.leader) && ok;
      c->Required("ratio", &coupling.ratio);
      c->Optional("offset", &coupling.offset);
      c->Optional("breakaway", &coupling.breakaway);
      c->Finish();
      if (ok && have_model) {
        ok = CheckDofJoint(m, coupling.joint, *jv) && CheckDofJoint(m, coupling.leader, *lv);
        if (ok && coupling.joint == coupling.leader) {
          jv->Error("joint '" + coupling.joint + "' cannot follow itself");
          ok = false;
        }
        if (ok && hand.CouplingOf(coupling.joint)) {
          jv->Error("joint '" + coupling.joint + "' already follows another joint (one coupling per follower)");
          ok = false;
        }
      }
      if (ok) hand.couplings_.push_back(coupling);
    }
    // Leaders must not (transitively) follow their followers.
    for (const Coupling& c : hand.couplings_) {
      std::string at = c.leader;
      for (size_t steps = 0; steps <= hand.couplings_.size(); ++steps) {
        const Coupling* up = hand.CouplingOf(at);
        if (!up) break;
        if (up->leader == c.joint || steps == hand.couplings_.size()) {
          couplings->value().Error("couplings form a cycle through joint '" + c.joint + "'");
          break;
        }
        at = up->leader;
      }
    }
  } else if (have_model) {
    // No couplings key: the URDF's <mimic> tags are the defaults.
    for (const JointInfo& j : m.joints()) {
      if (j.mimic) hand.couplings_.push_back({j.name, j.mimic->leader, j.mimic->multiplier, j.mimic->offset, false});
    }
  }

  root->Required("l_max", &sc.l_max, Range::Positive());
  auto preshapes_value = root->Get("preshapes", true);
  const bool have_preshapes_file = preshapes_value && preshapes_value->AsExistingPath(&sc.preshapes);
  root->Finish();

  const bool structure_ok = diagnostics.error_count() == errors_before;
  if (!structure_ok) return std::nullopt;

  // The fixed part: no joint may move a fixed link relative to the approach link (so the
  // cylinder about H bounds it in every configuration), and the approach link itself must not be
  // moved by a closing joint.
  const int approach = m.LinkIndex(sc.approach_link);
  for (const JointInfo& joint : m.joints()) {
    if (joint.dof < 0) continue;
    const std::vector<int> below = m.LinksBelow(m.JointIndex(joint.name));
    const bool moves_approach = std::find(below.begin(), below.end(), approach) != below.end();
    if (moves_approach && hand.ClosingSign(joint.name) != 0) {
      approach_link_value->Error("the approach link '" + sc.approach_link + "' is moved by the closing joint '" + joint.name +
                                 "' (expected a link of the fixed part)");
      continue;
    }
    for (const std::string& link : sc.fixed_links) {
      const bool moves_link = std::find(below.begin(), below.end(), m.LinkIndex(link)) != below.end();
      if (moves_link != moves_approach) {
        fixed_links_value->Error("fixed link '" + link + "' is moved relative to the approach link by joint '" + joint.name +
                                 "' (the fixed part is what no joint moves)");
      }
    }
  }
  // Each held cylinder: on a link no closing joint moves relative to the approach link (it stays
  // still while the fingers close), bounding that link's collision geometry in its own frame.
  for (size_t i = 0; i < sc.held.size(); ++i) {
    const HeldCylinder& h = sc.held[i];
    const int link = m.LinkIndex(h.link);
    if (link < 0) continue;
    for (const JointInfo& joint : m.joints()) {
      if (joint.dof < 0 || hand.ClosingSign(joint.name) == 0) continue;
      const std::vector<int> below = m.LinksBelow(m.JointIndex(joint.name));
      const bool moves_link = std::find(below.begin(), below.end(), link) != below.end();
      const bool moves_approach = std::find(below.begin(), below.end(), approach) != below.end();
      if (moves_link != moves_approach) {
        held_values[i].Error("held link '" + h.link + "' is moved by the closing joint '" + joint.name +
                             "' (expected a link that stays still while the fingers close)");
        break;
      }
    }
    const Eigen::VectorXd zero = hand.Configuration(std::map<std::string, double>{});
    double front = 0;
    const BoundingCylinder needed = CylinderAbout(CollisionPoints(m, {h.link}, zero), m.LinkPoses(zero)[link] * h.X_LC, &front);
    constexpr double kHeldSlack = 1e-4;
    if (h.cylinder.radius + kHeldSlack < needed.radius || h.cylinder.length + kHeldSlack < needed.length || front > kHeldSlack)
      held_values[i].Error("the cylinder (radius " + Number(h.cylinder.radius) + ", length " + Number(h.cylinder.length) +
                           ") does not bound link '" + h.link + "' (its geometry reaches " + Number(needed.radius) + " m from the axis, " +
                           Number(needed.length) + " m behind the pose and " + Number(front) + " m in front of it)");
  }
  double protrusion = 0;
  const BoundingCylinder needed = hand.ComputeBoundingCylinder(sc.fixed_links, hand.Configuration(std::map<std::string, double>{}), &protrusion);
  const double slack = 1e-4;
  if (sc.cylinder.radius + slack < needed.radius) {
    cylinder_value->Error("radius " + Number(sc.cylinder.radius) + " does not bound the fixed part (its geometry reaches " +
                          Number(needed.radius) + " m from the approach axis; expected radius >= " + Number(needed.radius) + ")");
  }
  if (sc.cylinder.length + slack < needed.length) {
    cylinder_value->Error("length " + Number(sc.cylinder.length) + " does not bound the fixed part (its geometry reaches " +
                          Number(needed.length) + " m behind the approach frame; expected length >= " +
                          Number(needed.length) + ")");
  }
  if (protrusion > 0.001) {
    cylinder_value->Warning("the fixed part reaches " + Number(protrusion) +
                            " m in front of the approach frame's origin (expected the origin on the palm's contact face)");
  }

  if (have_preshapes_file) hand.preshapes_ = LoadPreshapes(sc.preshapes, hand, diagnostics);
  if (diagnostics.error_count() != errors_before) return std::nullopt;
  return hand;
}

const Preshape* Hand::FindPreshape(const std::string& name) const {
  for (const Preshape& p : preshapes_)
    if (p.name == name) return &p;
  return nullptr;
}

std::vector<std::string> Hand::PreshapeNames() const {
  std::vector<std::string> names;
  for (const Preshape& p : preshapes_) names.push_back(p.name);
  return names;
}

int Hand::ClosingSign(const std::string& joint) const {
  for (const auto& [name, sign] : sidecar_.closing)
    if (name == joint) return sign;
  return 0;
}

const Coupling* Hand::CouplingOf(const std::string& joint) const {
  for (const Coupling& c : couplings_)
    if (c.joint == joint) return &c;
  return nullptr;
}

std::vector<std::string> Hand::ActuatedJoints() const {
  std::vector<std::string> names;
  for (const std::string& name : model_.DofNames())
    if (!CouplingOf(name)) names.push_back(name);
  return names;
}

Eigen::VectorXd Hand::Configuration(const std::map<std::string, double>& actuated) const {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model_.num_dofs());
  for (const auto& [name, value] : actuated) {
    const int j = model_.JointIndex(name);
    if (j >= 0 && model_.joints()[j].dof >= 0) q[model_.joints()[j].dof] = value;
  }
  // Followers after their leaders; chains resolve in as many passes as they are long.
  for (size_t pass = 0; pass < couplings_.size(); ++pass) {
    for (const Coupling& c : couplings_) {
      const int follower = model_.joints()[model_.JointIndex(c.joint)].dof;
      const int leader = model_.joints()[model_.JointIndex(c.leader)].dof;
      q[follower] = c.ratio * q[leader] + c.offset;
    }
  }
  return q;
}

Eigen::Isometry3d Hand::ApproachFrame(const Eigen::VectorXd& q) const {
  if (!has_sidecar_) return Eigen::Isometry3d::Identity();
  const int link = model_.LinkIndex(sidecar_.approach_link);
  return model_.LinkPoses(q)[link] * sidecar_.X_LH;
}

std::vector<Eigen::Isometry3d> Hand::LinkPosesInHand(const Eigen::VectorXd& q) const {
  std::vector<Eigen::Isometry3d> X_RL = model_.LinkPoses(q);
  const Eigen::Isometry3d X_HR = ApproachFrame(q).inverse();
  for (Eigen::Isometry3d& X : X_RL) X = X_HR * X;
  return X_RL;
}

namespace {

// Every collision vertex of `links` at configuration q, in the root frame (primitives finely
// tessellated, so curved surfaces are bounded within micrometres).
std::vector<Eigen::Vector3d> CollisionPoints(const KinematicModel& m, const std::vector<std::string>& links,
                                             const Eigen::VectorXd& q) {
  const std::vector<Eigen::Isometry3d> X_RL = m.LinkPoses(q);
  std::vector<Eigen::Vector3d> points;
  for (const std::string& name : links) {
    const int l = m.LinkIndex(name);
    if (l < 0) continue;
    const CollisionGeometry& g = m.links()[l].collision;
    for (const PosedPrimitive& p : g.primitives) {
      for (const Eigen::Vector3d& v : Tessellate(p.shape, 0.001).vertices) points.push_back(X_RL[l] * p.X_BP * v);
    }
    for (const auto& [X_LM, mesh] : g.convex_meshes) {
      for (const Eigen::Vector3d& v : mesh.vertices) points.push_back(X_RL[l] * X_LM * v);
    }
  }
  return points;
}

BoundingCylinder CylinderAbout(const std::vector<Eigen::Vector3d>& points_R, const Eigen::Isometry3d& X_RH,
                               double* protrusion) {
  BoundingCylinder cylinder;
  double front = 0;
  const Eigen::Isometry3d X_HR = X_RH.inverse();
  for (const Eigen::Vector3d& p_R : points_R) {
    const Eigen::Vector3d p_H = X_HR * p_R;
    cylinder.radius = std::max(cylinder.radius, std::hypot(p_H.x(), p_H.y()));
    cylinder.length = std::max(cylinder.length, -p_H.z());
    front = std::max(front, p_H.z());
  }
  if (protrusion) *protrusion = front;
  return cylinder;
}

}  // namespace

BoundingCylinder Hand::ComputeBoundingCylinder(const std::vector<std::string>& links, const Eigen::VectorXd& q,
                                               double* protrusion) const {
  return CylinderAbout(CollisionPoints(model_, links, q), ApproachFrame(q), protrusion);
}

std::vector<PlacedCylinder> Hand::WristCylinders(const Eigen::VectorXd& q) const {
  const std::vector<Eigen::Isometry3d> X_RL = model_.LinkPoses(q);
  const Eigen::Isometry3d X_HR = ApproachFrame(q).inverse();
  if (parts_.empty()) {
    std::vector<PlacedCylinder> cylinders{PlacedCylinder{Eigen::Isometry3d::Identity(), sidecar_.cylinder}};
    for (const HeldCylinder& h : sidecar_.held) cylinders.push_back({X_HR * X_RL[model_.LinkIndex(h.link)] * h.X_LC, h.cylinder});
    return cylinders;
  }
  std::vector<PlacedCylinder> cylinders;
  for (const PairPart& part : parts_) cylinders.push_back({X_HR * X_RL[part.approach_link] * part.X_LH, part.cylinder});
  return cylinders;
}

double Hand::PairWidth(const Eigen::VectorXd& q) const {
  if (parts_.size() != 2) return 0;
  const std::vector<PlacedCylinder> c = WristCylinders(q);
  return (c[0].X_HC.translation() - c[1].X_HC.translation()).norm();
}

std::vector<int> Hand::DistalLinks() const {
  std::vector<int> links;
  for (const FingerSpec& f : sidecar_.fingers)
    for (const std::string& name : f.distal_links) links.push_back(model_.LinkIndex(name));
  return links;
}

namespace {

// One preshape's joint values (every actuated joint of `hand`, within limits, with the followers
// they imply within theirs); problems are recorded at the entry's values. `label` names the
// preshape in messages.
bool ReadJointValues(YamlMap& entry, const Hand& hand, const std::string& label, std::map<std::string, double>* values) {
  const KinematicModel& m = hand.model();
  const std::vector<std::string> actuated = hand.ActuatedJoints();
  bool ok = true;
  for (const std::string& joint : entry.Keys()) {
    auto v = entry.Get(joint);
    const int j = m.JointIndex(joint);
    if (j < 0 || m.joints()[j].dof < 0) {
      v->Error(label + " sets joint '" + joint + "', which the URDF does not have (it has: " + JoinNames(actuated) + ")");
      ok = false;
      continue;
    }
    if (const Coupling* c = hand.CouplingOf(joint)) {
      v->Error(label + " sets joint '" + joint + "', which follows '" + c->leader + "' through a coupling (set '" +
               c->leader + "' instead)");
      ok = false;
      continue;
    }
    const JointInfo& info = m.joints()[j];
    double value = 0;
    if (!v->As(&value, Range::Closed(info.lower, info.upper))) {
      ok = false;
      continue;
    }
    (*values)[joint] = value;
  }
  entry.Finish();  // every name was read: this reports keys that are no names
  std::vector<std::string> missing;
  for (const std::string& a : actuated)
    if (!entry.Has(a)) missing.push_back(a);
  if (!missing.empty()) {
    entry.value().Error(label + " does not set " + JoinNames(missing) + " (a preshape gives every actuated joint)");
    ok = false;
  }
  if (ok) {
    // The followers a preshape implies must be within their limits too.
    const Eigen::VectorXd q = hand.Configuration(*values);
    for (const Coupling& c : hand.couplings()) {
      const JointInfo& info = m.joints()[m.JointIndex(c.joint)];
      const double value = q[info.dof];
      if (value < info.lower - 1e-9 || value > info.upper + 1e-9) {
        entry.value().Error(label + " puts follower '" + c.joint + "' at " + Number(value) + ", outside its limits [" +
                            Number(info.lower) + ", " + Number(info.upper) + "]");
        ok = false;
      }
    }
  }
  return ok;
}

// A preshape set file ({hand: SIDECAR, preshapes: {NAME: {...}, ...}}): `read` reads one entry
// (recording its problems) and says whether it is good; the good ones are returned in file order.
std::vector<Preshape> ReadPreshapeSet(const std::filesystem::path& path, Diagnostics& diagnostics,
                                      const std::function<bool(YamlMap& entry, Preshape* preshape)>& read) {
  std::vector<Preshape> preshapes;
  auto file = YamlFile::Load(path, diagnostics);
  if (!file) return preshapes;
  auto root = file->Root();
  if (!root) return preshapes;
  std::filesystem::path hand_path;
  if (auto v = root->Get("hand", true)) v->AsExistingPath(&hand_path);
  if (auto set = root->GetMap("preshapes", true)) {
    for (const std::string& name : set->Keys()) {
      auto entry = set->GetMap(name);
      if (!entry) continue;
      Preshape preshape;
      preshape.name = name;
      preshape.where = entry->location();
      if (read(*entry, &preshape)) preshapes.push_back(std::move(preshape));
    }
    set->Finish();
  }
  root->Finish();
  return preshapes;
}

}  // namespace

std::vector<Preshape> LoadPreshapes(const std::filesystem::path& path, const Hand& hand, Diagnostics& diagnostics) {
  return ReadPreshapeSet(path, diagnostics, [&](YamlMap& entry, Preshape* p) {
    return ReadJointValues(entry, hand, "preshape '" + p->name + "'", &p->values);
  });
}

std::string SuggestSidecar(const Hand& hand) {
  const KinematicModel& m = hand.model();
  std::ostringstream out;
  const std::vector<Eigen::Isometry3d> X_RL = m.LinkPoses(Eigen::VectorXd::Zero(m.num_dofs()));

  // Links rigidly attached to the root (fixed joints only).
  std::vector<std::string> fixed{m.links()[m.root_link()].name};
  std::vector<bool> rigid(m.links().size(), false);
  rigid[m.root_link()] = true;
  for (const JointInfo& j : m.joints()) {
    if (rigid[j.parent_link] && j.dof < 0) {
      rigid[j.child_link] = true;
      fixed.push_back(m.links()[j.child_link].name);
    }
  }
  // Finger chains: the valued joints on the path from the root to each leaf link.
  std::vector<bool> has_child(m.links().size(), false);
  for (const JointInfo& j : m.joints()) has_child[j.parent_link] = true;
  struct Chain {
    std::vector<std::string> joints;
    std::string distal;
    double length{0};
  };
  std::vector<Chain> chains;
  for (size_t leaf = 0; leaf < m.links().size(); ++leaf) {
    if (has_child[leaf]) continue;
    Chain chain;
    std::vector<int> path;
    for (int link = static_cast<int>(leaf); m.links()[link].parent_joint >= 0;
         link = m.joints()[m.links()[link].parent_joint].parent_link) {
      path.push_back(link);
    }
    std::reverse(path.begin(), path.end());
    for (int link : path) {
      const JointInfo& j = m.joints()[m.links()[link].parent_joint];
      if (j.dof >= 0) chain.joints.push_back(j.name);
      if (!m.links()[link].collision.empty()) chain.distal = m.links()[link].name;
    }
    if (chain.joints.empty() || chain.distal.empty()) continue;
    // Fully extended length guess: from the first joint to the farthest point of the distal link.
    const int first = m.JointIndex(chain.joints.front());
    const Eigen::Vector3d base = (X_RL[m.joints()[first].parent_link] * m.joints()[first].X_PJ).translation();
    const int distal = m.LinkIndex(chain.distal);
    for (const PosedPrimitive& p : m.links()[distal].collision.primitives)
      for (const Eigen::Vector3d& v : Tessellate(p.shape, 0.005).vertices)
        chain.length = std::max(chain.length, (X_RL[distal] * p.X_BP * v - base).norm());
    for (const auto& [X, mesh] : m.links()[distal].collision.convex_meshes)
      for (const Eigen::Vector3d& v : mesh.vertices) chain.length = std::max(chain.length, (X_RL[distal] * X * v - base).norm());
    chains.push_back(chain);
  }

  out << "# '" << m.path().string() << "' has no graspsynth sidecar. It loads for kinematics and collision ("
      << m.links().size() << " links, " << m.num_dofs() << " joints with values).\n"
      << "# To plan grasps, a sidecar YAML must add the keys below; values marked CHECK are guesses.\n";
  out << "name: " << (m.robot_name().empty() ? "hand" : m.robot_name()) << "\n";
  out << "urdf: " << m.path().filename().string() << "\n";
  // Guess: the approach is the root's +z, from the middle of the fixed part's top.
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(m.num_dofs());
  const std::vector<Eigen::Vector3d> fixed_points = CollisionPoints(m, fixed, zero);
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& p : fixed_points) box.extend(p);
  Eigen::Isometry3d X_RH = Eigen::Isometry3d::Identity();
  if (!box.isEmpty()) X_RH.translation() = Eigen::Vector3d(box.center().x(), box.center().y(), box.max().z());
  const Eigen::Vector3d o = X_RH.translation();
  out << "approach_frame:   # CHECK: origin at the centre of the palm's contact face, +z = approach direction\n"
      << "  link: " << m.links()[m.root_link()].name << "\n"
      << "  pose: {position: [" << Number(o.x()) << ", " << Number(o.y()) << ", " << Number(o.z())
      << "], orientation: [1, 0, 0, 0]}   # guess: the top of the fixed part along the root's +z\n";
  const BoundingCylinder guess = CylinderAbout(fixed_points, X_RH, nullptr);
  out << "fixed_part:   # links no closing joint moves; the cylinder bounds them about the approach axis\n"
      << "  links: [" << JoinNames(fixed) << "]\n"
      << "  cylinder: {radius: " << Number(guess.radius) << ", length: " << Number(guess.length)
      << "}   # computed for the approach frame above\n";
  out << "fingers:   # CHECK: joint chains from the root to each leaf link\n";
  double l_max = 0;
  for (size_t i = 0; i < chains.size(); ++i) {
    out << "  - {name: finger_" << i + 1 << ", joints: [" << JoinNames(chains[i].joints) << "], distal_links: ["
        << chains[i].distal << "]}\n";
    l_max = std::max(l_max, chains[i].length);
  }
  out << "closing:   # CHECK: joints the controller closes and the sign that closes (1 or -1)\n";
  std::set<std::string> listed;
  for (const Chain& c : chains)
    for (const std::string& j : c.joints)
      if (listed.insert(j).second && !hand.CouplingOf(j)) out << "  " << j << ": 1\n";
  out << "couplings:" << (hand.couplings().empty() ? " []" : "") << "   # from the URDF's <mimic> tags\n";
  for (const Coupling& c : hand.couplings()) {
    out << "  - {joint: " << c.joint << ", leader: " << c.leader << ", ratio: " << FormatDouble(c.ratio)
        << ", offset: " << FormatDouble(c.offset) << "}\n";
  }
  out << "l_max: " << Number(l_max) << "   # CHECK: the longest finger fully extended\n";
  out << "preshapes: preshapes.yaml   # a preshape set: every actuated joint per preshape\n";
  out << "# actuated joints: " << JoinNames(hand.ActuatedJoints()) << "\n";
  // The preshape set the sidecar names, as comments to copy: every actuated joint, at 0 or the
  // limit nearest it (CHECK each value).
  out << "# preshapes.yaml, a preshape set for this sidecar: every actuated joint of each preshape\n"
      << "#   hand: SIDECAR.yaml   # this file's name\n"
      << "#   preshapes:\n"
      << "#     open:   # CHECK: a shape that opens round the objects to grasp\n";
  for (const std::string& name : hand.ActuatedJoints()) {
    const JointInfo& j = m.joints()[m.JointIndex(name)];
    double value = 0;  // 0 moved into the limits (either may be infinite)
    if (std::isfinite(j.lower)) value = std::max(value, j.lower);
    if (std::isfinite(j.upper)) value = std::min(value, j.upper);
    out << "#       " << name << ": " << FormatDouble(value) << "   # limits [" << FormatDouble(j.lower) << ", "
        << FormatDouble(j.upper) << "]\n";
  }
  return out.str();
}

}  // namespace graspsynth

namespace graspsynth {
namespace {

constexpr const char* kVirtualWrist = "virtual_wrist";

// The rotation taking unit vectors a1 → b1 and a2 → b2 (a1 ⟂ a2, b1 ⟂ b2).
Eigen::Matrix3d RotationTaking(const Eigen::Vector3d& a1, const Eigen::Vector3d& a2, const Eigen::Vector3d& b1,
                               const Eigen::Vector3d& b2) {
  Eigen::Matrix3d A, B;
  A << a1, a2, a1.cross(a2);
  B << b1, b2, b1.cross(b2);
  return B * A.transpose();
}

}  // namespace

std::optional<Hand> Hand::LoadPair(const std::filesystem::path& path, YamlMap& root, Diagnostics& diagnostics) {
  const int errors_before = diagnostics.error_count();
  Hand pair;
  pair.has_sidecar_ = true;
  pair.sidecar_path_ = path;
  HandSidecar& sc = pair.sidecar_;
  root.Required("name", &sc.name);

  std::optional<Hand> hands[2];
  std::optional<YamlValue> where[2];
  const char* sides[2] = {"left", "right"};
  std::string forward = "y";
  double max_separation = 0, min_separation = 0;
  std::optional<YamlValue> forward_value, separation_value;
  if (auto p = root.GetMap("pair", true)) {
    for (int k = 0; k < 2; ++k) {
      where[k] = p->Get(sides[k], true);
      std::filesystem::path file;
      if (!where[k] || !where[k]->AsExistingPath(&file)) continue;
      // A pair of pairs (this file itself, say) is refused before it is loaded: loading it would
      // recurse without end.
      Diagnostics scratch;
      std::optional<YamlFile> peek = YamlFile::Load(file, scratch);
      const std::optional<YamlMap> peek_root = peek ? peek->Root() : std::nullopt;
      if (peek_root && peek_root->Has("pair")) {
        where[k]->Error("'" + file.string() + "' is itself a pair (expected a one-hand sidecar)");
        continue;
      }
      hands[k] = Hand::Load(file, diagnostics);
      if (!hands[k]) {
        where[k]->Error("the " + std::string(sides[k]) + " hand '" + file.string() + "' could not be loaded (see above)");
      }
    }
    forward_value = p->Get("forward", true);
    if (forward_value) forward_value->AsEnum(&forward, {"x", "y", "-x", "-y"});
    p->Required("max_separation", &max_separation, Range::Positive());
    separation_value = p->Get("min_separation", true);
    if (separation_value) separation_value->As(&min_separation, Range::NonNegative());
    if (separation_value && max_separation > 0 && !(min_separation < max_separation)) {
      separation_value->Error("min_separation " + Number(min_separation) + " is not below max_separation " +
                              Number(max_separation));
    }
    p->Finish();
  }
  auto preshapes_value = root.Get("preshapes", true);
  const bool have_preshapes_file = preshapes_value && preshapes_value->AsExistingPath(&sc.preshapes);
  root.Finish();
  if (!hands[0] || !hands[1] || diagnostics.error_count() != errors_before) return std::nullopt;

  if (hands[0]->sidecar().fingers.size() != hands[1]->sidecar().fingers.size()) {
    where[1]->Error("the right hand '" + hands[1]->name() + "' has " + std::to_string(hands[1]->sidecar().fingers.size()) +
                    " fingers and the left hand '" + hands[0]->name() + "' " +
                    std::to_string(hands[0]->sidecar().fingers.size()) +
                    " (expected two hands that mirror each other, with as many fingers)");
    return std::nullopt;
  }

  // Each hand's H in the virtual wrist's frame at slide value 0: its +z (out of its palm) along
  // +x for the left hand and -x for the right, its `forward` axis along +z (the pair's approach),
  // its origin at -+max_separation / 2 on x.
  const double sign = forward[0] == '-' ? -1.0 : 1.0;
  const Eigen::Vector3d f = sign * (forward.back() == 'x' ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY());
  std::vector<KinematicModel::Attachment> attachments;
  for (int k = 0; k < 2; ++k) {
    const Hand& h = *hands[k];
    const KinematicModel& m = h.model();
    const int approach = m.LinkIndex(h.sidecar().approach_link);
    // The approach link must be rigidly attached to the root, so the slide moves H exactly.
    for (int link = approach; m.links()[link].parent_joint >= 0;) {
      const JointInfo& j = m.joints()[m.links()[link].parent_joint];
      if (j.dof >= 0) {
        where[k]->Error("the " + std::string(sides[k]) + " hand's approach link '" + h.sidecar().approach_link +
                        "' is moved by joint '" + j.name + "' (expected it fixed to the URDF's root link)");
        return std::nullopt;
      }
      link = j.parent_link;
    }
    const Eigen::Isometry3d X_RH = m.LinkPoses(Eigen::VectorXd::Zero(m.num_dofs()))[approach] * h.sidecar().X_LH;
    const double toward = k == 0 ? 1.0 : -1.0;  // the direction this hand closes along x
    Eigen::Isometry3d X_WrH = Eigen::Isometry3d::Identity();
    X_WrH.linear() = RotationTaking(Eigen::Vector3d::UnitZ(), f, toward * Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ());
    X_WrH.translation() = Eigen::Vector3d(-toward * 0.5 * max_separation, 0, 0);
    KinematicModel::Attachment a;
    a.part = &m;
    a.joint.name = std::string("virtual_") + sides[k] + "_slide";
    a.joint.type = JointInfo::Type::kPrismatic;
    a.joint.X_PJ = X_WrH * X_RH.inverse();
    a.joint.axis = a.joint.X_PJ.linear().transpose() * (toward * Eigen::Vector3d::UnitX());
    a.joint.lower = 0;
    a.joint.upper = 0.5 * (max_separation - min_separation);
    attachments.push_back(a);
  }
  try {
    pair.model_ = KinematicModel::Join(sc.name, kVirtualWrist, attachments);
  } catch (const std::invalid_argument& e) {
    where[1]->Error(std::string(e.what()).substr(std::string("KinematicModel::Join: ").size()) +
                    " in both hands (expected distinct link and joint names, e.g. l_ and r_ prefixes)");
    return std::nullopt;
  }
  pair.max_separation_ = max_separation;

  sc.approach_link = kVirtualWrist;
  sc.X_LH = Eigen::Isometry3d::Identity();
  sc.fingers.clear();
  for (int k = 0; k < 2; ++k) {
    const std::string slide = attachments[k].joint.name;
    sc.fingers.push_back({std::string(sides[k]) + "_slide", {slide}, {}});
    sc.closing.emplace_back(slide, 1);
  }
  for (int k = 0; k < 2; ++k) {
    const Hand& h = *hands[k];
    const HandSidecar& part = h.sidecar();
    for (FingerSpec finger : part.fingers) {
      finger.name = std::string(sides[k]) + "_" + finger.name;
      sc.fingers.push_back(std::move(finger));
    }
    for (const auto& c : part.closing) sc.closing.push_back(c);
    for (const Coupling& c : h.couplings()) pair.couplings_.push_back(c);
    for (const std::string& l : part.fixed_links) sc.fixed_links.push_back(l);
    sc.cylinder.radius = std::max(sc.cylinder.radius, part.cylinder.radius);
    sc.cylinder.length = std::max(sc.cylinder.length, part.cylinder.length);
    sc.l_max = std::max(sc.l_max, part.l_max);
    pair.parts_.push_back({sides[k], h.sidecar_path(), pair.model_.LinkIndex(part.approach_link), part.X_LH, part.cylinder,
                           attachments[k].joint.name});
  }

  // The pair's preshapes: a width (between the two H origins) and each hand's joint values.
  if (have_preshapes_file) {
    pair.preshapes_ = ReadPreshapeSet(sc.preshapes, diagnostics, [&](YamlMap& entry, Preshape* p) {
      double width = 0;
      bool ok = entry.Required("width", &width, Range::OpenClosed(min_separation, max_separation));
      for (int k = 0; k < 2; ++k) {
        auto values = entry.GetMap(sides[k], true);
        ok = values && ReadJointValues(*values, *hands[k], "preshape '" + p->name + "' (" + sides[k] + " hand)", &p->values) &&
             ok;
      }
      entry.Finish();
      if (ok) {
        for (int k = 0; k < 2; ++k) p->values[attachments[k].joint.name] = 0.5 * (max_separation - width);
      }
      return ok;
    });
  }
  if (diagnostics.error_count() != errors_before) return std::nullopt;
  return pair;
}

}  // namespace graspsynth
