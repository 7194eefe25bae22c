#pragma once
// CGNS files written with raw cgnslib calls, independently of flapwing's writer, the way grid
// generators lay them out.
#include <array>
#include <string>

// Requires a cgnslib call to succeed, reporting the library's message if not.
#define CG(call)                   \
  do {                             \
    const int cg_status_ = (call); \
    INFO(cg_get_error());          \
    REQUIRE(cg_status_ == CG_OK);  \
  } while (0)

namespace flapwing::test {

// Three zones:
//  A: 5 x 4 x 3 nodes, x = i/4, y = j/3, z = k/2 (double coordinates).
//  B: 4 x 3 x 3 nodes beside A (x in [1, 2]) with rotated axes: x = 1 + j/2, y = 1 - i/3,
//     z = k/2 (float coordinates). B jmin meets A imax; that 1-to-1 interface is written on the
//     B side only, Transform [-2, 1, 3].
//  C: 5 x 4 x 3 nodes on top of A (z in [1, 2]): C kmin meets A kmax, written on both sides,
//     Transform [1, 2, 3].
// BCs through families Inflow (BCInflowSubsonic), Wing (BCWallViscous), Far (BCFarfield),
// Outflow (BCOutflowSubsonic); A kmin is BCSymmetryPlane directly, B kmin is BCWallInviscid
// directly with a FaceCenter range. ReferenceState (Mach 0.3, Reynolds 1e4), GasModel
// SpecificHeatRatio 1.4, ThermalConductivityModel Prandtl 0.72f and the settings descriptor
// `settings`.
// `adf`: the older ADF file format instead of HDF5.
void write_raw_case(const std::string& path, const std::string& settings, bool adf = false);
std::array<double, 3> raw_node(char zone, int i, int j, int k);  // exact coordinates

// Opens `path` for writing and writes a base of the given cell dimension; returns fn, sets B.
int raw_open(const std::string& path, int cell_dim, int& B, bool adf = false);
// Writes a structured 3D zone with coordinates x = i, y = j, z = k; returns its index.
int raw_box_zone(int fn, int B, const char* name, int ni, int nj, int nk);
// Adds a BC with a FamilyName on a whole face ("imin", ...; CGNS PointRange).
void raw_family_bc(int fn, int B, int Z, const char* name, const std::array<int, 6>& range,
                   const char* family);
void raw_close(int fn);

}  // namespace flapwing::test
