// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

// The checks made on a PLY file before CGAL::IO::read_PLY() sees it. CGAL 5.5's reader trusts its
// input: it reserves memory for the vertex count of the header and resizes a list to the length
// read from the data without comparing either with the file's size, skips property types it does
// not know (so the data that follows is misread), dereferences null pointers when x, y, z have
// mixed or integer types, when a property comes before any element or when a vertex property is
// named like a map of Point_set_3 ("point", "normal", "index"), and prints to std::cerr. Every file
// that passes these checks is one on which CGAL's reader allocates no more than the file justifies
// and fails, if it fails, only on the data (truncation, a value that is not a number), silently.
// Used by point_set_io.cpp only.
//
// Known in CGAL 5.5.1; no upstream fix found (upstream's read_ply_points.h and
// Point_set_3/IO/PLY.h, as far as found, still build a verbose PLY_reader). The checks stay on every CGAL
// version regardless: they are what makes a damaged file an error that names the file and the
// header line, the messages the tool promises; on upgrade, recheck which of them CGAL still needs.

#ifndef CGAL_NONLOCAL_SMOOTHING_SUPPORT_IO_PLY_HEADER_CHECK_H
#define CGAL_NONLOCAL_SMOOTHING_SUPPORT_IO_PLY_HEADER_CHECK_H

#include <algorithm>
#include <cstdint>
#include <istream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Nonlocal_smoothing {
namespace support {
namespace io {
namespace ply_check {

struct Property
{
  std::string name;
  std::string type;           // scalar type, or the type of the list entries
  std::size_t bytes = 0;      // in binary files
  bool list = false;
  std::size_t length_bytes = 0;  // size of a list's length, in binary files
};

struct Element
{
  std::string name;
  std::uint64_t count = 0;
  std::vector<Property> properties;
  bool is_vertex() const { return name == "vertex" || name == "vertices"; }
  const Property* find(const std::string& n) const
  {
    for(const Property& p : properties)
      if(p.name == n)
        return &p;
    return nullptr;
  }
};

struct Header
{
  bool binary = false;
  bool big_endian = false;
  std::vector<Element> elements;
  std::size_t vertex_element = 0;
  std::uint64_t vertex_count = 0;
  std::vector<std::string> dropped;   // what CGAL reads but a point set cannot keep
};

// The message of a header that cannot be read, without the file name.
struct Error
{
  std::string what;
};

// The types CGAL's PLY reader knows, with their sizes; 0 for an unknown type.
inline std::size_t type_bytes(const std::string& t)
{
  if(t == "char" || t == "int8" || t == "uchar" || t == "uint8") return 1;
  if(t == "short" || t == "int16" || t == "ushort" || t == "uint16") return 2;
  if(t == "int" || t == "int32" || t == "uint" || t == "uint32" || t == "float" || t == "float32") return 4;
  if(t == "double" || t == "float64") return 8;
  return 0;
}

inline bool is_float_type(const std::string& t) { return t == "float" || t == "float32"; }
inline bool is_double_type(const std::string& t) { return t == "double" || t == "float64"; }

inline std::vector<std::string> tokens_of(const std::string& line)
{
  std::vector<std::string> t;
  std::istringstream iss(line);
  std::string s;
  while(iss >> s)
    t.push_back(s);
  return t;
}

inline std::string quote(const std::string& s) { return "'" + s + "'"; }

// A decimal count: digits only (CGAL's reader would turn "-1" into 2^64 - 1).
inline bool parse_count(const std::string& s, std::uint64_t& n)
{
  if(s.empty() || s.size() > 19 || s.find_first_not_of("0123456789") != std::string::npos)
    return false;
  n = std::stoull(s);
  return true;
}

// Reads the header from the current position of `in` (after the "ply" line's start) up to and
// including end_header, leaving `in` at the first data byte.
inline Header read_header(std::istream& in)
{
  Header h;
  std::string line;
  std::size_t line_number = 0;
  auto next_line = [&] {
    if(!std::getline(in, line))
      return false;
    ++line_number;
    if(!line.empty() && line.back() == '\r')
      line.pop_back();
    return true;
  };
  auto at = [&] { return "header line " + std::to_string(line_number) + ": "; };

  if(!next_line() || tokens_of(line) != std::vector<std::string>{"ply"})
    throw Error{"first line is not 'ply'"};
  // CGAL expects the format on the second line, exactly.
  if(!next_line())
    throw Error{"no format line"};
  std::vector<std::string> t = tokens_of(line);
  if(t.size() != 3 || t[0] != "format")
    throw Error{at() + "expected 'format ascii|binary_little_endian|binary_big_endian 1.0'"};
  if(t[1] == "binary_little_endian")
    h.binary = true;
  else if(t[1] == "binary_big_endian")
    h.binary = h.big_endian = true;
  else if(t[1] != "ascii")
    throw Error{"unknown format " + quote(t[1])};

  bool ended = false;
  while(!ended && next_line())
  {
    t = tokens_of(line);
    if(t.empty())
      throw Error{at() + "empty line"};
    if(t[0] == "comment" || t[0] == "obj_info")
      continue;
    if(t[0] == "end_header" && t.size() == 1)
      ended = true;
    else if(t[0] == "element" && t.size() == 3)
    {
      Element e;
      e.name = t[1];
      if(!parse_count(t[2], e.count))
        throw Error{at() + "bad element count " + quote(t[2])};
      h.elements.push_back(e);
    }
    else if(t[0] == "property" && (t.size() == 3 || (t.size() == 5 && t[1] == "list")))
    {
      if(h.elements.empty())
        throw Error{at() + "property before any element"};
      Property p;
      p.list = t.size() == 5;
      p.type = p.list ? t[3] : t[1];
      p.name = t.back();
      p.bytes = type_bytes(p.type);
      if(p.bytes == 0)
        throw Error{at() + "unsupported property type " + quote(p.type)};
      if(p.list)
      {
        p.length_bytes = type_bytes(t[2]);
        if(p.length_bytes == 0 || is_float_type(t[2]) || is_double_type(t[2]))
          throw Error{at() + "unsupported list length type " + quote(t[2])};
      }
      h.elements.back().properties.push_back(p);
    }
    else
      throw Error{at() + "unexpected " + quote(line)};
  }
  if(!ended)
    throw Error{"no end_header"};

  bool found = false;
  for(std::size_t i = 0; i < h.elements.size(); ++i)
  {
    const Element& e = h.elements[i];
    if(!e.is_vertex())
    {
      if(e.count > 0)
        h.dropped.push_back(std::to_string(e.count) + " items of element " + quote(e.name));
      continue;
    }
    if(found)
      throw Error{"more than one vertex element"};
    found = true;
    h.vertex_element = i;
    h.vertex_count = e.count;
    for(std::size_t j = 0; j < e.properties.size(); ++j)
    {
      const Property& p = e.properties[j];
      for(std::size_t k = 0; k < j; ++k)
        if(e.properties[k].name == p.name)
          throw Error{"two vertex properties are named " + quote(p.name)};
      if(p.name == "point" || p.name == "normal" || p.name == "index")
        throw Error{"a vertex property named " + quote(p.name) + " is not supported"};
      const bool coordinate = p.name == "x" || p.name == "y" || p.name == "z" ||
                              p.name == "nx" || p.name == "ny" || p.name == "nz";
      if(p.list && coordinate)
        throw Error{"vertex property " + quote(p.name) + " is a list"};
      if(p.list)
        h.dropped.push_back("list property " + quote(p.name) + " of the vertices");
    }
  }
  if(!found)
    throw Error{"no vertex element"};

  const Element& v = h.elements[h.vertex_element];
  const Property* xyz[3] = {v.find("x"), v.find("y"), v.find("z")};
  if(!xyz[0] || !xyz[1] || !xyz[2])
    throw Error{"the vertices have no x, y, z properties"};
  const bool floats = is_float_type(xyz[0]->type);
  for(const Property* p : xyz)
    if(!(floats ? is_float_type(p->type) : is_double_type(p->type)))
      throw Error{"the vertex coordinates x, y, z must be all float or all double"};
  const Property* n[3] = {v.find("nx"), v.find("ny"), v.find("nz")};
  if(n[0] && n[1] && n[2])
  {
    for(const Property* p : n)
      if(!(is_float_type(p->type) || (!floats && is_double_type(p->type))))
        throw Error{"the normals nx, ny, nz must be float, or double with double coordinates"};
  }
  else
    for(const Property* p : n)
      if(p)
        h.dropped.push_back("property " + quote(p->name) + " of the vertices (nx, ny, nz go together)");
  return h;
}

// Every element needs at least this many bytes per item: its values in a binary file, a digit and
// a separator per value in an ASCII one (a list takes at least its length).
inline std::uint64_t minimum_item_bytes(const Element& e, bool binary)
{
  std::uint64_t b = 0;
  for(const Property& p : e.properties)
    b += binary ? (p.list ? p.length_bytes : p.bytes) : 2;
  return b;
}

// Refuses counts the file cannot hold, before anything is allocated for them. `data_bytes` is the
// size of the file after end_header.
inline void check_counts(const Header& h, std::uint64_t data_bytes)
{
  // An ASCII file may end without a separator after its last value.
  std::uint64_t budget = h.binary ? data_bytes : data_bytes + 1;
  for(const Element& e : h.elements)
  {
    // An element without properties costs no bytes, but CGAL still loops over its items.
    const std::uint64_t item = std::max<std::uint64_t>(1, minimum_item_bytes(e, h.binary));
    if(e.count > budget / item)
      throw Error{"the header announces " + std::to_string(e.count) + " items of element " + quote(e.name) +
                  ", more than the " + std::to_string(data_bytes) + " bytes of data can hold"};
    budget -= e.count * item;
  }
}

inline bool has_long_lists(const Header& h)
{
  for(const Element& e : h.elements)
    for(const Property& p : e.properties)
      if(p.list && p.length_bytes >= 4)
        return true;
  return false;
}

// CGAL resizes a list to the length it reads before reading its entries: with 32-bit lengths, a
// lying length is up to 16 GB. This walks the data (without converting values) and checks each
// length against the bytes left, and refuses truncated data. `in` is at the first data byte; `end`
// is the file size.
inline void check_list_lengths(const Header& h, std::istream& in, std::uint64_t end)
{
  auto truncated = [&](const Element& e, std::uint64_t item) {
    return Error{"item " + std::to_string(item) + " of element " + quote(e.name) + ": truncated data"};
  };
  auto too_long = [&](const Element& e, const Property& p, std::uint64_t item, const std::string& n) {
    return Error{"item " + std::to_string(item) + " of element " + quote(e.name) + ": list " + quote(p.name) +
                 " has length " + n + ", more than the file holds"};
  };
  for(const Element& e : h.elements)
    for(std::uint64_t i = 0; i < e.count; ++i)
      for(const Property& p : e.properties)
      {
        std::uint64_t entries = 1;
        if(p.list)
        {
          std::uint64_t length = 0;
          if(h.binary)
          {
            unsigned char b[4] = {0, 0, 0, 0};
            // CGAL's reader would take a partly read length from uninitialised bytes.
            if(!in.read(reinterpret_cast<char*>(b), std::streamsize(p.length_bytes)))
              throw truncated(e, i);
            for(std::size_t k = 0; k < p.length_bytes; ++k)
              length = (length << 8) | b[h.big_endian ? k : p.length_bytes - 1 - k];
          }
          else
          {
            std::string s;
            if(!(in >> s))
              throw truncated(e, i);
            // CGAL reads a negative length as a huge unsigned one.
            if(!parse_count(s, length))
              throw Error{"item " + std::to_string(i) + " of element " + quote(e.name) + ": list " + quote(p.name) +
                          " has length " + quote(s)};
          }
          const std::streamoff pos = in.tellg();
          const std::uint64_t left = pos < 0 ? 0 : end - std::uint64_t(pos);
          if(length > (h.binary ? left / p.bytes : left / 2 + 1))
            throw too_long(e, p, i, std::to_string(length));
          entries = length;
        }
        if(h.binary)
          in.seekg(std::streamoff(entries * p.bytes), std::ios::cur);
        else
        {
          std::string s;
          for(std::uint64_t k = 0; k < entries; ++k)
            if(!(in >> s))
              throw truncated(e, i);
        }
        if(!in || (h.binary && std::uint64_t(in.tellg()) > end))
          throw truncated(e, i);
      }
}

} // namespace ply_check
} // namespace io
} // namespace support
} // namespace Nonlocal_smoothing
} // namespace CGAL

#endif // CGAL_NONLOCAL_SMOOTHING_SUPPORT_IO_PLY_HEADER_CHECK_H
