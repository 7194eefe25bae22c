#include "coupling/prefix_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <fstream>
#include <sstream>

#include "mesh/error.hpp"

namespace flapwing::coupling {

namespace {

std::string holder(const std::string& path) {
  std::ifstream in(path);
  std::string text;
  std::getline(in, text);
  return text.empty() ? std::string("a run that has not written its name yet") : text;
}

// True if fd is still the file at `path` (not unlinked by the run that held it before).
bool same_file(int fd, const std::string& path) {
  struct stat a {
  }, b{};
  return ::fstat(fd, &a) == 0 && ::stat(path.c_str(), &b) == 0 && a.st_dev == b.st_dev &&
         a.st_ino == b.st_ino;
}

}  // namespace

PrefixLock::PrefixLock(const std::string& prefix) : path_(prefix + ".lock") {
  for (int attempt = 0; attempt < 10; ++attempt) {
    fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0)
      throw InputError(path_ + ": cannot create the lock file of output prefix '" + prefix + "' (" +
                       std::strerror(errno) + ")");
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      ::close(fd_);
      fd_ = -1;
      if (err == EWOULDBLOCK)
        throw InputError("output prefix '" + prefix + "' is in use by another run (" +
                         holder(path_) + "; lock file " + path_ +
                         "): wait for it to end or choose another output.prefix");
      throw InputError(path_ + ": cannot lock (" + std::strerror(err) + ")");
    }
    if (same_file(fd_, path_)) break;
    ::close(fd_);  // the previous holder removed the file after we opened it: again
    fd_ = -1;
  }
  if (fd_ < 0) throw InputError(path_ + ": cannot lock (the file keeps being replaced)");
  char host[256] = {0};
  ::gethostname(host, sizeof host - 1);
  std::ostringstream who;
  const std::time_t now = std::time(nullptr);
  char when[64] = {0};
  std::strftime(when, sizeof when, "%Y-%m-%d %H:%M:%S UTC", std::gmtime(&now));
  who << "flapwing pid " << ::getpid() << " on " << host << ", started " << when << "\n";
  const std::string text = who.str();
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, text.data(), text.size(), 0) < 0) {
    // The lock holds without its text; the holder is then described as unnamed.
  }
}

PrefixLock::~PrefixLock() {
  if (fd_ < 0) return;
  ::unlink(path_.c_str());  // while still locked: a waiting opener sees another file
  ::close(fd_);
}

}  // namespace flapwing::coupling
