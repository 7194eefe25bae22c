#pragma once
// Private: a solution series file kept open for modification between writes, whose name always
// shows a complete version. Before a change the live file gets a second name (<path>.tmp, a
// hard link) and <path> becomes a copy of it (<path>.copy.tmp, renamed); the change goes into
// the live file, which is flushed and renamed back to <path>. A kill or a failed write (full
// disk) at any moment leaves <path> complete, with every earlier level. Cost per change: one
// copy of the file (no re-reading of its node tree, which grows with the levels). Without hard
// links (some file systems) each change copies, reopens and renames (replace_file).
#include <functional>
#include <memory>
#include <string>

#include "io/cgns_file.hpp"

namespace flapwing::io::detail {

class SeriesFile {
 public:
  // Creates <path> by `create` (on a new file, written through <path>.tmp) and opens it.
  SeriesFile(std::string path, const std::function<void(const CgnsFile&)>& create);
  // Opens the existing <path> (InputError naming it if it is not a readable CGNS file).
  explicit SeriesFile(std::string path);
  ~SeriesFile();
  // Applies `change` to the file; InputError with the operating system's reason on failure,
  // <path> then being the version before the change.
  void update(const std::function<void(const CgnsFile&)>& change);

 private:
  std::string path_;
  std::unique_ptr<CgnsFile> file_;  // the live file; null after a failed change
};

}  // namespace flapwing::io::detail
