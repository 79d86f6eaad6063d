#include "rl/zip_integrity.h"

#include <zlib.h>

#include <algorithm>
#include <cstdint>
#include <string>

namespace t2m::rl {
namespace {

constexpr uint32_t kEndOfDirectory = 0x06054b50;
constexpr uint32_t kDirectoryEntry = 0x02014b50;
constexpr uint32_t kLocalHeader = 0x04034b50;
constexpr uint32_t kZip64 = 0xffffffff;  // the size lives in an extra field
constexpr uint32_t kZip64Locator = 0x07064b50;
constexpr uint32_t kZip64End = 0x06064b50;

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
  uint64_t U64(size_t at) const {
    return U32(at) | uint64_t(U32(at + 4)) << 32;
  }
};

// CRC-32 of a raw-deflate stream that must inflate to exactly `size` bytes.
bool InflatedCrc(const char* data, size_t compressed, size_t size, uLong* crc) {
  std::string out(size, '\0');
  z_stream z{};
  if (inflateInit2(&z, -MAX_WBITS) != Z_OK) return false;
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data));
  z.avail_in = static_cast<uInt>(compressed);
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = static_cast<uInt>(size);
  const int rc = inflate(&z, Z_FINISH);
  const bool ok = rc == Z_STREAM_END && z.total_out == size;
  inflateEnd(&z);
  if (ok)
    *crc = crc32(0L, reinterpret_cast<const Bytef*>(out.data()),
                 static_cast<uInt>(size));
  return ok;
}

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
  if (entries == 0) return "the zip directory lists no entries";
  // libtorch's writer adds a zip64 end record; its reader may follow it,
  // so it must say what the classic record says.
  if (end >= 20 && r.U32(end - 20) == kZip64Locator) {
    const uint64_t record = r.U64(end - 12);
    if (!r.Has(record, 56) || r.U32(record) != kZip64End ||
        r.U64(record + 32) != entries || r.U64(record + 48) != at)
      return "the zip64 directory record disagrees with the classic one";
  }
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
    // Files this size never need zip64 sizes; libtorch stores or deflates.
    if (size == kZip64 || raw == kZip64 || raw > bytes.size() * 1100ull ||
        (method != 0 && method != 8) || (method == 0 && size != raw))
      return "zip entry '" + name + "' has implausible sizes or method";
    if (!r.Has(local, 30) || r.U32(local) != kLocalHeader)
      return "zip entry '" + name + "' has no local header";
    const size_t data = local + 30 + r.U16(local + 26) + r.U16(local + 28);
    if (!r.Has(data, size)) return "zip entry '" + name + "' is truncated";
    uLong actual = 0;
    if (method == 0) {
      // zlib's crc32 takes at most 4 GB per call; entries here are smaller.
      actual = crc32(0L, reinterpret_cast<const Bytef*>(bytes.data() + data),
                     static_cast<uInt>(size));
    } else if (!InflatedCrc(bytes.data() + data, size, raw, &actual)) {
      return "zip entry '" + name + "' does not inflate";
    }
    if (actual != crc) return "zip entry '" + name + "' fails its CRC";
  }
  return "";
}

}  // namespace t2m::rl
