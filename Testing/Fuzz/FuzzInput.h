#pragma once
// Shared by the fuzz targets: the input written to a file with a given name in a private
// folder (the readers read files), and the allocation limit a fuzzer runs with.

#include "MeshSegFileUtilities.h"
#include "MeshSegVTKMessageCapture.h"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace meshseg::fuzz {

/// A folder of this process, made once; the files in it are overwritten by each input.
inline const std::filesystem::path& Folder()
{
  static const std::filesystem::path folder = [] {
    auto path = std::filesystem::temp_directory_path() / ("meshseg-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(path);
    SilenceToolkitLogging();
    SetAllocationLimit(size_t(256) << 20); // an input that declares more must be refused, not read
    return path;
  }();
  return folder;
}

inline std::string WriteInput(const std::string& name, const uint8_t* data, size_t size)
{
  const std::string path = (Folder() / name).string();
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data),
                                                                static_cast<std::streamsize>(size));
  return path;
}

} // namespace meshseg::fuzz
