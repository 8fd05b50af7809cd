// Strict YAML reading with locations: every value read says where it came from, every problem
// is recorded (not thrown) so that a file's problems are all reported in one pass, and keys that
// nobody read are reported as unknown together with the keys that are allowed.
//
//   Diagnostics diag;
//   auto file = YamlFile::Load("scene.yaml", diag);
//   YamlMap root = file->Root();
//   root.Optional("scale", &scale, Range::Positive());
//   root.Finish();  // "unknown key 'scael' (expected one of: mesh, pose, scale)"
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/diagnostics.h"

namespace graspsynth {

/// An allowed interval for a number; open or closed at each end.
struct Range {
  double min{-std::numeric_limits<double>::infinity()};
  double max{std::numeric_limits<double>::infinity()};
  bool min_open{false};
  bool max_open{false};

  static Range Any() { return {}; }
  static Range Positive() { return {0.0, std::numeric_limits<double>::infinity(), true, true}; }
  static Range NonNegative() { return {0.0, std::numeric_limits<double>::infinity(), false, true}; }
  static Range Closed(double lo, double hi) { return {lo, hi, false, false}; }
  static Range OpenClosed(double lo, double hi) { return {lo, hi, true, false}; }
  bool Contains(double x) const;
  std::string Describe() const;  ///< "[0, 1]", "(0, inf)"
};

class YamlMap;
class YamlSeq;

/// Shared state of one file being read: its path and the collector.
struct YamlContext {
  std::filesystem::path path;  ///< as given (used in messages)
  Diagnostics* diagnostics{nullptr};
};

/// One value in a YAML file, with its key path and location.
class YamlValue {
 public:
  YamlValue(YAML::Node node, std::shared_ptr<const YamlContext> context, std::string key_path);

  const YAML::Node& node() const { return node_; }
  const std::string& key_path() const { return key_path_; }
  SourceLocation location() const;
  const std::filesystem::path& file() const { return context_->path; }
  Diagnostics& diagnostics() const { return *context_->diagnostics; }

  /// Records an error (or warning) located at this value.
  void Error(const std::string& message) const;
  void Warning(const std::string& message) const;

  // Decoders: on a problem they record an error and return false, leaving *out unchanged.
  bool As(double* out, const Range& range = Range::Any()) const;
  bool As(int* out, int min = std::numeric_limits<int>::min(),
          int max = std::numeric_limits<int>::max()) const;
  bool As(uint64_t* out) const;
  bool As(bool* out) const;
  bool As(std::string* out) const;
  bool As(Eigen::Vector3d* out, const Range& range = Range::Any()) const;
  bool As(std::vector<double>* out, const Range& range = Range::Any()) const;
  bool As(std::vector<std::string>* out) const;
  /// A (w, x, y, z) quaternion: zero norm is an error; a norm off 1 by more than 1e-6 is
  /// normalised with a warning.
  bool AsQuaternion(Eigen::Quaterniond* out) const;
  /// {position: [x, y, z], orientation: [w, x, y, z]} (orientation optional, default identity).
  bool AsPose(Eigen::Isometry3d* out) const;
  /// A file path, resolved relative to this YAML file's folder; it must exist.
  bool AsExistingPath(std::filesystem::path* out) const;
  /// A string that must be one of `allowed`.
  bool AsEnum(std::string* out, const std::vector<std::string>& allowed) const;

  std::optional<YamlMap> AsMap() const;
  std::optional<YamlSeq> AsSeq() const;

  /// A value inside this one (same file), with the given key path.
  YamlValue Child(YAML::Node node, std::string key_path) const {
    return YamlValue(std::move(node), context_, std::move(key_path));
  }

 private:
  YAML::Node node_;
  std::shared_ptr<const YamlContext> context_;
  std::string key_path_;
};

/// A YAML mapping whose keys are consumed by the readers; `Finish` reports the rest.
class YamlMap {
 public:
  explicit YamlMap(const YamlValue& value);

  const YamlValue& value() const { return value_; }
  SourceLocation location() const { return value_.location(); }
  bool Has(const std::string& key) const;
  /// Every key, in file order.
  std::vector<std::string> Keys() const;

  /// The value at `key`, marking it read; nullopt when absent (an error if `required`).
  std::optional<YamlValue> Get(const std::string& key, bool required = false);

  /// Reads `key` into *out if present (with the type's decoder); absent keys keep the default.
  template <typename T, typename... Args>
  bool Optional(const std::string& key, T* out, Args&&... args) {
    auto v = Get(key, false);
    return v ? v->As(out, std::forward<Args>(args)...) : true;
  }
  /// Like Optional but an absent key is an error.
  template <typename T, typename... Args>
  bool Required(const std::string& key, T* out, Args&&... args) {
    auto v = Get(key, true);
    return v ? v->As(out, std::forward<Args>(args)...) : false;
  }
  std::optional<YamlMap> GetMap(const std::string& key, bool required = false);
  std::optional<YamlSeq> GetSeq(const std::string& key, bool required = false);

  /// Reports every key no reader asked for, naming the allowed keys.
  void Finish() const;

 private:
  YamlValue value_;
  std::set<std::string> used_;
};

/// A YAML sequence.
class YamlSeq {
 public:
  explicit YamlSeq(const YamlValue& value) : value_(value) {}
  const YamlValue& value() const { return value_; }
  size_t size() const { return value_.node().size(); }
  YamlValue operator[](size_t i) const;

 private:
  YamlValue value_;
};

/// A parsed YAML file. Load reports a missing file or a syntax error (with its line) and
/// returns nullopt.
class YamlFile {
 public:
  static std::optional<YamlFile> Load(const std::filesystem::path& path, Diagnostics& diagnostics);
  /// Parses text as if it were the file `path` (for tests and generated input).
  static std::optional<YamlFile> Parse(const std::string& text, const std::filesystem::path& path,
                                       Diagnostics& diagnostics);
  /// The root mapping; nullopt (with an error) when the document is not a mapping.
  std::optional<YamlMap> Root() const;
  const std::filesystem::path& path() const { return context_->path; }

 private:
  YamlFile(YAML::Node root, std::shared_ptr<const YamlContext> context)
      : root_(std::move(root)), context_(std::move(context)) {}
  YAML::Node root_;
  std::shared_ptr<const YamlContext> context_;
};

}  // namespace graspsynth
