#include "io/h5_file.hpp"

#include <algorithm>
#include <utility>

#include "mesh/error.hpp"

namespace flapwing::io::detail {

H5Handle& H5Handle::operator=(H5Handle&& o) noexcept {
  if (this != &o) {
    reset();
    id_ = std::exchange(o.id_, -1);
    closer_ = o.closer_;
  }
  return *this;
}

herr_t H5Handle::reset() {
  herr_t status = 0;
  if (id_ >= 0 && closer_) status = closer_(id_);
  id_ = -1;
  return status;
}

void H5File::fail(const std::string& object, const std::string& what) const {
  throw InputError(path + ": " + object + ": " + what);
}

H5Handle H5File::create_group(const std::string& name) const {
  H5Handle g(H5Gcreate2(file.get(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
  if (!g.valid()) fail(name, "cannot create group");
  return g;
}

namespace {

herr_t collect_name(hid_t, const char* name, const H5L_info_t*, void* out) {
  static_cast<std::vector<std::string>*>(out)->push_back(name);
  return 0;
}

template <class T>
void write_vector(const H5File& f, const std::string& name, hid_t type, const std::vector<T>& v) {
  const hsize_t n = v.size();
  H5Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose);
  // Chunked with a Fletcher32 checksum per chunk, so that damaged data are detected on reading
  // (HDF5 verifies it by default). Chunks of at most 2^20 values (8 MB of doubles).
  H5Handle create(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  if (n > 0) {
    const hsize_t chunk = std::min<hsize_t>(n, hsize_t(1) << 20);
    if (H5Pset_chunk(create.get(), 1, &chunk) < 0 || H5Pset_fletcher32(create.get()) < 0)
      f.fail(name, "cannot set up the checksum of the dataset");
  }
  H5Handle set(H5Dcreate2(f.file.get(), name.c_str(), type, space.get(), H5P_DEFAULT, create.get(),
                          H5P_DEFAULT),
               H5Dclose);
  if (!space.valid() || !set.valid()) f.fail(name, "cannot create dataset");
  if (n > 0 && H5Dwrite(set.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0) {
    f.fail(name, "cannot write dataset");
  }
}

template <class T>
std::vector<T> read_vector(const H5File& f, const std::string& name, hid_t type) {
  if (!f.exists(name)) f.fail(name, "dataset missing");
  H5Handle set(H5Dopen2(f.file.get(), name.c_str(), H5P_DEFAULT), H5Dclose);
  if (!set.valid()) f.fail(name, "not a dataset");
  H5Handle space(H5Dget_space(set.get()), H5Sclose);
  if (!space.valid() || H5Sget_simple_extent_ndims(space.get()) != 1) {
    f.fail(name, "dataset is not one-dimensional");
  }
  hsize_t n = 0;
  H5Sget_simple_extent_dims(space.get(), &n, nullptr);
  std::vector<T> v(n);
  if (n > 0 && H5Dread(set.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0) {
    H5Handle create(H5Dget_create_plist(set.get()), H5Pclose);
    unsigned flags = 0;
    std::size_t nvalues = 0;
    char filter[32];
    const bool checked = create.valid() &&
                         H5Pget_filter_by_id2(create.get(), H5Z_FILTER_FLETCHER32, &flags, &nvalues,
                                              nullptr, sizeof filter, filter, nullptr) >= 0;
    f.fail(name, checked ? "cannot read dataset: its data do not match their Fletcher32 "
                           "checksum (the file is damaged)"
                         : "cannot read dataset (wrong type?)");
  }
  return v;
}

}  // namespace

std::vector<std::string> H5File::children(const std::string& group) const {
  std::vector<std::string> names;
  H5Handle g(H5Gopen2(file.get(), group.c_str(), H5P_DEFAULT), H5Gclose);
  if (!g.valid()) fail(group, "group missing");
  hsize_t idx = 0;
  if (H5Literate(g.get(), H5_INDEX_NAME, H5_ITER_INC, &idx, collect_name, &names) < 0) {
    fail(group, "cannot list group");
  }
  return names;
}

bool H5File::exists(const std::string& object) const {
  // Check every prefix: H5Lexists fails when an intermediate group is missing.
  for (std::size_t pos = object.find('/', 1);; pos = object.find('/', pos + 1)) {
    const std::string prefix = object.substr(0, pos);
    if (H5Lexists(file.get(), prefix.c_str(), H5P_DEFAULT) <= 0) return false;
    if (pos == std::string::npos) return true;
  }
}

void H5File::write_doubles(const std::string& name, const std::vector<double>& v) const {
  write_vector(*this, name, H5T_NATIVE_DOUBLE, v);
}
void H5File::write_int64s(const std::string& name, const std::vector<std::int64_t>& v) const {
  write_vector(*this, name, H5T_NATIVE_INT64, v);
}
std::vector<double> H5File::read_doubles(const std::string& name) const {
  return read_vector<double>(*this, name, H5T_NATIVE_DOUBLE);
}
std::vector<std::int64_t> H5File::read_int64s(const std::string& name) const {
  return read_vector<std::int64_t>(*this, name, H5T_NATIVE_INT64);
}

void H5File::write_attribute(const std::string& owner, const std::string& name, hid_t type,
                             const void* value) const {
  H5Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  H5Handle a(H5Acreate_by_name(file.get(), owner.c_str(), name.c_str(), type, space.get(),
                               H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
             H5Aclose);
  if (!a.valid() || H5Awrite(a.get(), type, value) < 0) {
    fail(owner, "cannot write attribute " + name);
  }
}

void H5File::write_string_attribute(const std::string& owner, const std::string& name,
                                    const std::string& value) const {
  H5Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), H5T_VARIABLE);
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  const char* text = value.c_str();
  write_attribute(owner, name, type.get(), &text);
}

namespace {

H5Handle open_attribute(const H5File& f, const std::string& owner, const std::string& name) {
  if (H5Aexists_by_name(f.file.get(), owner.c_str(), name.c_str(), H5P_DEFAULT) <= 0) {
    f.fail(owner, "attribute " + name + " missing");
  }
  H5Handle a(H5Aopen_by_name(f.file.get(), owner.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT),
             H5Aclose);
  if (!a.valid()) f.fail(owner, "cannot open attribute " + name);
  return a;
}

}  // namespace

void H5File::read_attribute(const std::string& owner, const std::string& name, hid_t type,
                            void* value) const {
  H5Handle a = open_attribute(*this, owner, name);
  if (H5Aread(a.get(), type, value) < 0) fail(owner, "cannot read attribute " + name);
}

std::string H5File::read_string_attribute(const std::string& owner, const std::string& name) const {
  H5Handle a = open_attribute(*this, owner, name);
  H5Handle stored(H5Aget_type(a.get()), H5Tclose);
  if (H5Tget_class(stored.get()) != H5T_STRING) fail(owner, "attribute " + name + " not a string");
  if (H5Tis_variable_str(stored.get()) > 0) {
    H5Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(type.get(), H5T_VARIABLE);
    H5Tset_cset(type.get(), H5Tget_cset(stored.get()));
    char* text = nullptr;
    if (H5Aread(a.get(), type.get(), &text) < 0) fail(owner, "cannot read attribute " + name);
    std::string value = text ? text : "";
    H5free_memory(text);
    return value;
  }
  const std::size_t size = H5Tget_size(stored.get());
  std::string value(size, '\0');
  H5Handle type(H5Tcopy(stored.get()), H5Tclose);  // same size and padding as stored
  if (H5Aread(a.get(), type.get(), value.data()) < 0) fail(owner, "cannot read attribute " + name);
  value.resize(value.find_last_not_of('\0') + 1);  // fixed-length strings may be null-padded
  return value;
}

}  // namespace flapwing::io::detail
