#pragma once
// Run outputs: CGNS volume and wall-surface time series (rank 0 writes what the ranks send,
// one zone at a time),
// rotating HDF5 checkpoints, and restart from a checkpoint on any number of ranks.
#include <memory>
#include <string>

#include "coupling/prefix_lock.hpp"
#include "coupling/setup.hpp"
#include "coupling/state.hpp"
#include "io/checkpoint.hpp"
#include "io/file_series.hpp"
#include "io/solution_writer.hpp"
#include "solver/output_fields.hpp"

namespace flapwing::coupling {

class Outputs {
 public:
  // continue_series: a restarted run appends to the existing time series (levels at or after
  // its first written step are replaced) instead of starting new files.
  Outputs(const CaseSetup& setup, const mesh::Comm& comm, bool continue_series = false);
  ~Outputs();
  // Writes what is asked for at this step; the node coordinates are gathered once for all.
  // Returns the checkpoint path (root only; empty if none was written).
  std::string write(const CaseSetup& setup, const State& st, bool volume, bool surface,
                    bool checkpoint);
  std::string base() const { return base_; }  // output.directory / output.prefix
  std::string volume_path() const { return base_ + ".volume.cgns"; }
  std::string surface_path() const { return base_ + ".surface.cgns"; }
  std::string checkpoint_prefix() const { return base_ + ".checkpoint"; }
  std::string history_path() const { return base_ + ".history.csv"; }
  std::string beam_index_path() const { return base_ + ".beam.vtk.series"; }
  // Adds a beam file written at `time` (s) to the beam's ParaView file-series index (collective,
  // written by the root; an empty path, as on the other ranks or for a rigid wing, is ignored).
  void index_beam(const std::string& file, double time);

 private:
  // Each writes zone by zone: the root gathers, writes and frees one zone's data at a time.
  void write_volume(const CaseSetup& setup, const State& st);
  // output.fields of the local pieces (cells x fields).
  std::vector<mesh::CellField> derived_fields(const State& st);
  void write_surface(const CaseSetup& setup, const State& st);
  std::string write_checkpoint(const CaseSetup& setup, const State& st);

  mesh::Comm comm_;
  std::string base_;
  std::unique_ptr<PrefixLock> lock_;  // root: this run owns the prefix
  std::string settings_toml_;
  solver::OutputFieldSet fields_;      // output.fields
  solver::OutputScales field_scales_;  // their units
  std::vector<std::string> volume_variables_;
  std::unique_ptr<io::VolumeWriter> volume_;
  std::unique_ptr<io::SurfaceWriter> surface_;
  bool continue_series_ = false;
  std::unique_ptr<io::FileSeriesIndex> beam_index_;  // created with the first beam file
};

// Loads a checkpoint into `st` (every rank reads the file and takes its pieces; st.wing, if
// set, restores its grid levels, beam and accelerator). The zones of the checkpoint must be
// those of the case. Returns the checkpoint (its settings text, ...).
// Collective: errors on any rank stop every rank with the same message.
io::Checkpoint restore_checkpoint(const std::string& path, const CaseSetup& setup, State& st,
                                  const mesh::Comm& comm);
// The same from a checkpoint read already (`path` names it in messages).
void restore_checkpoint(const io::Checkpoint& c, const std::string& path, const CaseSetup& setup,
                        State& st);

}  // namespace flapwing::coupling
