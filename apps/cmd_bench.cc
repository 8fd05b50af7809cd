// graspsynth bench / tables: the paper's benchmark protocol (SPEC §7) and its tables.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <map>
#include <ostream>
#include <sstream>

#include "cli.h"
#include "core/files.h"
#include "io/raw_rows.h"
#include "methods/method.h"
#include "protocol/bench.h"
#include "scene/random_scene.h"

namespace graspsynth::cli {
namespace {

const char kBenchHelp[] =
    "usage: graspsynth bench [--quick | --protocol FILE] [--split NAME] [--scenes N] [--runs N] [--hands LIST]\n"
    "                        [--objects LIST] [--methods LIST] [--seed N] [--threads N] [--shard K/N]\n"
    "                        [--resume] [--out DIR]\n"
    "                        [--table1-runs N] [--random-runs N] [--fig9-seeds N] [--no-handmade]\n"
    "                        [--params FILE]\n"
    "                        [--table-cache DIR]\n"
    "\n"
    "Runs a benchmark protocol (default configs/protocol.yaml, the paper's) and appends one raw row\n"
    "per validated grasp to DIR/raw-K-of-N.csv as each run finishes (DIR/bench.yaml records the\n"
    "context). The paper's protocol:\n"
    "  Table I    per object, one clutter scene (the dev split's: scenes/4X-seed7.yaml; other seeds:\n"
    "             generated from the seed): the GA --table1-runs times (63) against random\n"
    "             sampling --random-runs times (10; each 10,080 seeds, 1008 validated);\n"
    "  Table II   scenes 1-3 and --scenes generated scenes per object (seed derived from --seed,\n"
    "             the object and the index), the GA --runs times each (top 16 validated);\n"
    "  Table III  the same scenes, grasp tables (also the GA's preshape's alone) and shape\n"
    "             primitives once each;\n"
    "  Fig. 9     per object, --fig9-seeds seeds (20,000) validated without the GA.\n"
    "Clearance maps are computed once per scene. The rows do not depend on --threads or on the\n"
    "sharding; merge shards with 'graspsynth tables DIR...'.\n"
    "\n"
    "  --quick           a few minutes' bench that fills every table with a small sample\n"
    "                    (configs/quick.yaml with configs/quick-params.yaml; not numbers to\n"
    "                    report) and writes the tables into --out\n"
    "  --protocol FILE   the protocol to run (default configs/protocol.yaml); the flags below\n"
    "                    change single values of it\n"
    "  --split NAME      run the protocol's split NAME (dev, test): sets the bench seed\n"
    "  --scenes N        generated scenes per object (paper: 100)\n"
    "  --runs N          GA runs per scene, two-handed runs per two-handed scene (paper: 30)\n"
    "  --hands LIST      comma-separated hands/<name>/<name>.yaml (paper: barrett)\n"
    "  --objects LIST    comma-separated of A,B,C,D (paper: all)\n"
    "  --methods LIST    keep only these methods' runs (protocol: ga,random,table,table_own,primitives)\n"
    "  --seed N          the bench seed (default 1, the dev split's)\n"
    "  --threads N       threads for maps and validation (default 1)\n"
    "  --shard K/N       run the K-th of N shards (scenes K, K+N, ...; default 1/1)\n"
    "  --resume          continue DIR's rows: finished runs are skipped, cut-off ones redone\n"
    "  --out DIR         the bench directory (default bench-out)\n"
    "  --table1-runs N   GA runs in Table I's scenes (paper: 63; 0 leaves Table I's GA out)\n"
    "  --random-runs N   random-sampling runs in Table I's scenes (protocol: 10; the paper: 1);\n"
    "                    it and --table1-runs are usage errors when that method does not run\n"
    "  --fig9-seeds N    seeds validated per object for Fig. 9 (paper: 20000; 0: none)\n"
    "  --no-handmade     leave scenes 1-3 out\n"
    "  --params FILE     parameters under each scene's own, on top of the protocol's params file\n"
    "                    (default built-in = configs/paper.yaml)\n"
    "  --table-cache DIR grasp tables (default DIR/tables-cache)\n";

const char kTablesHelp[] =
    "usage: graspsynth tables DIR... [--out DIR]\n"
    "\n"
    "Writes table1_ga_vs_random.csv, table2_scenes.csv, table3_baselines.csv, table4_runtimes.csv,\n"
    "fig9_cost_vs_success.csv and fig8_contact_safety.csv from the raw rows of the bench\n"
    "directories (shards of one bench) into --out (default the first DIR). Each file starts with\n"
    "the bench's context as '#' lines. Byte-identical, table4's timing columns aside, for any\n"
    "sharding or thread count.\n";

std::vector<std::string> SplitList(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

std::string Clock(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  char b[32];
  std::snprintf(b, sizeof(b), "%02ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  return b;
}

}  // namespace

int BenchCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  const ParsedOptions options = ParseOptions(
      args, {{"help", false}, {"scenes", true}, {"runs", true}, {"hands", true}, {"objects", true}, {"methods", true},
             {"seed", true}, {"threads", true}, {"shard", true}, {"resume", false}, {"out", true}, {"table1-runs", true}, {"random-runs", true},
             {"fig9-seeds", true}, {"no-handmade", false}, {"params", true}, {"table-cache", true},
             {"protocol", true}, {"split", true}, {"quick", false}});
  auto usage_error = [&](const std::string& message) {
    err << "graspsynth bench: " << message << "\n\n" << kBenchHelp;
    return 2;
  };
  if (!options.error.empty()) return usage_error(options.error);
  if (options.Has("help")) {
    out << kBenchHelp;
    return 0;
  }
  if (!options.positional.empty()) return usage_error("unexpected argument '" + options.positional[0] + "'");
  const bool quick = options.Has("quick");
  if (quick && options.Has("protocol")) return usage_error("give --quick or --protocol, not both");
  BenchOptions b;
  b.data_dir = DataDir();
  b.out = options.Has("out") ? std::filesystem::path(options.values.at("out")) : std::filesystem::path("bench-out");
  ProtocolOverrides overrides;
  auto count = [&](const char* name, std::optional<int>* value, uint64_t lo, uint64_t hi) {
    if (!options.Has(name)) return true;
    uint64_t v = 0;
    if (!ParseUnsigned(options.values.at(name), &v) || v < lo || v > hi) return false;
    *value = static_cast<int>(v);
    return true;
  };
  std::optional<int> threads;
  if (!count("scenes", &overrides.scenes, 0, 100000)) return usage_error("--scenes is not an integer in [0, 100000]");
  if (!count("runs", &overrides.runs, 0, 100000)) return usage_error("--runs is not an integer in [0, 100000]");
  if (!count("threads", &threads, 1, 256)) return usage_error("--threads is not an integer in [1, 256]");
  if (!count("table1-runs", &overrides.table1_runs, 0, 100000)) return usage_error("--table1-runs is not an integer in [0, 100000]");
  if (!count("random-runs", &overrides.random_runs, 0, 100000)) return usage_error("--random-runs is not an integer in [0, 100000]");
  if (!count("fig9-seeds", &overrides.fig9_seeds, 0, 10000000)) return usage_error("--fig9-seeds is not an integer in [0, 10000000]");
  if (threads) b.threads = *threads;
  if (options.Has("seed") && !ParseUnsigned(options.values.at("seed"), &b.seed)) return usage_error("--seed is not a non-negative integer");
  if (options.Has("hands")) overrides.hands = SplitList(options.values.at("hands"));
  if (options.Has("objects")) {
    overrides.objects = SplitList(options.values.at("objects"));
    for (const std::string& o : *overrides.objects)
      if (LibraryObjectName(o).empty()) return usage_error("unknown object '" + o + "' in --objects (expected A, B, C, D or a library object)");
  }
  if (options.Has("methods")) {
    overrides.methods = SplitList(options.values.at("methods"));
    for (const std::string& m : *overrides.methods)
      if (!FindMethod(m)) return usage_error("unknown method '" + m + "' in --methods (expected one of: " + MethodList() + ")");
  }
  if (options.Has("shard")) {
    const std::string s = options.values.at("shard");
    const size_t slash = s.find('/');
    uint64_t k = 0, n = 0;
    if (slash == std::string::npos || !ParseUnsigned(s.substr(0, slash), &k) || !ParseUnsigned(s.substr(slash + 1), &n) || k < 1 ||
        k > n || n > 100000) {
      return usage_error("--shard '" + s + "' is not K/N with 1 <= K <= N");
    }
    b.shard = static_cast<int>(k), b.shards = static_cast<int>(n);
  }
  b.resume = options.Has("resume");
  overrides.no_handmade = options.Has("no-handmade");
  if (options.Has("table-cache")) b.table_cache = options.values.at("table-cache");
  {
    Diagnostics d;
    b.protocol_file = quick                   ? (b.data_dir / "configs" / "quick.yaml").string()
                      : options.Has("protocol") ? options.values.at("protocol")
                                                : DefaultProtocolFile(b.data_dir).string();
    std::optional<Protocol> protocol = LoadProtocol(b.protocol_file, MethodNames(), d);
    // The protocol's own parameter file first, then --params on top of it.
    if (protocol && !protocol->params.empty()) LoadParamsFile(b.data_dir / protocol->params, &b.params, d);
    if (options.Has("params")) LoadParamsFile(options.values.at("params"), &b.params, d);
    else if (quick) LoadParamsFile(b.data_dir / "configs" / "quick-params.yaml", &b.params, d);
    err << d.FormatAll();
    if (d.HasErrors() || !protocol) return 2;
    if (options.Has("split")) {
      const ProtocolSplit* split = protocol->FindSplit(options.values.at("split"));
      if (!split) return usage_error("--split '" + options.values.at("split") + "' is not a split of " + b.protocol_file);
      if (options.Has("seed") && b.seed != split->seed) return usage_error("--split " + split->name + " runs seed " +
                                                                            std::to_string(split->seed) + ", not --seed " +
                                                                            options.values.at("seed"));
      b.seed = split->seed;
    }
    b.protocol = ApplyOverrides(*protocol, overrides);
    // A count for a method that does not run here would be silently ignored: say so instead.
    auto runs_of = [](const MethodRuns& runs, const std::string& method) {
      for (const auto& [name, n] : runs)
        if (name == method) return true;
      return false;
    };
    if (overrides.random_runs && !runs_of(b.protocol.table1_methods, "random")) {
      return usage_error("--random-runs: random sampling does not run in Table I here (not in " + b.protocol_file + "'s table1 or not in --methods)");
    }
    if (overrides.table1_runs && !runs_of(b.protocol.table1_methods, "ga")) {
      return usage_error("--table1-runs: the GA does not run in Table I here (not in " + b.protocol_file + "'s table1 or not in --methods)");
    }
    for (const std::string& o : b.protocol.objects) {
      if (LibraryObjectName(o).empty()) return usage_error("unknown object '" + o + "' in " + b.protocol_file + " (expected A, B, C, D or a library object)");
    }
  }

  const bool terminal = ::isatty(2);
  const auto start = std::chrono::steady_clock::now();
  int last_units = -1;
  try {
    RunBench(b, [&](const BenchProgress& p) {
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      // The rate of the jobs run by this process: on --resume, those already in the rows took no time.
      // The ETA is by work (the bench's estimate from the times of each kind of job), not by runs.
      const double rate = elapsed > 0 ? (p.jobs_done - p.jobs_resumed) / elapsed : 0;
      const double eta = p.eta_s >= 0 ? p.eta_s : 0;
      if (terminal) {
        const int width = 30, filled = p.units_total ? width * p.units_done / p.units_total : width;
        err << "\r[" << std::string(filled, '#') << std::string(width - filled, '.') << "] " << p.units_done << "/" << p.units_total
            << " scenes, " << p.jobs_done << "/" << p.jobs_total << " runs, " << (rate * 60) << " runs/min, ETA " << Clock(eta)
            << "   " << std::flush;
      } else if (p.units_done != last_units) {
        err << "graspsynth bench: " << p.units_done << "/" << p.units_total << " scenes (" << p.unit << "), " << p.jobs_done << "/"
            << p.jobs_total << " runs, elapsed " << Clock(elapsed) << ", ETA " << Clock(eta) << "\n";
      }
      last_units = p.units_done;
    });
  } catch (const WriteError& e) {
    if (terminal) err << "\n";
    err << "graspsynth bench: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    if (terminal) err << "\n";
    err << "graspsynth bench: " << e.what() << "\n";
    return 2;
  }
  if (terminal) err << "\n";
  // A summary of what was written.
  const std::filesystem::path rows_file = b.out / ("raw-" + std::to_string(b.shard) + "-of-" + std::to_string(b.shards) + ".csv");
  try {
    const std::vector<RawRow> rows = ReadRawRows(rows_file);
    std::map<std::string, std::pair<int, int>> by;  // experiment -> (validated, valid)
    for (const RawRow& r : rows) {
      if (r.reason == "error") continue;
      auto& [n, valid] = by[r.experiment];
      ++n, valid += r.valid;
    }
    out << "graspsynth bench: " << rows.size() << " rows in " << rows_file.string() << ", "
        << Clock(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()) << "\n";
    for (const auto& [experiment, v] : by) {
      char line[160];
      std::snprintf(line, sizeof(line), "  %-7s %6d validated, %6d valid (%.1f %%, grasps pooled; the tables give run-level rates)\n",
                    experiment.c_str(), v.first, v.second, v.first ? 100.0 * v.second / v.first : 0.0);
      out << line;
    }
    if (quick && b.shards == 1) {
      const auto tables = MakeTables({b.out});
      for (const auto& [name, text] : tables) WriteFileAtomically(b.out / name, text);
      out << "  tables (quick protocol, not numbers to report): " << b.out.string() << "/table*.csv, notes in tables.md\n";
    } else {
      out << "  make the tables with: graspsynth tables " << b.out.string() << (b.shards > 1 ? " <the other shards' folders>" : "")
          << " --out DIR\n";
    }
  } catch (const std::exception& e) {
    err << "graspsynth bench: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

int TablesCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  const ParsedOptions options = ParseOptions(args, {{"help", false}, {"out", true}});
  if (!options.error.empty() || (options.positional.empty() && !options.Has("help"))) {
    err << "graspsynth tables: " << (options.error.empty() ? "expected at least one bench DIR" : options.error) << "\n\n" << kTablesHelp;
    return 2;
  }
  if (options.Has("help")) {
    out << kTablesHelp;
    return 0;
  }
  std::vector<std::filesystem::path> dirs(options.positional.begin(), options.positional.end());
  const std::filesystem::path to = options.Has("out") ? std::filesystem::path(options.values.at("out")) : dirs[0];
  try {
    const auto tables = MakeTables(dirs);
    if (std::error_code ec; !std::filesystem::create_directories(to, ec) && ec) {
      throw WriteError("cannot make the folder '" + to.string() + "' (" + ec.message() + ")");
    }
    for (const auto& [name, text] : tables) WriteFileAtomically(to / name, text);
    int csv = 0;
    for (const auto& entry : tables) csv += entry.first.size() > 4 && entry.first.substr(entry.first.size() - 4) == ".csv";
    out << "graspsynth tables: wrote " << csv << " tables (plain CSV), their notes (tables.md) and the bench's context (bench.yaml) in "
        << to.string() << "\n";
  } catch (const WriteError& e) {
    err << "graspsynth tables: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    err << "graspsynth tables: " << e.what() << "\n";
    return 2;
  }
  return 0;
}

}  // namespace graspsynth::cli
