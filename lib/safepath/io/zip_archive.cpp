#include "safepath/io/zip_archive.hpp"

#include <zlib.h>

#include <algorithm>
#include <limits>

#include "safepath/core/error.hpp"

namespace safepath::io {
namespace {

// Record signatures (PKWARE APPNOTE 6.3, §4.3).
constexpr std::uint32_t kLocalHeader = 0x04034b50;
constexpr std::uint32_t kCentralHeader = 0x02014b50;
constexpr std::uint32_t kEndOfCentralDirectory = 0x06054b50;
constexpr std::uint32_t kZip64Locator = 0x07064b50;
constexpr std::uint32_t kZip64End = 0x06064b50;
constexpr std::uint16_t kZip64ExtraId = 0x0001;
constexpr std::uint32_t k32 = 0xFFFFFFFFu;  // "see the zip64 record"
// Deflate cannot expand data by more than about 1032:1; a larger declared
// size is a corrupt (or hostile) header, refused before anything is allocated.
constexpr std::uint64_t kMaxDeflateRatio = 1032;
constexpr std::uint64_t kMaxEntryBytes = std::uint64_t{1} << 30;

// Little-endian fields of `bytes`, bounds-checked: a read past the end is a
// truncated archive, named by the record being read.
class Reader {
 public:
  Reader(const std::string& bytes, const std::string& where) : bytes_(bytes), where_(where) {}
  std::uint64_t size() const { return bytes_.size(); }
  void need(std::uint64_t offset, std::uint64_t length, const std::string& field) const {
    if (offset > bytes_.size() || length > bytes_.size() - offset)
      throw core::InputError(where_, field, "a complete zip archive (the file ends inside this record: truncated?)");
  }
  std::uint64_t le(std::uint64_t offset, int width, const std::string& field) const {
    need(offset, width, field);
    std::uint64_t v = 0;
    for (int i = width - 1; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(bytes_[offset + i]);
    return v;
  }
  std::uint16_t u16(std::uint64_t o, const std::string& f) const { return static_cast<std::uint16_t>(le(o, 2, f)); }
  std::uint32_t u32(std::uint64_t o, const std::string& f) const { return static_cast<std::uint32_t>(le(o, 4, f)); }
  std::uint64_t u64(std::uint64_t o, const std::string& f) const { return le(o, 8, f); }
  std::string text(std::uint64_t offset, std::uint64_t length, const std::string& field) const {
    need(offset, length, field);
    return bytes_.substr(offset, length);
  }

 private:
  const std::string& bytes_;
  const std::string& where_;
};

// The end-of-central-directory record is the last 22 bytes plus a comment of
// up to 65535 bytes, so it is searched backwards over that span only.
std::uint64_t find_end_record(const Reader& r, const std::string& where) {
  const std::string field = "zip end-of-central-directory record";
  if (r.size() < 22) throw core::InputError(where, field, "a zip archive (.npz) of at least 22 bytes (truncated?)");
  const std::uint64_t lowest = r.size() > 22 + 65535 ? r.size() - 22 - 65535 : 0;
  for (std::uint64_t at = r.size() - 22 + 1; at-- > lowest;)
    if (r.u32(at, field) == kEndOfCentralDirectory && at + 22 + r.u16(at + 20, field) == r.size()) return at;
  throw core::InputError(where, field, "a zip archive (.npz) ending in its central directory's end record (truncated?)");
}

}  // namespace

ZipArchive::ZipArchive(std::string bytes, std::string where) : bytes_(std::move(bytes)), where_(std::move(where)) {
  const Reader r(bytes_, where_);
  const std::uint64_t end = find_end_record(r, where_);
  const std::string end_field = "zip end-of-central-directory record";
  if (r.u16(end + 4, end_field) != 0 || r.u16(end + 6, end_field) != 0)
    throw core::InputError(where_, end_field, "a single-disk zip archive");
  std::uint64_t count = r.u16(end + 10, end_field);
  std::uint64_t directory_size = r.u32(end + 12, end_field);
  std::uint64_t directory = r.u32(end + 16, end_field);
  if (count == 0xFFFF || directory_size == k32 || directory == k32) {
    // Zip64: a locator just before the end record points at the zip64 end record.
    const std::string field = "zip64 end-of-central-directory locator";
    if (end < 20 || r.u32(end - 20, field) != kZip64Locator)
      throw core::InputError(where_, field, "a zip64 locator before the end record (its sizes say 'see zip64')");
    const std::uint64_t end64 = r.u64(end - 20 + 8, field);
    const std::string field64 = "zip64 end-of-central-directory record";
    if (r.u32(end64, field64) != kZip64End) throw core::InputError(where_, field64, "the zip64 end record's signature");
    count = r.u64(end64 + 32, field64);
    directory_size = r.u64(end64 + 40, field64);
    directory = r.u64(end64 + 48, field64);
  }
  r.need(directory, directory_size, "zip central directory");

  std::uint64_t at = directory;
  for (std::uint64_t k = 0; k < count; ++k) {
    const std::string field = "zip central directory entry " + std::to_string(k + 1);
    if (r.u32(at, field) != kCentralHeader) throw core::InputError(where_, field, "a central directory file header");
    Entry e;
    e.flags = r.u16(at + 8, field);
    e.method = r.u16(at + 10, field);
    e.crc = r.u32(at + 16, field);
    e.compressed = r.u32(at + 20, field);
    e.uncompressed = r.u32(at + 24, field);
    const std::uint16_t name_length = r.u16(at + 28, field);
    const std::uint16_t extra_length = r.u16(at + 30, field);
    const std::uint16_t comment_length = r.u16(at + 32, field);
    e.local_header = r.u32(at + 42, field);
    e.name = r.text(at + 46, name_length, field);
    // The zip64 extra field holds, in this order, only the values that are
    // 0xFFFFFFFF above.
    std::uint64_t x = at + 46 + name_length;
    const std::uint64_t x_end = x + extra_length;
    r.need(x, extra_length, field);
    while (x + 4 <= x_end) {
      const std::uint16_t id = r.u16(x, field), length = r.u16(x + 2, field);
      if (x + 4 + length > x_end) throw core::InputError(where_, field, "extra fields that fit inside the entry");
      if (id == kZip64ExtraId) {
        std::uint64_t v = x + 4;
        auto take = [&](std::uint64_t& value) {
          if (value != k32) return;
          if (v + 8 > x + 4 + length) throw core::InputError(where_, field + " zip64 extra field", "8 bytes per 0xFFFFFFFF value");
          value = r.u64(v, field);
          v += 8;
        };
        take(e.uncompressed);
        take(e.compressed);
        take(e.local_header);
      }
      x += 4 + length;
    }
    entries_.push_back(std::move(e));
    at = x_end + comment_length;
  }
}

std::vector<std::string> ZipArchive::names() const {
  std::vector<std::string> out;
  for (const auto& e : entries_) out.push_back(e.name);
  return out;
}

bool ZipArchive::contains(const std::string& name) const {
  return std::any_of(entries_.begin(), entries_.end(), [&](const Entry& e) { return e.name == name; });
}

const ZipArchive::Entry& ZipArchive::entry(const std::string& name) const {
  for (const auto& e : entries_)
    if (e.name == name) return e;
  std::string listed;
  for (const auto& e : entries_) listed += (listed.empty() ? "" : ", ") + e.name;
  throw core::InputError(where_, "entry '" + name + "'", "an entry of the archive (it holds: " +
                                                       (listed.empty() ? std::string("nothing") : listed) + ")");
}

std::string ZipArchive::extract(const std::string& name) const {
  const Entry& e = entry(name);
  const Reader r(bytes_, where_);
  const std::string field = "entry '" + name + "'";
  if (e.flags & 0x1) throw core::InputError(where_, field, "an unencrypted entry");
  if (r.u32(e.local_header, field + " local header") != kLocalHeader)
    throw core::InputError(where_, field + " local header", "a local file header where the central directory points");
  // The local header's own name and extra lengths place the data (NumPy's
  // local extra field differs from its central one).
  const std::uint64_t data =
      e.local_header + 30 + r.u16(e.local_header + 26, field) + std::uint64_t{r.u16(e.local_header + 28, field)};
  r.need(data, e.compressed, field + " data");

  std::string out;
  if (e.method == 0) {
    if (e.compressed != e.uncompressed)
      throw core::InputError(where_, field, "a stored entry whose compressed and uncompressed sizes agree");
    out = bytes_.substr(data, e.compressed);
  } else if (e.method == 8) {
    if (e.compressed > kMaxEntryBytes || e.uncompressed > kMaxEntryBytes ||
        e.uncompressed > kMaxDeflateRatio * e.compressed + 1024)
      throw core::InputError(where_, field, "an uncompressed size deflate can reach from " + std::to_string(e.compressed) +
                                          " bytes (at most 1 GiB), found " + std::to_string(e.uncompressed));
    out.assign(e.uncompressed, '\0');
    z_stream z{};
    // Negative window bits: raw deflate, no zlib header (zip entries have none).
    if (inflateInit2(&z, -MAX_WBITS) != Z_OK) throw core::InputError(where_, field, "zlib to start inflating");
    z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes_.data() + data));
    z.avail_in = static_cast<uInt>(e.compressed);
    z.next_out = reinterpret_cast<Bytef*>(out.data());
    z.avail_out = static_cast<uInt>(out.size());
    const int status = inflate(&z, Z_FINISH);
    const std::uint64_t produced = z.total_out;
    inflateEnd(&z);
    if (status != Z_STREAM_END || produced != e.uncompressed)
      throw core::InputError(where_, field, "deflate data that inflates to the " + std::to_string(e.uncompressed) +
                                          " bytes its header declares (corrupt or truncated)");
  } else {
    throw core::InputError(where_, field, "stored (0) or deflate (8) compression, found method " + std::to_string(e.method));
  }
  const auto crc = crc32_z(crc32_z(0L, Z_NULL, 0), reinterpret_cast<const Bytef*>(out.data()), out.size());
  if (crc != e.crc) throw core::InputError(where_, field, "data matching its CRC-32 (corrupt)");
  return out;
}

}  // namespace safepath::io
