#pragma once
/// \file
/// `stiffx export CASE --format vtu[,inp][,msh] [--out DIR] [--mesh LEVEL]`: writes the case's FE
/// model for other tools into `<out>/<case>_export/` (README, "Export"). Several formats may be
/// asked at once; the files of a format not asked this time are kept from the previous export, so
/// `--format vtu` then `--format inp` leaves both. The folder is swapped in whole (nothing
/// partial).
#include <string>
#include <vector>

#include "crossval/mesh_level.hpp"

namespace stiffx::crossval {

/// The formats `export` writes, in the order they are written.
inline const std::vector<std::string> kExportFormats = {"vtu", "inp", "msh"};

/// The format a file of an export folder belongs to ("vtu", "inp" or "msh"; "" for the folder's
/// marker): model.msh is the gmsh mesh; model.inp, its sidecar model.stiffx.json and every other
/// model.* (what ccx writes beside the deck: .dat, .frd, .sta, .cvg) belong to the deck;
/// everything else is VTK.
std::string export_format_of(const std::string& filename);

/// Runs the export; `result_files`: the deck also writes its results to the .frd (`--frd`).
/// \return the exit status (0 written, 1 the case or its model failed).
int run_export(const std::string& file, const std::vector<std::string>& formats, MeshLevel mesh,
               const std::string& out, double max_memory_bytes, bool result_files);

}  // namespace stiffx::crossval
