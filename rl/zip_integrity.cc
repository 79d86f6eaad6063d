#include "rl/zip_integrity.h"

#include <zlib.h>

#include <algorithm>
#include <cstdint>

namespace t2m::rl {
namespace {

constexpr uint32_t kEndOfDirectory = 0x06054b50;
constexpr uint32_t kDirectoryEntry = 0x02014b50;
constexpr uint32_t kLocalHeader = 0x04034b50;
constexpr uint32_t kZip64 = 0xffffffff;  // the size lives in an extra field

// Little-endian fields; false when [at, at + n) is outside the file.
struct Reader {
  const std::string& bytes;
  bool Has(size_t at, size_t n) const {
    return at <= bytes.size() && n <= bytes.size() - at;
  }
  uint32_t U16(size_t at) const {
    return uint8_t(bytes[at]) | uint32_t(uint8_t(bytes[at + 1])) << 8;
  }
  uint32_t U32(size_t at) const { return U16(at) | U16(at + 2) << 16; }
};

}  // namespace

std::string ZipIntegrityError(const std::string& bytes) {
  const Reader r{bytes};
  // The end-of-directory record: 22 bytes plus a comment of up to 64 KB.
  if (bytes.size() < 22) return "too short for a zip archive";
  size_t end = std::string::npos;
  const size_t lowest =
      bytes.size() > 22 + 65535 ? bytes.size() - 22 - 65535 : 0;
  for (size_t at = bytes.size() - 22 + 1; at-- > lowest;)
    if (r.U32(at) == kEndOfDirectory) {
      end = at;
      break;
    }
  if (end == std::string::npos) return "no zip directory (truncated?)";
  const uint32_t entries = r.U16(end + 10);
  size_t at = r.U32(end + 16);
  for (uint32_t i = 0; i < entries; ++i) {
    if (!r.Has(at, 46) || r.U32(at) != kDirectoryEntry)
      return "zip directory entry " + std::to_string(i) + " is damaged";
    const uint32_t method = r.U16(at + 10), crc = r.U32(at + 16);
    const uint32_t size = r.U32(at + 20), raw = r.U32(at + 24);
    const uint32_t name_len = r.U16(at + 28), extra_len = r.U16(at + 30),
                   comment_len = r.U16(at + 32);
    const size_t local = r.U32(at + 42);
    if (!r.Has(at + 46, name_len)) return "zip directory is truncated";
    const std::string name = bytes.substr(at + 46, name_len);
    at += 46 + name_len + extra_len + comment_len;
    // libtorch stores its entries; a compressed or zip64 one is not ours
    // to check (the reader then decides).
    if (method != 0 || size == kZip64 || size != raw) continue;
    if (!r.Has(local, 30) || r.U32(local) != kLocalHeader)
      return "zip entry '" + name + "' has no local header";
    const size_t data = local + 30 + r.U16(local + 26) + r.U16(local + 28);
    if (!r.Has(data, size)) return "zip entry '" + name + "' is truncated";
    // zlib's crc32 takes at most 4 GB per call; entries here are smaller.
    const uLong actual =
        crc32(0L, reinterpret_cast<const Bytef*>(bytes.data() + data),
              static_cast<uInt>(size));
    if (actual != crc) return "zip entry '" + name + "' fails its CRC";
  }
  return "";
}

}  // namespace t2m::rl
