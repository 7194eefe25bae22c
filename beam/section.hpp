#pragma once
// Cross-section and material of a beam. A, Iy, Iz (principal, about the
// centroid), J and Iw (about the shear centre) are section constants; the nodes lie on a
// reference line from which the centroid (yc, zc) and the shear centre (ys, zs) are offset, in
// the local section axes y, z.
#include <string>

namespace flapwing::beam {

struct Section {
  // Material.
  double E = 0.0;    // Young's modulus
  double G = 0.0;    // shear modulus
  double rho = 0.0;  // density (0 is allowed for static runs)
  // Geometry.
  double A = 0.0;             // area
  double Iy = 0.0;            // second moment about local y (bending in the local x-z plane)
  double Iz = 0.0;            // second moment about local z (bending in the local x-y plane)
  double J = 0.0;             // St Venant torsion constant
  double Iw = 0.0;            // warping constant (sectorial moment, m^6)
  double Ip = 0.0;            // polar moment about the shear centre; 0 means Iy + Iz + A d_cs^2
  double yc = 0.0, zc = 0.0;  // centroid offset from the reference line
  double ys = 0.0, zs = 0.0;  // shear-centre offset from the reference line
  double Irr = 0.0;  // integral of r^4 dA (Wagner large-twist term); 0 drops the phi'^4 term
  // Rotary inertias per unit length about the centroid; negative means rho (Iy + Iz, Iy, Iz).
  double rho_Ix = -1.0, rho_Iy = -1.0, rho_Iz = -1.0;

  double polar() const {
    return Ip > 0.0 ? Ip : Iy + Iz + A * ((ys - yc) * (ys - yc) + (zs - zc) * (zs - zc));
  }
  double mass_per_length() const { return rho * A; }
  double rotary_x() const { return rho_Ix >= 0.0 ? rho_Ix : rho * (Iy + Iz); }  // about centroid
  double rotary_y() const { return rho_Iy >= 0.0 ? rho_Iy : rho * Iy; }
  double rotary_z() const { return rho_Iz >= 0.0 ? rho_Iz : rho * Iz; }

  // Sets G = E / (2 (1 + nu)).
  void set_poisson(double nu);
  // Throws InputError naming the offending key (prefix + key) for non-physical values.
  void validate(const std::string& prefix = "section.") const;
};

// Solid thin rectangle b (along local y) x t (along local z), t <= b: the paper's plate.
// J after Timoshenko & Goodier (1970) sec. 109: J = b t^3 (1/3 - 0.21 (t/b)(1 - t^4/(12 b^4)));
// Iw = b^3 t^3 / 144 (Vlasov's rectangle warping constant).
Section thin_rectangle(double b, double t);
// Solid NACA 00xx profile of chord c (along local y, from the leading edge towards the
// trailing edge) and thickness ratio tau, about its centroid. Thin-profile approximations:
// J = (1/3) int t^3 ds; shear centre at int x t^3 / int t^3 (ys, ahead of the centroid);
// Iw = int (x - x_s)^2 t^3 / 12 dx (secondary warping of a thin solid profile).
Section naca00xx(double c, double tau);
// Doubly symmetric I-section, centre-line dimensions: web height h (along local z, between
// flange mid-lines), flange width b (along y), thicknesses tf, tw. Iw = tf b^3 h^2 / 24.
Section i_section(double h, double b, double tf, double tw);
// Thin-walled rectangular box, centre-line width b (flanges, thickness tf, along y) and height
// h (webs, thickness tw, along z). Bredt J = 2 b^2 h^2 tf tw / (b tw + h tf); Iw from the
// shear-flow-corrected sectorial coordinate (see section.cpp).
Section thin_walled_box(double b, double h, double tf, double tw);

}  // namespace flapwing::beam
