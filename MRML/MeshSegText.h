#pragma once
// Small text helpers the file readers share (header keys, whitespace-separated fields).

#include "MeshSegMRMLExport.h"

#include <string>
#include <vector>

namespace meshseg {

/// ASCII lower case ("NaN" -> "nan"); bytes outside ASCII are kept.
MESHSEGMRML_EXPORT std::string LowerCase(std::string text);

/// The whitespace-separated words of \p text, in order ("1 2\t3" -> {"1", "2", "3"}).
MESHSEGMRML_EXPORT std::vector<std::string> SplitWords(const std::string& text);

} // namespace meshseg
