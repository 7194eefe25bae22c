// mesh::Profile: phases are exclusive, so a phase entered inside another pauses it and the
// phases never add up to more than the wall-clock time (an inclusive count would add the inner
// phase twice: 150 ms more than the elapsed time here).
#include <catch2/catch.hpp>
#include <chrono>
#include <thread>

#include "mesh/profile.hpp"

using namespace flapwing;
using namespace std::chrono_literals;

TEST_CASE("profile phases are exclusive and add up to at most the elapsed time", "[profile]") {
  mesh::Profile& p = mesh::Profile::instance();
  p.reset();
  const auto t0 = std::chrono::steady_clock::now();
  {
    const mesh::ProfileScope outer(mesh::Phase::Residual);
    std::this_thread::sleep_for(20ms);
    {
      const mesh::ProfileScope inner(mesh::Phase::Halo);
      std::this_thread::sleep_for(150ms);
    }
    std::this_thread::sleep_for(20ms);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto s = p.seconds();
  CHECK(s[int(mesh::Phase::Halo)] >= 0.150);
  CHECK(s[int(mesh::Phase::Residual)] >= 0.040);
  CHECK(p.total() <= wall + 1e-6);
  CHECK(p.total() == Approx(s[int(mesh::Phase::Halo)] + s[int(mesh::Phase::Residual)]));
  // Time outside every phase is not charged to any.
  std::this_thread::sleep_for(30ms);
  CHECK(mesh::Profile::instance().total() == Approx(p.total()));
  p.reset();
  CHECK(p.total() == 0.0);
  CHECK(std::string(mesh::phase_name(mesh::Phase::Implicit)) == "implicit (AF-ADI)");
}
