#pragma once
// Numbers in the words of labels and messages, with printf's formats ("%g mm", "%.3g").

#include <cstdio>
#include <string>

namespace meshseg {

/// printf's \p format applied to \p numbers, up to 255 characters.
template <typename... Numbers>
std::string Format(const char* format, Numbers... numbers)
{
  char text[256];
  std::snprintf(text, sizeof(text), format, numbers...);
  return text;
}

} // namespace meshseg
