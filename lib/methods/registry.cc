// The registered methods. A new method: its .cc in this folder (added to the folder's sources in
// lib/CMakeLists.txt), its factory declared here, and one line in kFactories.
#include <cstdlib>

#include "methods/method.h"

namespace graspsynth {

std::unique_ptr<GraspMethod> MakeGaMethod();              // ga.cc
std::unique_ptr<GraspMethod> MakeRandomSamplingMethod();  // random_sampling.cc
std::unique_ptr<GraspMethod> MakeGraspTableMethod();      // grasp_table.cc
std::unique_ptr<GraspMethod> MakePrimitivesMethod();      // primitive_rules.cc
std::unique_ptr<GraspMethod> MakeSeedMethod();            // seeds.cc

namespace {

using Factory = std::unique_ptr<GraspMethod> (*)();
constexpr Factory kFactories[] = {
    MakeGaMethod, MakeRandomSamplingMethod, MakeGraspTableMethod, MakePrimitivesMethod, MakeSeedMethod,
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

std::string GraspMethod::Unsupported(const Scene&) const { return {}; }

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

std::string MethodList() {
  std::string list;
  for (const std::string& name : MethodNames()) list += (list.empty() ? "" : ", ") + name;
  return list;
}

std::filesystem::path DefaultTableCache() {
  if (const char* dir = std::getenv("GRASPSYNTH_CACHE"); dir && *dir) return dir;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return std::filesystem::path(xdg) / "graspsynth";
  if (const char* home = std::getenv("HOME"); home && *home) return std::filesystem::path(home) / ".cache" / "graspsynth";
  return std::filesystem::temp_directory_path() / "graspsynth-cache";
}

}  // namespace graspsynth
