#include "io/protocol_file.h"

#include <algorithm>
#include <sstream>

#include "core/yaml_reader.h"

namespace graspsynth {
namespace {

// {method: runs, ...} in file order, each method known.
MethodRuns ReadMethodRuns(YamlMap map, const std::vector<std::string>& known) {
  MethodRuns out;
  for (const std::string& name : map.Keys()) {
    std::optional<YamlValue> v = map.Get(name, true);
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      std::string list;
      for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
      v->Error("unknown method '" + name + "' (expected one of: " + list + ")");
      continue;
    }
    int runs = 0;
    if (v->As(&runs, 0, 1000000)) out.emplace_back(name, runs);
  }
  map.Finish();  // every name was read: this reports keys that are no names
  return out;
}

// [{id, file, object}, ...]: with `has_object` false there is no object key and the id stands
// for it (a two-handed scene is its own object).
std::vector<ProtocolScene> ReadScenes(YamlSeq& list, bool has_object) {
  std::vector<ProtocolScene> scenes;
  for (size_t i = 0; i < list.size(); ++i) {
    std::optional<YamlMap> s = list[i].AsMap();
    if (!s) continue;
    ProtocolScene scene;
    s->Required("id", &scene.id);
    s->Required("file", &scene.file);
    if (has_object) s->Required("object", &scene.object);
    s->Finish();
    if (!has_object) scene.object = scene.id;
    scenes.push_back(scene);
  }
  return scenes;
}

std::optional<Protocol> ReadProtocol(const std::optional<YamlFile>& file, const std::vector<std::string>& known,
                                     Diagnostics& diagnostics) {
  if (!file) return std::nullopt;
  std::optional<YamlMap> root = file->Root();
  if (!root) return std::nullopt;
  const int errors_before = diagnostics.error_count();
  Protocol p;
  std::string schema;
  if (root->Required("schema", &schema) && schema != "graspsynth.protocol/1") {
    root->Get("schema")->Error("expected 'graspsynth.protocol/1', found '" + schema + "'");
  }
  root->Required("hands", &p.hands);
  root->Required("objects", &p.objects);
  if (std::optional<YamlMap> t1 = root->GetMap("table1", true)) {
    if (std::optional<YamlMap> m = t1->GetMap("methods", true)) p.table1_methods = ReadMethodRuns(*m, known);
    t1->Finish();
  }
  if (std::optional<YamlMap> t2 = root->GetMap("table2", true)) {
    if (std::optional<YamlSeq> handmade = t2->GetSeq("handmade", true)) p.handmade = ReadScenes(*handmade, true);
    t2->Required("generated", &p.generated, 0, 1000000);
    if (std::optional<YamlMap> m = t2->GetMap("methods", true)) p.table2_methods = ReadMethodRuns(*m, known);
    t2->Finish();
  }
  if (std::optional<YamlMap> f9 = root->GetMap("fig9", true)) {
    f9->Required("seeds", &p.fig9_seeds, 0, 100000000);
    f9->Finish();
  }
  if (std::optional<YamlMap> f8 = root->GetMap("fig8", true)) {
    f8->Required("grasps", &p.fig8_grasps, 0, 100000000);
    f8->Finish();
  }
  if (std::optional<YamlMap> splits = root->GetMap("splits", true)) {
    for (const std::string& name : splits->Keys()) {
      std::optional<YamlMap> s = splits->GetMap(name, true);
      if (!s) continue;
      ProtocolSplit split;
      split.name = name;
      s->Required("seed", &split.seed);
      s->Optional("tune_scenes", &split.tune_scenes, 0, 1000000);
      if (std::optional<YamlValue> v = s->Get("table1_scene", true); v && v->As(&split.table1_scene)) {
        if (split.table1_scene != "generated" && split.table1_scene.find("{object}") == std::string::npos) {
          v->Error("expected 'generated' or a file pattern with {object}");
        }
      }
      s->Finish();
      for (const ProtocolSplit& other : p.splits) {
        if (other.seed == split.seed) s->value().Error("split '" + name + "' has the seed of split '" + other.name + "'");
      }
      p.splits.push_back(split);
    }
    splits->Finish();
  }
  if (std::optional<YamlMap> th = root->GetMap("two_handed")) {
    TwoHandedExperiment e;
    th->Required("hand", &e.hand);
    if (std::optional<YamlMap> m = th->GetMap("methods", true)) e.methods = ReadMethodRuns(*m, known);
    if (std::optional<YamlSeq> scenes = th->GetSeq("scenes", true)) e.scenes = ReadScenes(*scenes, false);
    th->Finish();
    p.two_handed = e;
  }
  root->Optional("params", &p.params);
  if (std::optional<YamlMap> preshapes = root->GetMap("preshapes")) {
    for (const std::string& hand : preshapes->Keys()) {
      std::optional<YamlMap> objects = preshapes->GetMap(hand, true);
      if (!objects) continue;
      if (std::find(p.hands.begin(), p.hands.end(), hand) == p.hands.end()) {
        objects->value().Error("preshapes for hand '" + hand + "', which is not one of the protocol's hands");
      }
      for (const std::string& object : objects->Keys()) {
        std::string name;
        // Objects the protocol does not run are allowed: a protocol cut down to fewer objects
        // keeps the frozen map whole.
        if (objects->Required(object, &name)) p.preshapes[hand][object] = name;
      }
      objects->Finish();
    }
    preshapes->Finish();
  }
  root->Finish();
  if (diagnostics.error_count() > errors_before) return std::nullopt;
  return p;
}

std::string Quoted(const std::string& s) { return "\"" + s + "\""; }

std::string Runs(const MethodRuns& runs) {
  std::string out = "{";
  for (size_t i = 0; i < runs.size(); ++i) out += (i ? ", " : "") + runs[i].first + ": " + std::to_string(runs[i].second);
  return out + "}";
}

}  // namespace

const ProtocolSplit* Protocol::SplitOfSeed(uint64_t seed) const {
  for (const ProtocolSplit& s : splits)
    if (s.seed == seed) return &s;
  return nullptr;
}

std::string Protocol::PreshapeFor(const std::string& hand, const std::string& object) const {
  const auto h = preshapes.find(hand);
  if (h == preshapes.end()) return "";
  const auto o = h->second.find(object);
  return o == h->second.end() ? "" : o->second;
}

const ProtocolSplit* Protocol::FindSplit(const std::string& name) const {
  for (const ProtocolSplit& s : splits)
    if (s.name == name) return &s;
  return nullptr;
}

std::optional<Protocol> LoadProtocol(const std::filesystem::path& path, const std::vector<std::string>& known_methods,
                                     Diagnostics& diagnostics) {
  return ReadProtocol(YamlFile::Load(path, diagnostics), known_methods, diagnostics);
}

std::optional<Protocol> ParseProtocol(const std::string& text, const std::filesystem::path& path,
                                      const std::vector<std::string>& known_methods, Diagnostics& diagnostics) {
  return ReadProtocol(YamlFile::Parse(text, path, diagnostics), known_methods, diagnostics);
}

std::string ProtocolYaml(const Protocol& p, int indent) {
  std::ostringstream out;
  auto list = [](const std::vector<std::string>& v) {
    std::string s = "[";
    for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + v[i];
    return s + "]";
  };
  out << "schema: graspsynth.protocol/1\n";
  out << "hands: " << list(p.hands) << "\n" << "objects: " << list(p.objects) << "\n";
  out << "table1:\n  methods: " << Runs(p.table1_methods) << "\n";
  out << "table2:\n  handmade:" << (p.handmade.empty() ? " []" : "") << "\n";
  for (const ProtocolScene& s : p.handmade) {
    out << "    - {id: " << Quoted(s.id) << ", file: " << s.file << ", object: " << s.object << "}\n";
  }
  out << "  generated: " << p.generated << "\n" << "  methods: " << Runs(p.table2_methods) << "\n";
  out << "fig9:\n  seeds: " << p.fig9_seeds << "\n" << "fig8:\n  grasps: " << p.fig8_grasps << "\n";
  out << "splits:" << (p.splits.empty() ? " {}" : "") << "\n";
  for (const ProtocolSplit& s : p.splits) {
    out << "  " << s.name << ": {seed: " << s.seed << ", tune_scenes: " << s.tune_scenes << ", table1_scene: "
        << Quoted(s.table1_scene) << "}\n";
  }
  if (p.two_handed) {
    out << "two_handed:\n  hand: " << p.two_handed->hand << "\n  methods: " << Runs(p.two_handed->methods) << "\n  scenes:"
        << (p.two_handed->scenes.empty() ? " []" : "") << "\n";
    for (const ProtocolScene& s : p.two_handed->scenes) out << "    - {id: " << Quoted(s.id) << ", file: " << s.file << "}\n";
  }
  if (!p.params.empty()) out << "params: " << Quoted(p.params) << "\n";
  if (!p.preshapes.empty()) {
    out << "preshapes:\n";
    for (const auto& [hand, objects] : p.preshapes) {
      out << "  " << hand << ": {";
      bool first = true;
      for (const auto& [object, name] : objects) {
        out << (first ? "" : ", ") << object << ": " << name;
        first = false;
      }
      out << "}\n";
    }
  }
  if (indent == 0) return out.str();
  const std::string pad(indent, ' ');
  std::istringstream lines(out.str());
  std::string indented;
  for (std::string line; std::getline(lines, line);) indented += pad + line + "\n";
  return indented;
}

}  // namespace graspsynth
