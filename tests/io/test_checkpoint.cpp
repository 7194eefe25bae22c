// HDF5 checkpoints: exact round trip, atomic replacement, rotation and read errors.
#include <hdf5.h>
#include <sys/resource.h>

#include <csignal>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>

#include "io/checkpoint.hpp"
#include "io_support.hpp"
#include "mesh/error.hpp"

using namespace flapwing;
using Catch::Contains;
namespace fs = std::filesystem;

namespace {

io::Checkpoint sample_checkpoint(std::int64_t step) {
  io::Checkpoint c;
  c.step = step;
  c.time = 0.1 * double(step) + 1e-17;
  c.settings_toml = "[flow]\nmach = 0.3\n\n[run]\nname = \"wing ü\"\n";
  c.zone_names = {"wing", "far.p1", "far.p0"};
  for (const char* field : {"U", "U_prev"}) {
    auto& per_zone = c.zone_fields[field];
    for (int z = 0; z < 3; ++z) {
      std::vector<double> v;
      for (int q = 0; q < 50 * (z + 1); ++q) v.push_back(std::sin(0.37 * q + z) / 3.0 + step);
      per_zone.push_back(v);
    }
  }
  c.zone_fields["U"][1].push_back(std::numeric_limits<double>::denorm_min());
  c.zone_fields["U"][2].push_back(-0.0);
  c.global["beam_q"] = {1.0 / 3.0, -2.5e-300, 7.0};
  c.global["empty"] = {};
  c.integers["newton_iterations"] = {3, -4, std::numeric_limits<std::int64_t>::max()};
  return c;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

void check_equal(const io::Checkpoint& got, const io::Checkpoint& want) {
  CHECK(got.step == want.step);
  CHECK(got.time == want.time);
  CHECK(got.settings_toml == want.settings_toml);
  CHECK(got.zone_names == want.zone_names);
  REQUIRE(got.zone_fields.size() == want.zone_fields.size());
  for (const auto& [name, per_zone] : want.zone_fields) {
    REQUIRE(got.zone_fields.count(name));
    REQUIRE(got.zone_fields.at(name).size() == per_zone.size());
    for (std::size_t z = 0; z < per_zone.size(); ++z) {
      CHECK(same_bits(got.zone_fields.at(name)[z], per_zone[z]));
    }
  }
  REQUIRE(got.global.size() == want.global.size());
  for (const auto& [name, v] : want.global) CHECK(same_bits(got.global.at(name), v));
  CHECK(got.integers == want.integers);
}

// Edits a written checkpoint with raw HDF5 calls.
void edit(const std::string& path, const std::function<void(hid_t)>& change) {
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  REQUIRE(f >= 0);
  change(f);
  REQUIRE(H5Fclose(f) >= 0);
}

}  // namespace

TEST_CASE("checkpoints round trip bit for bit and leave no temporary file", "[io][hdf5]") {
  const std::string dir = test::scratch_dir("checkpoint");
  const std::string path = dir + "/run.h5";
  const io::Checkpoint c = sample_checkpoint(42);
  io::write_checkpoint(path, c);
  CHECK_FALSE(fs::exists(path + ".tmp"));
  check_equal(io::read_checkpoint(path), c);
  // Overwriting an existing checkpoint works the same way.
  const io::Checkpoint d = sample_checkpoint(43);
  io::write_checkpoint(path, d);
  check_equal(io::read_checkpoint(path), d);
  CHECK_FALSE(fs::exists(path + ".tmp"));
}

TEST_CASE("a settings attribute of fixed length is read too", "[io][hdf5]") {
  const std::string path = test::scratch_dir("checkpoint_fixed") + "/run.h5";
  io::write_checkpoint(path, sample_checkpoint(1));
  const std::string text = "mach = 0.5\n";
  edit(path, [&](hid_t f) {
    REQUIRE(H5Adelete(f, "settings") >= 0);
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, text.size());
    H5Tset_strpad(type, H5T_STR_NULLPAD);
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t a = H5Acreate2(f, "settings", type, space, H5P_DEFAULT, H5P_DEFAULT);
    REQUIRE(H5Awrite(a, type, text.data()) >= 0);
    H5Aclose(a);
    H5Sclose(space);
    H5Tclose(type);
  });
  CHECK(io::read_checkpoint(path).settings_toml == text);
}

TEST_CASE("a failed checkpoint write keeps the previous checkpoint", "[io][hdf5]") {
  const std::string dir = test::scratch_dir("checkpoint_atomic");
  const std::string path = dir + "/run.h5";
  const io::Checkpoint old = sample_checkpoint(7);
  io::write_checkpoint(path, old);
  fs::create_directory(path + ".tmp");  // the writer cannot create its temporary file
  CHECK_THROWS_WITH(io::write_checkpoint(path, sample_checkpoint(8)),
                    Contains(path + ".tmp") && Contains("cannot create"));
  check_equal(io::read_checkpoint(path), old);
  fs::remove(path + ".tmp");

  // A write that fails half-way (file size limit: the data no longer fit) leaves no trace.
  {
    io::Checkpoint big = sample_checkpoint(10);
    big.global["large"] = std::vector<double>(1 << 18, 0.5);  // 2 MiB
    struct rlimit old_limit;
    REQUIRE(getrlimit(RLIMIT_FSIZE, &old_limit) == 0);
    struct rlimit small = old_limit;
    small.rlim_cur = 256 * 1024;
    const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
    REQUIRE(setrlimit(RLIMIT_FSIZE, &small) == 0);
    CHECK_THROWS_WITH(io::write_checkpoint(path, big), Contains(path + ".tmp"));
    REQUIRE(setrlimit(RLIMIT_FSIZE, &old_limit) == 0);
    std::signal(SIGXFSZ, old_handler);
    check_equal(io::read_checkpoint(path), old);
    CHECK_FALSE(fs::exists(path + ".tmp"));
  }

  // The rename fails when the name is taken by a non-empty directory: no temporary remains.
  const std::string taken = dir + "/taken.h5";
  fs::create_directories(taken + "/inside");
  CHECK_THROWS_WITH(io::write_checkpoint(taken, old), Contains(taken) && Contains("cannot rename"));
  CHECK_FALSE(fs::exists(taken + ".tmp"));

  // A name HDF5 cannot store fails before anything is written.
  io::Checkpoint bad = sample_checkpoint(9);
  bad.zone_names[1] = "a/b";
  CHECK_THROWS_WITH(io::write_checkpoint(path, bad), Contains("a/b"));
  check_equal(io::read_checkpoint(path), old);
  CHECK_FALSE(fs::exists(path + ".tmp"));
}

TEST_CASE("rotating checkpoints keep the newest N files of the prefix", "[io][hdf5]") {
  const std::string dir = test::scratch_dir("checkpoint_rotation");
  const std::string prefix = dir + "/wing";
  test::write_text_file(dir + "/wing_notes.txt", "not a checkpoint");
  test::write_text_file(dir + "/other_00000001.h5", "another prefix");
  std::string last;
  for (int step : {5, 10, 15, 20, 100000000}) {
    last = io::write_rotating_checkpoint(prefix, sample_checkpoint(step), 3);
  }
  CHECK(last == prefix + "_100000000.h5");
  CHECK_FALSE(fs::exists(prefix + "_00000005.h5"));
  CHECK_FALSE(fs::exists(prefix + "_00000010.h5"));
  CHECK(fs::exists(prefix + "_00000015.h5"));
  CHECK(fs::exists(prefix + "_00000020.h5"));
  CHECK(fs::exists(prefix + "_100000000.h5"));
  CHECK(fs::exists(dir + "/wing_notes.txt"));
  CHECK(fs::exists(dir + "/other_00000001.h5"));
  CHECK(io::read_checkpoint(prefix + "_00000020.h5").step == 20);
  // After a restart from an older step, the file just written survives the rotation.
  io::write_rotating_checkpoint(prefix, sample_checkpoint(17), 2);
  CHECK(fs::exists(prefix + "_00000017.h5"));
  CHECK(fs::exists(prefix + "_100000000.h5"));
  CHECK_FALSE(fs::exists(prefix + "_00000020.h5"));
  CHECK_FALSE(fs::exists(prefix + "_00000015.h5"));
  CHECK_THROWS_WITH(io::write_rotating_checkpoint(prefix, sample_checkpoint(1), 0),
                    Contains("at least 1"));
}

TEST_CASE("checkpoint read errors name the file and the dataset", "[io][hdf5]") {
  const std::string dir = test::scratch_dir("checkpoint_errors");
  const std::string missing = dir + "/missing.h5";
  CHECK_THROWS_WITH(io::read_checkpoint(missing), Contains(missing) && Contains("does not exist"));
  const std::string text = dir + "/text.h5";
  test::write_text_file(text, "[flow]\nmach = 0.3\n");
  CHECK_THROWS_WITH(io::read_checkpoint(text), Contains(text) && Contains("not an HDF5 file"));

  const std::string path = dir + "/run.h5";
  io::write_checkpoint(path, sample_checkpoint(3));
  SECTION("missing dataset") {
    edit(path, [](hid_t f) { REQUIRE(H5Ldelete(f, "/zones/far.p1/U_prev", H5P_DEFAULT) >= 0); });
    CHECK_THROWS_WITH(io::read_checkpoint(path),
                      Contains(path) && Contains("/zones/far.p1/U_prev") && Contains("missing"));
  }
  SECTION("wrong format version") {
    edit(path, [](hid_t f) {
      const int v = 99;
      const hid_t a = H5Aopen(f, "format", H5P_DEFAULT);
      REQUIRE(H5Awrite(a, H5T_NATIVE_INT, &v) >= 0);
      H5Aclose(a);
    });
    CHECK_THROWS_WITH(io::read_checkpoint(path), Contains(path) && Contains("format version 99"));
  }
  SECTION("not a checkpoint") {
    edit(path, [](hid_t f) { REQUIRE(H5Adelete(f, "format") >= 0); });
    CHECK_THROWS_WITH(io::read_checkpoint(path),
                      Contains(path) && Contains("not a flapwing checkpoint"));
  }
  SECTION("a flipped bit in the data is caught by the checksum") {
    // The stored bytes of beam_q[0] = 1/3 (native little-endian doubles); one bit flipped.
    std::ifstream in(path, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    in.close();
    const double third = 1.0 / 3.0;
    const std::string pattern(reinterpret_cast<const char*>(&third), sizeof third);
    const auto at = bytes.find(pattern);
    REQUIRE(at != std::string::npos);
    bytes[at + 3] = char(bytes[at + 3] ^ 0x04);
    std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
    CHECK_THROWS_WITH(io::read_checkpoint(path), Contains(path) && Contains("/global/beam_q") &&
                                                     Contains("Fletcher32 checksum"));
  }
  SECTION("truncated") {
    fs::resize_file(path, fs::file_size(path) / 2);
    CHECK_THROWS_WITH(io::read_checkpoint(path), Contains(path));
  }
}
