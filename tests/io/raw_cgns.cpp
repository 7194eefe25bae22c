#include "raw_cgns.hpp"

#include <cgnslib.h>

#include <catch2/catch.hpp>
#include <vector>

namespace flapwing::test {

std::array<double, 3> raw_node(char zone, int i, int j, int k) {
  switch (zone) {
    case 'A':
      return {i / 4.0, j / 3.0, k / 2.0};
    case 'B':
      return {1.0 + j / 2.0, 1.0 - i / 3.0, k / 2.0};
    default:
      return {i / 4.0, j / 3.0, 1.0 + k / 2.0};
  }
}

int raw_open(const std::string& path, int cell_dim, int& B, bool adf) {
  int fn = 0;
  CG(cg_set_file_type(adf ? CG_FILE_ADF : CG_FILE_HDF5));
  CG(cg_open(path.c_str(), CG_MODE_WRITE, &fn));
  CG(cg_base_write(fn, "Base", cell_dim, 3, &B));
  return fn;
}

void raw_close(int fn) {
  CG(cg_close(fn));
}

namespace {

template <class Real>
void write_coordinates(int fn, int B, int Z, char zone, const std::array<int, 3>& n,
                       CGNS_ENUMT(DataType_t) type) {
  const char* names[3] = {"CoordinateX", "CoordinateY", "CoordinateZ"};
  for (int d = 0; d < 3; ++d) {
    std::vector<Real> v;
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i) v.push_back(Real(raw_node(zone, i, j, k)[d]));
    int C = 0;
    CG(cg_coord_write(fn, B, Z, type, names[d], v.data(), &C));
  }
}

int zone(int fn, int B, const char* name, const std::array<int, 3>& n) {
  cgsize_t size[9] = {n[0], n[1], n[2], n[0] - 1, n[1] - 1, n[2] - 1, 0, 0, 0};
  int Z = 0;
  CG(cg_zone_write(fn, B, name, size, CGNS_ENUMV(Structured), &Z));
  return Z;
}

int bc(int fn, int B, int Z, const char* name, CGNS_ENUMT(BCType_t) type,
       const std::array<int, 6>& range) {
  const cgsize_t pnts[6] = {range[0], range[1], range[2], range[3], range[4], range[5]};
  int BC = 0;
  CG(cg_boco_write(fn, B, Z, name, type, CGNS_ENUMV(PointRange), 2, pnts, &BC));
  return BC;
}

void one_to_one(int fn, int B, int Z, const char* name, const char* donor,
                const std::array<int, 6>& range, const std::array<int, 6>& donor_range,
                const std::array<int, 3>& transform) {
  cgsize_t r[6], d[6];
  for (int q = 0; q < 6; ++q) r[q] = range[q], d[q] = donor_range[q];
  int I = 0;
  CG(cg_1to1_write(fn, B, Z, name, donor, r, d, transform.data(), &I));
}

void families(int fn, int B) {
  const std::pair<const char*, CGNS_ENUMT(BCType_t)> fams[] = {
      {"Inflow", CGNS_ENUMV(BCInflowSubsonic)},
      {"Wing", CGNS_ENUMV(BCWallViscous)},
      {"Far", CGNS_ENUMV(BCFarfield)},
      {"Outflow", CGNS_ENUMV(BCOutflowSubsonic)}};
  for (const auto& [name, type] : fams) {
    int F = 0, FB = 0;
    CG(cg_family_write(fn, B, name, &F));
    CG(cg_fambc_write(fn, B, F, "FamBC", type, &FB));
  }
}

void reference(int fn, int B, const std::string& settings) {
  const double mach = 0.3, reynolds = 1e4, gamma = 1.4;
  const cgsize_t one = 1;
  CG(cg_goto(fn, B, "end"));
  CG(cg_descriptor_write("FlapwingSettings", settings.c_str()));
  CG(cg_state_write("free stream"));
  CG(cg_goto(fn, B, "ReferenceState_t", 1, "end"));
  CG(cg_array_write("Mach", CGNS_ENUMV(RealDouble), 1, &one, &mach));
  CG(cg_array_write("Reynolds", CGNS_ENUMV(RealDouble), 1, &one, &reynolds));
  CG(cg_goto(fn, B, "end"));
  CG(cg_equationset_write(3));
  CG(cg_goto(fn, B, "FlowEquationSet_t", 1, "end"));
  CG(cg_model_write("GasModel_t", CGNS_ENUMV(Ideal)));
  CG(cg_goto(fn, B, "FlowEquationSet_t", 1, "GasModel_t", 1, "end"));
  CG(cg_array_write("SpecificHeatRatio", CGNS_ENUMV(RealDouble), 1, &one, &gamma));
  CG(cg_goto(fn, B, "FlowEquationSet_t", 1, "end"));
  CG(cg_model_write("ThermalConductivityModel_t", CGNS_ENUMV(ConstantPrandtl)));
  CG(cg_goto(fn, B, "FlowEquationSet_t", 1, "ThermalConductivityModel_t", 1, "end"));
  const float prandtl = 0.72f;  // single precision: read_case converts
  CG(cg_array_write("Prandtl", CGNS_ENUMV(RealSingle), 1, &one, &prandtl));
}

void family_bc(int fn, int B, int Z, const char* name, const std::array<int, 6>& range,
               const char* family) {
  const int BC = bc(fn, B, Z, name, CGNS_ENUMV(FamilySpecified), range);
  CG(cg_goto(fn, B, "Zone_t", Z, "ZoneBC_t", 1, "BC_t", BC, "end"));
  CG(cg_famname_write(family));
}

}  // namespace

void raw_family_bc(int fn, int B, int Z, const char* name, const std::array<int, 6>& range,
                   const char* family) {
  family_bc(fn, B, Z, name, range, family);
}

int raw_box_zone(int fn, int B, const char* name, int ni, int nj, int nk) {
  const int Z = zone(fn, B, name, {ni, nj, nk});
  const char* names[3] = {"CoordinateX", "CoordinateY", "CoordinateZ"};
  for (int d = 0; d < 3; ++d) {
    std::vector<double> v;
    for (int k = 0; k < nk; ++k)
      for (int j = 0; j < nj; ++j)
        for (int i = 0; i < ni; ++i) v.push_back(d == 0 ? i : (d == 1 ? j : k));
    int C = 0;
    CG(cg_coord_write(fn, B, Z, CGNS_ENUMV(RealDouble), names[d], v.data(), &C));
  }
  return Z;
}

void write_raw_case(const std::string& path, const std::string& settings, bool adf) {
  int B = 0;
  const int fn = raw_open(path, 3, B, adf);
  families(fn, B);
  const int A = zone(fn, B, "A", {5, 4, 3});
  write_coordinates<double>(fn, B, A, 'A', {5, 4, 3}, CGNS_ENUMV(RealDouble));
  family_bc(fn, B, A, "inlet", {1, 1, 1, 1, 4, 3}, "Inflow");
  family_bc(fn, B, A, "wing", {1, 1, 1, 5, 1, 3}, "Wing");
  family_bc(fn, B, A, "top", {1, 4, 1, 5, 4, 3}, "Far");
  bc(fn, B, A, "symmetry", CGNS_ENUMV(BCSymmetryPlane), {1, 1, 1, 5, 4, 1});
  one_to_one(fn, B, A, "A_C", "C", {1, 1, 3, 5, 4, 3}, {1, 1, 1, 5, 4, 1}, {1, 2, 3});

  const int Bz = zone(fn, B, "B", {4, 3, 3});
  write_coordinates<float>(fn, B, Bz, 'B', {4, 3, 3}, CGNS_ENUMV(RealSingle));
  family_bc(fn, B, Bz, "far_y1", {1, 1, 1, 1, 3, 3}, "Far");
  family_bc(fn, B, Bz, "wing_y0", {4, 1, 1, 4, 3, 3}, "Wing");
  family_bc(fn, B, Bz, "outlet", {1, 3, 1, 4, 3, 3}, "Outflow");
  const int slip = bc(fn, B, Bz, "slip", CGNS_ENUMV(BCWallInviscid), {1, 1, 1, 3, 2, 1});
  CG(cg_boco_gridlocation_write(fn, B, Bz, slip, CGNS_ENUMV(FaceCenter)));
  family_bc(fn, B, Bz, "far_top", {1, 1, 3, 4, 3, 3}, "Far");
  one_to_one(fn, B, Bz, "B_A", "A", {1, 1, 1, 4, 1, 3}, {5, 4, 1, 5, 1, 3}, {-2, 1, 3});

  const int Cz = zone(fn, B, "C", {5, 4, 3});
  write_coordinates<double>(fn, B, Cz, 'C', {5, 4, 3}, CGNS_ENUMV(RealDouble));
  family_bc(fn, B, Cz, "inlet", {1, 1, 1, 1, 4, 3}, "Inflow");
  family_bc(fn, B, Cz, "far_x1", {5, 1, 1, 5, 4, 3}, "Far");
  family_bc(fn, B, Cz, "wing", {1, 1, 1, 5, 1, 3}, "Wing");
  family_bc(fn, B, Cz, "far_y1", {1, 4, 1, 5, 4, 3}, "Far");
  family_bc(fn, B, Cz, "far_top", {1, 1, 3, 5, 4, 3}, "Far");
  one_to_one(fn, B, Cz, "C_A", "A", {1, 1, 1, 5, 4, 1}, {1, 1, 3, 5, 4, 3}, {1, 2, 3});
  reference(fn, B, settings);
  raw_close(fn);
}

}  // namespace flapwing::test
