// Dynamics with the consistent inertia of Le, Battini & Hjiaj (2014) (mass = "consistent"):
// cantilever frequencies, energy conservation of a large-amplitude flexible spinning beam with
// quadratic Newton, against the closed forms / invariants stated in each test.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "beam/hht.hpp"
#include "beam/modal.hpp"

using namespace flapwing::beam;

namespace {
Structure chain(const Section& s, double L, int n) {
  Structure st;
  for (int i = 0; i <= n; ++i) st.add_node(Vec3(L * i / n, 0.0, 0.0));
  for (int i = 0; i < n; ++i) st.add_element(i, i + 1, s, Vec3(0.0, 1.0, 0.0));
  st.set_mass_model(MassModel::consistent);
  return st;
}
}  // namespace

TEST_CASE("consistent mass: cantilever bending frequencies", "[beam][verification]") {
  // f_n = (beta_n L)^2 / (2 pi L^2) sqrt(EI / rho A), beta_n L = 1.87510, 4.69409, 7.85476
  // (Euler-Bernoulli cantilever); the paper's plate, 20 elements; tolerance 0.5 %.
  Section s = thin_rectangle(0.1, 0.001);
  s.E = 210e9;
  s.set_poisson(0.3);
  s.rho = 7800.0;
  const double L = 0.3;
  Structure st = chain(s, L, 20);
  st.fix_all(0);
  const Modes m = natural_modes(st, st.initial_state(), 12);
  const double c = std::sqrt(s.E * s.Iy / (s.rho * s.A)) / (2.0 * M_PI * L * L);
  for (double bl : {1.87510407, 4.69409113, 7.85475744}) {
    const double ref = bl * bl * c;
    double got = m.frequency_hz[0];
    for (double f : m.frequency_hz)
      if (std::abs(f - ref) < std::abs(got - ref)) got = f;
    INFO("beta L = " << bl << ": " << got << " Hz vs " << ref << " Hz");
    CHECK(std::abs(got - ref) / ref < 5e-3);
  }
}

TEST_CASE("consistent mass: energy of a large-amplitude flexible spinning beam",
          "[beam][verification]") {
  // No supports, no loads, alpha = 0: T + Phi is a constant of the motion (the inertia force
  // is the Lagrangian one of T). A flexible 1 m bar (10 x 10 mm, E = 2 GPa, rho = 1200, first
  // free-free bending mode ~13 Hz) of 4 elements spins at 3 Hz about z and bends with a large
  // amplitude (local rotations > 0.1 rad, where the deformation dependence of the consistent
  // mass matters); 400 steps of 2.5e-4 s. Tolerance 1e-3 relative
  // on the total energy. Newton (the exact iteration matrix with M, C, Kq of the consistent
  // inertia): corrections d_{k+1} <= C d_k^2 with C = 50 once d_k < 1e-3 and d_{k+1} above
  // round-off (1e-11), as in test_dynamics.cpp (observed max C 42, most pairs < 10), over
  // >= 100 pairs with d_k < 2e-4; a Newton converging linearly with a contraction of 1e-2
  // gives C = 1e-2 / d_k > 50 there and fails.
  Section s = thin_rectangle(0.01, 0.01);
  s.E = 2e9;
  s.set_poisson(0.3);
  s.rho = 1200.0;
  const Structure st = chain(s, 1.0, 4);
  BeamState b = st.initial_state();
  const Vec3 omega(0.5, 0.0, 2.0 * M_PI * 3.0), centre(0.5, 0.0, 0.0);
  for (int i = 0; i < st.nodes(); ++i) {
    const double xi = st.initial_position(i).x() - 0.5;
    b.v.segment<3>(kNodeDofs * i) =
        omega.cross(b.x[i] - centre) + Vec3(0.0, 0.0, 40.0 * xi * xi - 3.0);
    b.v.segment<3>(kNodeDofs * i + 3) = omega;
  }
  HhtOptions opt;
  opt.alpha = 0.0;
  opt.tolerance = 1e-11;
  HhtAlpha hht(st, opt);
  hht.initialize(b);
  const double E0 = hht.kinetic_energy() + hht.strain_energy();
  double worst = 0.0, max_local = 0.0;
  double worst_C = 0.0;
  int pairs = 0, small = 0;
  for (int k = 0; k < 400; ++k) {
    const StepReport r = hht.step(2.5e-4);
    worst = std::max(worst, std::abs(hht.kinetic_energy() + hht.strain_energy() - E0) / E0);
    for (int e = 0; e < st.elements(); ++e) {
      const Vec9 q = st.element(e).local_displacements(st.element_config(hht.current(), e));
      max_local = std::max(max_local, q.segment<6>(1).cwiseAbs().maxCoeff());
    }
    const auto& d = r.corrections;
    for (size_t i = 0; i + 1 < d.size(); ++i)
      if (d[i] < 1e-3 && d[i + 1] > 1e-11) {
        worst_C = std::max(worst_C, d[i + 1] / (d[i] * d[i]));
        ++pairs;
        if (d[i] < 2e-4) ++small;
      }
  }
  INFO("max relative energy error " << worst << " of E0 = " << E0 << " J; max local rotation "
                                    << max_local << " rad; Newton: max C " << worst_C << " over "
                                    << pairs << " pairs (" << small << " with d_k < 2e-4)");
  CHECK(worst < 1e-3);
  CHECK(max_local > 0.1);  // large local deformation
  CHECK(worst_C <= 50.0);
  CHECK(pairs >= 200);
  CHECK(small >= 100);
  WARN("consistent spinning beam: energy error " << worst << ", max local rotation " << max_local
                                                 << " rad, Newton max C " << worst_C << " ("
                                                 << pairs << " pairs)");
}
