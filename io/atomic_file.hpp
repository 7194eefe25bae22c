#pragma once
// Private: files replaced in one step. A new version is written to "<path>.tmp", flushed to
// disk and renamed over <path>; a crash or a failed write (full disk) at any moment leaves the
// previous version complete, and what failed is named with the operating system's reason.
#include <functional>
#include <string>

namespace flapwing::io::detail {

// fsync(2) of a file or directory (a rename must not overtake the data); errors ignored.
void sync_path(const std::string& path);

// Copies the file `from` to `to` (replaced if it exists); InputError "<from>: cannot copy it to
// <to> (<reason>)" with the operating system's reason (std::filesystem::copy_file reports a
// full disk as an I/O error). A failed copy leaves `to` behind: the caller removes it.
void copy_file(const std::string& from, const std::string& to);

// Writes <path> through <path>.tmp: `write(tmp)` creates the temporary file (copy_existing:
// it starts as a copy of <path>), then it replaces <path>. On failure the temporary file goes
// and the error is re-thrown as InputError "<what> (<reason>)", the reason being the
// operating system's when it reported one (no space left, quota, read-only, I/O error).
void replace_file(const std::string& path, bool copy_existing,
                  const std::function<void(const std::string& tmp)>& write);

// `what` with " (<strerror(err)>)" added when err tells why a write failed (no space, quota,
// read-only, I/O error, too large, permission) and `what` does not say it already.
std::string with_os_reason(const std::string& what, int err);

// The operating system's reason for a failed open(2)/creat(2) of `path` for writing, found by
// trying it ("" when the file can be created: the failure lies elsewhere).
std::string create_error(const std::string& path);

}  // namespace flapwing::io::detail
