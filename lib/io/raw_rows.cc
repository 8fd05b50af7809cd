#include "io/raw_rows.h"

#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "core/number.h"

namespace graspsynth {
namespace {

constexpr char kHeader[] =
    "hand,experiment,scene,object,method,scene_seed,run,rows_in_run,rank,cost,valid,reason,epsilon,contacts,"
    "contacts_unsafe,cylcm_s,concm_s,cost_s,validation_s,error";
constexpr size_t kFields = 20;

// Error messages go in one CSV field: no commas, quotes or newlines.
std::string Field(std::string s) {
  for (char& c : s)
    if (c == ',' || c == '"' || c == '\n' || c == '\r') c = ' ';
  return s;
}

}  // namespace

std::string RawHeader() { return kHeader; }

std::string FormatRawRow(const RawRow& r) {
  std::ostringstream out;
  out << r.hand << "," << r.experiment << "," << r.scene << "," << r.object << "," << r.method << "," << r.scene_seed << ","
      << r.run << "," << r.rows_in_run << "," << r.rank << "," << FormatDouble(r.cost) << "," << (r.valid ? 1 : 0) << ","
      << r.reason << "," << FormatDouble(r.epsilon) << "," << r.contacts << "," << r.contacts_unsafe << ","
      << FormatDouble(r.cylcm_s) << "," << FormatDouble(r.concm_s) << "," << FormatDouble(r.cost_s) << ","
      << FormatDouble(r.validation_s) << "," << Field(r.error);
  return out.str();
}

std::vector<RawRow> ReadRawRows(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": cannot be read");
  std::vector<RawRow> rows;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (number == 1) {
      if (line != kHeader) throw std::runtime_error(file.string() + ":1: expected the raw-row header '" + std::string(kHeader) + "'");
      continue;
    }
    if (in.eof() && !line.empty()) break;  // a last line without its newline: cut off by a kill
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) f.push_back(cell);
    if (!line.empty() && line.back() == ',') f.push_back("");
    if (f.size() != kFields) {
      throw std::runtime_error(file.string() + ":" + std::to_string(number) + ": expected " + std::to_string(kFields) +
                               " fields, found " + std::to_string(f.size()));
    }
    try {
      RawRow r;
      r.hand = f[0], r.experiment = f[1], r.scene = f[2], r.object = f[3], r.method = f[4];
      r.scene_seed = std::stoull(f[5]);
      r.run = std::stoi(f[6]), r.rows_in_run = std::stoi(f[7]), r.rank = std::stoi(f[8]);
      r.cost = ParseDouble(f[9]);
      r.valid = f[10] == "1";
      r.reason = f[11];
      r.epsilon = ParseDouble(f[12]);
      r.contacts = std::stoi(f[13]), r.contacts_unsafe = std::stoi(f[14]);
      r.cylcm_s = ParseDouble(f[15]), r.concm_s = ParseDouble(f[16]), r.cost_s = ParseDouble(f[17]);
      r.validation_s = ParseDouble(f[18]);
      r.error = f[19];
      rows.push_back(std::move(r));
    } catch (const std::exception&) {
      throw std::runtime_error(file.string() + ":" + std::to_string(number) + ": a field is not a number where one is expected");
    }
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
