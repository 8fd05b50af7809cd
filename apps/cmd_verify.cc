// graspsynth verify: re-checks grasps with the independent verifier (lib/verify), from a grasp
// file or from a bench's raw rows.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <fstream>
#include <map>
#include <ostream>
#include <sstream>
#include <thread>

#include "cli.h"
#include "core/diagnostics.h"
#include "core/files.h"
#include "core/number.h"
#include "hand/hand.h"
#include "io/bench_context.h"
#include "io/grasp_file.h"
#include "io/raw_rows.h"
#include "methods/method.h"
#include "verify/verify.h"

namespace graspsynth::cli {
namespace {

const char kVerifyHelp[] =
    "usage: graspsynth verify SCENE.yaml GRASPS.json [--hand SIDECAR] [--all] [options]\n"
    "       graspsynth verify --bench DIR [--out FILE.csv [--resume]] [options]\n"
    "\n"
    "Re-checks grasps said to be valid with an independent verifier that shares no scene, hand,\n"
    "contact or force-closure code with the planner: its own forward kinematics, the controller's\n"
    "recorded path replayed against the clutter's true surfaces with FCL distances, its own contacts\n"
    "(link surface points within 0.15 mm of the object's true surface) and its own force-closure\n"
    "test (twelve LPs: each of +-e1..e6 a non-negative combination of the wrenches). Friction and\n"
    "pyramid edges come from configs/paper.yaml or --params, never from the grasp file.\n"
    "\n"
    "With a grasp file: every grasp it calls valid (--all: every validated grasp). The hand is the\n"
    "scene's 'hand' (or --hand). With --bench: every valid grasp of DIR's raw rows (plain CSV:\n"
    "decompress a committed .csv.xz first), scenes from DIR/scenes or the data folder.\n"
    "\n"
    "  --params FILE  friction and pyramid edges (default configs/paper.yaml)\n"
    "  --hand FILE    the hand sidecar (grasp file mode; default the scene's)\n"
    "  --all          grasp file mode: also the grasps it calls invalid (reported, never a failure)\n"
    "  --out FILE     one CSV row per grasp checked\n"
    "  --threads N    grasps checked at once (default 1; results do not depend on it)\n"
    "  --limit N      bench mode: at most N grasps per scene (the first by job order)\n"
    "  --verbose      list the contacts the verifier found (bench mode: of grasps it does not confirm)\n"
    "  --only SCENE   bench mode: that scene's rows only\n"
    "  --resume       bench mode with --out: the rows are kept in FILE.partial as each scene is\n"
    "                 checked (FILE appears when all are); a run stopped part way, started again\n"
    "                 with --resume, checks only the scenes FILE.partial does not hold in full\n"
    "\n"
    "Exit status: 0 when every grasp said to be valid is confirmed, 1 when one is not, 2 bad input.\n";

struct Item {
  verify::Grasp grasp;
  bool claimed_valid{false};
  std::string claimed_reason, group;
  verify::Verdict verdict;
};

void CheckAll(const verify::Model& model, std::vector<Item*>& items, int threads) {
  std::atomic<size_t> next{0};
  auto work = [&] {
    for (size_t i = next++; i < items.size(); i = next++) items[i]->verdict = verify::Check(model, items[i]->grasp);
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
}

std::string Describe(const verify::Verdict& v) {
  std::ostringstream out;
  out << v.reason;
  if (!v.detail.empty()) out << " (" << v.detail << ")";
  out << ", clearance " << FormatFixed(1e3 * v.min_clearance, 3) << " mm, " << v.contacts << " contacts on " << v.links_in_contact
      << " links, q " << FormatFixed(v.quality, 5);
  return out.str();
}

const char kCsvHeader[] =
    "id,group,claimed_valid,claimed_reason,valid,reason,detail,min_clearance_mm,clearance_body,contacts,links_in_contact,quality,steps\n";

std::string CsvRow(const Item& i) {
  std::string detail = i.verdict.detail;
  std::replace(detail.begin(), detail.end(), ',', ' ');
  std::ostringstream out;
  out << i.grasp.id << "," << i.group << "," << (i.claimed_valid ? 1 : 0) << "," << i.claimed_reason << "," << (i.verdict.valid ? 1 : 0)
      << "," << i.verdict.reason << "," << detail << "," << FormatDouble(1e3 * i.verdict.min_clearance) << "," << i.verdict.clearance_body
      << "," << i.verdict.contacts << "," << i.verdict.links_in_contact << "," << FormatDouble(i.verdict.quality) << ","
      << i.verdict.steps << "\n";
  return out.str();
}

void WriteCsv(const std::filesystem::path& file, const std::vector<Item>& items) {
  std::string text = kCsvHeader;
  for (const Item& i : items) text += CsvRow(i);
  WriteFileAtomically(file, text);
}

// The rows of an earlier, stopped --resume run (FILE.partial): each whole line by grasp id; a
// line cut off by the stop is dropped. Throws on a file that is not such a CSV.
std::map<std::string, std::string> ReadPartial(const std::filesystem::path& file) {
  std::map<std::string, std::string> rows;
  const std::string text = ReadFile(file);
  if (text.rfind(kCsvHeader, 0) != 0)
    throw std::runtime_error(file.string() + ":1: not a verify CSV (expected the header '" +
                             std::string(kCsvHeader, sizeof(kCsvHeader) - 2) + "')");
  size_t at = sizeof(kCsvHeader) - 1;
  int line = 1;
  for (size_t end; (end = text.find('\n', at)) != std::string::npos; at = end + 1) {
    ++line;
    const std::string row = text.substr(at, end - at + 1);
    if (std::count(row.begin(), row.end(), ',') != 12)
      throw std::runtime_error(file.string() + ":" + std::to_string(line) + ": expected 13 comma-separated fields");
    rows[row.substr(0, row.find(','))] = row;
  }
  return rows;
}

// An item's verdict back from its CSV row (what the summary and the report use).
void FromRow(const std::string& row, Item* item) {
  std::vector<std::string> f;
  std::istringstream in(row.substr(0, row.size() - 1));
  for (std::string field; std::getline(in, field, ',');) f.push_back(field);
  f.resize(13);
  verify::Verdict& v = item->verdict;
  v.valid = f[4] == "1";
  v.reason = f[5];
  v.detail = f[6];
  v.min_clearance = 1e-3 * ParseDouble(f[7]);
  v.clearance_body = f[8];
  v.contacts = std::stoi(f[9]);
  v.links_in_contact = std::stoi(f[10]);
  v.quality = ParseDouble(f[11]);
  v.steps = std::stoi(f[12]);
}

// The summary and the exit status: every claimed-valid grasp confirmed?
int Summarize(const std::vector<Item>& items, std::ostream& out) {
  std::map<std::string, std::pair<int, int>> by_group;  // claimed valid, confirmed
  int claimed = 0, confirmed = 0, invalid_claims = 0, verifier_valid_of_invalid = 0;
  std::map<std::string, int> reasons;
  double least = INFINITY;
  int under_margin = 0;
  for (const Item& i : items) {
    if (i.claimed_valid) {
      ++claimed;
      auto& [c, ok] = by_group[i.group];
      ++c;
      if (i.verdict.valid) ++confirmed, ++ok;
      else ++reasons[i.verdict.reason];
      if (i.verdict.valid) {
        least = std::min(least, i.verdict.min_clearance);
        under_margin += i.verdict.min_clearance < 1e-4;
      }
    } else {
      ++invalid_claims;
      verifier_valid_of_invalid += i.verdict.valid;
    }
  }
  if (by_group.size() > 1 || (by_group.size() == 1 && !by_group.begin()->first.empty())) {
    for (const auto& [group, counts] : by_group) out << "  " << group << ": " << counts.second << " of " << counts.first << " confirmed\n";
  }
  out << "verify: " << confirmed << " of " << claimed << " grasps said to be valid confirmed";
  if (claimed > 0) out << " (" << FormatFixed(100.0 * confirmed / claimed, 2) << " %)";
  out << "\n";
  for (const auto& [reason, n] : reasons) out << "  not confirmed, " << reason << ": " << n << "\n";
  if (confirmed > 0)
    out << "  least clutter clearance of a confirmed grasp: " << FormatFixed(1e3 * least, 4) << " mm (" << under_margin
        << " below 0.1 mm)\n";
  if (invalid_claims > 0)
    out << "  of " << invalid_claims << " grasps said to be invalid, the verifier finds " << verifier_valid_of_invalid
        << " valid (its test of the recorded path and contacts only)\n";
  return confirmed == claimed ? 0 : 1;
}

}  // namespace

int VerifyCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  const ParsedOptions options = ParseOptions(
      args, {{"help"}, {"params", true}, {"hand", true}, {"all"}, {"out", true}, {"threads", true}, {"bench", true}, {"limit", true}, {"verbose"}, {"only", true}, {"resume"}});
  auto usage_error = [&](const std::string& message) {
    err << "graspsynth verify: " << message << "\n\n" << kVerifyHelp;
    return 2;
  };
  if (!options.error.empty()) return usage_error(options.error);
  if (options.Has("help")) {
    out << kVerifyHelp;
    return 0;
  }
  int threads = 1;
  if (options.Has("threads")) {
    uint64_t t = 0;
    if (!ParseUnsigned(options.values.at("threads"), &t) || t < 1 || t > 256)
      return usage_error("--threads '" + options.values.at("threads") + "' is not an integer in [1, 256]");
    threads = static_cast<int>(t);
  }
  uint64_t limit = 0;
  if (options.Has("limit") && !ParseUnsigned(options.values.at("limit"), &limit))
    return usage_error("--limit '" + options.values.at("limit") + "' is not a non-negative integer");
  const bool bench = options.Has("bench");
  if (options.Has("resume") && (!bench || !options.Has("out"))) return usage_error("--resume needs --bench and --out");
  if (bench ? !options.positional.empty() : options.positional.size() != 2)
    return usage_error(bench ? "--bench takes no SCENE or GRASPS arguments" : "expected SCENE.yaml and GRASPS.json");
  if (options.Has("out")) {
    if (const std::string problem = OutputFileProblem(options.values.at("out")); !problem.empty()) {
      err << "graspsynth verify: cannot write --out '" << options.values.at("out") << "': " << problem << "\n";
      return 1;
    }
  }
  const std::filesystem::path data = DataDir();

  std::vector<Item> items;
  try {
    const std::filesystem::path params_file = options.Has("params") ? std::filesystem::path(options.values.at("params")) : data / "configs" / "paper.yaml";
    const verify::Settings settings = verify::ReadSettings(params_file);
    if (!bench) {
      const std::filesystem::path scene = options.positional[0], grasps = options.positional[1];
      if (!std::filesystem::is_regular_file(grasps)) throw std::runtime_error(grasps.string() + ": file does not exist");
      const GraspFile file = ReadGraspJson(ReadFile(grasps), grasps.string());
      std::filesystem::path hand = options.Has("hand") ? std::filesystem::path(options.values.at("hand")) : verify::SceneHand(scene);
      if (hand.empty()) hand = data / "hands" / file.hand / (file.hand + ".yaml");
      const std::shared_ptr<const verify::Model> model = verify::LoadModel(scene, hand, settings);
      for (const GraspFileEntry& e : file.grasps) {
        if (!e.has_candidate || !e.validated || (!e.valid && !options.Has("all"))) continue;
        Item i;
        i.grasp.id = "rank " + std::to_string(e.rank);
        i.grasp.X_WR = e.X_WR.Isometry();
        i.grasp.root_given = true;
        for (const auto& [name, value] : e.joints) i.grasp.joint_names.push_back(name), i.grasp.joints.push_back(value);
        i.grasp.path = e.path;
        i.claimed_valid = e.valid;
        i.claimed_reason = e.reason;
        items.push_back(std::move(i));
      }
      std::vector<Item*> all;
      for (Item& i : items) all.push_back(&i);
      CheckAll(*model, all, threads);
      for (const Item& i : items) {
        out << i.grasp.id << ": said " << i.claimed_reason << "; verifier " << Describe(i.verdict) << "\n";
        if (options.Has("verbose"))
          for (const verify::Contact& c : i.verdict.contact_points)
            out << "    contact " << c.link << " at " << c.position.transpose() << " normal " << c.normal.transpose() << "\n";
      }
    } else {
      const std::filesystem::path dir = options.values.at("bench");
      Diagnostics d;
      const std::optional<BenchContext> context = ReadBenchContext(dir / "bench.yaml", MethodNames(), d);
      if (!context) throw std::runtime_error(d.FormatAll());
      std::vector<RawRow> rows;
      std::set<std::string> seen;
      std::vector<std::filesystem::path> files;
      for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        const std::string name = entry.path().filename().string();
        if (name.rfind("raw-", 0) == 0 && entry.path().extension() == ".csv") files.push_back(entry.path());
      }
      std::sort(files.begin(), files.end());
      if (files.empty()) throw std::runtime_error(dir.string() + ": no raw-K-of-N.csv (decompress a .csv.xz with 'xz -dk' first)");
      for (const auto& f : files) {
        int version = 0;
        std::vector<RawRow> got = CompleteJobs(ReadRawRows(f, &version), &seen);
        if (version < 3) throw std::runtime_error(f.string() + ": raw rows of version " + std::to_string(version) + " carry no controller path (version 3 does)");
        for (RawRow& r : got)
          if (r.valid) rows.push_back(std::move(r));
      }
      // Group by hand and scene; one model per group.
      std::map<std::pair<std::string, std::string>, std::vector<size_t>> groups;
      for (size_t k = 0; k < rows.size(); ++k) groups[{rows[k].hand, rows[k].scene}].push_back(k);
      std::map<std::string, std::vector<std::string>> joint_names;
      items.reserve(rows.size());
      // The scenes' batches first (no checking yet), so that a resumed run knows which scenes
      // FILE.partial holds in full.
      struct Batch {
        std::string scene_id, hand_name;
        std::filesystem::path scene, hand;
        std::vector<Item*> items;
      };
      std::vector<Batch> batches;
      for (auto& [key, members] : groups) {
        const auto& [hand_name, scene_id] = key;
        if (options.Has("only") && scene_id != options.values.at("only")) continue;
        const std::filesystem::path hand = data / "hands" / hand_name / (hand_name + ".yaml");
        if (!joint_names.count(hand_name)) {
          // The raw rows' joint order is the planner's (its URDF reading); only the names come from it.
          Diagnostics hd;
          const std::optional<Hand> h = Hand::Load(hand, hd);
          if (!h) throw std::runtime_error(hd.FormatAll());
          joint_names[hand_name] = h->model().DofNames();
        }
        std::filesystem::path scene = dir / "scenes" / (scene_id + ".yaml");
        for (const ProtocolScene& s : context->protocol.handmade)
          if (s.id == scene_id) scene = data / s.file;
        if (!std::filesystem::exists(scene)) scene = data / "scenes" / (scene_id + ".yaml");
        Batch b{scene_id, hand_name, scene, hand, {}};
        std::vector<Item*>& batch = b.items;
        for (size_t k : members) {
          if (limit > 0 && batch.size() >= limit) break;
          const RawRow& r = rows[k];
          Item i;
          i.grasp.id = r.experiment + "/" + r.scene + "/" + r.method + "/" + std::to_string(r.run) + "/" + std::to_string(r.rank);
          i.grasp.X_WH.translation() = Eigen::Vector3d(r.pose[0], r.pose[1], r.pose[2]);
          i.grasp.X_WH.linear() = Eigen::Quaterniond(r.pose[3], r.pose[4], r.pose[5], r.pose[6]).normalized().toRotationMatrix();
          i.grasp.joint_names = joint_names[hand_name];
          i.grasp.joints = r.joints;
          i.grasp.path = r.path;
          i.claimed_valid = true;
          i.claimed_reason = r.reason;
          i.group = r.experiment + " " + r.method;
          items.push_back(std::move(i));
          batch.push_back(&items.back());
        }
        batches.push_back(std::move(b));
      }

      // With --out, the rows go to FILE.partial scene by scene and FILE.partial becomes FILE at
      // the end; --resume first keeps the scenes an earlier run wrote in full.
      const std::filesystem::path partial = options.Has("out") ? options.values.at("out") + ".partial" : std::string();
      std::map<std::string, std::string> earlier;
      if (options.Has("resume") && std::filesystem::exists(partial)) earlier = ReadPartial(partial);
      std::vector<bool> reuse(batches.size(), false);
      std::string kept = kCsvHeader;
      size_t reused = 0;
      for (size_t b = 0; b < batches.size(); ++b) {
        reuse[b] = !earlier.empty() && std::all_of(batches[b].items.begin(), batches[b].items.end(),
                                                   [&](const Item* i) { return earlier.count(i->grasp.id) > 0; });
        if (!reuse[b]) continue;
        for (Item* i : batches[b].items) {
          FromRow(earlier.at(i->grasp.id), i);
          kept += earlier.at(i->grasp.id);
        }
        reused += batches[b].items.size();
      }
      if (options.Has("resume"))
        out << "resuming: " << reused << " grasps of " << std::count(reuse.begin(), reuse.end(), true) << " scenes already checked in "
            << partial.string() << "\n";
      if (!partial.empty()) WriteFileAtomically(partial, kept);
      for (size_t b = 0; b < batches.size(); ++b) {
        std::vector<Item*>& batch = batches[b].items;
        if (!reuse[b]) {
          const std::shared_ptr<const verify::Model> model = verify::LoadModel(batches[b].scene, batches[b].hand, settings);
          CheckAll(*model, batch, threads);
          if (!partial.empty()) {
            std::string text;
            for (const Item* i : batch) text += CsvRow(*i);
            std::ofstream file(partial, std::ios::app | std::ios::binary);
            file << text;
            file.flush();
            if (!file) throw WriteError("cannot append to " + partial.string());
          }
        }
        int ok = 0;
        for (const Item* i : batch) ok += i->verdict.valid;
        out << batches[b].scene_id << " (" << batches[b].hand_name << "): " << ok << " of " << batch.size() << " confirmed\n";
        for (const Item* i : batch) {
          if (i->verdict.valid) continue;
          out << "  " << i->grasp.id << ": " << Describe(i->verdict) << "\n";
          if (options.Has("verbose"))
            for (const verify::Contact& c : i->verdict.contact_points)
              out << "    contact " << c.link << " at " << c.position.transpose() << " normal " << c.normal.transpose() << "\n";
        }
        out.flush();
      }
      if (!partial.empty()) {
        std::error_code ec;
        std::filesystem::rename(partial, options.values.at("out"), ec);
        if (ec) throw WriteError("cannot rename " + partial.string() + " to " + options.values.at("out") + " (" + ec.message() + ")");
      }
    }
    if (options.Has("out") && !bench) WriteCsv(options.values.at("out"), items);
  } catch (const WriteError& e) {
    err << "graspsynth verify: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    err << "graspsynth verify: " << e.what() << "\n";
    return 2;
  }
  return Summarize(items, out);
}

}  // namespace graspsynth::cli
