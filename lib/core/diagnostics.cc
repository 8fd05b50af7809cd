#include "core/diagnostics.h"

#include <algorithm>
#include <map>
#include <sstream>
#include <tuple>
#include <vector>

namespace graspsynth {
namespace {

std::string JoinErrors(const std::vector<Diagnostic>& diagnostics) {
  std::ostringstream out;
  for (size_t i = 0; i < diagnostics.size(); ++i) {
    if (i > 0) out << '\n';
    out << diagnostics[i].Format();
  }
  return out.str();
}

std::vector<Diagnostic> ErrorsOnly(const std::vector<Diagnostic>& items) {
  std::vector<Diagnostic> errors;
  for (const Diagnostic& d : items) {
    if (d.severity == Severity::kError) errors.push_back(d);
  }
  return errors;
}

}  // namespace

std::string JoinNames(const std::vector<std::string>& names) {
  std::string out;
  for (size_t i = 0; i < names.size(); ++i) out += (i ? ", " : "") + names[i];
  return out;
}

std::string Diagnostic::Format() const {
  std::ostringstream out;
  if (!where.file.empty()) {
    out << where.file;
    if (where.line > 0) out << ':' << where.line;
    if (where.line > 0 && where.column > 0) out << ':' << where.column;
    out << ": ";
  }
  out << (severity == Severity::kError ? "error: " : "warning: ");
  if (!key_path.empty()) out << "at '" << key_path << "': ";
  out << message;
  return out.str();
}

InputError::InputError(std::vector<Diagnostic> diagnostics)
    : std::runtime_error(JoinErrors(diagnostics)), diagnostics_(std::move(diagnostics)) {}

InputError::InputError(const std::string& message)
    : InputError(std::vector<Diagnostic>{Diagnostic{Severity::kError, SourceLocation{"", 0, 0}, "", message}}) {}

void Diagnostics::Error(SourceLocation where, std::string key_path, std::string message) {
  items_.push_back({Severity::kError, std::move(where), std::move(key_path), std::move(message)});
  ++error_count_;
}

void Diagnostics::Warning(SourceLocation where, std::string key_path, std::string message) {
  items_.push_back({Severity::kWarning, std::move(where), std::move(key_path), std::move(message)});
}

void Diagnostics::Append(const Diagnostics& other) {
  for (const Diagnostic& d : other.items_) items_.push_back(d);
  error_count_ += other.error_count_;
}

std::string Diagnostics::FormatAll() const {
  // In the order of the files' lines (problems without a line first, in the order found), so
  // that a reader fixes them top to bottom.
  // Files keep the order they were first named in.
  std::map<std::string, size_t> file_order;
  for (const Diagnostic& d : items_) file_order.emplace(d.where.file, file_order.size());
  std::vector<const Diagnostic*> sorted;
  for (const Diagnostic& d : items_) sorted.push_back(&d);
  std::stable_sort(sorted.begin(), sorted.end(), [&](const Diagnostic* a, const Diagnostic* b) {
    return std::make_tuple(file_order.at(a->where.file), a->where.line, a->where.column) <
           std::make_tuple(file_order.at(b->where.file), b->where.line, b->where.column);
  });
  std::ostringstream out;
  for (const Diagnostic* d : sorted) out << d->Format() << '\n';
  return out.str();
}

std::string Diagnostics::FormatWarnings() const {
  std::ostringstream out;
  for (const Diagnostic& d : items_) {
    if (d.severity == Severity::kWarning) out << d.Format() << '\n';
  }
  return out.str();
}

void Diagnostics::ThrowIfErrors() const {
  if (HasErrors()) throw InputError(ErrorsOnly(items_));
}

}  // namespace graspsynth
