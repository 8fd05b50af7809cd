// The grasp-table cache file: the force-closure grasps of one object and hand, found offline on
// the object alone (SPEC §5), written once and read by every later run of that object and hand.
// Text, every digit (Write(Read(text)) == text); poses in the object's frame O.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "core/content_hash.h"

namespace graspsynth {

/// One grasp of a table.
struct GraspTableFileEntry {
  Eigen::Vector3d p_OH{0, 0, 0};
  Eigen::Quaterniond q_OH{Eigen::Quaterniond::Identity()};  ///< canonical (w >= 0)
  std::string preshape;
  double epsilon{0};  ///< ε found offline
  struct Contact {
    Eigen::Vector3d p_O{0, 0, 0}, n_O{0, 0, 1};
    std::string link;
  };
  std::vector<Contact> contacts;
  std::string rule;  ///< what made it (free text, may hold spaces)
};

/// The whole file.
struct GraspTableFile {
  std::string key;  ///< hash of everything the table depends on (the cache key)
  int tried{0};     ///< candidate grasps closed offline
  std::vector<GraspTableFileEntry> grasps;
};

/// The file's text.
std::string WriteGraspTableFile(const GraspTableFile& table);

/// Reads the file's text; std::nullopt when it is not a complete table file of this version (a
/// cache treats that as stale and rebuilds).
std::optional<GraspTableFile> ReadGraspTableFile(const std::string& text);

/// The version line the file carries; part of every table cache key.
const char* GraspTableFileVersion();

}  // namespace graspsynth
