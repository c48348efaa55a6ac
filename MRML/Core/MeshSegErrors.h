#pragma once
// Error types shared by every layer. The bindings map them onto Python's exceptions:
// FileError -> OSError (FileNotFoundError when the file is missing), DataError -> ValueError,
// std::invalid_argument -> ValueError.

#include <stdexcept>
#include <string>

namespace meshseg {

/// A file that cannot be opened, read, written or renamed.
class FileError : public std::runtime_error
{
public:
  enum class Reason { NotFound, Unreadable, Unwritable };
  FileError(Reason reason, const std::string& message)
    : std::runtime_error(message), m_Reason(reason) {}
  Reason GetReason() const { return m_Reason; }

private:
  Reason m_Reason;
};

/// Content that is read but is not valid: a corrupt file, a non-manifold mesh, NaN coordinates,
/// volumes of one sequence that do not share their geometry.
class DataError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

} // namespace meshseg

namespace meshseg {

/// Derived data that no longer matches what it was derived from (an edge map of a volume whose
/// geometry changed): it is dropped with a warning and computed again when needed.
class StaleDataError : public DataError
{
public:
  using DataError::DataError;
};

} // namespace meshseg

namespace meshseg {

/// A long operation (propagation, Track Mesh, a tracking task) stopped because it was asked to:
/// nothing it computed is kept.
class OperationCancelled : public std::runtime_error
{
public:
  OperationCancelled() : std::runtime_error("Cancelled") {}
};

} // namespace meshseg
