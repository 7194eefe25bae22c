#include "coupling/wing_grid.hpp"

#include <cmath>

#include "mesh/profile.hpp"
#include "mesh/zone_data.hpp"

namespace flapwing::coupling {

mesh::RigidMotion rigid_motion(const io::Settings& s) {
  mesh::RigidMotion m;
  m.plunge_amplitude = s.real("motion.plunge_amplitude");
  m.frequency = s.real("motion.frequency");
  m.pitch_amplitude = s.real("motion.pitch_amplitude") * M_PI / 180.0;
  m.pitch_phase = s.real("motion.pitch_phase") * M_PI / 180.0;
  m.pivot = s.vec3("motion.pivot");
  m.axis = s.vec3("motion.axis");
  const auto& a = m.axis;
  if (!(a[0] * a[0] + a[1] * a[1] + a[2] * a[2] > 0.0))
    throw InputError("settings: 'motion.axis' = [0, 0, 0] is not a direction");
  if ((m.plunge_amplitude != 0.0 || m.pitch_amplitude != 0.0) && m.frequency <= 0.0)
    throw InputError("settings: 'motion.frequency' = " + std::to_string(m.frequency) +
                     " but the plunge or pitch amplitude is not zero: give the frequency in Hz");
  return m;
}

mesh::DeformOptions deform_options(const io::Settings& s) {
  mesh::DeformOptions o;
  o.support_radius = s.real("deform.support_radius");
  o.tolerance = s.real("deform.tolerance");
  o.max_centres = int(s.integer("deform.max_centres"));
  o.interior = s.text("deform.interior") == "tfi" ? mesh::DeformOptions::Interior::Tfi
                                                  : mesh::DeformOptions::Interior::Rbf;
  return o;
}

WingGrid::WingGrid(const CaseSetup& setup, const mesh::RigidMotion& motion,
                   const std::optional<mesh::DeformOptions>& elastic)
    : part_(setup.part), motion_(motion), inv_length_(1.0 / setup.settings.real("flow.length")) {
  // The pieces' body-frame coordinates in SI, cut exactly from the zones of the file.
  reference_ = setup.part.pieces;
  for (auto& b : reference_.blocks) b.xyz.clear();
  for (int p : setup.part.local) {
    mesh::Block& b = reference_.blocks[p];
    b.xyz = mesh::extract_piece_nodes(setup.file.grid.blocks[b.zone].xyz,
                                      setup.file.grid.blocks[b.zone], b);
  }
  body_ = placed_ = reference_;
  if (elastic) {
    mesh::DeformOptions o = *elastic;
    mesh::SymmetryPlane plane;
    if (o.symmetry && mesh::symmetry_plane_of(setup.file.grid, plane))
      o.plane = plane;
    else
      o.symmetry = false;
    wall_points_ = mesh::unique_wall_nodes(setup.file.grid);
    if (wall_points_.empty())
      throw InputError(setup.file.path +
                       ": the flexible wing needs wall patches; the grid has none");
    deformer_ = std::make_unique<mesh::GridDeformer>(reference_, wall_points_, o);
  }
}

std::vector<std::vector<double>> WingGrid::place(double t, const std::vector<mesh::Vec3>* d) {
  const mesh::MultiBlock* body = &reference_;
  if (d) {
    FLAPWING_ASSERT(deformer_ != nullptr);
    const mesh::ProfileScope scope(mesh::Phase::Deformation);
    deformer_->deform(*d, body_, "at t = " + std::to_string(t) + " s");
    body = &body_;
  }
  const mesh::ProfileScope scope(mesh::Phase::GridMotion);
  mesh::move_grid(*body, motion_, t, placed_);
  std::vector<std::vector<double>> x;
  for (int p : part_.local) {
    x.push_back(placed_.blocks[p].xyz);
    for (double& v : x.back()) v *= inv_length_;
  }
  return x;
}

std::vector<int> WingGrid::rbf_centres() const {
  return deformer_ ? deformer_->interpolant().centres() : std::vector<int>{};
}

void WingGrid::set_rbf_centres(const std::vector<int>& centres) {
  if (deformer_) deformer_->interpolant().set_centres(centres);
}

}  // namespace flapwing::coupling
