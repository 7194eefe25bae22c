#include "io/series_file.hpp"

#include <cgnslib.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "io/atomic_file.hpp"
#include "mesh/error.hpp"
#include "mesh/fault.hpp"

namespace flapwing::io::detail {

namespace {

void remove_regular(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_regular_file(path, ec)) std::filesystem::remove(path, ec);
}

[[noreturn]] void fail(const std::string& what) {
  throw InputError(what + " (" + std::strerror(errno) + ")");
}

}  // namespace

SeriesFile::SeriesFile(std::string path, const std::function<void(const CgnsFile&)>& create)
    : path_(std::move(path)) {
  replace_file(path_, false, [&](const std::string& tmp) {
    CgnsFile f(tmp, CG_MODE_WRITE, path_);
    create(f);
    f.close();
  });
  file_ = std::make_unique<CgnsFile>(path_, CG_MODE_MODIFY);
}

SeriesFile::SeriesFile(std::string path) : path_(std::move(path)) {
  file_ = std::make_unique<CgnsFile>(path_, CG_MODE_MODIFY);
}

SeriesFile::~SeriesFile() = default;

void SeriesFile::update(const std::function<void(const CgnsFile&)>& change) {
  const std::string live = path_ + ".tmp", copy = path_ + ".copy.tmp";
  remove_regular(live);  // names left by a run that was killed
  remove_regular(copy);
  if (!file_) file_ = std::make_unique<CgnsFile>(path_, CG_MODE_MODIFY);
  if (::link(path_.c_str(), live.c_str()) != 0) {
    if (errno == ENOSPC || errno == EDQUOT || errno == EROFS) fail(path_ + ": cannot link " + live);
    file_.reset();  // no hard links here: copy, change the copy, rename
    replace_file(path_, true, [&](const std::string& tmp) {
      CgnsFile f(tmp, CG_MODE_MODIFY, path_);
      change(f);
      f.close();
    });
    return;
  }
  try {
    copy_file(path_, copy);
  } catch (const InputError&) {
    remove_regular(copy);
    ::unlink(live.c_str());
    throw;
  }
  sync_path(copy);
  if (std::rename(copy.c_str(), path_.c_str()) != 0) {
    const int err = errno;
    remove_regular(copy);
    ::unlink(live.c_str());
    errno = err;
    fail(path_ + ": cannot rename " + copy + " to it");
  }
  // <path> is now the copy; the open file is named <path>.tmp.
  try {
    errno = 0;
    change(*file_);
    file_->flush();
    if (fault_injected("write", path_)) {
      errno = ENOSPC;
      throw InputError(path_ + ": cannot write " + live + " (injected fault)");
    }
  } catch (const InputError& e) {
    const int err = errno;
    file_.reset();  // the live file may be half written: it goes, <path> stays as it was
    ::unlink(live.c_str());
    throw InputError(with_os_reason(e.what(), err));
  }
  sync_path(live);
  if (std::rename(live.c_str(), path_.c_str()) != 0) {
    const int err = errno;
    file_.reset();
    ::unlink(live.c_str());
    errno = err;
    fail(path_ + ": cannot rename " + live + " to it");
  }
  const std::string dir = std::filesystem::path(path_).parent_path().string();
  sync_path(dir.empty() ? "." : dir);
}

}  // namespace flapwing::io::detail
