// Benchmark: one HHT-alpha step of the 39-element wing beam (the
// paper's 0.3 x 0.1 x 0.001 m steel plate, 40 nodes x 7 DOF = 280 DOF) under root plunge,
// with the Newton iterations it takes (2 with the rigid root-frame predictor). Target: under
// 1 ms per step on one core. Prints CPU time (robust on a shared machine) and wall time, for
// the default (corotated) inertia, the same with Rayleigh damping, and the consistent inertia of
// Le, Battini & Hjiaj (2014).
#include <chrono>
#include <cstdio>
#include <ctime>

#include "beam/hht.hpp"

using namespace flapwing::beam;

namespace {
// Steps of the plunging 39-element plate with the given inertia; prints the figures.
void run(MassModel mass, const char* name, int steps, double rayleigh = 0.0) {
  Section s = thin_rectangle(0.1, 0.001);
  s.E = 210e9;
  s.set_poisson(0.3);
  s.rho = 7800.0;
  const int n = 39;
  Structure st;
  for (int i = 0; i <= n; ++i) st.add_node(Vec3(0.3 * i / n, 0.0, 0.0));
  for (int i = 0; i < n; ++i) st.add_element(i, i + 1, s, Vec3(0.0, 1.0, 0.0));
  st.set_mass_model(mass);
  HhtOptions opt;
  opt.alpha = -0.05;
  opt.rayleigh_mass = rayleigh;  // C = a_M M + b_K K, zeta ~ 1 % in the first mode
  opt.rayleigh_stiffness = 1e-4 * rayleigh;
  HhtAlpha hht(st, opt);
  RootMotion m;
  m.z0 = 0.0175;
  m.frequency = 1.78;
  hht.set_root_motion(m, {0});
  hht.initialize(rigid_frame_state(st, m, 0.0));
  Eigen::VectorXd f = Eigen::VectorXd::Zero(st.dofs());
  const double dt = 1e-3;
  for (int k = 0; k < 50; ++k) hht.step(dt);  // warm-up
  int iterations = 0;
  // CPU time of this process as well as wall time: the figure is robust on a shared machine.
  auto cpu_now = [] {
    timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return ts.tv_sec * 1e6 + ts.tv_nsec * 1e-3;
  };
  const double c0 = cpu_now();
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < steps; ++k) {
    f[kNodeDofs * n + 2] = 1e-3 * std::sin(20.0 * hht.time());  // loads supplied each step
    hht.set_loads(f);
    iterations += hht.step(dt).iterations;
  }
  const double wall =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  const double us = cpu_now() - c0;
  std::printf("flapwing-bench-beam (mass = %s): %d elements, %d DOF, %d HHT steps\n", name, n,
              st.dofs(), steps);
  std::printf("  %.2f Newton corrections per step (each: assembly + band LU)\n",
              double(iterations) / steps);
  std::printf("  %.3f ms CPU per HHT step, %.3f ms CPU per Newton iteration (wall %.3f ms/step)\n",
              us / steps / 1000.0, us / iterations / 1000.0, wall / steps / 1000.0);
  std::printf("  a step with 3 Newton corrections would take ~%.3f ms CPU\n",
              3.0 * us / iterations / 1000.0);
}
}  // namespace

int main() {
  run(MassModel::corotated, "corotated (default)", 500);
  run(MassModel::corotated, "corotated, Rayleigh damping", 500, 1.0);
  run(MassModel::consistent, "consistent, Le et al. 2014", 20);
  return 0;
}
