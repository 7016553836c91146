#pragma once
// Outputs are written to a temporary name beside the target and renamed into
// place, so an interrupted run never leaves half a file under its final name.
#include <sstream>
#include <string>

namespace safepath::core {

// Writes `content` to `path` atomically (temp file + fsync + rename). Creates
// parent directories. Throws InputError if the folder cannot be written.
void write_file_atomically(const std::string& path, const std::string& content);

// Collects text in memory; commit() publishes it atomically. Nothing appears
// under `path` unless commit() is called.
class AtomicWriter {
 public:
  explicit AtomicWriter(std::string path) : path_(std::move(path)) {}
  std::ostream& stream() { return buffer_; }
  template <class T>
  AtomicWriter& operator<<(const T& value) {
    buffer_ << value;
    return *this;
  }
  void commit() { write_file_atomically(path_, buffer_.str()); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::ostringstream buffer_;
};

// Reads a whole file; throws InputError naming the file if it cannot be read.
std::string read_file(const std::string& path);

}  // namespace safepath::core
