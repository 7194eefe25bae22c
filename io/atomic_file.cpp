#include "io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <vector>

#include "mesh/error.hpp"
#include "mesh/fault.hpp"

namespace flapwing::io::detail {

void sync_path(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

namespace {

// errno values that say why a write failed in words a user can act on.
bool telling(int err) {
  return err == ENOSPC || err == EDQUOT || err == EROFS || err == EIO || err == EFBIG ||
         err == EACCES || err == EPERM;
}

}  // namespace

void copy_file(const std::string& from, const std::string& to) {
  const auto fail = [&](int err) {
    throw InputError(from + ": cannot copy it to " + to + " (" + std::strerror(err) + ")");
  };
  const int in = ::open(from.c_str(), O_RDONLY);
  if (in < 0) fail(errno);
  const int out = ::open(to.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (out < 0) {
    const int err = errno;
    ::close(in);
    fail(err);
  }
  std::vector<char> buffer(std::size_t(1) << 20);
  int err = 0;
  for (;;) {
    const ssize_t n = ::read(in, buffer.data(), buffer.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      err = n < 0 ? errno : 0;
      break;
    }
    for (ssize_t done = 0; done < n && err == 0;) {
      const ssize_t w = ::write(out, buffer.data() + done, std::size_t(n - done));
      if (w < 0 && errno == EINTR) continue;
      if (w <= 0)
        err = w < 0 ? errno : ENOSPC;
      else
        done += w;
    }
    if (err != 0) break;
  }
  ::close(in);
  if (::close(out) != 0 && err == 0) err = errno;
  if (err != 0) fail(err);
}

std::string with_os_reason(const std::string& what, int err) {
  if (!telling(err) || what.find(std::strerror(err)) != std::string::npos) return what;
  return what + " (" + std::strerror(err) + ")";
}

void replace_file(const std::string& path, bool copy_existing,
                  const std::function<void(const std::string& tmp)>& write) {
  const std::string tmp = path + ".tmp";
  std::error_code ec;
  // Ours only (a run that was killed left it); anything else blocking the name stays.
  auto remove_tmp = [&] {
    if (std::filesystem::is_regular_file(tmp, ec)) std::filesystem::remove(tmp, ec);
  };
  remove_tmp();
  try {
    if (copy_existing) {
      copy_file(path, tmp);
    }
    errno = 0;
    write(tmp);
    if (fault_injected("write", path)) {
      errno = ENOSPC;
      throw InputError(path + ": cannot write " + tmp + " (injected fault)");
    }
  } catch (const InputError& e) {
    const int err = errno;
    remove_tmp();
    throw InputError(with_os_reason(e.what(), err));
  } catch (...) {
    remove_tmp();
    throw;
  }
  sync_path(tmp);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    remove_tmp();
    throw InputError(path + ": cannot rename " + tmp + " to it (" + why + ")");
  }
  const std::string dir = std::filesystem::path(path).parent_path().string();
  sync_path(dir.empty() ? "." : dir);
}

std::string create_error(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return "it is a directory";
  const bool existed = std::filesystem::exists(path, ec);
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT, 0644);
  if (fd < 0) return std::strerror(errno);
  ::close(fd);
  if (!existed) ::unlink(path.c_str());
  return {};
}

}  // namespace flapwing::io::detail
