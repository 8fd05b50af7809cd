#include "io/grasp_table_file.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/number.h"

namespace graspsynth {
namespace {

constexpr char kTableVersion[] = "graspsynth grasp table v1";

}  // namespace

std::string WriteGraspTableFile(const GraspTableFile& table) {
  std::ostringstream out;
  out << "# " << kTableVersion << ": the force-closure grasps of one object and hand (graspsynth run --method table)\n";
  out << "key " << table.key << "\n" << "tried " << table.tried << "\n" << "grasps " << table.grasps.size() << "\n";
  auto num = [](double x) { return FormatDouble(x); };
  for (const GraspTableFileEntry& g : table.grasps) {
    const Eigen::Quaterniond& q = g.q_OH;
    const Eigen::Vector3d& p = g.p_OH;
    out << "grasp " << num(p.x()) << " " << num(p.y()) << " " << num(p.z()) << " " << num(q.w()) << " " << num(q.x()) << " "
        << num(q.y()) << " " << num(q.z()) << " " << g.preshape << " " << num(g.epsilon) << " " << g.contacts.size();
    for (const GraspTableFileEntry::Contact& c : g.contacts) {
      out << " " << num(c.p_O.x()) << " " << num(c.p_O.y()) << " " << num(c.p_O.z()) << " " << num(c.n_O.x()) << " "
          << num(c.n_O.y()) << " " << num(c.n_O.z()) << " " << c.link;
    }
    out << " | " << g.rule << "\n";
  }
  return out.str();
}

std::optional<GraspTableFile> ReadGraspTableFile(const std::string& text) {
  std::istringstream in(text);
  std::string line, word;
  GraspTableFile table;
  size_t expected = 0;
  bool header = false;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') {
      header |= line.find(kTableVersion) != std::string::npos;
      continue;
    }
    std::istringstream row(line);
    row >> word;
    if (word == "key") {
      row >> table.key;
    } else if (word == "tried") {
      row >> table.tried;
    } else if (word == "grasps") {
      row >> expected;
    } else if (word == "grasp") {
      GraspTableFileEntry g;
      double q[4];
      size_t contacts = 0;
      row >> g.p_OH.x() >> g.p_OH.y() >> g.p_OH.z() >> q[0] >> q[1] >> q[2] >> q[3] >> g.preshape >> g.epsilon >> contacts;
      if (!row) return std::nullopt;
      g.q_OH = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
      if (std::abs(g.q_OH.norm() - 1) > 1e-9) return std::nullopt;
      for (size_t k = 0; k < contacts; ++k) {
        GraspTableFileEntry::Contact c;
        row >> c.p_O.x() >> c.p_O.y() >> c.p_O.z() >> c.n_O.x() >> c.n_O.y() >> c.n_O.z() >> c.link;
        if (!row) return std::nullopt;
        g.contacts.push_back(c);
      }
      row >> word;
      if (word != "|") return std::nullopt;
      std::getline(row, g.rule);
      if (!g.rule.empty() && g.rule[0] == ' ') g.rule.erase(0, 1);
      table.grasps.push_back(std::move(g));
    } else {
      return std::nullopt;
    }
  }
  if (!header || table.key.empty() || table.grasps.size() != expected) return std::nullopt;
  return table;
}

const char* GraspTableFileVersion() { return kTableVersion; }

}  // namespace graspsynth
