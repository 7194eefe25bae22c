#include "coupling/state.hpp"

#include <cmath>

namespace flapwing::coupling {

std::array<double, kNumPrimitive> free_stream(const io::Settings& s) {
  const double mach = s.real("flow.mach"), gamma = s.real("flow.gamma");
  const double a = s.real("flow.angle_of_attack") * M_PI / 180.0;
  const double b = s.real("flow.sideslip") * M_PI / 180.0;
  return {1.0 / (gamma * mach * mach), std::cos(a) * std::cos(b), std::sin(b),
          std::sin(a) * std::cos(b), 1.0};
}

State initial_state(const CaseSetup& setup) {
  State st;
  const auto q = free_stream(setup.settings);
  for (int p : setup.part.local) {
    st.q.emplace_back(setup.part.pieces.blocks[p].cells, kNumPrimitive);
    auto& raw = st.q.back().raw();
    for (std::size_t c = 0; c < raw.size(); c += kNumPrimitive)
      for (int v = 0; v < kNumPrimitive; ++v) raw[c + v] = q[v];
  }
  return st;
}

}  // namespace flapwing::coupling
