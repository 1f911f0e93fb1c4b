// Plain binary encoding of numbers and arrays for checkpoints (native byte order: a
// checkpoint is resumed on the machine and build that wrote it).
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

// Throws std::runtime_error when the data ends early.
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
    const auto n = get<uint64_t>();
    std::vector<T> v(n);
    if (n > 0) std::memcpy(v.data(), take(n * sizeof(T)), n * sizeof(T));
    return v;
  }
  Eigen::ArrayXd get_array() {
    const auto n = get<uint64_t>();
    Eigen::ArrayXd a(static_cast<Eigen::Index>(n));
    if (n > 0) std::memcpy(a.data(), take(n * sizeof(double)), n * sizeof(double));
    return a;
  }
  std::string get_string() {
    const auto n = get<uint64_t>();
    return std::string(take(n), n);
  }
  bool at_end() const { return offset_ == bytes_.size(); }

private:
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
