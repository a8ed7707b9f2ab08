#include "fedem_terramechanics/core/state_container.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "fedem_terramechanics/core/read_file.h"

namespace fedem_terramechanics {
namespace core {
namespace {
constexpr char kMagic[8] = {'F', 'E', 'D', 'E', 'M', 'S', 'T', 'A'};
constexpr std::size_t kHeader = 8 + 4 + 8 + 8;

std::uint64_t fnv1a(const std::vector<char>& b) {
  std::uint64_t h = 1469598103934665603ull;
  for (char c : b) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  return h;
}
}  // namespace

void ByteReader::raw(void* p, std::size_t n) {
  if (pos_ + n > bytes_.size())
    throw Error(what_ + ": truncated (needs " + std::to_string(pos_ + n) + " bytes)");
  std::memcpy(p, bytes_.data() + pos_, n);
  pos_ += n;
}
std::uint64_t ByteReader::u64() {
  std::uint64_t v;
  raw(&v, sizeof v);
  return v;
}
std::int64_t ByteReader::i64() {
  std::int64_t v;
  raw(&v, sizeof v);
  return v;
}
double ByteReader::f64() {
  double v;
  raw(&v, sizeof v);
  return v;
}
Eigen::Vector3d ByteReader::vec3() {
  Eigen::Vector3d v;
  raw(v.data(), 3 * sizeof(double));
  return v;
}
std::string ByteReader::str() {
  const std::uint64_t n = u64();
  if (n > bytes_.size()) throw Error(what_ + ": corrupt string length");
  std::string s(n, '\0');
  raw(s.data(), n);
  return s;
}

namespace {
// All of `n` bytes to `fd`; false (errno set) when the disk refuses them.
bool writeAll(int fd, const char* p, std::size_t n) {
  while (n > 0) {
    const ssize_t k = ::write(fd, p, n);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return false;
    p += k;
    n -= std::size_t(k);
  }
  return true;
}

[[noreturn]] void failWriting(const std::string& tmp, int fd, const std::string& what) {
  const std::string why = std::strerror(errno);
  if (fd >= 0) ::close(fd);
  ::unlink(tmp.c_str());
  throw Error(what + " state file '" + tmp + "': " + why);
}
}  // namespace

// Written beside the target and renamed over it once on disk (fsync), so that a process killed or a
// machine that fails at any moment leaves either the old file or the new one, never a part of one.
void writeStateFile(const std::string& path, const std::vector<char>& payload) {
  const std::string tmp = path + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) failWriting(tmp, fd, "cannot write");
  char header[kHeader];
  const std::uint32_t version = kStateFormatVersion;
  const std::uint64_t size = payload.size(), sum = fnv1a(payload);
  std::memcpy(header, kMagic, 8);
  std::memcpy(header + 8, &version, 4);
  std::memcpy(header + 12, &size, 8);
  std::memcpy(header + 20, &sum, 8);
  if (!writeAll(fd, header, kHeader) || !writeAll(fd, payload.data(), payload.size()))
    failWriting(tmp, fd, "failed writing");
  if (::fsync(fd) != 0) failWriting(tmp, fd, "failed writing");
  if (::close(fd) != 0) failWriting(tmp, -1, "failed writing");
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(tmp.c_str());
    throw Error("cannot move state file into place at '" + path + "': " + why);
  }
}

std::vector<char> readStateFile(const std::string& path) {
  const std::string data = readRegularFile(path, "state file");
  if (data.size() < kHeader) throw Error("state file '" + path + "' is truncated (no complete header)");
  if (std::memcmp(data.data(), kMagic, 8) != 0)
    throw Error("'" + path + "' is not a fedem state file (bad magic)");
  std::uint32_t version;
  std::uint64_t size, sum;
  std::memcpy(&version, data.data() + 8, 4);
  std::memcpy(&size, data.data() + 12, 8);
  std::memcpy(&sum, data.data() + 20, 8);
  if (version != kStateFormatVersion)
    throw Error("state file '" + path + "' has format version " + std::to_string(version) +
                ", this build reads " + std::to_string(kStateFormatVersion));
  if (data.size() - kHeader != size)
    throw Error("state file '" + path + "' is truncated or padded: header says " + std::to_string(size) +
                " payload bytes, file has " + std::to_string(data.size() - kHeader));
  std::vector<char> payload(data.begin() + kHeader, data.end());
  if (fnv1a(payload) != sum) throw Error("state file '" + path + "' is corrupt (checksum mismatch)");
  return payload;
}

}  // namespace core
}  // namespace fedem_terramechanics
