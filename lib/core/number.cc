#include "core/number.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace graspsynth {
namespace {

const char* NonFinite(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  return nullptr;
}

}  // namespace

std::string FormatDouble(double x) {
  if (const char* word = NonFinite(x)) return word;
  if (x == 0.0) return "0";  // also folds -0 into 0
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), x);
  return std::string(buffer, result.ptr);
}

std::string FormatFixed(double x, int decimals) {
  if (const char* word = NonFinite(x)) return word;
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", decimals, x);
  return buffer;
}

double ParseDouble(const std::string& text) {
  if (text == "nan") return std::numeric_limits<double>::quiet_NaN();
  if (text == "inf") return std::numeric_limits<double>::infinity();
  if (text == "-inf") return -std::numeric_limits<double>::infinity();
  double x = 0;
  const char* end = text.data() + text.size();
  const auto result = std::from_chars(text.data(), end, x);
  if (text.empty() || result.ec != std::errc() || result.ptr != end) {
    throw std::invalid_argument("'" + text + "' is not a number");
  }
  return x;
}

}  // namespace graspsynth
