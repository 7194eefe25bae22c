#pragma once
// NACA four-digit symmetric sections (NACA 00xx), thickness in units of the chord.
// Abbott & von Doenhoff (1959), eq. 6.2, with the last coefficient changed from -0.1015 to
// -0.1036 so that the trailing edge closes exactly (y_t(1) = 0), the common closed-TE variant.
namespace flapwing::mesh {

// Half thickness y_t(x) of a NACA 00xx section, x in [0, 1] (chords), t = thickness ratio.
double naca00_half_thickness(double x, double t);

// Derivative dy_t/dx (infinite at the leading edge; x > 0 required).
double naca00_half_thickness_slope(double x, double t);

// Leading-edge radius of a NACA 00xx section: 1.1019 t^2 (Abbott & von Doenhoff, 6.2).
inline double naca00_le_radius(double t) {
  return 1.1019 * t * t;
}

}  // namespace flapwing::mesh
