#include "safepath/app/output_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "safepath/core/error.hpp"

namespace safepath::app {

OutputLock::OutputLock(const std::string& dir, const std::string& program, Mode mode)
    : path_((std::filesystem::path(dir.empty() ? "." : dir) / ("." + program + ".lock")).string()), mode_(mode) {
  std::error_code ec;
  std::filesystem::create_directories(dir.empty() ? "." : dir, ec);
  if (ec) throw core::InputError(dir, "output folder", "a folder that can be created (" + ec.message() + ")");
  // An exclusive holder removes the file when it is done (below). A run that
  // opened it just before could then lock the removed file while a third run
  // locks a new one: so a lock counts only if the path is still the file
  // locked, else it is taken again on the new file.
  for (;;) {
    fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0)
      throw core::InputError(dir, "output folder", std::string("a folder where ") + path_ + " can be made (" + std::strerror(errno) + ")");
    if (::flock(fd_, (mode == Mode::Exclusive ? LOCK_EX : LOCK_SH) | LOCK_NB) != 0) {
      const int err = errno;
      ::close(fd_);
      fd_ = -1;
      if (err == EWOULDBLOCK)
        throw core::InputError(dir, "output folder",
                         "no other " + program + " run writing into it (one holds " + path_ +
                             " now: wait for it to end or choose another --out)");
      throw core::InputError(dir, "output folder", std::string("a folder that can be locked (") + std::strerror(err) + ")");
    }
    struct stat held {}, named {};
    if (::fstat(fd_, &held) == 0 && ::stat(path_.c_str(), &named) == 0 && held.st_ino == named.st_ino &&
        held.st_dev == named.st_dev)
      return;
    ::close(fd_);
  }
}

OutputLock::~OutputLock() {
  if (fd_ < 0) return;
  // Only an exclusive holder knows that no one else holds the file.
  if (mode_ == Mode::Exclusive) ::unlink(path_.c_str());
  ::close(fd_);
}

}  // namespace safepath::app
