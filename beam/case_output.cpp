// flapwing-beam outputs: legacy VTK and VTK XML PolyData of the deformed beam, ParaView
// collections (.pvd) of series (case.hpp).
#include <fstream>

#include "beam/case.hpp"
#include "beam/rotation.hpp"
#include "mesh/error.hpp"

namespace flapwing::beam {

void write_vtk(const std::string& path, const Structure& st, const BeamState& s,
               const std::string& title, const std::vector<VtkPointArray>& extra) {
  std::ofstream o(path);
  if (!o) throw RunError("cannot write " + path);
  o.precision(10);
  const int n = st.nodes();
  o << "# vtk DataFile Version 3.0\n" << title << "\nASCII\nDATASET POLYDATA\n";
  o << "POINTS " << n << " double\n";
  for (const Vec3& x : s.x) o << x.x() << ' ' << x.y() << ' ' << x.z() << '\n';
  o << "LINES " << st.elements() << ' ' << 3 * st.elements() << '\n';
  for (int e = 0; e < st.elements(); ++e)
    o << "2 " << st.connectivity(e)[0] << ' ' << st.connectivity(e)[1] << '\n';
  o << "POINT_DATA " << n << "\nVECTORS displacement double\n";
  for (int i = 0; i < n; ++i) {
    const Vec3 u = s.x[i] - st.initial_position(i);
    o << u.x() << ' ' << u.y() << ' ' << u.z() << '\n';
  }
  o << "VECTORS rotation_vector double\n";
  for (int i = 0; i < n; ++i) {
    const Vec3 r = log_so3(s.R[i]);
    o << r.x() << ' ' << r.y() << ' ' << r.z() << '\n';
  }
  o << "SCALARS warping double 1\nLOOKUP_TABLE default\n";
  for (int i = 0; i < n; ++i) o << s.alpha[i] << '\n';
  for (const VtkPointArray& a : extra) {
    FLAPWING_ASSERT((a.components == 1 || a.components == 3) &&
                    a.values.size() == std::size_t(a.components) * n);
    if (a.components == 1)
      o << "SCALARS " << a.name << " double 1\nLOOKUP_TABLE default\n";
    else
      o << "VECTORS " << a.name << " double\n";
    for (int i = 0; i < n; ++i) {
      for (int c = 0; c < a.components; ++c)
        o << (c ? " " : "") << a.values[std::size_t(a.components) * i + c];
      o << '\n';
    }
  }
  if (!o) throw RunError("cannot write " + path);
}

void write_vtp(const std::string& path, const Structure& st, const BeamState& s) {
  std::ofstream o(path);
  if (!o) throw RunError("cannot write " + path);
  o.precision(10);
  const int n = st.nodes(), ne = st.elements();
  o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" "
       "byte_order=\"LittleEndian\">\n<PolyData>\n<Piece NumberOfPoints=\""
    << n << "\" NumberOfLines=\"" << ne << "\">\n";
  o << "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const Vec3& x : s.x) o << x.x() << ' ' << x.y() << ' ' << x.z() << '\n';
  o << "</DataArray></Points>\n<Lines>\n<DataArray type=\"Int32\" Name=\"connectivity\" "
       "format=\"ascii\">\n";
  for (int e = 0; e < ne; ++e) o << st.connectivity(e)[0] << ' ' << st.connectivity(e)[1] << '\n';
  o << "</DataArray>\n<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">\n";
  for (int e = 0; e < ne; ++e) o << 2 * (e + 1) << '\n';
  o << "</DataArray>\n</Lines>\n<PointData Vectors=\"displacement\">\n";
  o << "<DataArray type=\"Float64\" Name=\"displacement\" NumberOfComponents=\"3\" "
       "format=\"ascii\">\n";
  for (int i = 0; i < n; ++i) {
    const Vec3 u = s.x[i] - st.initial_position(i);
    o << u.x() << ' ' << u.y() << ' ' << u.z() << '\n';
  }
  o << "</DataArray>\n<DataArray type=\"Float64\" Name=\"rotation_vector\" "
       "NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (int i = 0; i < n; ++i) {
    const Vec3 r = log_so3(s.R[i]);
    o << r.x() << ' ' << r.y() << ' ' << r.z() << '\n';
  }
  o << "</DataArray>\n<DataArray type=\"Float64\" Name=\"warping\" format=\"ascii\">\n";
  for (int i = 0; i < n; ++i) o << s.alpha[i] << '\n';
  o << "</DataArray>\n</PointData>\n</Piece>\n</PolyData>\n</VTKFile>\n";
}

void write_pvd(const std::string& path, const std::vector<std::pair<double, std::string>>& files) {
  std::ofstream o(path);
  if (!o) throw RunError("cannot write " + path);
  o.precision(12);
  o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  for (const auto& [t, f] : files)
    o << "<DataSet timestep=\"" << t << "\" part=\"0\" file=\"" << f << "\"/>\n";
  o << "</Collection>\n</VTKFile>\n";
}

}  // namespace flapwing::beam
