#include "core/content_hash.h"

#include <cstdio>
#include <fstream>
#include <iterator>

namespace graspsynth {

void ContentHash::Bytes(const void* data, size_t n) {
  const unsigned char* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < n; ++i) {
    h_ ^= p[i];
    h_ *= 1099511628211ull;
  }
}

void ContentHash::Text(const std::string& s) {
  Bytes(s.data(), s.size());
  Bytes("\0", 1);
}

void ContentHash::File(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  Text(std::string(std::istreambuf_iterator<char>(in), {}));
}

std::string ContentHash::Hex() const {
  char hex[17];
  std::snprintf(hex, sizeof(hex), "%016llx", static_cast<unsigned long long>(h_));
  return hex;
}

}  // namespace graspsynth
