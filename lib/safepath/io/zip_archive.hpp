#pragma once
// The entries of a zip archive held in memory: what a NumPy .npz is (np.savez
// stores its arrays, np.savez_compressed deflates them). Only what .npz files
// use is read: one disk, stored (method 0) or deflate (method 8) entries, the
// zip64 fields NumPy writes, no encryption. Every entry is checked against its
// CRC-32. Anything else is an core::InputError naming the archive and the part
// of it that is wrong.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace safepath::io {

class ZipArchive {
 public:
  // Parses the end-of-central-directory record and the central directory of
  // `bytes`; `where` names the archive in errors (its path).
  ZipArchive(std::string bytes, std::string where);

  // Entry names in central-directory order.
  std::vector<std::string> names() const;
  bool contains(const std::string& name) const;
  // The entry's uncompressed bytes (inflated if deflated, CRC-checked).
  std::string extract(const std::string& name) const;

 private:
  struct Entry {
    std::string name;
    std::uint16_t method = 0;
    std::uint16_t flags = 0;
    std::uint32_t crc = 0;
    std::uint64_t compressed = 0;
    std::uint64_t uncompressed = 0;
    std::uint64_t local_header = 0;
  };
  const Entry& entry(const std::string& name) const;
  std::string bytes_;
  std::string where_;
  std::vector<Entry> entries_;
};

}  // namespace safepath::io
