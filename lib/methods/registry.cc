// The registered methods. A new method: its .cc in this folder, listed in sources.cmake beside it,
// its factory declared here, and one line in kFactories.
#include <algorithm>

#include "methods/method.h"

namespace graspsynth {

std::unique_ptr<GraspMethod> MakeGaMethod();              // ga.cc
std::unique_ptr<GraspMethod> MakeRandomSamplingMethod();  // random_sampling.cc
std::unique_ptr<GraspMethod> MakeGraspTableMethod();      // grasp_table.cc
std::unique_ptr<GraspMethod> MakeOwnPreshapeTableMethod();  // grasp_table.cc
std::unique_ptr<GraspMethod> MakePrimitivesMethod();      // primitive_rules.cc
std::unique_ptr<GraspMethod> MakeSeedMethod();            // seeds.cc
std::unique_ptr<GraspMethod> MakeTwoHandedMethod();       // two_handed.cc

namespace {

using Factory = std::unique_ptr<GraspMethod> (*)();
constexpr Factory kFactories[] = {
    MakeGaMethod, MakeRandomSamplingMethod, MakeGraspTableMethod, MakeOwnPreshapeTableMethod, MakePrimitivesMethod, MakeSeedMethod,
    MakeTwoHandedMethod,
};

const std::vector<std::unique_ptr<GraspMethod>>& Registry() {
  static const std::vector<std::unique_ptr<GraspMethod>> methods = [] {
    std::vector<std::unique_ptr<GraspMethod>> v;
    for (Factory make : kFactories) v.push_back(make());
    return v;
  }();
  return methods;
}

}  // namespace

std::string GraspMethod::UnsupportedScene(const Scene&) const { return {}; }

std::string GraspMethod::Unsupported(const Scene& scene) const {
  if (scene.hand && scene.hand->is_pair() != two_handed()) {
    return scene.hand->is_pair() ? "its hand '" + scene.hand->name() + "' is a two-handed pair (use --method two_handed)"
                                 : "its hand '" + scene.hand->name() + "' is one hand (two_handed needs a pair sidecar)";
  }
  return UnsupportedScene(scene);
}

std::string DefaultMethod(const Hand& hand) { return hand.is_pair() ? "two_handed" : "ga"; }

const GraspMethod* FindMethod(const std::string& name) {
  for (const auto& m : Registry())
    if (m->name() == name) return m.get();
  return nullptr;
}

std::vector<std::string> MethodNames() {
  std::vector<std::string> names;
  for (const auto& m : Registry()) names.push_back(m->name());
  return names;
}

std::string MethodHelp() {
  std::string text;
  for (const auto& m : Registry()) {
    std::string name = m->name();
    name.resize(std::max<size_t>(name.size() + 1, 12), ' ');
    text += "    " + name + m->description() + "\n";
  }
  return text;
}

std::string MethodList() {
  std::string list;
  for (const std::string& name : MethodNames()) list += (list.empty() ? "" : ", ") + name;
  return list;
}

}  // namespace graspsynth
