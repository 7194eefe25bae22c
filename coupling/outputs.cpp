#include "coupling/outputs.hpp"

#include "coupling/flow_setup.hpp"
#include "coupling/periodic.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>

#include "coupling/wing_coupling.hpp"
#include "io/checkpoint.hpp"
#include "mesh/error.hpp"
#include "mesh/fault.hpp"
#include "mesh/zone_data.hpp"

namespace flapwing::coupling {

namespace {

const std::vector<std::string> kVolumeVariables = {"Density",   "VelocityX", "VelocityY",
                                                   "VelocityZ", "Pressure",  "Temperature"};
const std::vector<std::string> kSurfaceVariables = {"Pressure", "CoefPressure"};

using mesh::on_root;

// One field of every local block of the flow solver.
std::vector<const mesh::CellField*> pointers(const State& st,
                                             mesh::CellField solver::BlockFlow::*f) {
  std::vector<const mesh::CellField*> p;
  for (const auto& b : st.flow->blocks()) p.push_back(&(b.*f));
  return p;
}

// The SI node coordinates of zone z on the root (collective).
std::vector<double> zone_nodes_si(const CaseSetup& setup, const mesh::Comm& comm, int z) {
  auto xyz = mesh::gather_zone_nodes(setup.part, setup.file.grid, comm, z);
  const double length = setup.settings.real("flow.length");
  for (double& x : xyz) x *= length;
  return xyz;
}

// Streams n items gathered collectively (gather(i), the root's item; any other rank's is
// discarded) to a writer on the root that takes them in order through next(i) and holds one at
// a time: the root's memory stays at one item, not the grid. The other ranks take part in the
// same n gathers. A writer that fails stops asking; the root then does the remaining gathers,
// keeping nothing, so that every rank leaves together, and the error is agreed with its message
// (mesh::together). errno is kept across a gather: a failed write reports the system's reason.
template <class T>
void stream_to_root(const mesh::Comm& comm, std::size_t n,
                    const std::function<T(std::size_t)>& gather,
                    const std::function<void(const std::function<T(std::size_t)>&)>& write) {
  std::size_t done = 0;
  const std::function<T(std::size_t)> next = [&](std::size_t i) {
    FLAPWING_ASSERT(i == done && i < n);
    ++done;
    const int saved = errno;
    T item = gather(i);
    errno = saved;
    return item;
  };
  auto rest = [&] {
    while (done < n) next(done);
  };
  mesh::together(comm, [&] {
    if (!comm.is_root()) return rest();
    try {
      write(next);
    } catch (...) {
      rest();
      throw;
    }
    rest();  // a writer that asked for fewer
  });
}

// Tangential directions of a face, ascending: the patch's 2D index order (t0 fastest).
void tangential(mesh::Face f, int& t0, int& t1) {
  const int d = mesh::face_dir(f);
  t0 = d == 0 ? 1 : 0;
  t1 = d == 2 ? 1 : 2;
}

// A restart continues the same kind of run: a steady field has no time levels to go on from,
// and an unsteady run's step counter means nothing to a steady one.
void check_time_mode(const io::Checkpoint& c, const std::string& path, const io::Settings& s) {
  std::string then;
  try {
    then = io::Settings::parse(c.settings_toml, path + ": settings", {}).text("time.mode");
  } catch (const InputError&) {
    return;  // settings of another version: the field checks below still apply
  }
  const std::string now = s.text("time.mode");
  if (then != now)
    throw InputError(path + ": the checkpoint is of " + (then == "unsteady" ? "an " : "a ") + then +
                     " run (step " + std::to_string(c.step) + "), this run is " + now +
                     " ('time.mode'): a restart continues the same kind of run");
}

}  // namespace

Outputs::Outputs(const CaseSetup& setup, const mesh::Comm& comm, bool continue_series)
    : comm_(comm), continue_series_(continue_series) {
  const auto& s = setup.settings;
  base_ = (std::filesystem::path(s.text("output.directory")) / s.text("output.prefix"))
              .lexically_normal()
              .string();
  settings_toml_ = s.to_toml();
  fields_ = solver::OutputFieldSet::parse(s.texts("output.fields"));
  field_scales_.rate = s.real("flow.velocity") / s.real("flow.length");
  const auto axis = s.vec3("motion.axis");
  field_scales_.span = solver::Vec3(axis[0], axis[1], axis[2]);
  if (fields_.vorticity && field_scales_.span.norm() == 0.0)
    throw InputError(
        "settings: 'motion.axis' = [0, 0, 0] is not a direction (the span of "
        "VorticitySpan, output.fields)");
  if (field_scales_.span.norm() > 0.0) field_scales_.span.normalize();
  volume_variables_ = kVolumeVariables;
  for (const auto& n : solver::output_field_names(fields_)) volume_variables_.push_back(n);
  on_root(comm_, [&] {
    std::error_code ec;
    std::filesystem::create_directories(s.text("output.directory"), ec);
    if (ec)
      throw InputError("output.directory '" + s.text("output.directory") + "': cannot create it (" +
                       ec.message() + ")");
    lock_ = std::make_unique<PrefixLock>(base_);
    const auto start = continue_series && std::filesystem::exists(volume_path()) &&
                               std::filesystem::exists(surface_path())
                           ? io::SeriesStart::Continue
                           : io::SeriesStart::New;
    volume_ = std::make_unique<io::VolumeWriter>(volume_path(), setup.file.grid, volume_variables_,
                                                 settings_toml_, start);
    surface_ = std::make_unique<io::SurfaceWriter>(surface_path(), setup.file.grid,
                                                   kSurfaceVariables, settings_toml_, start);
  });
}

Outputs::~Outputs() = default;

void Outputs::index_beam(const std::string& file, double time) {
  on_root(comm_, [&] {  // collective: the file is named on the root only
    if (file.empty()) return;
    if (!beam_index_)  // a continued series keeps the entries before its first (restart) step
      beam_index_ = std::make_unique<io::FileSeriesIndex>(
          beam_index_path(), continue_series_ ? time : -std::numeric_limits<double>::infinity());
    beam_index_->add(time, file);
  });
}

std::string Outputs::write(const CaseSetup& setup, const State& st, bool volume, bool surface,
                           bool checkpoint) {
  if (volume) write_volume(setup, st);
  if (surface) write_surface(setup, st);
  return checkpoint ? write_checkpoint(setup, st) : std::string();
}

void Outputs::write_volume(const CaseSetup& setup, const State& st) {
  const auto& zones = setup.file.grid;
  const auto q = pointers(st, &solver::BlockFlow::q);
  const std::vector<mesh::CellField> derived = derived_fields(st);
  std::vector<const mesh::CellField*> dp;
  for (const auto& d : derived) dp.push_back(&d);
  const std::size_t nd = volume_variables_.size() - kVolumeVariables.size();
  const double gm2 =
      setup.settings.real("flow.gamma") * std::pow(setup.settings.real("flow.mach"), 2);
  // One zone at a time: its nodes, flow and derived fields gathered, converted, written, freed.
  auto zone = [&](std::size_t z) {
    io::ZoneSolution data;
    data.xyz = zone_nodes_si(setup, comm_, int(z));
    const auto qz = mesh::gather_zone_cells(setup.part, zones, q, comm_, int(z));
    const auto dz = nd > 0 ? mesh::gather_zone_cells(setup.part, zones, dp, comm_, int(z))
                           : std::vector<double>();
    if (!comm_.is_root()) return data;
    const long n = zones.blocks[z].num_cells();
    data.fields.assign(volume_variables_.size(), std::vector<double>(n));
    for (long c = 0; c < n; ++c) {
      const double* p = &qz[5 * c];
      data.fields[0][c] = gm2 * p[0] / p[4];  // p = rho T / (gamma M^2)
      for (int v = 1; v < 4; ++v) data.fields[v][c] = p[v];
      data.fields[4][c] = p[0];
      data.fields[5][c] = p[4];
      for (std::size_t v = 0; v < nd; ++v)
        data.fields[kVolumeVariables.size() + v][c] = dz[nd * c + v];
    }
    return data;
  };
  stream_to_root<io::ZoneSolution>(
      comm_, zones.blocks.size(), zone,
      [&](const io::ZoneSource& next) { volume_->write(int(st.step), st.time, next); });
}

std::vector<mesh::CellField> Outputs::derived_fields(const State& st) {
  if (fields_.empty()) return {};
  st.flow->refresh_ghosts();  // the gradients read the ghost states of the final iterate
  const int nvar = int(volume_variables_.size() - kVolumeVariables.size());
  std::vector<mesh::CellField> out;
  auto& blocks = st.flow->blocks();
  out.reserve(blocks.size());
  for (std::size_t l = 0; l < blocks.size(); ++l) {
    const auto& m = st.flow->metrics()[l];
    out.emplace_back(m.cells, nvar, 0.0, 0);
    solver::output_fields(st.flow->config().gas, m, blocks[l].q.view(), fields_, field_scales_,
                          out.back().view());
  }
  return out;
}

void Outputs::write_surface(const CaseSetup& setup, const State& st) {
  const auto& zones = setup.file.grid;
  const double p_inf = st.flow->config().gas.free_stream_pressure();
  // Each rank packs (wall index, face index, p) for the wall faces of its pieces.
  std::vector<std::pair<int, int>> walls;  // (zone, zone patch) -> wall index
  for (const auto& z : zones.blocks)
    for (int p = 0; p < int(z.patches.size()); ++p)
      if (z.patches[p].kind == mesh::BcKind::Wall) walls.emplace_back(z.id, p);
  auto wall_index = [&](int zone, int patch) {
    for (int w = 0; w < int(walls.size()); ++w)
      if (walls[w] == std::make_pair(zone, patch)) return w;
    return -1;
  };
  std::vector<double> mine;
  for (std::size_t l = 0; l < setup.part.local.size(); ++l) {
    const auto& b = setup.part.pieces.blocks[setup.part.local[l]];
    for (const auto& pt : b.patches) {
      if (pt.kind != mesh::BcKind::Wall) continue;
      const int zp = pt.zone_patch >= 0 ? pt.zone_patch : 0;
      const int w = wall_index(b.zone, zp);
      const auto& zr = zones.blocks[b.zone].patches[zp].range;
      const int d = mesh::face_dir(pt.face);
      int t0, t1;
      tangential(pt.face, t0, t1);
      const int n0 = zr.hi[t0] - zr.lo[t0];
      for (int c1 = pt.range.lo[t1]; c1 < pt.range.hi[t1]; ++c1)
        for (int c0 = pt.range.lo[t0]; c0 < pt.range.hi[t0]; ++c0) {
          mesh::Ijk c{0, 0, 0};
          c[d] = mesh::face_is_max(pt.face) ? b.cells[d] - 1 : 0;
          c[t0] = c0;
          c[t1] = c1;
          const long face =
              long(c1 + b.zone_offset[t1] - zr.lo[t1]) * n0 + (c0 + b.zone_offset[t0] - zr.lo[t0]);
          // Wall pressure: mean of the interior cell and its ghost (the face value).
          mesh::Ijk g = c;
          g[d] += mesh::face_is_max(pt.face) ? 1 : -1;
          const auto& qf = st.flow->blocks()[l].q;
          const double pw = 0.5 * (qf(c[0], c[1], c[2], 0) + qf(g[0], g[1], g[2], 0));
          mine.insert(mine.end(), {double(w), double(face), pw});
        }
    }
  }
  const auto all = comm_.gather(mine, nullptr);
  // The patch nodes, from the nodes of one zone with walls at a time.
  std::vector<io::ZoneSolution> data(walls.size());
  for (const auto& z : zones.blocks) {
    if (std::none_of(walls.begin(), walls.end(), [&](const auto& w) { return w.first == z.id; }))
      continue;
    const std::vector<double> xyz = zone_nodes_si(setup, comm_, z.id);
    if (!comm_.is_root()) continue;
    for (std::size_t w = 0; w < walls.size(); ++w) {
      if (walls[w].first != z.id) continue;
      const auto& r = z.patches[walls[w].second].range;
      int t0, t1;
      tangential(z.patches[walls[w].second].face, t0, t1);
      mesh::Ijk n = r.lo;
      for (n[t1] = r.lo[t1]; n[t1] <= r.hi[t1]; ++n[t1])
        for (n[t0] = r.lo[t0]; n[t0] <= r.hi[t0]; ++n[t0]) {
          const double* x = &xyz[3 * z.node_index(n[0], n[1], n[2])];
          data[w].xyz.insert(data[w].xyz.end(), x, x + 3);
        }
    }
  }
  on_root(comm_, [&] {
    for (std::size_t w = 0; w < walls.size(); ++w) {
      const auto& z = zones.blocks[walls[w].first];
      const auto& r = z.patches[walls[w].second].range;
      int t0, t1;
      tangential(z.patches[walls[w].second].face, t0, t1);
      const long faces = long(r.hi[t0] - r.lo[t0]) * (r.hi[t1] - r.lo[t1]);
      data[w].fields.assign(kSurfaceVariables.size(), std::vector<double>(faces, 0.0));
    }
    for (std::size_t e = 0; e + 2 < all.size(); e += 3) {
      const int w = int(all[e]);
      const long f = long(all[e + 1]);
      data[w].fields[0][f] = all[e + 2];
      data[w].fields[1][f] = (all[e + 2] - p_inf) / 0.5;  // Cp with rho_inf = U_inf = 1
    }
    surface_->write(int(st.step), st.time, data);
  });
}

std::string Outputs::write_checkpoint(const CaseSetup& setup, const State& st) {
  const auto& zones = setup.file.grid;
  io::Checkpoint c;
  c.step = st.step;
  c.time = st.time;
  c.settings_toml = settings_toml_;
  for (const auto& z : zones.blocks) c.zone_names.push_back(z.name);
  // The zone fields are gathered as the writer asks for them, one zone and field at a time.
  std::map<std::string, mesh::ZoneGather> fields;
  for (const auto& [name, f] :
       {std::pair("q", &solver::BlockFlow::q), std::pair("vw_n", &solver::BlockFlow::vw_n),
        std::pair("vw_nm1", &solver::BlockFlow::vw_nm1)})
    fields[name] = [&, p = pointers(st, f)](int z) {
      return mesh::gather_zone_cells(setup.part, zones, p, comm_, z);
    };
  fields["xyz"] = [&](int z) { return zone_nodes_si(setup, comm_, z); };
  c.integers["time_levels"] = {static_cast<std::int64_t>(st.flow->time_levels())};
  c.integers["pseudo_iterations_done"] = {st.flow->iterations_done()};
  if (st.wing) st.wing->save(c, fields);
  if (st.periodic) c.global["periods"] = st.periodic->save();
  // Item i = zone i / nf, field i % nf by name: the order in which the writer asks.
  std::vector<const mesh::ZoneGather*> by_index;
  io::StreamedZoneFields streamed;
  for (const auto& [name, g] : fields) {
    streamed.names.push_back(name);
    by_index.push_back(&g);
  }
  const std::size_t nf = by_index.size();
  std::string path;
  stream_to_root<std::vector<double>>(
      comm_, zones.blocks.size() * nf,
      [&](std::size_t i) { return (*by_index[i % nf])(int(i / nf)); },
      [&](const std::function<std::vector<double>(std::size_t)>& next) {
        streamed.get = [&](const std::string& name, std::size_t z) {
          const auto f = std::find(streamed.names.begin(), streamed.names.end(), name);
          return next(z * nf + std::size_t(f - streamed.names.begin()));
        };
        path = io::write_rotating_checkpoint(checkpoint_prefix(), c,
                                             int(setup.settings.integer("output.checkpoint_keep")),
                                             streamed);
      });
  return path;
}

io::Checkpoint restore_checkpoint(const std::string& path, const CaseSetup& setup, State& st,
                                  const mesh::Comm& comm) {
  io::Checkpoint c;
  mesh::together(comm, [&] {  // a read may fail on one rank
    if (fault_injected("read", path)) throw InputError(path + ": cannot read (injected fault)");
    c = io::read_checkpoint(path);
  });
  mesh::together(comm, [&] { restore_checkpoint(c, path, setup, st); });
  return c;
}

void restore_checkpoint(const io::Checkpoint& c, const std::string& path, const CaseSetup& setup,
                        State& st) {
  check_time_mode(c, path, setup.settings);
  const auto& zones = setup.file.grid;
  if (c.zone_names.size() != zones.blocks.size())
    throw InputError(path + ": checkpoint has " + std::to_string(c.zone_names.size()) +
                     " zones, the case " + setup.file.path + " has " +
                     std::to_string(zones.blocks.size()));
  for (const auto& z : zones.blocks)
    if (c.zone_names[z.id] != z.name)
      throw InputError(path + ": checkpoint zone " + std::to_string(z.id + 1) + " is '" +
                       c.zone_names[z.id] + "', the case has '" + z.name + "'");
  for (const char* name : {"q", "vw_n", "vw_nm1"}) {
    const auto it = c.zone_fields.find(name);
    if (it == c.zone_fields.end())
      throw InputError(path + ": checkpoint has no flow field '" + name + "'");
    for (const auto& z : zones.blocks)
      if (long(it->second[z.id].size()) != z.num_cells() * 5)
        throw InputError(path + ": zone '" + z.name + "' holds " +
                         std::to_string(it->second[z.id].size() / 5) + " cells of '" + name +
                         "' in the checkpoint, " + std::to_string(z.num_cells()) + " in the case");
  }
  const auto lv = c.integers.find("time_levels");
  if (lv == c.integers.end() || lv->second.size() != 1 || lv->second[0] < 0 || lv->second[0] > 2)
    throw InputError(path + ": checkpoint has no valid 'time_levels'");
  st.step = c.step;
  st.time = c.time;
  st.flow->set_time_levels(static_cast<solver::TimeLevels>(lv->second[0]));
  const auto done = c.integers.find("pseudo_iterations_done");
  if (done == c.integers.end() || done->second.size() != 1)
    throw InputError(path + ": checkpoint has no 'pseudo_iterations_done'");
  st.flow->set_iterations_done(done->second[0]);
  auto& blocks = st.flow->blocks();
  for (std::size_t l = 0; l < setup.part.local.size(); ++l) {
    const auto& piece = setup.part.pieces.blocks[setup.part.local[l]];
    const auto& zone = zones.blocks[piece.zone];
    mesh::extract_piece_cells(c.zone_fields.at("q")[piece.zone], zone, piece, blocks[l].q);
    mesh::extract_piece_cells(c.zone_fields.at("vw_n")[piece.zone], zone, piece, blocks[l].vw_n);
    mesh::extract_piece_cells(c.zone_fields.at("vw_nm1")[piece.zone], zone, piece,
                              blocks[l].vw_nm1);
  }
  if (st.wing) {
    try {
      st.wing->restore(c, time_step(setup.settings));
      if (st.periodic) {
        const auto it = c.global.find("periods");
        if (it != c.global.end()) st.periodic->restore(it->second);
      }
    } catch (const InputError& e) {
      throw InputError(path + ": " + e.what());
    }
  }
}

}  // namespace flapwing::coupling
