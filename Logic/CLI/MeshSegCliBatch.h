#pragma once
// The `meshseg batch` subcommand: recorded work over many studies on Dask. The runner is Python
// (meshseg.batch, beside the compiled module); the command hands its arguments to it.

#include "MeshSegCliArguments.h"

#include <map>
#include <string>

namespace meshseg::cli {

/// Adds `batch` to \p commands.
void AddBatchSubcommand(std::map<std::string, Subcommand>& commands);

} // namespace meshseg::cli
