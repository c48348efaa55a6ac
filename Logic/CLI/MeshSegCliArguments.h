#pragma once
// The `meshseg` command's argument helpers, shared by its subcommands' files.

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace meshseg::cli {

/// A wrong command line: exit status 2 and the subcommand's synopsis.
struct UsageError : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

/// The number an option was given; a UsageError naming the option otherwise.
inline double NumberArgument(const std::string& option, const std::string& text)
{
  try
  {
    size_t used = 0;
    const double value = std::stod(text, &used);
    if (used == text.size())
      return value;
  }
  catch (const std::exception&)
  {
  }
  throw UsageError(option + " needs a number, got '" + text + "'");
}

/// The whole number an option was given (within int); a UsageError otherwise.
inline int WholeArgument(const std::string& option, const std::string& text)
{
  const double value = NumberArgument(option, text);
  if (value != static_cast<double>(static_cast<long long>(value)) || value < -2147483648.0 || value > 2147483647.0)
    throw UsageError(option + " needs a whole number, got '" + text + "'");
  return static_cast<int>(value);
}

/// The value given after option args[a], which a then points to; a UsageError when none is.
inline const std::string& OptionValue(const std::vector<std::string>& args, size_t& a)
{
  if (a + 1 >= args.size())
    throw UsageError(args[a] + " needs a value");
  return args[++a];
}

struct Subcommand
{
  std::string synopsis;
  std::string help;
  std::function<void(const std::vector<std::string>&)> run;
};

} // namespace meshseg::cli
