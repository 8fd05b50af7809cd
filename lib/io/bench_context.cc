#include "io/bench_context.h"

#include <algorithm>
#include <sstream>

#include "core/yaml_reader.h"

namespace graspsynth {
namespace {

constexpr char kSchema[] = "graspsynth.bench/2";

bool Has(const std::vector<std::string>& list, const std::string& x) {
  return std::find(list.begin(), list.end(), x) != list.end();
}

// The first context's protocol keys, as the protocol they stood for.
Protocol LegacyProtocol(YamlMap& root) {
  Protocol p;
  int scenes = 0, runs = 0, table1_runs = 0, fig9_seeds = 0;
  bool handmade = true;
  std::vector<std::string> methods;
  root.Required("scenes", &scenes, 0, 1000000);
  root.Required("runs", &runs, 0, 1000000);
  root.Required("table1_runs", &table1_runs, 0, 1000000);
  root.Required("fig9_seeds", &fig9_seeds, 0, 100000000);
  root.Required("hands", &p.hands);
  root.Required("objects", &p.objects);
  root.Required("methods", &methods);
  root.Required("handmade_scenes", &handmade);
  if (Has(methods, "ga")) p.table1_methods.emplace_back("ga", table1_runs);
  if (Has(methods, "random")) p.table1_methods.emplace_back("random", 1);
  if (handmade) {
    p.handmade = {{"1", "scenes/1-dish-rack.yaml", "A"}, {"2", "scenes/2-table-of-mugs.yaml", "A"}, {"3", "scenes/3-shelf.yaml", "A"}};
  }
  p.generated = scenes;
  if (Has(methods, "ga")) p.table2_methods.emplace_back("ga", runs);
  for (const char* m : {"table", "primitives"})
    if (Has(methods, m)) p.table2_methods.emplace_back(m, 1);
  p.fig9_seeds = fig9_seeds;
  p.fig8_grasps = 1000;
  return p;
}

}  // namespace

std::string WriteBenchContext(const BenchContext& c) {
  std::ostringstream out;
  out << "# graspsynth bench context: what produced the raw rows beside it\n";
  out << "schema: " << kSchema << "\n";
  out << "tool: " << c.tool << "\n" << "git: " << c.git << "\n" << "build_type: " << c.build_type << "\n";
  out << "dependencies: " << c.dependencies << "\n";
  out << "seed: " << c.seed << "\n" << "split: " << c.split << "\n";
  out << "protocol:\n" << ProtocolYaml(c.protocol, 2);
  out << "params:\n";
  for (const auto& [key, value] : c.params) out << "  " << key << ": " << value << "\n";
  return out.str();
}

std::optional<BenchContext> ReadBenchContext(const std::filesystem::path& path, const std::vector<std::string>& known_methods,
                                             Diagnostics& diagnostics) {
  const std::optional<YamlFile> file = YamlFile::Load(path, diagnostics);
  if (!file) return std::nullopt;
  std::optional<YamlMap> root = file->Root();
  if (!root) return std::nullopt;
  const int errors_before = diagnostics.error_count();
  BenchContext c;
  root->Required("tool", &c.tool);
  root->Required("git", &c.git);
  root->Required("build_type", &c.build_type);
  root->Required("dependencies", &c.dependencies);
  root->Required("seed", &c.seed);
  std::string schema;
  if (root->Optional("schema", &schema) && !schema.empty()) {
    if (schema != kSchema) root->Get("schema")->Error(std::string("expected '") + kSchema + "', found '" + schema + "'");
    root->Required("split", &c.split);
    if (std::optional<YamlValue> v = root->Get("protocol", true)) {
      // The embedded protocol is read by the protocol file's own reader.
      std::ostringstream text;
      text << v->node();
      const std::optional<Protocol> p = ParseProtocol(text.str(), path.string() + " (protocol)", known_methods, diagnostics);
      if (p) c.protocol = *p;
    }
  } else {
    c.protocol = LegacyProtocol(*root);
  }
  if (std::optional<YamlMap> params = root->GetMap("params", true)) {
    for (const std::string& key : params->Keys()) {
      std::string value;
      if (params->Required(key, &value)) c.params.emplace_back(key, value);
    }
    params->Finish();
  }
  root->Finish();
  if (diagnostics.error_count() > errors_before) return std::nullopt;
  return c;
}

}  // namespace graspsynth
