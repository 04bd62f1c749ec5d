// A benchmark method: a name, a family (which function runs) and key=value parameters,
// read from a methods file (one method per line), so that the list is data, not code.
#ifndef NONLOCAL_BENCHMARK_METHOD_SPEC_H
#define NONLOCAL_BENCHMARK_METHOD_SPEC_H

#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace nonlocal_benchmark {

struct Method
{
  std::string name;
  std::string family;
  std::map<std::string, std::string> params;

  bool has(const std::string& key) const { return params.count(key) != 0; }

  std::string text(const std::string& key, const std::string& fallback) const
  {
    auto it = params.find(key);
    return it == params.end() ? fallback : it->second;
  }

  double number(const std::string& key, double fallback) const
  {
    auto it = params.find(key);
    if(it == params.end())
      return fallback;
    try
    {
      std::size_t used = 0;
      const double v = std::stod(it->second, &used);
      if(used != it->second.size())
        throw std::invalid_argument("");
      return v;
    }
    catch(const std::exception&)
    {
      throw std::invalid_argument("method '" + name + "': parameter " + key + "=" + it->second +
                                  " is not a number");
    }
  }
};

// Keys each family accepts: a typo in a methods file is an error, not a silently ignored parameter.
inline const std::map<std::string, std::set<std::string> >& family_keys()
{
  static const std::map<std::string, std::set<std::string> > keys = {
    {"noisy", {}},
    // Both variants' keys, then the improved one's, then the paper's (nonlocal_runner.cpp rejects a
    // key of the other variant, as the library does).
    {"nonlocal", {"variant", "K", "move_fraction", "iters", "radius", "max_n", "window", "sheet_fits", "theta", "scheme", "cap",
                  "cap_from_n", "descriptor_frame"}},
    {"jet", {"K", "degree_fitting", "degree_monge", "iters", "tag", "max_n"}},
    {"bilateral", {"K", "normals", "normal_K", "sharpness", "iters", "tag", "max_n"}},
    {"wlop", {"select", "radius", "radius_x_spacing", "iters", "uniform", "tag", "max_n"}},
    {"pcl_mls", {"radius", "radius_x_spacing", "order", "projection", "max_n"}}};
  return keys;
}

// Format: `name family key=value key=value ...`; '#' starts a comment.
inline std::vector<Method> read_methods(const std::string& path)
{
  std::ifstream in(path);
  if(!in)
    throw std::runtime_error("cannot read the methods file '" + path + "'");
  std::vector<Method> methods;
  std::set<std::string> names;
  std::string line;
  int line_number = 0;
  while(std::getline(in, line))
  {
    ++line_number;
    const std::string where = path + ":" + std::to_string(line_number) + ": ";
    line = line.substr(0, line.find('#'));
    std::istringstream words(line);
    Method m;
    if(!(words >> m.name))
      continue;
    if(!(words >> m.family))
      throw std::runtime_error(where + "method '" + m.name + "' has no family");
    auto keys = family_keys().find(m.family);
    if(keys == family_keys().end())
      throw std::runtime_error(where + "unknown family '" + m.family + "'");
    std::string word;
    while(words >> word)
    {
      const std::size_t eq = word.find('=');
      if(eq == std::string::npos || eq == 0 || eq + 1 == word.size())
        throw std::runtime_error(where + "expected key=value, got '" + word + "'");
      const std::string key = word.substr(0, eq);
      if(!keys->second.count(key))
        throw std::runtime_error(where + "family '" + m.family + "' has no parameter '" + key + "'");
      m.params[key] = word.substr(eq + 1);
    }
    if(!names.insert(m.name).second)
      throw std::runtime_error(where + "duplicate method name '" + m.name + "'");
    methods.push_back(m);
  }
  if(methods.empty())
    throw std::runtime_error("no method in '" + path + "'");
  return methods;
}

inline std::vector<std::string> split(const std::string& s, char sep)
{
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(s);
  while(std::getline(in, item, sep))
    if(!item.empty())
      out.push_back(item);
  return out;
}

} // namespace nonlocal_benchmark

#endif
