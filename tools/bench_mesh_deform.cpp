// Benchmark: paper-level wing grid generation, and one RBF deformation of it on one
// core including the greedy centre selection, then a second deformation that reuses the
// centres (the per-stage cost in a coupled run).
//   bench_mesh_deform [level=paper] [tip deflection / c = 0.5] [tip twist deg = 5]
//                     [tolerance = 1e-3] [support radius m = 0.5] [interior: rbf | tfi]
#include <chrono>
#include <cstdio>
#include <exception>
#include <cstdlib>
#include <ctime>
#include <string>

#include "mesh/deform.hpp"
#include "mesh/quality.hpp"
#include "mesh/wing_grid.hpp"
#include "tests/mesh_wing/wing_shapes.hpp"

using namespace flapwing;

namespace {
double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

static int run(int argc, char** argv) {
  const std::string level = argc > 1 ? argv[1] : "paper";
  const double tip = argc > 2 ? std::atof(argv[2]) : 0.5;
  const double twist = argc > 3 ? std::atof(argv[3]) : 5.0;
  const auto spec = mesh::wing_grid_spec(mesh::wing_level_from_name(level));
  double t = now();
  const auto ref = mesh::make_wing_grid(spec);
  const double t_grid = now() - t;
  const auto q = mesh::grid_quality(ref);
  std::printf("grid %s: %ld cells, %zu blocks, generated in %.3f s\n", level.c_str(), q.cells,
              ref.blocks.size(), t_grid);

  mesh::DeformOptions opt;  // R = 0.5 m = 5 c, tolerance 1e-3 of max |d|
  if (argc > 4) opt.tolerance = std::atof(argv[4]);
  if (argc > 5) opt.support_radius = std::atof(argv[5]);
  if (argc > 6 && std::string(argv[6]) == "tfi") opt.interior = mesh::DeformOptions::Interior::Tfi;
  t = now();
  mesh::GridDeformer def(ref, opt);
  const double t_setup = now() - t;
  test::WingBending shape;
  shape.tip_deflection = tip * spec.chord;
  shape.tip_twist = twist * M_PI / 180.0;
  auto out = ref;
  for (int pass = 0; pass < 2; ++pass) {
    if (pass == 1) shape.tip_deflection *= 0.9;  // next stage: a slightly different shape
    const auto d = shape.on(def.wall_points());
    t = now();
    const std::clock_t c0 = std::clock();
    const auto st = def.deform(d, out);
    const double t_def = now() - t, cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
    std::printf(
        "deformation %d (tip %.2f c, twist %.1f deg): %.3f s wall, %.3f s cpu (fit %.3f s, %d "
        "passes%s; "
        "evaluate %.3f s; volume check %.3f s), %d centres of %zu wall nodes, max wall error "
        "%.3e m = %.2e of max |d|, %ld nodes moved, min volume ratio %.3f\n",
        pass + 1, shape.tip_deflection / spec.chord, twist, t_def, cpu, st.seconds_fit,
        st.fit.passes, st.fit.reselected ? ", centres added" : ", centres kept",
        st.seconds_evaluate, t_def - st.seconds_fit - st.seconds_evaluate, st.fit.centres,
        def.wall_points().size(), st.fit.max_error, st.fit.max_error / st.fit.max_displacement,
        st.nodes_moved, mesh::min_volume_ratio(out, ref));
  }
  std::printf("set-up (wall nodes, roles) %.3f s\n", t_setup);
  return 0;
}

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {  // bad level name or option: say which, no abort
    std::fprintf(stderr, "%s: error: %s\n", argv[0], e.what());
    return 1;
  }
}
