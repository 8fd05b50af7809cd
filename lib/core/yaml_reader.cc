#include "core/yaml_reader.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/number.h"
#include "core/pose.h"

namespace graspsynth {
namespace {

std::string NumberText(double x) {
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  return FormatDouble(x);
}

std::string Shown(const YAML::Node& node) {
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsSequence()) return "a sequence";
  if (node.IsMap()) return "a mapping";
  return "nothing";
}

// Whether a scalar spells a non-finite number in any YAML way (nan, .nan, NaN, -inf, .Inf, ...),
// so that every spelling gets the same message.
bool SpellsNonFinite(const YAML::Node& node) {
  if (!node.IsScalar()) return false;
  std::string s;
  for (char c : node.Scalar()) s += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (!s.empty() && (s[0] == '+' || s[0] == '-')) s.erase(0, 1);
  if (!s.empty() && s[0] == '.') s.erase(0, 1);
  return s == "nan" || s == "inf" || s == "infinity";
}

// Whether a scalar is a number too large in magnitude for a double (1e400), which the decoder
// refuses like a word.
bool OverflowsDouble(const YAML::Node& node) {
  if (!node.IsScalar() || node.Scalar().empty()) return false;
  const char* text = node.Scalar().c_str();
  char* end = nullptr;
  errno = 0;
  const double x = std::strtod(text, &end);
  return *end == '\0' && errno == ERANGE && std::isinf(x);
}

// Edit distance with adjacent transpositions (optimal string alignment), for "did you mean".
size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<std::vector<size_t>> d(a.size() + 1, std::vector<size_t>(b.size() + 1));
  for (size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    for (size_t j = 1; j <= b.size(); ++j) {
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[a.size()][b.size()];
}

// The allowed name closest to `key` when it is close enough to be a misspelling ("" otherwise):
// no guess for keys of one or two characters, one edit up to four, two up to eight, three beyond.
std::string Closest(const std::string& key, const std::vector<std::string>& allowed) {
  const size_t limit = key.size() <= 2 ? 0 : key.size() <= 4 ? 1 : key.size() <= 8 ? 2 : 3;
  std::string best;
  size_t best_distance = limit + 1;
  for (const std::string& name : allowed) {
    const size_t d = EditDistance(key, name);
    if (d < best_distance) best = name, best_distance = d;
  }
  return best;
}

}  // namespace

bool Range::Contains(double x) const {
  if (min_open ? !(x > min) : !(x >= min)) return false;
  if (max_open ? !(x < max) : !(x <= max)) return false;
  return true;
}

std::string Range::Describe() const {
  return std::string(min_open ? "(" : "[") + NumberText(min) + ", " + NumberText(max) +
         (max_open ? ")" : "]");
}

YamlValue::YamlValue(YAML::Node node, std::shared_ptr<const YamlContext> context, std::string key_path)
    : node_(std::move(node)), context_(std::move(context)), key_path_(std::move(key_path)) {}

SourceLocation YamlValue::location() const {
  const YAML::Mark mark = node_.Mark();
  SourceLocation where{context_->path.string(), 0, 0};
  if (mark.line >= 0) {
    where.line = mark.line + 1;
    where.column = mark.column + 1;
  }
  return where;
}

void YamlValue::Error(const std::string& message) const {
  context_->diagnostics->Error(location(), key_path_, message);
}

void YamlValue::Warning(const std::string& message) const {
  context_->diagnostics->Warning(location(), key_path_, message);
}

bool YamlValue::As(double* out, const Range& range) const {
  double x = 0.0;
  if (SpellsNonFinite(node_)) {
    Error("expected a finite number, got " + Shown(node_));
    return false;
  }
  if (OverflowsDouble(node_)) {
    Error("expected a finite number, got " + Shown(node_) + " (beyond the range of a double)");
    return false;
  }
  if (!node_.IsScalar() || !YAML::convert<double>::decode(node_, x)) {
    Error("expected a number, got " + Shown(node_));
    return false;
  }
  if (!std::isfinite(x)) {
    Error("expected a finite number, got " + Shown(node_));
    return false;
  }
  if (!range.Contains(x)) {
    Error("expected a number in " + range.Describe() + ", got " + NumberText(x));
    return false;
  }
  *out = x;
  return true;
}

bool YamlValue::As(int* out, int min, int max) const {
  long long x = 0;
  if (!node_.IsScalar() || !YAML::convert<long long>::decode(node_, x)) {
    Error("expected an integer, got " + Shown(node_));
    return false;
  }
  if (x < min || x > max) {
    Error("expected an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "], got " +
          std::to_string(x));
    return false;
  }
  *out = static_cast<int>(x);
  return true;
}

bool YamlValue::As(uint64_t* out) const {
  unsigned long long x = 0;
  if (!node_.IsScalar() || node_.Scalar().starts_with("-") ||
      !YAML::convert<unsigned long long>::decode(node_, x)) {
    Error("expected a non-negative integer, got " + Shown(node_));
    return false;
  }
  *out = x;
  return true;
}

bool YamlValue::As(bool* out) const {
  bool x = false;
  if (!node_.IsScalar() || !YAML::convert<bool>::decode(node_, x)) {
    Error("expected true or false, got " + Shown(node_));
    return false;
  }
  *out = x;
  return true;
}

bool YamlValue::As(std::string* out) const {
  if (!node_.IsScalar() || node_.Scalar().empty()) {
    Error("expected a non-empty string, got " + Shown(node_));
    return false;
  }
  *out = node_.Scalar();
  return true;
}

bool YamlValue::As(std::vector<double>* out, const Range& range) const {
  if (!node_.IsSequence()) {
    Error("expected a sequence of numbers, got " + Shown(node_));
    return false;
  }
  std::vector<double> values(node_.size());
  bool ok = true;
  for (size_t i = 0; i < node_.size(); ++i) {
    ok = YamlValue(node_[i], context_, key_path_ + "[" + std::to_string(i) + "]").As(&values[i], range) && ok;
  }
  if (ok) *out = std::move(values);
  return ok;
}

bool YamlValue::As(std::vector<std::string>* out) const {
  if (!node_.IsSequence()) {
    Error("expected a sequence of strings, got " + Shown(node_));
    return false;
  }
  std::vector<std::string> values(node_.size());
  bool ok = true;
  for (size_t i = 0; i < node_.size(); ++i) {
    ok = YamlValue(node_[i], context_, key_path_ + "[" + std::to_string(i) + "]").As(&values[i]) && ok;
  }
  if (ok) *out = std::move(values);
  return ok;
}

bool YamlValue::As(Eigen::Vector3d* out, const Range& range) const {
  std::vector<double> values;
  if (!As(&values, range)) return false;
  if (values.size() != 3) {
    Error("expected 3 numbers [x, y, z], got " + std::to_string(values.size()));
    return false;
  }
  *out = Eigen::Vector3d(values[0], values[1], values[2]);
  return true;
}

bool YamlValue::AsQuaternion(Eigen::Quaterniond* out) const {
  std::vector<double> values;
  if (!As(&values)) return false;
  if (values.size() != 4) {
    Error("expected a quaternion of 4 numbers [w, x, y, z], got " + std::to_string(values.size()));
    return false;
  }
  Eigen::Quaterniond q(values[0], values[1], values[2], values[3]);
  const double norm = q.norm();
  if (norm < 1e-12) {
    Error("expected a unit quaternion [w, x, y, z], got the zero quaternion");
    return false;
  }
  if (std::abs(norm - 1.0) > 1e-6) {
    Warning("quaternion has norm " + FormatDouble(norm) + ", not 1; normalised");
  }
  *out = q.normalized();
  return true;
}

bool YamlValue::AsPose(Eigen::Isometry3d* out) const {
  auto map = AsMap();
  if (!map) return false;
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  bool ok = map->Required("position", &p);
  if (auto o = map->Get("orientation")) ok = o->AsQuaternion(&q) && ok;
  map->Finish();
  if (ok) *out = MakePose(p, q);
  return ok;
}

bool YamlValue::AsExistingPath(std::filesystem::path* out) const {
  std::string text;
  if (!As(&text)) return false;
  std::filesystem::path p(text);
  if (p.is_relative()) p = context_->path.parent_path() / p;
  p = p.lexically_normal();
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(p, ec);
  if (std::filesystem::is_directory(status)) {
    Error("'" + p.string() + "' is a folder (expected a file)");
    return false;
  }
  if (ec && ec != std::errc::no_such_file_or_directory && ec != std::errc::not_a_directory) {
    Error("file '" + p.string() + "' cannot be reached (" + ec.message() + ")");
    return false;
  }
  if (!std::filesystem::is_regular_file(status)) {
    if (std::filesystem::path(text).is_relative())
      Error("file '" + p.string() + "' does not exist (paths are relative to the folder of '" + context_->path.string() +
            "'; a scene from 'graspsynth scene' saved in another folder needs --out FILE or --relative-to DIR)");
    else
      Error("file '" + p.string() + "' does not exist");
    return false;
  }
  *out = p;
  return true;
}

bool YamlValue::AsEnum(std::string* out, const std::vector<std::string>& allowed) const {
  std::string text;
  if (!As(&text)) return false;
  for (const std::string& a : allowed) {
    if (a == text) {
      *out = text;
      return true;
    }
  }
  Error("expected one of: " + JoinNames(allowed) + "; got '" + text + "'");
  return false;
}

std::optional<YamlMap> YamlValue::AsMap() const {
  if (!node_.IsMap()) {
    Error("expected a mapping, got " + Shown(node_));
    return std::nullopt;
  }
  return YamlMap(*this);
}

std::optional<YamlSeq> YamlValue::AsSeq() const {
  if (!node_.IsSequence()) {
    Error("expected a sequence, got " + Shown(node_));
    return std::nullopt;
  }
  return YamlSeq(*this);
}

YamlMap::YamlMap(const YamlValue& value) : value_(value) {}

bool YamlMap::Has(const std::string& key) const { return static_cast<bool>(value_.node()[key]); }

std::vector<std::string> YamlMap::Keys() const {
  // Only keys that are names: Get() finds each of them. A null, list or map key (`: 1`, `[a]: 1`)
  // is reported by Finish().
  std::vector<std::string> keys;
  for (const auto& item : value_.node())
    if (item.first.IsScalar()) keys.push_back(item.first.Scalar());
  return keys;
}

std::optional<YamlValue> YamlMap::Get(const std::string& key, bool required) {
  used_.insert(key);
  const YAML::Node child = value_.node()[key];
  const std::string path = value_.key_path().empty() ? key : value_.key_path() + "." + key;
  if (!child) {
    if (required) {
      value_.diagnostics().Error(value_.location(), value_.key_path(), "missing required key '" + key + "'");
    }
    return std::nullopt;
  }
  return value_.Child(child, path);
}

std::optional<YamlMap> YamlMap::GetMap(const std::string& key, bool required) {
  auto v = Get(key, required);
  return v ? v->AsMap() : std::nullopt;
}

std::optional<YamlSeq> YamlMap::GetSeq(const std::string& key, bool required) {
  auto v = Get(key, required);
  return v ? v->AsSeq() : std::nullopt;
}

void YamlMap::Finish() const {
  std::vector<std::string> allowed(used_.begin(), used_.end());
  std::set<std::string> seen;
  for (const auto& item : value_.node()) {
    if (!item.first.IsScalar()) {
      value_.Child(item.first, value_.key_path())
          .Error("a key that is not a name: got " + Shown(item.first) + " (expected a word before the ':')");
      continue;
    }
    const std::string key = item.first.Scalar();
    const std::string path = value_.key_path().empty() ? key : value_.key_path() + "." + key;
    if (!seen.insert(key).second) {
      value_.Child(item.first, path).Error("duplicate key '" + key + "' (each key may appear once)");
      continue;
    }
    if (used_.count(key)) continue;
    const std::string guess = Closest(key, allowed);
    value_.Child(item.first, path)
        .Error("unknown key '" + key + "' (" + (guess.empty() ? "" : "did you mean '" + guess + "'? ") +
               "expected one of: " + JoinNames(allowed) + ")");
  }
}

YamlValue YamlSeq::operator[](size_t i) const {
  return value_.Child(value_.node()[i], value_.key_path() + "[" + std::to_string(i) + "]");
}

std::optional<YamlFile> YamlFile::Parse(const std::string& text, const std::filesystem::path& path,
                                        Diagnostics& diagnostics) {
  auto context = std::make_shared<YamlContext>(YamlContext{path, &diagnostics});
  try {
    return YamlFile(YAML::Load(text), std::move(context));
  } catch (const YAML::Exception& e) {
    SourceLocation where{path.string(), e.mark.line >= 0 ? e.mark.line + 1 : 0,
                         e.mark.column >= 0 ? e.mark.column + 1 : 0};
    diagnostics.Error(where, "", "YAML syntax error: " + e.msg);
    return std::nullopt;
  }
}

std::optional<YamlFile> YamlFile::Load(const std::filesystem::path& path, Diagnostics& diagnostics) {
  std::ifstream in(path, std::ios::binary);
  std::error_code ec;
  if (!in || std::filesystem::is_directory(path, ec)) {
    diagnostics.Error({path.string(), 0, 0}, "", "cannot open file (expected a readable YAML file)");
    return std::nullopt;
  }
  std::ostringstream text;
  text << in.rdbuf();
  return Parse(text.str(), path, diagnostics);
}

std::optional<YamlMap> YamlFile::Root() const {
  YamlValue root(root_, context_, "");
  if (!root_.IsMap()) {
    context_->diagnostics->Error({context_->path.string(), 1, 1}, "",
                                 "expected a YAML mapping at the top level, got " + Shown(root_));
    return std::nullopt;
  }
  return YamlMap(root);
}

}  // namespace graspsynth
