// Plain binary encoding of numbers and arrays for checkpoints (native byte order: a
// checkpoint is resumed on the machine and build that wrote it), and the FNV-1a 64 checksum
// that seals one.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace millsim {

// FNV-1a, 64 bits: a cheap checksum that any changed byte changes.
inline uint64_t fnv1a_64(std::string_view bytes) {
  uint64_t h = 14695981039346656037ull;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  return h;
}

class BinaryWriter {
public:
  template <class T> void put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes_.append(reinterpret_cast<const char*>(&value), sizeof(T));
  }
  template <class T> void put_vector(const std::vector<T>& v) {
    put<uint64_t>(v.size());
    bytes_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  void put_array(const Eigen::ArrayXd& a) {
    put<uint64_t>(static_cast<uint64_t>(a.size()));
    bytes_.append(reinterpret_cast<const char*>(a.data()),
                  static_cast<size_t>(a.size()) * sizeof(double));
  }
  void put_string(std::string_view s) {
    put<uint64_t>(s.size());
    bytes_.append(s);
  }
  const std::string& bytes() const { return bytes_; }

private:
  std::string bytes_;
};

// Throws std::runtime_error when the data ends early; a count is checked against the bytes
// that remain before anything is allocated for it.
class BinaryReader {
public:
  explicit BinaryReader(std::string_view bytes) : bytes_(bytes) {}
  template <class T> T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    T value;
    std::memcpy(&value, take(sizeof(T)), sizeof(T));
    return value;
  }
  template <class T> std::vector<T> get_vector() {
    const auto n = get_count(sizeof(T));
    std::vector<T> v(n);
    if (n > 0) std::memcpy(v.data(), take(n * sizeof(T)), n * sizeof(T));
    return v;
  }
  Eigen::ArrayXd get_array() {
    const auto n = get_count(sizeof(double));
    Eigen::ArrayXd a(static_cast<Eigen::Index>(n));
    if (n > 0) std::memcpy(a.data(), take(n * sizeof(double)), n * sizeof(double));
    return a;
  }
  std::string get_string() {
    const auto n = get_count(1);
    return std::string(take(n), n);
  }
  bool at_end() const { return offset_ == bytes_.size(); }

private:
  // A count of items of `size` bytes each, no more than the bytes left can hold.
  size_t get_count(size_t size) {
    const auto n = get<uint64_t>();
    if (n > (bytes_.size() - offset_) / size)
      throw std::runtime_error("the checkpoint is truncated");
    return static_cast<size_t>(n);
  }
  const char* take(size_t n) {
    if (n > bytes_.size() - offset_) throw std::runtime_error("the checkpoint is truncated");
    const char* p = bytes_.data() + offset_;
    offset_ += n;
    return p;
  }
  std::string_view bytes_;
  size_t offset_ = 0;
};

} // namespace millsim
