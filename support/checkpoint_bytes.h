// The byte level of checkpoints (docs/checkpoints.md): a bounds-checked
// little codec for numbers, strings and arrays and a 64-bit FNV-1a hash; the
// files are written atomically by file_write.h.
#pragma once

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "file_write.h"  // write_file_durably, the way checkpoints are written
#include "sixmat/errors.h"

namespace sixmat {

/// FNV-1a, 64 bits, continued from `h` (start with kFnvOffset).
inline constexpr std::uint64_t kFnvOffset = 0xcbf29ce484222325ULL;
std::uint64_t fnv1a(const void* data, std::size_t size, std::uint64_t h = kFnvOffset);

/// Appends values in the machine's byte order (the header records which).
class ByteWriter {
 public:
  template <class T>
  void put(const T& x) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* b = reinterpret_cast<const char*>(&x);
    out_.append(b, sizeof(T));
  }
  void put_bytes(const void* data, std::size_t size) {
    out_.append(static_cast<const char*>(data), size);
  }
  /// u64 length, then the bytes.
  void put_string(std::string_view s) {
    put<std::uint64_t>(s.size());
    out_.append(s.data(), s.size());
  }
  /// u64 count, then the doubles.
  void put_doubles(const double* x, std::size_t count) {
    put<std::uint64_t>(count);
    put_bytes(x, count * sizeof(double));
  }
  std::string& bytes() { return out_; }

 private:
  std::string out_;
};

/// Reads what ByteWriter wrote; running past the end throws CheckpointError
/// naming `what` (the section being read).
class ByteReader {
 public:
  ByteReader(std::string_view data, std::string what) : data_(data), what_(std::move(what)) {}
  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    T x;
    std::memcpy(&x, take(sizeof(T)), sizeof(T));
    return x;
  }
  std::string get_string(std::size_t max_size) { return std::string(get_view(max_size)); }
  /// A length-prefixed run of bytes, viewed in place (valid while the data is).
  std::string_view get_view(std::size_t max_size);
  /// Exactly `count` doubles (the stored count must match).
  void get_doubles(double* x, std::size_t count);
  std::vector<double> get_double_vector(std::size_t max_count);
  const char* take(std::size_t size);
  std::size_t left() const { return data_.size() - pos_; }
  [[noreturn]] void fail(const std::string& why) const;

 private:
  std::string_view data_;
  std::size_t pos_ = 0;
  std::string what_;
};

}  // namespace sixmat
