#pragma once
// Reading and writing a flapwing case: a structured multiblock CGNS/HDF5 file whose grid,
// boundary conditions (through families), 1-to-1 connectivity and the case settings (a TOML
// document in a Descriptor_t node) make up the whole case.
#include <optional>
#include <string>

#include "mesh/block.hpp"

namespace flapwing::io {

// Name of the Descriptor_t node under the CGNSBase_t that holds the TOML settings.
inline constexpr const char* kSettingsDescriptor = "FlapwingSettings";

struct ReferenceValues {  // from FlowEquationSet_t / ReferenceState_t when the file has them
  std::optional<double> mach, reynolds, gamma, prandtl;
};

struct CaseFile {
  std::string path;
  mesh::MultiBlock grid;      // every zone, with node coordinates; ids = zone order as cgnslib
                              // lists them (sorted by name, which need not be the written order)
  std::string settings_toml;  // empty when the file has no FlapwingSettings descriptor
  ReferenceValues reference;
};

// Reads any structured multiblock CGNS file (first base; HDF5 or ADF). BCs come from ZoneBC
// (BCType, or FamilyName resolved through Family_t / FamilyBC_t); interfaces from
// ZoneGridConnectivity GridConnectivity1to1 nodes. Unsupported content gets an InputError naming
// the file and node. Also calls mesh::complete_interfaces and mesh::validate_topology.
// BC types: BCWall, BCWallViscous, BCWallViscousHeatFlux, BCWallViscousIsothermal -> Wall;
// BCWallInviscid, BCSymmetryPlane -> Symmetry; BCFarfield, BCInflow, BCOutflow -> Farfield;
// BCInflowSubsonic, BCTunnelInflow -> Inlet; BCOutflowSubsonic, BCTunnelOutflow -> Outlet; any
// other type is an error. BC ranges: PointRange at Vertex or FaceCenter (I/J/KFaceCenter).
// Patch::family is the FamilyName (empty if the BC has none).
CaseFile read_case(const std::string& path);

// As read_case, but without mesh::complete_interfaces and mesh::validate_topology: the zones,
// coordinates, patches and interfaces exactly as the file has them (for tools that complete an
// incomplete case, e.g. a grid without BCs, before validating it).
CaseFile read_case_unchecked(const std::string& path);

// Writes a case file: one zone per block, every BC through a Family_t with FamilyBC_t (Wall ->
// BCWallViscous, Symmetry -> BCSymmetryPlane, Farfield -> BCFarfield, Outlet ->
// BCOutflowSubsonic, Inlet -> BCInflowSubsonic; patches without a family get one per kind,
// "Wall", "Farfield", ...), both sides of every interface as GridConnectivity1to1 (missing
// reverses added), and the settings descriptor (none if the text is empty). BC and connection
// names are made unique within a zone by appending "_2", "_3", ...
void write_case(const std::string& path, const mesh::MultiBlock& grid,
                const std::string& settings_toml);

// Replaces (or adds) the settings descriptor of an existing case file.
void write_settings(const std::string& path, const std::string& settings_toml);

}  // namespace flapwing::io
