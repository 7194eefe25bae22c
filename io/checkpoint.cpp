// HDF5 checkpoints (layout in checkpoint.hpp), written atomically through "<path>.tmp".
#include "io/checkpoint.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <set>

#include "io/atomic_file.hpp"
#include "io/cgns_file.hpp"
#include "io/h5_file.hpp"
#include "mesh/error.hpp"
#include "mesh/fault.hpp"

namespace flapwing::io {

using detail::H5File;
using detail::H5Handle;

namespace {

constexpr int kFormatVersion = 1;

void check_name(const std::string& what, const std::string& name, const std::string& path) {
  if (name.empty() || name == "." || name.find('/') != std::string::npos) {
    throw InputError(path + ": " + what + " name '" + name + "' cannot be an HDF5 name");
  }
}

void check_content(const Checkpoint& c, const StreamedZoneFields& streamed,
                   const std::string& path) {
  for (const auto& z : c.zone_names) check_name("zone", z, path);
  for (const auto& [name, per_zone] : c.zone_fields) {
    check_name("field", name, path);
    FLAPWING_ASSERT(per_zone.size() == c.zone_names.size());
  }
  for (const auto& name : streamed.names) {
    check_name("field", name, path);
    FLAPWING_ASSERT(streamed.get && !c.zone_fields.count(name));
  }
  for (const auto& g : c.global) check_name("dataset", g.first, path);
  for (const auto& g : c.integers) check_name("dataset", g.first, path);
  if (std::set<std::string>(c.zone_names.begin(), c.zone_names.end()).size() !=
      c.zone_names.size()) {
    throw InputError(path + ": zone names are not unique");
  }
}

void write_content(const H5File& f, const Checkpoint& c, const StreamedZoneFields& streamed) {
  std::set<std::string> fields(streamed.names.begin(), streamed.names.end());
  for (const auto& per_zone : c.zone_fields) fields.insert(per_zone.first);
  const int format = kFormatVersion;
  f.write_attribute("/", "format", H5T_NATIVE_INT, &format);
  f.write_attribute("/", "step", H5T_NATIVE_INT64, &c.step);
  f.write_attribute("/", "time", H5T_NATIVE_DOUBLE, &c.time);
  f.write_string_attribute("/", "settings", c.settings_toml);
  f.create_group("/zones");
  for (std::size_t z = 0; z < c.zone_names.size(); ++z) {
    const std::string group = "/zones/" + c.zone_names[z];
    f.create_group(group);
    const int index = int(z);
    f.write_attribute(group, "zone", H5T_NATIVE_INT, &index);
    for (const auto& name : fields) {
      const auto given = c.zone_fields.find(name);
      if (given != c.zone_fields.end()) {
        f.write_doubles(group + "/" + name, given->second[z]);
      } else {
        f.write_doubles(group + "/" + name, streamed.get(name, z));  // freed at once
      }
      if (fault_injected("zone", f.path + ":" + c.zone_names[z])) {  // a full disk mid-file
        errno = ENOSPC;
        f.fail(group + "/" + name, "cannot write (injected fault)");
      }
    }
  }
  f.create_group("/global");
  for (const auto& [name, v] : c.global) f.write_doubles("/global/" + name, v);
  f.create_group("/integers");
  for (const auto& [name, v] : c.integers) f.write_int64s("/integers/" + name, v);
}

void write_file(const std::string& tmp, const Checkpoint& c, const StreamedZoneFields& streamed) {
  H5File f{tmp,
           H5Handle(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose)};
  if (!f.file.valid()) {
    const std::string why = detail::create_error(tmp);
    throw InputError(tmp + ": cannot create checkpoint file" +
                     (why.empty() ? "" : " (" + why + ")"));
  }
  write_content(f, c, streamed);
  if (H5Fflush(f.file.get(), H5F_SCOPE_GLOBAL) < 0 || f.file.reset() < 0) {
    throw InputError(tmp + ": cannot write checkpoint file");
  }
}

}  // namespace

void write_checkpoint(const std::string& path, const Checkpoint& c,
                      const StreamedZoneFields& streamed) {
  detail::silence_hdf5_errors();
  check_content(c, streamed, path);
  std::error_code ec;
  if (std::filesystem::is_directory(path + ".tmp", ec))
    throw InputError(path + ".tmp: cannot create checkpoint file (it is a directory)");
  detail::replace_file(path, false, [&](const std::string& tmp) { write_file(tmp, c, streamed); });
}

namespace {

H5File open_checkpoint(const std::string& path) {
  detail::silence_hdf5_errors();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw InputError(path + ": checkpoint file does not exist");
  }
  if (H5Fis_hdf5(path.c_str()) <= 0) throw InputError(path + ": not an HDF5 file");
  H5File f{path, H5Handle(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose)};
  if (!f.file.valid()) throw InputError(path + ": cannot open HDF5 file (truncated?)");
  return f;
}

// Zone names in zone-index order, from the "zone" attributes of the /zones groups.
std::vector<std::string> read_zone_names(const H5File& f) {
  const std::vector<std::string> groups = f.children("/zones");
  std::vector<std::string> names(groups.size());
  for (const auto& g : groups) {
    int index = -1;
    f.read_attribute("/zones/" + g, "zone", H5T_NATIVE_INT, &index);
    if (index < 0 || index >= int(names.size()) || !names[index].empty()) {
      f.fail("/zones/" + g, "attribute zone = " + std::to_string(index) + " is not a valid index");
    }
    names[index] = g;
  }
  return names;
}

void read_zone_fields(const H5File& f, Checkpoint& c) {
  std::set<std::string> fields;
  for (const auto& z : c.zone_names) {
    for (const auto& name : f.children("/zones/" + z)) fields.insert(name);
  }
  for (const auto& name : fields) {
    auto& per_zone = c.zone_fields[name];
    for (const auto& z : c.zone_names)
      per_zone.push_back(f.read_doubles("/zones/" + z + "/" + name));
  }
}

}  // namespace

Checkpoint read_checkpoint(const std::string& path) {
  const H5File f = open_checkpoint(path);
  if (H5Aexists_by_name(f.file.get(), "/", "format", H5P_DEFAULT) <= 0)
    throw InputError(path +
                     ": not a flapwing checkpoint (an HDF5 file without the attribute "
                     "'format' at /; a CGNS file?)");
  int format = 0;
  f.read_attribute("/", "format", H5T_NATIVE_INT, &format);
  if (format != kFormatVersion) {
    f.fail("/ attribute format", "checkpoint format version " + std::to_string(format) +
                                     " is not supported (this flapwing reads version " +
                                     std::to_string(kFormatVersion) + ")");
  }
  Checkpoint c;
  f.read_attribute("/", "step", H5T_NATIVE_INT64, &c.step);
  f.read_attribute("/", "time", H5T_NATIVE_DOUBLE, &c.time);
  c.settings_toml = f.read_string_attribute("/", "settings");
  c.zone_names = read_zone_names(f);
  read_zone_fields(f, c);
  for (const auto& name : f.children("/global")) c.global[name] = f.read_doubles("/global/" + name);
  for (const auto& name : f.children("/integers")) {
    c.integers[name] = f.read_int64s("/integers/" + name);
  }
  return c;
}

namespace {

// Steps of the existing "<stem>_<digits>.h5" files in `dir`, with their paths.
std::vector<std::pair<long long, std::filesystem::path>> rotation_files(
    const std::filesystem::path& dir, const std::string& stem) {
  std::vector<std::pair<long long, std::filesystem::path>> files;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.size() <= stem.size() + 4 || name.compare(0, stem.size() + 1, stem + "_") != 0 ||
        name.compare(name.size() - 3, 3, ".h5") != 0) {
      continue;
    }
    const std::string digits = name.substr(stem.size() + 1, name.size() - stem.size() - 4);
    if (digits.size() < 8 || !std::all_of(digits.begin(), digits.end(), ::isdigit)) continue;
    files.emplace_back(std::stoll(digits), entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

std::string write_rotating_checkpoint(const std::string& prefix, const Checkpoint& c, int keep,
                                      const StreamedZoneFields& streamed) {
  if (keep < 1) throw InputError(prefix + ": checkpoints to keep must be at least 1");
  char digits[32];
  std::snprintf(digits, sizeof digits, "_%08lld.h5", static_cast<long long>(c.step));
  const std::string path = prefix + digits;
  write_checkpoint(path, c, streamed);
  const std::filesystem::path p(prefix);
  const std::filesystem::path dir = p.has_parent_path() ? p.parent_path() : ".";
  // The file just written always stays (after a restart it need not have the highest step);
  // of the others, the newest keep - 1 stay.
  auto files = rotation_files(dir, p.filename().string());
  std::erase_if(files, [&](const auto& f) { return f.first == c.step; });
  std::error_code ec;
  for (std::size_t i = 0; i + keep - 1 < files.size(); ++i) {
    std::filesystem::remove(files[i].second, ec);
  }
  return path;
}

}  // namespace flapwing::io
