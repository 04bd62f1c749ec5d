// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

// The file library's names (support/io/) as the tool's code and tests use them, in the tool's
// namespace.

#ifndef CGAL_NONLOCAL_SMOOTH_TOOL_IO_H
#define CGAL_NONLOCAL_SMOOTH_TOOL_IO_H

#include <CGAL/Nonlocal_smoothing/support/io/atomic_file.h>
#include <CGAL/Nonlocal_smoothing/support/io/point_set_io.h>
#include <CGAL/Nonlocal_smoothing/support/io/tile_files.h>

namespace nonlocal_smooth_tool {

namespace io = CGAL::Nonlocal_smoothing::support::io;

using io::Kernel;
using io::Point_3;
using io::Vector_3;
using io::Point_set;
using io::Io_error;
using io::Write_cancelled;
using io::Temporary_file_registry;
using io::write_file_atomically;

using io::File_format;
using io::format_from_path;
using io::format_name;
using io::unsupported_format_message;
using io::Read_info;
using io::read_point_set_file;
using io::properties_not_storable;
using io::write_point_set_stream;
using io::write_point_set_file_atomically;
using io::Ply_point_stream;

using io::Tile_entry;
using io::core_flag;
using io::tile_file;
using io::result_file;
using io::Tile_request;
using io::tile_bytes_per_point;
using io::tiled_run_base_bytes;
using io::Tile_settings_measure;
using io::Tile_plan;
using io::plan_tiles;
using io::assemble_tiles;

} // namespace nonlocal_smooth_tool

#endif // CGAL_NONLOCAL_SMOOTH_TOOL_IO_H
