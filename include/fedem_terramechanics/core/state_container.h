// Binary state files: versioned, checksummed, written atomically (temporary file + rename). The
// container of the DEM's restart files, the beds and the simulation's checkpoints.
//
// Layout: magic "FEDEMSTA", u32 format version, u64 payload size, u64 FNV-1a checksum of the
// payload, then the payload: a sequence of length-prefixed fields written by ByteWriter.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "fedem_terramechanics/core/error.h"

namespace fedem_terramechanics {
namespace core {

/// 2: contact history with the elastic-plastic rolling springs (pairs and surfaces).
constexpr std::uint32_t kStateFormatVersion = 2;

class ByteWriter {
 public:
  void u64(std::uint64_t v) { raw(&v, sizeof v); }
  void i64(std::int64_t v) { raw(&v, sizeof v); }
  void f64(double v) { raw(&v, sizeof v); }
  void vec3(const Eigen::Vector3d& v) { raw(v.data(), 3 * sizeof(double)); }
  void str(const std::string& s) {
    u64(s.size());
    raw(s.data(), s.size());
  }
  void raw(const void* p, std::size_t n) {
    const char* c = static_cast<const char*>(p);
    bytes_.insert(bytes_.end(), c, c + n);
  }
  const std::vector<char>& bytes() const { return bytes_; }

 private:
  std::vector<char> bytes_;
};

/// Reads what ByteWriter wrote; every read past the end throws Error naming `what`.
class ByteReader {
 public:
  ByteReader(const std::vector<char>& bytes, std::string what) : bytes_(bytes), what_(std::move(what)) {}
  std::uint64_t u64();
  std::int64_t i64();
  double f64();
  Eigen::Vector3d vec3();
  std::string str();
  void raw(void* p, std::size_t n);
  bool atEnd() const { return pos_ == bytes_.size(); }
  std::size_t remaining() const { return bytes_.size() - pos_; }

 private:
  const std::vector<char>& bytes_;
  std::string what_;
  std::size_t pos_ = 0;
};

/// Writes magic, version, size, checksum and payload to `path` atomically; throws Error on failure.
void writeStateFile(const std::string& path, const std::vector<char>& payload);
/// Reads and checks a state file; a missing, truncated, corrupt or other-version file throws Error.
std::vector<char> readStateFile(const std::string& path);

/// An array as its length and its elements' bytes (T trivially copyable).
template <typename T>
void writeVector(ByteWriter& w, const std::vector<T>& v) {
  w.u64(v.size());
  if (!v.empty()) w.raw(v.data(), v.size() * sizeof(T));
}
/// What writeVector wrote. The length is checked against the bytes left before anything is
/// allocated: a corrupt length cannot ask for more memory than the file holds.
template <typename T>
std::vector<T> readVector(ByteReader& r) {
  const std::uint64_t n = r.u64();
  if (n > r.remaining() / sizeof(T))
    throw Error("corrupt array length " + std::to_string(n) + " (" + std::to_string(r.remaining()) +
                " bytes left)");
  std::vector<T> v(n);
  if (n) r.raw(v.data(), n * sizeof(T));
  return v;
}

}  // namespace core
}  // namespace fedem_terramechanics
