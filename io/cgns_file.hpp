#pragma once
// Private helpers of the io module: an owning handle of an open CGNS file whose checks throw
// InputErrors naming the file and the CGNS node at fault.
#include <string>

namespace flapwing::io::detail {

// Keeps the HDF5 library from printing error stacks for files it cannot read (we report the
// failure ourselves) and, on the first call, from installing its exit handler (which crashes
// after a failed write) and from locking files (unless HDF5_USE_FILE_LOCKING is set), so that
// a viewer reading a solution file does not stop the run. Call it before any other HDF5 or
// CGNS call.
void silence_hdf5_errors();

class CgnsFile {
 public:
  // mode: CG_MODE_READ, CG_MODE_WRITE or CG_MODE_MODIFY. For reading and modifying, the file
  // must exist and be a CGNS file; otherwise InputError naming the file. `shown` (default:
  // path) names the file in messages, e.g. the series file while its temporary copy is open.
  CgnsFile(std::string path, int mode, std::string shown = "");
  ~CgnsFile();
  CgnsFile(const CgnsFile&) = delete;
  CgnsFile& operator=(const CgnsFile&) = delete;

  int fn() const { return fn_; }
  const std::string& path() const { return shown_; }  // as named in messages
  // Closes the file (writing it out); throws if the library reports a failure.
  void close();
  // Writes everything to disk, leaving the file open (complete on disk for other readers).
  void flush() const;

  // Throws InputError "<file>: <node>: <what> (<CGNS message>)" unless ier == CG_OK.
  void check(int ier, const std::string& node, const std::string& what) const;
  [[noreturn]] void fail(const std::string& node, const std::string& what) const;

 private:
  std::string path_;
  std::string shown_;
  int fn_ = -1;
};

// Copies a CGNS name (at most 32 characters) from a fixed buffer.
std::string cgns_name(const char* buffer);
// Shortens `name` to a valid CGNS node name (at most 32 characters, no '/').
std::string valid_node_name(const std::string& name);

}  // namespace flapwing::io::detail
