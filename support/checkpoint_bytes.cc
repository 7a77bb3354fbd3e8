#include "checkpoint_bytes.h"

namespace sixmat {

std::uint64_t fnv1a(const void* data, std::size_t size, std::uint64_t h) {
  const auto* b = static_cast<const unsigned char*>(data);
  for (std::size_t k = 0; k < size; ++k) {
    h ^= b[k];
    h *= 0x100000001b3ULL;
  }
  return h;
}

const char* ByteReader::take(std::size_t size) {
  if (size > left()) fail("it ends early");
  const char* p = data_.data() + pos_;
  pos_ += size;
  return p;
}

void ByteReader::fail(const std::string& why) const {
  throw CheckpointError("the " + what_ + " section is damaged: " + why);
}

std::string_view ByteReader::get_view(std::size_t max_size) {
  const auto n = get<std::uint64_t>();
  if (n > max_size || n > left()) fail("a text of " + std::to_string(n) + " bytes does not fit");
  return std::string_view(take(n), n);
}

void ByteReader::get_doubles(double* x, std::size_t count) {
  const auto n = get<std::uint64_t>();
  if (n != count) {
    fail(std::to_string(n) + " numbers where " + std::to_string(count) + " belong");
  }
  const char* from = take(count * sizeof(double));
  if (count > 0) std::memcpy(x, from, count * sizeof(double));  // x is null for an empty matrix
}

std::vector<double> ByteReader::get_double_vector(std::size_t max_count) {
  const auto n = get<std::uint64_t>();
  if (n > max_count || n > left() / sizeof(double)) {
    fail("an array of " + std::to_string(n) + " numbers does not fit");
  }
  std::vector<double> out(n);
  if (n) std::memcpy(out.data(), take(n * sizeof(double)), n * sizeof(double));
  return out;
}

}  // namespace sixmat
