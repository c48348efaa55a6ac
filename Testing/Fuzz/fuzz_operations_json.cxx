// libFuzzer target: the reader of recorded operations (JSON, as `meshseg replay` reads them).
// std::invalid_argument is the documented error; a read list must write back to JSON that reads
// to the same operations.
#include "MeshSegOperation.h"

#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<meshseg::OperationRecord> records;
  try
  {
    records = meshseg::OperationsFromJson(text);
  }
  catch (const std::invalid_argument&)
  {
    return 0;
  }
  for (const auto& record : records)
  {
    const std::string json = meshseg::OperationToJson(record);
    if (meshseg::OperationToJson(meshseg::OperationFromJson(json)) != json)
      std::abort(); // what we write must read back the same
  }
  return 0;
}
