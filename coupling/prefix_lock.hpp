#pragma once
// One run per output prefix: "<prefix>.lock" holds an exclusive flock(2) for the lifetime of the
// run and says who holds it (pid, host, start time). The kernel drops the lock when the
// process ends in any way (kill -9 included), so a killed run never leaves it stuck; the file
// itself is removed by the run that held it.
#include <string>

namespace flapwing::coupling {

class PrefixLock {
 public:
  // InputError naming the prefix, the lock file and the run holding it, if another holds it.
  explicit PrefixLock(const std::string& prefix);
  ~PrefixLock();
  PrefixLock(const PrefixLock&) = delete;
  PrefixLock& operator=(const PrefixLock&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace flapwing::coupling
