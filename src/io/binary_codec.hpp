// Little helpers for the project's binary files (stored states, bed cache): append and
// read plain values and arrays, and a 64-bit FNV-1a checksum over the payload.
#pragma once

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace crater {

inline std::uint64_t fnv1a(std::string_view bytes) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

class BinaryWriter {
 public:
  template <class T>
  void put(const T& value) {
    out_.append(reinterpret_cast<const char*>(&value), sizeof value);
  }
  template <class T, class Allocator>
  void putArray(const std::vector<T, Allocator>& values) {
    put<std::uint64_t>(values.size());
    out_.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
  }
  void putString(std::string_view s) {
    put<std::uint64_t>(s.size());
    out_.append(s);
  }
  const std::string& bytes() const { return out_; }

 private:
  std::string out_;
};

/// Reads what BinaryWriter wrote; throws std::out_of_range when the data run out.
class BinaryReader {
 public:
  explicit BinaryReader(std::string_view bytes) : in_(bytes) {}
  template <class T>
  T get() {
    T value;
    need(sizeof value);
    std::memcpy(&value, in_.data() + at_, sizeof value);
    at_ += sizeof value;
    return value;
  }
  template <class T>
  std::vector<T> getArray(std::uint64_t max_count) {
    const auto n = get<std::uint64_t>();
    if (n > max_count) throw std::out_of_range("array length out of range");
    need(n * sizeof(T));
    std::vector<T> values(n);
    // An empty vector's data() may be null, and memcpy(nullptr, .., 0) is undefined.
    if (n > 0) std::memcpy(values.data(), in_.data() + at_, n * sizeof(T));
    at_ += n * sizeof(T);
    return values;
  }
  std::string getString(std::uint64_t max_size) {
    const auto n = get<std::uint64_t>();
    if (n > max_size) throw std::out_of_range("string length out of range");
    need(n);
    std::string s(in_.substr(at_, n));
    at_ += n;
    return s;
  }
  std::size_t remaining() const { return in_.size() - at_; }

 private:
  void need(std::uint64_t bytes) const {
    if (bytes > in_.size() - at_) throw std::out_of_range("file ends early");
  }
  std::string_view in_;
  std::size_t at_ = 0;
};

}  // namespace crater
