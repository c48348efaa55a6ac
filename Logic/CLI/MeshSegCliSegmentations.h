#pragma once
// The `meshseg` command's segmentation subcommands (docs/scripting-api.md): meshes to one
// labelmap, a labelmap's labels to meshes, and the comparison of two segmentations.

#include "MeshSegCliArguments.h"

#include <map>
#include <string>
#include <vector>

namespace meshseg::cli {

/// Adds `labelmap` and `mesh-from-labelmap` to \p commands.
void AddSegmentationSubcommands(std::map<std::string, Subcommand>& commands);

/// `info FILE.seg.nrrd [--json]`: the grid, the layers and every segment (name, ID, label value,
/// layer, voxels, colour).
void SegmentationInfo(const std::string& path, bool json);

/// Does `metrics` compare (`--reference`, `--labelmap`, `--reference-labelmap` given)?
bool IsComparison(const std::vector<std::string>& args);
/// `metrics A --reference B` (meshes) or `metrics --labelmap L --reference-labelmap R`
/// (labelmaps of one grid), with `--tolerance T` (mm, 1) and `--json`.
void CompareSegmentations(const std::vector<std::string>& args);

} // namespace meshseg::cli
