#include "backend/recognition/body/model_codec.h"

#include <cmath>
#include <cstring>

namespace attendant::recognition {

std::uint64_t fnv1a64(std::string_view data, std::uint64_t hash) {
  constexpr std::uint64_t kPrime = 0x100000001b3ULL;
  for (const char c : data) {
    hash ^= static_cast<std::uint8_t>(c);
    hash *= kPrime;
  }
  return hash;
}

void ModelWriter::doubles(const std::vector<double>& v) {
  u64(v.size());
  raw(v.data(), v.size() * sizeof(double));
}

bool ModelReader::raw(void* p, std::size_t n) {
  if (failed_ || data_.size() - offset_ < n) {
    failed_ = true;
    return false;
  }
  std::memcpy(p, data_.data() + offset_, n);
  offset_ += n;
  return true;
}

bool ModelReader::finite(double* v) {
  if (!f64(v)) return false;
  if (!std::isfinite(*v)) failed_ = true;
  return !failed_;
}

bool ModelReader::doubles(std::vector<double>* v, std::size_t max_count) {
  std::uint64_t n = 0;
  if (!u64(&n)) return false;
  if (n > max_count || n * sizeof(double) > data_.size() - offset_) {
    failed_ = true;
    return false;
  }
  v->resize(static_cast<std::size_t>(n));
  for (double& x : *v) {
    if (!finite(&x)) return false;
  }
  return true;
}

}  // namespace attendant::recognition
