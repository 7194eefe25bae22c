#include "mesh/deform_connect.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "mesh/error.hpp"

namespace flapwing::mesh {

namespace {

struct FaceRef {
  int block;
  Face face;
};

// Index directions of a face: normal d, tangential t0 < t1.
struct FaceAxes {
  int d, t0, t1;
};
FaceAxes axes_of(Face f) {
  const int d = face_dir(f);
  return {d, d == 0 ? 1 : 0, d == 2 ? 1 : 2};
}

// Node of face f at tangential position (a, c) (along t0, t1).
Ijk face_node(const Block& b, Face f, int a, int c) {
  const FaceAxes x = axes_of(f);
  Ijk n{0, 0, 0};
  n[x.d] = face_is_max(f) ? b.cells[x.d] : 0;
  n[x.t0] = a;
  n[x.t1] = c;
  return n;
}

bool uncovered(const Block& b, Face f) {
  for (const Patch& p : b.patches)
    if (p.face == f) return false;
  for (const Interface& i : b.interfaces)
    if (i.face == f) return false;
  return true;
}

bool close(const double* a, const double* b, double tol) {
  return std::abs(a[0] - b[0]) <= tol && std::abs(a[1] - b[1]) <= tol &&
         std::abs(a[2] - b[2]) <= tol;
}

// One of the 8 maps of the face lattice of A onto that of B: swap the axes, then flip.
struct Orientation {
  bool swap, flip0, flip1;
};

// Node of B's face matching A's face node (a, c) under o (B has n0 x n1 cells along its t0, t1).
void map_ac(const Orientation& o, int a, int c, int n0, int n1, int& ba, int& bc) {
  int u = o.swap ? c : a, v = o.swap ? a : c;
  ba = o.flip0 ? n0 - u : u;
  bc = o.flip1 ? n1 - v : v;
}

bool matches(const Block& A, Face fa, const Block& B, Face fb, const Orientation& o, double tol) {
  const FaceAxes xa = axes_of(fa), xb = axes_of(fb);
  const int na0 = A.cells[xa.t0], na1 = A.cells[xa.t1];
  const int nb0 = B.cells[xb.t0], nb1 = B.cells[xb.t1];
  if ((o.swap ? na1 : na0) != nb0 || (o.swap ? na0 : na1) != nb1) return false;
  // Corners first (cheap rejection), then every node.
  for (int pass = 0; pass < 2; ++pass)
    for (int c = 0; c <= na1; c += (pass == 0 ? na1 : 1))
      for (int a = 0; a <= na0; a += (pass == 0 ? na0 : 1)) {
        int ba, bc;
        map_ac(o, a, c, nb0, nb1, ba, bc);
        const Ijk p = face_node(A, fa, a, c), q = face_node(B, fb, ba, bc);
        if (!close(A.node(p[0], p[1], p[2]), B.node(q[0], q[1], q[2]), tol)) return false;
      }
  return true;
}

bool collapsed(const Block& b, Face f, double tol) {
  const FaceAxes x = axes_of(f);
  const int n0 = b.cells[x.t0], n1 = b.cells[x.t1];
  const Ijk c[4] = {face_node(b, f, 0, 0), face_node(b, f, n0, 0), face_node(b, f, n0, n1),
                    face_node(b, f, 0, n1)};
  for (int p = 0; p < 4; ++p)
    for (int q = p + 1; q < 4; ++q)
      if (close(b.node(c[p][0], c[p][1], c[p][2]), b.node(c[q][0], c[q][1], c[q][2]), tol))
        return true;
  return false;
}

// The interface on A's face fa whose donor is B's face fb under orientation o.
Interface make_interface(const Block& A, Face fa, const Block& B, Face fb, const Orientation& o) {
  const FaceAxes xa = axes_of(fa), xb = axes_of(fb);
  const int nb0 = B.cells[xb.t0], nb1 = B.cells[xb.t1];
  Interface itf;
  itf.name = std::string(face_name(fa)) + "_to_" + B.name + "_" + face_name(fb);
  itf.donor = B.id;
  itf.face = fa;
  itf.donor_face = fb;
  itf.range = {face_node(A, fa, 0, 0), face_node(A, fa, A.cells[xa.t0], A.cells[xa.t1])};
  int ba, bc;
  map_ac(o, 0, 0, nb0, nb1, ba, bc);
  itf.donor_range.lo = face_node(B, fb, ba, bc);
  map_ac(o, A.cells[xa.t0], A.cells[xa.t1], nb0, nb1, ba, bc);
  itf.donor_range.hi = face_node(B, fb, ba, bc);
  // Transform: A's t0 runs along +-B's (swap ? t1 : t0), A's t1 along the other; stepping out
  // of A across fa steps into B across fb.
  const int b_of_a0 = o.swap ? xb.t1 : xb.t0, b_of_a1 = o.swap ? xb.t0 : xb.t1;
  const bool flip_a0 = o.swap ? o.flip1 : o.flip0, flip_a1 = o.swap ? o.flip0 : o.flip1;
  itf.transform.t[xa.t0] = (flip_a0 ? -1 : 1) * (b_of_a0 + 1);
  itf.transform.t[xa.t1] = (flip_a1 ? -1 : 1) * (b_of_a1 + 1);
  const bool same_sense = face_is_max(fa) != face_is_max(fb);  // out of A = into B
  itf.transform.t[xa.d] = (same_sense ? 1 : -1) * (xb.d + 1);
  return itf;
}

}  // namespace

int connect_matching_faces(MultiBlock& mb, double tol) {
  std::vector<FaceRef> open;
  for (const Block& b : mb.blocks) {
    if (!b.has_coordinates())
      throw InputError("connect_matching_faces: block '" + b.name + "' has no coordinates");
    for (int f = 0; f < 6; ++f)
      if (uncovered(b, Face(f)) && !collapsed(b, Face(f), tol)) open.push_back({b.id, Face(f)});
  }
  std::vector<char> used(open.size(), 0);
  int added = 0;
  for (std::size_t p = 0; p < open.size(); ++p) {
    if (used[p]) continue;
    for (std::size_t q = p + 1; q < open.size() && !used[p]; ++q) {
      if (used[q]) continue;
      const Block &A = mb.blocks[open[p].block], &B = mb.blocks[open[q].block];
      for (int m = 0; m < 8; ++m) {
        const Orientation o{bool(m & 1), bool(m & 2), bool(m & 4)};
        if (!matches(A, open[p].face, B, open[q].face, o, tol)) continue;
        Interface ab = make_interface(A, open[p].face, B, open[q].face, o);
        Interface ba;
        ba.name =
            std::string(face_name(open[q].face)) + "_to_" + A.name + "_" + face_name(open[p].face);
        ba.donor = A.id;
        ba.face = open[q].face;
        ba.donor_face = open[p].face;
        ba.range = ab.donor_range;
        ba.donor_range = ab.range;
        ba.transform = ab.transform.inverse();
        normalize_interface(ba);
        mb.blocks[A.id].interfaces.push_back(ab);
        mb.blocks[B.id].interfaces.push_back(ba);
        used[p] = used[q] = 1;
        added += 2;
        break;
      }
    }
  }
  return added;
}

}  // namespace flapwing::mesh
