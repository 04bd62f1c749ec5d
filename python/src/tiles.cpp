// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The first and last steps of a run in tiles through files (the IO library's tile_files.h), for the
// package's smooth_tiled(), which runs the middle step, smooth() of each tile, as Dask tasks.

#include "tiles.h"

#include <nonlocal_smooth_tool/smooth.h>
#include <nonlocal_smooth_tool/io.h>

#include <CGAL/Nonlocal_smoothing/support/compiled_pipelines.h>

#include <pybind11/stl.h>

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace py = pybind11;
using namespace pybind11::literals;

namespace CGAL {
namespace Nonlocal_smoothing {
namespace python {
namespace {

namespace T = nonlocal_smooth_tool;

// What a Python dict carries of a plan: what assemble_tiles() and the tasks need.
py::dict plan_to_dict(const T::Tile_plan& plan)
{
  return py::dict("points"_a = plan.points, "binary_input"_a = plan.binary_input, "dropped"_a = plan.dropped,
                  "tile_points"_a = plan.tile_points, "k"_a = plan.settings.k, "peer_window"_a = plan.settings.window,
                  "sheet_fits"_a = plan.settings.sheet_fits ? "always" : "never", "wide_fit_size"_a = plan.settings.wide_k,
                  "move_fraction"_a = plan.settings.move_fraction,
                  "median_noise_excess"_a = plan.settings.median_noise_excess,
                  "iterations"_a = plan.settings.iterations, "halo"_a = plan.settings.halo, "reach"_a = plan.reach);
}

T::Tile_plan plan_from_dict(const py::dict& d)
{
  T::Tile_plan plan;
  plan.points = d["points"].cast<std::uint64_t>();
  plan.reach = d["reach"].cast<std::vector<std::size_t>>();
  return plan;
}

#ifdef CGAL_LINKED_WITH_TBB
typedef CGAL::Parallel_tag Tile_settings_tag;
#else
typedef CGAL::Sequential_tag Tile_settings_tag;
#endif

py::dict plan_tiles(const std::string& input, const std::string& dir, std::size_t tile_points,
                    std::optional<unsigned int> k, std::optional<unsigned int> peer_window,
                    std::optional<unsigned int> wide_fit_size, unsigned int iterations)
{
  T::Tile_request request;
  request.tile_points = tile_points;
  T::Tile_plan plan;
  {
    py::gil_scoped_release release;
    plan = T::plan_tiles(input, dir, request, [&](const std::vector<Eigen::Vector3d>& core, std::size_t n) {
      return internal::measure_tile_settings<Tile_settings_tag>(core, n, k.value_or(0u), peer_window.value_or(0u), iterations,
                                                  Sheet_following::FROM_DATA, 0., wide_fit_size);
    });
  }
  return plan_to_dict(plan);
}

void assemble_tiles(const std::string& dir, const py::dict& plan, const std::string& output, bool binary)
{
  const T::Tile_plan p = plan_from_dict(plan);
  py::gil_scoped_release release;
  T::assemble_tiles(dir, p, output, binary);
}

} // namespace

void bind_tiles(py::module_& m)
{
  // The tool's errors (unreadable files, requests that cannot be met) as Python's.
  py::register_exception_translator([](std::exception_ptr p) {
    try
    {
      if(p)
        std::rethrow_exception(p);
    }
    catch(const T::Io_error& e)
    {
      PyErr_SetString(PyExc_OSError, e.what());
    }
  });
  m.def("_plan_tiles", &plan_tiles, py::arg("input"), py::arg("dir"), py::arg("tile_points"), py::arg("k"),
        py::arg("peer_window"), py::arg("wide_fit_size"), py::arg("iterations"),
        "Cuts the PLY file `input` into tiles and writes their files into `dir` (the first step of "
        "smooth_tiled()); returns the plan as a dict.");
  m.def("_assemble_tiles", &assemble_tiles, py::arg("dir"), py::arg("plan"), py::arg("output"), py::arg("binary"),
        "Writes the PLY file `output` from the tiles' result files in `dir` (the last step of smooth_tiled()).");
}

} // namespace python
} // namespace Nonlocal_smoothing
} // namespace CGAL

namespace nonlocal_smooth_tool {

// The tile settings of the tool's command line in the module (nonlocal_smooth_tool/smooth.h): here,
// with the instantiation that _plan_tiles() uses; the tool's options limit its threads.
Tile_settings tile_settings(const std::vector<Eigen::Vector3d>& core, std::size_t n, const Smoothing_options& options)
{
  namespace NL = CGAL::Nonlocal_smoothing;
  const NL::support::Thread_limit limit(options.sequential ? std::optional<unsigned int>(1u) : options.threads);
  return NL::internal::measure_tile_settings<NL::python::Tile_settings_tag>(
    core, n, options.neighbors.value_or(0u), options.peer_window.value_or(0u),
    options.iterations.value_or(NL::default_number_of_iterations(options.chosen_variant())),
    options.sheet_following.value_or(NL::Sheet_following::FROM_DATA), options.radius.value_or(0.),
    options.wide_fit_size, options.move_fraction);
}

} // namespace nonlocal_smooth_tool
