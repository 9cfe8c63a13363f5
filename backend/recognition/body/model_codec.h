// A small binary encoding for trained models stored in the enrollment
// store: fixed-width integers and IEEE doubles in the host's byte order
// (little-endian on every platform this project builds for; a container
// magic read on a big-endian host does not match, so such a blob is refused
// rather than misread) and length-prefixed vectors. The reader
// checks every length against what is left, so a truncated or corrupt blob
// gives an error, never a read past the end or a huge allocation.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace attendant::recognition {

// FNV-1a, 64 bit: a checksum against accidental corruption (not a MAC).
std::uint64_t fnv1a64(std::string_view data, std::uint64_t hash = 0xcbf29ce484222325ULL);

// Not thread-safe.
class ModelWriter {
 public:
  void u8(std::uint8_t v) { raw(&v, 1); }
  void u32(std::uint32_t v) { raw(&v, sizeof(v)); }
  void i32(std::int32_t v) { raw(&v, sizeof(v)); }
  void u64(std::uint64_t v) { raw(&v, sizeof(v)); }
  void f64(double v) { raw(&v, sizeof(v)); }
  void doubles(const std::vector<double>& v);

  const std::string& data() const { return data_; }
  std::string release() { return std::move(data_); }

 private:
  void raw(const void* p, std::size_t n) { data_.append(static_cast<const char*>(p), n); }
  std::string data_;
};

// Every read returns false (and leaves the reader failed) when the data
// ends early or a length is implausible. Not thread-safe.
class ModelReader {
 public:
  explicit ModelReader(std::string_view data) : data_(data) {}

  bool u8(std::uint8_t* v) { return raw(v, 1); }
  bool u32(std::uint32_t* v) { return raw(v, sizeof(*v)); }
  bool i32(std::int32_t* v) { return raw(v, sizeof(*v)); }
  bool u64(std::uint64_t* v) { return raw(v, sizeof(*v)); }
  bool f64(double* v) { return raw(v, sizeof(*v)); }
  // A finite double.
  bool finite(double* v);
  // Up to `max_count` finite doubles.
  bool doubles(std::vector<double>* v, std::size_t max_count);

  bool failed() const { return failed_; }
  bool atEnd() const { return !failed_ && offset_ == data_.size(); }

 private:
  bool raw(void* p, std::size_t n);
  std::string_view data_;
  std::size_t offset_ = 0;
  bool failed_ = false;
};

}  // namespace attendant::recognition
