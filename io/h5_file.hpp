#pragma once
// Private: small owning wrappers of HDF5 identifiers and typed reads/writes whose failures are
// InputErrors naming the file and the object.
#include <hdf5.h>

#include <cstdint>
#include <string>
#include <vector>

namespace flapwing::io::detail {

class H5Handle {
 public:
  H5Handle() = default;
  H5Handle(hid_t id, herr_t (*closer)(hid_t)) : id_(id), closer_(closer) {}
  ~H5Handle() { reset(); }
  H5Handle(H5Handle&& o) noexcept : id_(o.id_), closer_(o.closer_) { o.id_ = -1; }
  H5Handle& operator=(H5Handle&& o) noexcept;
  H5Handle(const H5Handle&) = delete;
  H5Handle& operator=(const H5Handle&) = delete;
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  herr_t reset();  // closes; returns the status of the close

 private:
  hid_t id_ = -1;
  herr_t (*closer_)(hid_t) = nullptr;
};

// An open HDF5 file; `path` names it in error messages.
struct H5File {
  std::string path;
  H5Handle file;

  [[noreturn]] void fail(const std::string& object, const std::string& what) const;
  H5Handle create_group(const std::string& name) const;
  std::vector<std::string> children(const std::string& group) const;  // links, by name
  bool exists(const std::string& object) const;

  void write_doubles(const std::string& name, const std::vector<double>& v) const;
  void write_int64s(const std::string& name, const std::vector<std::int64_t>& v) const;
  std::vector<double> read_doubles(const std::string& name) const;
  std::vector<std::int64_t> read_int64s(const std::string& name) const;

  // Attributes of the object `owner` ("/" or a group path).
  void write_attribute(const std::string& owner, const std::string& name, hid_t type,
                       const void* value) const;
  void write_string_attribute(const std::string& owner, const std::string& name,
                              const std::string& value) const;
  // Reads a scalar attribute converted to `type`; InputError if missing.
  void read_attribute(const std::string& owner, const std::string& name, hid_t type,
                      void* value) const;
  std::string read_string_attribute(const std::string& owner, const std::string& name) const;
};

}  // namespace flapwing::io::detail
