#pragma once
// Little helpers for the rl layer's binary files (private header, not installed API).
// Values are written in the machine's byte order (x86-64: little endian); every file starts
// with an 8-byte magic and a version so that a foreign or stale file is rejected clearly.
#include <cstdint>
#include <cstring>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "treward/io/files.h"

namespace treward::rl::bin {

template <class T>
void put(std::ostream& os, const T& v) {
  static_assert(std::is_trivially_copyable_v<T>);
  os.write(reinterpret_cast<const char*>(&v), sizeof(T));
}

template <class T>
void putArray(std::ostream& os, const T* p, std::size_t n) {
  static_assert(std::is_trivially_copyable_v<T>);
  if (n > 0)
    os.write(reinterpret_cast<const char*>(p), static_cast<std::streamsize>(n * sizeof(T)));
}

template <class T>
void putVector(std::ostream& os, const std::vector<T>& v) {
  put<std::uint64_t>(os, v.size());
  putArray(os, v.data(), v.size());
}

inline void putString(std::ostream& os, const std::string& s) {
  put<std::uint64_t>(os, s.size());
  os.write(s.data(), static_cast<std::streamsize>(s.size()));
}

/// Reads from a stream; every failure throws std::runtime_error("<what>: ...").
class Reader {
 public:
  Reader(std::istream& is, std::string what) : is_(is), what_(std::move(what)) {}

  template <class T>
  T get(const char* field) {
    static_assert(std::is_trivially_copyable_v<T>);
    T v;
    is_.read(reinterpret_cast<char*>(&v), sizeof(T));
    if (!is_) fail(std::string("truncated data while reading ") + field);
    return v;
  }

  template <class T>
  void getArray(T* p, std::size_t n, const char* field) {
    if (n == 0) return;
    is_.read(reinterpret_cast<char*>(p), static_cast<std::streamsize>(n * sizeof(T)));
    if (!is_) fail(std::string("truncated data while reading ") + field);
  }

  /// Read a length-prefixed vector whose length must be @p expected (size mismatch otherwise).
  template <class T>
  void getVector(std::vector<T>& v, std::size_t expected, const char* field) {
    const auto n = get<std::uint64_t>(field);
    if (n != expected)
      fail(std::string("size mismatch for ") + field + ": file has " + std::to_string(n) +
           ", expected " + std::to_string(expected));
    v.resize(n);
    getArray(v.data(), n, field);
  }

  std::string getString(const char* field, std::size_t max_len = 1u << 20) {
    const auto n = get<std::uint64_t>(field);
    if (n > max_len) fail(std::string("implausible length for ") + field);
    std::string s(n, '\0');
    getArray(s.data(), n, field);
    return s;
  }

  /// Check an 8-byte magic string.
  void expectMagic(const char (&magic)[9]) {
    char buf[8];
    is_.read(buf, 8);
    if (!is_) fail("truncated data while reading the magic number");
    if (std::string(buf, 8) != std::string(magic, 8))
      fail(std::string("wrong magic number (not a ") + magic + " file)");
  }

  /// Check an 8-byte magic string, then a u32 version that must be @p version.
  void expectHeader(const char (&magic)[9], std::uint32_t version) {
    expectMagic(magic);
    const auto v = get<std::uint32_t>("version");
    if (v != version)
      fail("unsupported version " + std::to_string(v) + " (expected " + std::to_string(version) + ")");
  }

  [[noreturn]] void fail(const std::string& msg) const {
    throw std::runtime_error(what_ + ": " + msg);
  }
  const std::string& what() const { return what_; }

 private:
  std::istream& is_;
  std::string what_;
};

/// 64-bit checksum of a byte string (FNV-1a style over 8-byte words, then the tail bytes).
inline std::uint64_t checksum(const char* p, std::size_t n) {
  std::uint64_t h = 1469598103934665603ull ^ n;
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    std::uint64_t w;
    std::memcpy(&w, p + i, 8);
    h = (h ^ w) * 1099511628211ull;
    h ^= h >> 29;
  }
  for (; i < n; ++i) h = (h ^ static_cast<unsigned char>(p[i])) * 1099511628211ull;
  return h;
}

/// Start a file: the 8-byte magic and the version.
inline void putHeader(std::ostream& os, const char (&magic)[9], std::uint32_t version) {
  os.write(magic, 8);
  put<std::uint32_t>(os, version);
}

/// Append the checksum of @p data and write it to @p path atomically.
inline void writeChecked(const std::string& path, std::string data) {
  const std::uint64_t sum = checksum(data.data(), data.size());
  data.append(reinterpret_cast<const char*>(&sum), sizeof sum);
  io::writeFileAtomic(path, data);
}

/// @brief Check the framing of a file's bytes @p data read through @p is (an istringstream of
///        @p data): size, magic, version and trailing checksum; @p is is left at the payload.
/// @throw std::runtime_error "<what>: <problem>".
inline void checkFraming(const std::string& data, std::istream& is, const std::string& what,
                         const char (&magic)[9], std::uint32_t version) {
  if (data.size() < 8 + sizeof(std::uint64_t))
    throw std::runtime_error(what + ": too short (" + std::to_string(data.size()) + " bytes)");
  Reader rd(is, what);
  rd.expectHeader(magic, version);
  std::uint64_t stored;
  std::memcpy(&stored, data.data() + data.size() - sizeof stored, sizeof stored);
  if (stored != checksum(data.data(), data.size() - sizeof stored))
    rd.fail("checksum mismatch (file corrupted or truncated)");
}

}  // namespace treward::rl::bin
