// Walks the command line of a benchmark program: options, each optionally followed by one value.
#ifndef NONLOCAL_BENCHMARK_ARGUMENTS_H
#define NONLOCAL_BENCHMARK_ARGUMENTS_H

#include <stdexcept>
#include <string>

namespace nonlocal_benchmark {

class Arguments
{
  int m_argc;
  char** m_argv;
  int m_i = 0;
  std::string m_option;
public:
  Arguments(int argc, char** argv) : m_argc(argc), m_argv(argv) {}

  // Moves to the next option; false at the end.
  bool next()
  {
    if(++m_i >= m_argc)
      return false;
    m_option = m_argv[m_i];
    return true;
  }

  const std::string& option() const { return m_option; }

  // The value that follows the current option (consumed).
  std::string value()
  {
    if(m_i + 1 >= m_argc)
      throw std::invalid_argument("missing value after " + m_option);
    return m_argv[++m_i];
  }
};

} // namespace nonlocal_benchmark

#endif
