// Output steps by phase (coupling/output_schedule.hpp) and the beam's file-series index
// (io/file_series.hpp).
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "coupling/output_schedule.hpp"
#include "io/file_series.hpp"

namespace flapwing::coupling {
namespace {

std::vector<long> steps(const std::vector<PhaseOutput>& o) {
  std::vector<long> s;
  for (const auto& p : o) s.push_back(p.step);
  return s;
}

TEST_CASE("phase outputs: every period and the last, exact and nearest steps", "[unit]") {
  const double f = 2.0, dt = 1.0 / (f * 40.0);  // 40 steps per period
  const std::vector<double> quarters{0.25, 0.5, 0.75, 1.0};
  // Three periods: every period, phases at steps 10, 20, ..., 120.
  const auto every = phase_outputs(quarters, false, f, dt, 0, 120);
  CHECK(steps(every) == std::vector<long>{10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 110, 120});
  for (const auto& o : every) CHECK(o.exact());
  // The last period only: t/T in (2, 3].
  CHECK(steps(phase_outputs(quarters, true, f, dt, 0, 120)) ==
        std::vector<long>{90, 100, 110, 120});
  // A run ending at t/T = 2.6: the last period is (1.6, 2.6]: 1.75, 2.0, 2.25, 2.5.
  CHECK(steps(phase_outputs(quarters, true, f, dt, 0, 104)) == std::vector<long>{70, 80, 90, 100});
  // A restarted run from step 50 keeps only later steps.
  CHECK(steps(phase_outputs({0.5}, false, f, dt, 50, 120)) == std::vector<long>{60, 100});
  // t/T 0.26 falls between steps 10 (0.25) and 11 (0.275): step 10, reported as not exact
  // with its own t/T.
  const auto near = phase_outputs({0.26, 0.5}, false, f, dt, 0, 40);
  REQUIRE(steps(near) == std::vector<long>{10, 20});
  CHECK(!near[0].exact());
  CHECK(near[0].t_over_T == Approx(0.25));
  CHECK(near[1].exact());
  CHECK(describe(near) == "t/T 0.2600: step 10 (nearest, t/T 0.2500), t/T 0.5000: step 20");
  // Phase 0 and 1 of neighbouring periods are the same step: written once.
  CHECK(steps(phase_outputs({0.0, 1.0}, false, f, dt, 0, 80)) == std::vector<long>{40, 80});
}

TEST_CASE("file-series index: ParaView JSON, replaced entries, continued series", "[unit]") {
  const auto dir = std::filesystem::temp_directory_path() / "flapwing_file_series_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "run.beam.vtk.series").string();
  {
    io::FileSeriesIndex idx(path, -std::numeric_limits<double>::infinity());
    idx.add(0.0, (dir / "run.beam_00000000.vtk").string());
    idx.add(0.5, (dir / "run.beam_00000004.vtk").string());
    idx.add(1.0, (dir / "run.beam_00000008.vtk").string());
  }
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  CHECK(text.str() ==
        "{\n  \"file-series-version\": \"1.0\",\n  \"files\": [\n"
        "    { \"name\": \"run.beam_00000000.vtk\", \"time\": 0 },\n"
        "    { \"name\": \"run.beam_00000004.vtk\", \"time\": 0.5 },\n"
        "    { \"name\": \"run.beam_00000008.vtk\", \"time\": 1 }\n  ]\n}\n");
  // A restart at t = 0.5 keeps the earlier entries, replaces the rest.
  io::FileSeriesIndex cont(path, 0.5);
  REQUIRE(cont.entries().size() == 1);
  cont.add(0.5, "run.beam_00000004.vtk");
  cont.add(0.75, "run.beam_00000006.vtk");
  REQUIRE(cont.entries().size() == 3);
  CHECK(cont.entries()[2].file == "run.beam_00000006.vtk");
  CHECK(io::FileSeriesIndex(path, 10.0).entries().size() == 3);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace flapwing::coupling
