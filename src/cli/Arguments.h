// SPDX-License-Identifier: BSD-3-Clause
#ifndef TABLESHADE_CLI_ARGUMENTS_H
#define TABLESHADE_CLI_ARGUMENTS_H

#include <array>
#include <stdexcept>
#include <string>

namespace tableshade::cli
{

/// A user error: reported as one line "tableshade: <what>" with exit code 2.
struct UsageError : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

/// Walks argv; value() takes the argument after the current option.
class ArgumentCursor
{
public:
  ArgumentCursor(int argc, char** argv, int first)
    : Argc(argc)
    , Argv(argv)
    , Index(first)
  {
  }
  bool Done() const { return this->Index >= this->Argc; }
  std::string Next() { return this->Argv[this->Index++]; }
  std::string Value(const std::string& option);

private:
  int Argc;
  char** Argv;
  int Index;
};

double ParseNumber(const std::string& option, const std::string& text, double low, double high);
int ParseInteger(const std::string& option, const std::string& text, int low, int high);
std::array<double, 3> ParseTriple(
  const std::string& option, const std::string& text, double low, double high);
std::array<double, 2> ParsePair(const std::string& option, const std::string& text);
std::array<int, 2> ParseSize(const std::string& option, const std::string& text);

} // namespace tableshade::cli

#endif
