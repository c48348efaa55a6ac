#include "MeshSegFileUtilities.h"

#include "MeshSegErrors.h"
#include "MeshSegText.h"

#include <atomic>
#include <filesystem>
#include <system_error>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace meshseg {

std::string FileExtension(const std::string& path)
{
  const std::string name = LowerCase(fs::path(path).filename().string());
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

namespace {

std::atomic<size_t>& Limit()
{
  static std::atomic<size_t> limit{ [] {
    const long pages = ::sysconf(_SC_PHYS_PAGES), pageSize = ::sysconf(_SC_PAGE_SIZE);
    return pages > 0 && pageSize > 0 ? static_cast<size_t>(pages) * static_cast<size_t>(pageSize) / 2
                                     : size_t(4) << 30;
  }() };
  return limit;
}

std::string SystemReason(int error) { return std::error_code(error, std::generic_category()).message(); }

void SyncPath(const fs::path& path, int flags)
{
  const int fd = ::open(path.c_str(), flags | O_CLOEXEC);
  if (fd < 0)
    throw FileError(FileError::Reason::Unwritable, "Cannot open '" + path.string() + "': " + SystemReason(errno));
  const int result = ::fsync(fd), error = errno;
  ::close(fd);
  if (result != 0 && error != EINVAL) // EINVAL: a file system without fsync for this kind of file
    throw FileError(FileError::Reason::Unwritable, "Cannot flush '" + path.string() + "' to disk: " + SystemReason(error));
}

/// Temporary files of a target are named "." + name + ".tmp<pid>-<n><extension>".
std::string TemporaryPrefix(const std::string& targetName) { return "." + targetName + ".tmp"; }

/// Removes the temporary files of earlier writes of the same target whose process is gone.
void RemoveAbandonedTemporaries(const fs::path& folder, const std::string& targetName)
{
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(folder, ec))
    if (AbandonedTemporaryTarget(entry.path().filename().string()) == targetName)
      fs::remove(entry.path(), ec);
}

} // namespace

std::string AbandonedTemporaryTarget(const std::string& fileName)
{
  const auto tmp = fileName.rfind(".tmp");
  if (fileName.size() < 2 || fileName[0] != '.' || tmp == std::string::npos || tmp < 2)
    return "";
  const std::string target = fileName.substr(1, tmp - 1);
  const char* digits = fileName.c_str() + tmp + 4;
  char* end = nullptr;
  const long pid = std::strtol(digits, &end, 10);
  if (end == digits || *end != '-' || pid <= 0 || pid == ::getpid())
    return "";
  const char* counter = end + 1;
  const long n = std::strtol(counter, &end, 10);
  if (end == counter || n < 0 || std::string(end) != FileExtension(target))
    return "";
  return ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH ? target : "";
}

size_t AllocationLimit() { return Limit().load(); }

void SetAllocationLimit(size_t bytes)
{
  if (bytes == 0)
    throw std::invalid_argument("The allocation limit must be positive");
  Limit() = bytes;
}

void RequireAllocation(double bytes, const std::string& what)
{
  if (!(bytes <= static_cast<double>(AllocationLimit())))
    throw DataError(what + " would need " + std::to_string(static_cast<long long>(bytes / (1 << 20))) +
                    " MB, more than the allocation limit of " + std::to_string(AllocationLimit() >> 20) + " MB");
}

void WriteBytes(const std::string& path, const std::string& bytes)
{
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0)
    throw FileError(FileError::Reason::Unwritable, "Cannot create '" + path + "': " + SystemReason(errno));
  size_t written = 0;
  int error = 0;
  while (written < bytes.size())
  {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0 && errno == EINTR)
      continue;
    if (n <= 0)
    {
      error = n < 0 ? errno : ENOSPC;
      break;
    }
    written += static_cast<size_t>(n);
  }
  if (error == 0 && ::fsync(fd) != 0 && errno != EINVAL)
    error = errno;
  if (::close(fd) != 0 && error == 0)
    error = errno;
  if (error != 0)
    throw FileError(FileError::Reason::Unwritable, "Cannot write '" + path + "': " + SystemReason(error));
}

void WriteAtomically(const std::string& targetPath, const std::function<void(const std::string&)>& write)
{
  static std::atomic<unsigned> counter{ 0 };
  std::error_code ec;
  fs::path target(targetPath);
  if (fs::is_symlink(target, ec))
  {
    // Replace what the link points to, not the link.
    const fs::path resolved = fs::weakly_canonical(target, ec);
    if (ec)
      throw FileError(FileError::Reason::Unwritable, "Cannot follow the link '" + targetPath + "': " + ec.message());
    target = resolved;
  }
  fs::path folder = target.parent_path();
  if (folder.empty())
    folder = ".";
  if (!fs::is_directory(folder, ec))
    throw FileError(FileError::Reason::Unwritable,
                    "Cannot write '" + targetPath + "': folder '" + folder.string() + "' does not exist");

  const std::string temporaryName = TemporaryPrefix(target.filename().string()) +
    std::to_string(::getpid()) + "-" + std::to_string(counter++) + FileExtension(targetPath);
  const fs::path temporary = folder / temporaryName;
  try
  {
    try
    {
      write(temporary.string());
    }
    catch (const FileError& error)
    {
      // Name the file the caller asked for, not the temporary one.
      std::string message = error.what();
      for (auto at = message.find(temporary.string()); at != std::string::npos; at = message.find(temporary.string()))
        message.replace(at, temporary.string().size(), targetPath);
      throw FileError(error.GetReason(), message);
    }
    if (!fs::exists(temporary, ec))
      throw FileError(FileError::Reason::Unwritable, "Writing '" + targetPath + "' produced no file");
    SyncPath(temporary, O_RDONLY);
    struct stat existing;
    if (::stat(target.c_str(), &existing) == 0 && ::chmod(temporary.c_str(), existing.st_mode & 07777) != 0)
      throw FileError(FileError::Reason::Unwritable,
                      "Cannot give '" + targetPath + "' its previous permissions: " + SystemReason(errno));
    fs::rename(temporary, target, ec);
    if (ec)
      throw FileError(FileError::Reason::Unwritable, "Cannot replace '" + targetPath + "': " + ec.message());
  }
  catch (...)
  {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw;
  }
  SyncPath(folder, O_RDONLY | O_DIRECTORY);
  RemoveAbandonedTemporaries(folder, target.filename().string());
}

} // namespace meshseg
