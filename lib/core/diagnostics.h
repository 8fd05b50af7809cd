// Problems found in user input, collected so that one pass can report all of them.
//
// Every message carries where it came from (file:line:column, 1-based), the key path inside the
// file ("preshapes.mug.f1_prox") and what was expected. Loaders record problems into a
// Diagnostics and keep going; the caller decides whether to throw (`ThrowIfErrors`) or print them
// all (`graspsynth check`).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace graspsynth {

/// Where a problem is: a file and a 1-based line and column (0 when unknown).
struct SourceLocation {
  std::string file;  ///< path as the user gave it (or as resolved from a referencing file)
  int line{0};       ///< 1-based line, 0 when unknown
  int column{0};     ///< 1-based column, 0 when unknown
};

/// Severity of one diagnostic: warnings are reported but do not make the input invalid.
enum class Severity { kWarning, kError };

/// One problem with a location, a key path and a message that says what was expected.
struct Diagnostic {
  Severity severity{Severity::kError};
  SourceLocation where;
  std::string key_path;  ///< dotted path of the offending key, empty for whole-file problems
  std::string message;

  /// "file:line:col: error: at 'key.path': message".
  std::string Format() const;
};

/// Thrown when input is invalid; carries every problem found, formatted one per line in what().
class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<Diagnostic> diagnostics);
  /// A single problem with no YAML location (a command-line argument, a missing file).
  explicit InputError(const std::string& message);
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

/// "a, b, c": the names listed in messages ("expected one of: ...").
std::string JoinNames(const std::vector<std::string>& names);

/// A collector of diagnostics. Not thread-safe: one per loading pass.
class Diagnostics {
 public:
  void Error(SourceLocation where, std::string key_path, std::string message);
  void Warning(SourceLocation where, std::string key_path, std::string message);
  /// Appends everything another collector holds.
  void Append(const Diagnostics& other);

  bool HasErrors() const { return error_count_ > 0; }
  int error_count() const { return error_count_; }
  const std::vector<Diagnostic>& items() const { return items_; }
  /// Every item, errors and warnings, formatted one per line.
  std::string FormatAll() const;
  /// The warnings only, formatted one per line.
  std::string FormatWarnings() const;

  /// Throws InputError with every error (warnings dropped) if there is at least one error.
  void ThrowIfErrors() const;

 private:
  std::vector<Diagnostic> items_;
  int error_count_{0};
};

}  // namespace graspsynth
