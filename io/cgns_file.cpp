#include "io/cgns_file.hpp"

#include <cgns_io.h>
#include <cgnslib.h>
#include <hdf5.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "io/atomic_file.hpp"
#include "mesh/error.hpp"

namespace flapwing::io::detail {

void silence_hdf5_errors() {
  static const bool once = [] {
    // A reader of a solution file (ParaView showing a running case) must not make our next
    // write fail: without locking, HDF5 lets us open the file although it is open elsewhere.
    // HDF5_USE_FILE_LOCKING=TRUE in the environment keeps locking on.
    setenv("HDF5_USE_FILE_LOCKING", "FALSE", 0);
    // HDF5 1.10 crashes in its exit handler when a file ever failed to write (disk full,
    // quota): keep it from installing that handler. This only works before the library
    // initialises, so it comes first; all our files are closed explicitly anyway.
    return H5dont_atexit() >= 0;
  }();
  (void)once;
  H5Eset_auto(H5E_DEFAULT, nullptr, nullptr);
}

namespace {

std::string library_message() {
  const char* m = cg_get_error();
  return m && *m ? std::string(m) : std::string("no details from the CGNS library");
}

void require_cgns_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path + ": file does not exist");
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw InputError(path + ": not a regular file");
  }
  int type = CG_FILE_NONE;
  if (cg_is_cgns(path.c_str(), &type) != CG_OK || type == CG_FILE_NONE) {
    throw InputError(path + ": not a readable CGNS file (truncated, or not CGNS at all)");
  }
}

}  // namespace

CgnsFile::CgnsFile(std::string path, int mode, std::string shown)
    : path_(std::move(path)), shown_(shown.empty() ? path_ : std::move(shown)) {
  silence_hdf5_errors();
  if (mode != CG_MODE_WRITE) require_cgns_file(path_);
  if (mode == CG_MODE_WRITE) cg_set_file_type(CG_FILE_HDF5);
  if (cg_open(path_.c_str(), mode, &fn_) != CG_OK) {
    fn_ = -1;
    // The operating system's reason (permission denied, no such directory, name too long)
    // says more than the library's "File-open error".
    const std::string why = mode == CG_MODE_READ ? std::string() : create_error(path_);
    const char* action =
        mode == CG_MODE_WRITE ? "cannot create CGNS file" : "cannot open CGNS file";
    throw InputError(shown_ + ": " + action + " (" + (why.empty() ? library_message() : why) + ")");
  }
}

CgnsFile::~CgnsFile() {
  if (fn_ >= 0) cg_close(fn_);
}

void CgnsFile::close() {
  const int fn = fn_;
  fn_ = -1;
  if (cg_close(fn) != CG_OK) {
    throw InputError(shown_ + ": cannot write CGNS file (" + library_message() + ")");
  }
}

void CgnsFile::flush() const {
  int cgio = 0;
  if (cg_get_cgio(fn_, &cgio) != CG_OK || cgio_flush_to_disk(cgio) != CG_OK) {
    throw InputError(shown_ + ": cannot write CGNS file (" + library_message() + ")");
  }
}

void CgnsFile::check(int ier, const std::string& node, const std::string& what) const {
  if (ier != CG_OK) fail(node, what + " (" + library_message() + ")");
}

void CgnsFile::fail(const std::string& node, const std::string& what) const {
  throw InputError(shown_ + ": " + node + ": " + what);
}

std::string cgns_name(const char* buffer) {
  return std::string(buffer, strnlen(buffer, 32));
}

std::string valid_node_name(const std::string& name) {
  std::string s = name.empty() ? std::string("unnamed") : name;
  for (char& c : s) {
    if (c == '/') c = '_';
  }
  if (s.size() > 32) s.resize(32);
  return s;
}

}  // namespace flapwing::io::detail
