#pragma once
// The face Jacobians of solver/jacobian_kernels.hpp (face_jacobians: J_L = A(Q_L)/2 + P,
// J_R = A(Q_R)/2 - P with P = D/2 + N_v) for four faces at once in single precision, one face
// per lane of a v4f packet (solver/lanes.hpp), for the single-precision factorisation of the
// block operator (solver/af_adi.cpp, whose Thomas solve runs on four lines per packet,
// solver/block5_lanes.hpp): the templates of jacobian_kernels.hpp instantiated on v4f, with the
// packing of four faces' inputs. The inputs whose differences matter (the face mean state, the
// pressure jump, p - p_inf) are formed in double and rounded once. Agrees with the double
// face_jacobians to float round-off (tested in tests/solver/test_jacobian_kernels.cpp).
#include "solver/jacobian_kernels.hpp"
#include "solver/lanes.hpp"

namespace flapwing::solver::kernels {

inline constexpr int kFaceLanes = 4;

// The float constants of kernels::Constants and the Roe settings.
using LaneConstants = FaceConstants<float>;

// A cell state (CellState) per lane.
struct LaneCellState {
  v4f p, u[3], T, rho, rho_p, rho_T, H;
};

// The inputs of four faces (FaceInput) and the states of their two cells.
struct FaceLanes : FaceInput<v4f> {
  LaneCellState sl, sr;
};

// Four doubles as one packet of floats (built in registers: writing the lanes one by one to
// memory and loading the packet stalls store forwarding).
template <class F>
inline v4f pack4(F&& f) {
  return v4f{float(f(0)), float(f(1)), float(f(2)), float(f(3))};
}

// The inputs of four faces, lane l from the arguments of face_jacobians: ql[l], qr[l], the cell
// states sl[l], sr[l], S[l], vgn[l], vol[l] (and mu = k.mu(T_f)).
inline void set_faces(FaceLanes& in, const Constants& k, const double* const* ql,
                      const double* const* qr, const CellState* const* sl,
                      const CellState* const* sr, const double* const* S, const double* vgn,
                      const double* vol) {
  for (int v = 0; v < 5; ++v) in.qf[v] = pack4([&](int l) { return 0.5 * (ql[l][v] + qr[l][v]); });
  in.dp = pack4([&](int l) { return qr[l][kP] - ql[l][kP]; });
  in.dp_inf = pack4([&](int l) { return std::abs(0.5 * (ql[l][kP] + qr[l][kP]) - k.p_inf); });
  for (int a = 0; a < 3; ++a) in.S[a] = pack4([&](int l) { return S[l][a]; });
  in.vgn = pack4([&](int l) { return vgn[l]; });
  in.vol = pack4([&](int l) { return vol[l]; });
  in.mu = pack4([&](int l) { return k.mu(0.5 * (ql[l][kT] + qr[l][kT])); });
  for (int e = 0; e < 2; ++e) {
    const CellState* const* s = e == 0 ? sl : sr;
    LaneCellState& out = e == 0 ? in.sl : in.sr;
    out.p = pack4([&](int l) { return s[l]->p; });
    for (int a = 0; a < 3; ++a) out.u[a] = pack4([&](int l) { return s[l]->u[a]; });
    out.T = pack4([&](int l) { return s[l]->T; });
    out.rho = pack4([&](int l) { return s[l]->rho; });
    out.rho_p = pack4([&](int l) { return s[l]->rho_p; });
    out.rho_T = pack4([&](int l) { return s[l]->rho_T; });
    out.H = pack4([&](int l) { return s[l]->H; });
  }
}

// face_jacobians of four faces: J_L = A(Q_L)/2 + P, J_R = A(Q_R)/2 - P.
inline void face_jacobians(const LaneConstants& k, const FlowConfig& cfg, const FaceLanes& in,
                           bool viscous, v4f (&jl)[5][5], v4f (&jr)[5][5]) {
  face_jacobians(k, cfg, static_cast<const FaceInput<v4f>&>(in), in.sl, in.sr, viscous, jl, jr);
}

}  // namespace flapwing::solver::kernels
