#include "MeshSegFileUtilities.h"

#include "MeshSegErrors.h"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <filesystem>
#include <system_error>
#include <unistd.h>

namespace fs = std::filesystem;

namespace meshseg {

std::string FileExtension(const std::string& path)
{
  std::string name = fs::path(path).filename().string();
  std::transform(name.begin(), name.end(), name.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const char* doubled : { ".nii.gz", ".nrrd.gz" })
  {
    const std::string suffix(doubled);
    if (name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
      return suffix;
  }
  const auto dot = name.find_last_of('.');
  return (dot == std::string::npos || dot == 0) ? std::string() : name.substr(dot);
}

void RequireExistingPath(const std::string& path)
{
  std::error_code ec;
  if (path.empty() || !fs::exists(path, ec))
    throw FileError(FileError::Reason::NotFound, "No such file or directory: '" + path + "'");
}

void WriteAtomically(const std::string& targetPath, const std::function<void(const std::string&)>& write)
{
  static std::atomic<unsigned> counter{ 0 };
  const fs::path target(targetPath);
  fs::path folder = target.parent_path();
  if (folder.empty())
    folder = ".";
  std::error_code ec;
  if (!fs::is_directory(folder, ec))
    throw FileError(FileError::Reason::Unwritable,
                    "Cannot write '" + targetPath + "': folder '" + folder.string() + "' does not exist");

  const std::string temporaryName = "." + target.filename().string() + ".tmp" +
    std::to_string(::getpid()) + "-" + std::to_string(counter++) + FileExtension(targetPath);
  const fs::path temporary = folder / temporaryName;
  try
  {
    write(temporary.string());
  }
  catch (...)
  {
    fs::remove(temporary, ec);
    throw;
  }
  if (!fs::exists(temporary, ec))
    throw FileError(FileError::Reason::Unwritable, "Writing '" + targetPath + "' produced no file");
  fs::rename(temporary, target, ec);
  if (ec)
  {
    fs::remove(temporary, ec);
    throw FileError(FileError::Reason::Unwritable, "Cannot replace '" + targetPath + "': " + ec.message());
  }
}

} // namespace meshseg
