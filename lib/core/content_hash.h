// A content hash for cache keys and fingerprints: FNV-1a over bytes, 64 bits.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace graspsynth {

/// FNV-1a, 64 bits: the content hash behind cache keys.
class ContentHash {
 public:
  void Bytes(const void* data, size_t n);
  /// The text and a terminating zero byte, so that ("ab", "c") and ("a", "bc") differ.
  void Text(const std::string& s);
  /// A file's bytes as Text (an unreadable file hashes as empty).
  void File(const std::string& path);
  /// 16 lower-case hex digits.
  std::string Hex() const;
  /// The 64-bit value (for hash tables).
  uint64_t Value() const { return h_; }

 private:
  uint64_t h_{14695981039346656037ull};  // the FNV-1a 64-bit offset basis
};

}  // namespace graspsynth
