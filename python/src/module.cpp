// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// cgal_nonlocal_smoothing._core: smooth() on NumPy arrays. Arguments are checked here only as far
// as the C++ types cannot hold them (a negative K, a wrong string); everything else is the
// library's check, so that Python reports the library's message.

#include "command_line_binding.h"
#include "smooth_rows.h"
#include "tiles.h"
#include "watched_run.h"

#include <CGAL/Nonlocal_smoothing/parameters.h>
#include <CGAL/Nonlocal_smoothing/statistics.h>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

namespace py = pybind11;
using namespace pybind11::literals;

namespace CGAL {
namespace Nonlocal_smoothing {
namespace python {
namespace {

std::string type_name(const py::handle& h) { return py::str(py::type::handle_of(h).attr("__name__")); }

// A Python integer (int, numpy integer; not bool), or None.
std::optional<py::int_> optional_index(const py::object& value, const char* name)
{
  if(value.is_none())
    return std::nullopt;
  if(py::isinstance<py::bool_>(value) || !PyIndex_Check(value.ptr()))
    throw py::type_error(std::string("smooth: ") + name + " must be an integer or None, got " + type_name(value));
  return py::int_(py::reinterpret_steal<py::object>(PyNumber_Index(value.ptr())));
}

// An integer argument in [0, max of T], or None.
template <typename T>
std::optional<T> optional_integer(const py::object& value, const char* name, const char* cpp_name)
{
  const std::optional<py::int_> i = optional_index(value, name);
  if(!i)
    return std::nullopt;
  const bool negative = PyObject_RichCompareBool(i->ptr(), py::int_(0).ptr(), Py_LT) == 1;
  const unsigned long long v = negative ? 0 : PyLong_AsUnsignedLongLong(i->ptr());
  const bool overflow = v == (unsigned long long)(-1) && PyErr_Occurred();
  if(overflow)
    PyErr_Clear();
  if(negative || overflow || v > (std::numeric_limits<T>::max)())
    throw py::value_error(std::string("smooth: ") + name + " = " + std::string(py::str(value)) +
                          " is out of the range of the C++ parameter " + cpp_name + ", [0, " +
                          std::to_string((std::numeric_limits<T>::max)()) + "]");
  return static_cast<T>(v);
}

std::optional<double> optional_number(const py::object& value, const char* name)
{
  if(value.is_none())
    return std::nullopt;
  if(py::isinstance<py::bool_>(value) || !PyFloat_Check(value.ptr()) && !PyIndex_Check(value.ptr()) &&
                                          !py::hasattr(value, "__float__"))
    throw py::type_error(std::string("smooth: ") + name + " must be a number or None, got " + type_name(value));
  return value.cast<double>();
}

std::optional<std::string> optional_string(const py::object& value, const char* name)
{
  if(value.is_none())
    return std::nullopt;
  if(!py::isinstance<py::str>(value))
    throw py::type_error(std::string("smooth: ") + name + " must be a string, got " + type_name(value));
  return value.cast<std::string>();
}

Variant parse_variant(const py::object& value)
{
  const std::optional<std::string> v = optional_string(value, "variant");
  if(!v || *v == "default")
    return default_variant;
  if(*v == "improved")
    return Variant::IMPROVED;
  if(*v == "paper")
    return Variant::PAPER;
  throw py::value_error("smooth: variant must be 'default', 'improved' or 'paper', got '" + *v + "'");
}

std::optional<Descriptor_frame> parse_descriptor_frame(const py::object& value)
{
  const std::optional<std::string> v = optional_string(value, "descriptor_frame");
  if(!v)
    return std::nullopt;
  if(*v == "principal_axes")
    return Descriptor_frame::PRINCIPAL_AXES;
  if(*v == "input_axes")
    return Descriptor_frame::INPUT_AXES;
  throw py::value_error("smooth: descriptor_frame must be 'principal_axes' or 'input_axes', got '" + *v + "'");
}

std::optional<Sheet_following> parse_sheet_fits(const py::object& value)
{
  const std::optional<std::string> v = optional_string(value, "sheet_fits");
  if(!v)
    return std::nullopt;
  if(*v == "auto")
    return Sheet_following::FROM_DATA;
  if(*v == "always")
    return Sheet_following::ALWAYS;
  if(*v == "never")
    return Sheet_following::NEVER;
  throw py::value_error("smooth: sheet_fits must be 'auto', 'always' or 'never', got '" + *v + "'");
}

std::optional<int> parse_scheme(const py::object& value)
{
  const std::optional<py::int_> i = optional_index(value, "scheme");
  if(!i)
    return std::nullopt;
  // Any other number goes to the library, which names it an unknown iteration_scheme.
  int overflow = 0;
  const long long v = PyLong_AsLongLongAndOverflow(i->ptr(), &overflow);
  if(overflow != 0 || v < (std::numeric_limits<int>::min)() || v > (std::numeric_limits<int>::max)())
    return 0;
  return int(v);
}

const char* variant_name(Variant v) { return v == Variant::PAPER ? "paper" : "improved"; }

py::dict to_dict(const Stage_times& t)
{
  return py::dict("neighbors"_a = t.neighbors, "descriptors"_a = t.descriptors, "frames"_a = t.frames,
                  "search_index"_a = t.search_index, "update"_a = t.update, "total"_a = t.total());
}

py::dict to_dict(const Statistics& s)
{
  py::list iterations;
  for(const Iteration_statistics& it : s.iterations)
    iterations.append(py::dict("mean_similar_patches"_a = it.mean_similar_patches,
                               "min_similar_patches"_a = it.min_similar_patches,
                               "max_similar_patches"_a = it.max_similar_patches,
                               "mean_displacement"_a = it.mean_displacement,
                               "max_displacement"_a = it.max_displacement,
                               "wide_fits_adopted"_a = it.wide_fits_adopted, "times"_a = to_dict(it.times)));
  return py::dict("variant"_a = variant_name(s.variant), "number_of_points"_a = s.number_of_points,
                  "number_of_distinct_points"_a = s.number_of_distinct_points,
                  "number_of_neighbors"_a = s.number_of_neighbors, "peer_window_size"_a = s.peer_window_size,
                  "sheet_following_fits"_a = s.sheet_following_fits, "wide_fit_size"_a = s.wide_fit_size,
                  "move_fraction"_a = s.move_fraction, "median_noise_excess"_a = s.median_noise_excess,
                  "noise_sigma"_a = s.noise_sigma, "estimated_error_before"_a = s.estimated_error_before,
                  "estimated_error_after"_a = s.estimated_error_after,
                  "estimated_error_full_moves"_a = s.estimated_error_full_moves,
                  "similarity_threshold"_a = s.similarity_threshold,
                  "bounding_box_diagonal"_a = s.bounding_box_diagonal, "iterations_done"_a = s.iterations_done,
                  "interrupted"_a = s.interrupted, "mean_displacement"_a = s.mean_displacement,
                  "mean_similar_patches"_a = s.mean_similar_patches(), "iterations"_a = iterations);
}

// The one copy of the points: a new C-ordered array of the input's dtype, which is then smoothed in
// place. Any strides and either byte order of the input are read by NumPy.
py::array checked_copy(const py::object& points)
{
  if(!py::isinstance<py::array>(points))
    throw py::type_error("smooth: points must be a numpy.ndarray of shape (N, 3) or an open3d.geometry.PointCloud, got " +
                         type_name(points));
  const py::array a = py::reinterpret_borrow<py::array>(points);
  const py::dtype dt = a.dtype();
  const char kind = dt.kind();
  if(kind != 'f' || (dt.itemsize() != 4 && dt.itemsize() != 8))
    throw py::type_error("smooth: points must have dtype float64 or float32, got " + std::string(py::str(py::object(dt))));
  if(a.ndim() != 2 || a.shape(1) != 3)
    throw py::value_error("smooth: points must have shape (N, 3), got " + std::string(py::str(points.attr("shape"))));
  const py::dtype native = dt.itemsize() == 8 ? py::dtype::of<double>() : py::dtype::of<float>();
  return py::module_::import("numpy").attr("array")(a, "dtype"_a = native, "order"_a = "C", "copy"_a = true);
}

// The rows of the result array, taken with the GIL: the work runs without it.
struct Rows
{
  void* data;
  std::size_t n;
  bool is_double;
};

template <typename ConcurrencyTag>
Statistics smooth_rows_of(const Rows& rows, const Request& request, const std::function<bool(double)>& callback)
{
  if(rows.is_double)
    return smooth_rows<ConcurrencyTag>(static_cast<double*>(rows.data), rows.n, request, callback);
  return smooth_rows<ConcurrencyTag>(static_cast<float*>(rows.data), rows.n, request, callback);
}

py::object smooth(const py::object& points, const py::object& variant, const py::object& k,
                  const py::object& iterations, const py::object& radius, const py::object& peer_window,
                  const py::object& sheet_fits, const py::object& wide_fit_size, const py::object& move_fraction,
                  const py::object& theta, const py::object& scheme, const py::object& max_similar,
                  const py::object& descriptor_frame, const py::object& threads, const py::object& progress,
                  bool return_statistics)
{
  Request r;
  r.variant = parse_variant(variant);
  r.number_of_neighbors = optional_integer<unsigned int>(k, "k", "number_of_neighbors");
  r.number_of_iterations = optional_integer<unsigned int>(iterations, "iterations", "number_of_iterations");
  r.neighbor_radius = optional_number(radius, "radius");
  r.peer_window_size = optional_integer<unsigned int>(peer_window, "peer_window", "peer_window_size");
  r.sheet_following = parse_sheet_fits(sheet_fits);
  r.wide_fit_size = optional_integer<unsigned int>(wide_fit_size, "wide_fit_size", "wide_fit_size");
  r.move_fraction = optional_number(move_fraction, "move_fraction");
  r.similarity_threshold = optional_number(theta, "theta");
  r.iteration_scheme = parse_scheme(scheme);
  r.maximum_similar_patches = optional_integer<std::size_t>(max_similar, "max_similar", "maximum_similar_patches");
  r.descriptor_frame = parse_descriptor_frame(descriptor_frame);
  const std::optional<unsigned int> thread_count = optional_integer<unsigned int>(threads, "threads", "threads");
  if(thread_count && *thread_count == 0)
    throw py::value_error("smooth: threads must be at least 1 (or None: all cores)");
  if(!progress.is_none() && !PyCallable_Check(progress.ptr()))
    throw py::type_error("smooth: progress must be callable or None, got " + type_name(progress));

  py::array result = checked_copy(points);
  const Rows rows{result.mutable_data(), std::size_t(result.shape(0)), result.itemsize() == 8};
  const bool sequential = (thread_count && *thread_count == 1) || !parallel_available();
#ifdef CGAL_LINKED_WITH_TBB
  // Process-wide while it lives, as TBB's controls are.
  std::unique_ptr<tbb::global_control> limit;
  if(thread_count && !sequential)
    limit.reset(new tbb::global_control(tbb::global_control::max_allowed_parallelism, *thread_count));
#endif
  const Statistics stats = watched_run(
    [&](const std::function<bool(double)>& callback) {
#ifdef CGAL_LINKED_WITH_TBB
      if(!sequential)
        return smooth_rows_of<CGAL::Parallel_tag>(rows, r, callback);
#endif
      return smooth_rows_of<CGAL::Sequential_tag>(rows, r, callback);
    },
    progress);
  if(return_statistics)
    return py::make_tuple(result, to_dict(stats));
  return std::move(result);
}

const char* smooth_doc = R"doc(smooth(points, *, variant="default", k=None, iterations=None, radius=None, peer_window=None, sheet_fits=None, wide_fit_size=None, move_fraction=None, theta=None, scheme=None, max_similar=None, descriptor_frame=None, threads=None, progress=None, return_statistics=False)

Remove noise from a 3D point cloud while keeping its sharp features, with
CGAL::nonlocal_position_smooth_point_set(); returns the smoothed points.

Parameters
----------
points : numpy.ndarray, shape (N, 3), dtype float64 or float32
    Any memory layout (C or Fortran order, strided views). It is copied once
    into the result, of the same dtype, C-ordered; the input is never changed.
    float32 coordinates are computed in double and rounded at the end.
variant : {"default", "improved", "paper"}
    The filter; "default" is the library's default (the improved variant).
k : int, optional
    number_of_neighbors: the patch size K, the point itself included (>= 3).
    Default: with the improved variant, from the data: 100 (sigma / s)^2 for
    the measured noise sigma and spacing s, within [12, the table], the table
    where the fits do not follow the sheets; with the paper's, the table. The
    table, of the number of distinct points: 50 below 20k, 80 below 40k,
    100 below 80k, 120 above.
iterations : int, optional
    number_of_iterations. Default: 2 with the improved variant, 1 with the
    paper's.
radius : float, optional
    neighbor_radius: also limit patches to this radius, in input units.
    Default 0 (no limit).
peer_window : int, optional
    Improved variant only: peer_window_size (>= K). Default 5K.
sheet_fits : {"auto", "always", "never"}, optional
    Improved variant only: sheet_following, whether the fits follow each
    point's own sheet (keeping thin walls apart). Default "auto": they do
    unless the measured noise is above 2 point spacings on a shape mostly
    smooth at the scale of the noise.
wide_fit_size : int, optional
    Improved variant with the sheet fits only: each point is also fitted on
    its wide_fit_size nearest points, and that fit replaces its own where
    the two agree within the noise (0: none; otherwise > K). Default: 4K
    where K <= 16, 2K where K >= 45, none between and with a radius.
    Where they run the wide fits add about 70% to the time.
move_fraction : float, optional
    Improved variant only: every point is moved by this fraction of its
    smoothed displacement (0 < move_fraction <= 1). Default: from the data,
    1 except on clouds whose noise is below 0.8 point spacing and whose
    noise balls hold much more than the noise (walls, fins or rims thinner
    than the patches), where it is (0.15 / x)^1.5 for the median ball's
    excess x > 0.15 over the noise; the statistics report it
    ("move_fraction", and the ball's residual over the noise,
    "median_noise_excess").
theta : float, optional
    Paper's variant only: similarity_threshold (> 0), in the frame where the
    bounding-box diagonal is 1. Default 0.01.
scheme : {1, 2}, optional
    Paper's variant only: iteration_scheme, 1 recomputes the similar patches
    at every iteration (the default), 2 reuses the first search.
max_similar : int, optional
    Paper's variant only: maximum_similar_patches, 0 (the default) is no cap.
descriptor_frame : {"principal_axes", "input_axes"}, optional
    Paper's variant only. Default "principal_axes".
threads : int, optional
    None: CGAL::Parallel_tag on all cores; 1: CGAL::Sequential_tag; n > 1:
    Parallel_tag with at most n threads (a tbb::global_control, which is
    process-wide while the call runs). The results are bitwise identical.
progress : callable(float) -> bool | None, optional
    Called on the calling thread, about every 0.05 s while the fraction done
    (in [0, 1]) advances. Returning False (any false value but None) cancels
    the run and raises Cancelled; an exception it raises cancels the run and
    is re-raised.
return_statistics : bool
    If true, return (points, statistics) where statistics is a dict of
    CGAL::Nonlocal_smoothing::Statistics.

Raises
------
ValueError
    Bad input or parameter, with the C++ library's message (empty input, not
    more than K distinct points, K < 3, a peer window smaller than K, a
    wide fit size not above K or not below the distinct points, a move
    fraction outside (0, 1], theta <= 0,
    zero iterations, a negative radius, NaN or infinite coordinates, all
    points identical, a parameter of the other variant);
    also a wrong shape, string choice or an integer out of the C++ type's range.
TypeError
    points not a float32/float64 numpy.ndarray, or an argument of the wrong type.
Cancelled
    The progress callable returned False.
KeyboardInterrupt
    Ctrl-C (checked every 0.05 s); the run stops.

The GIL is released while the filter runs.
)doc";

} // namespace
} // namespace python
} // namespace Nonlocal_smoothing
} // namespace CGAL

PYBIND11_MODULE(_core, m)
{
  namespace NLpy = CGAL::Nonlocal_smoothing::python;
  // The docstring starts with its own signature, in Python's terms.
  py::options options;
  options.disable_function_signatures();
  m.doc() = "Non-local smoothing of 3D point clouds (CGAL::nonlocal_position_smooth_point_set) on NumPy arrays.";
  m.attr("__version__") = NONLOCAL_SMOOTHING_VERSION;
  py::register_exception<NLpy::Cancelled>(m, "Cancelled");
  m.def("smooth", &NLpy::smooth, py::arg("points"), py::kw_only(), py::arg("variant") = "default",
        py::arg("k") = py::none(), py::arg("iterations") = py::none(), py::arg("radius") = py::none(),
        py::arg("peer_window") = py::none(), py::arg("sheet_fits") = py::none(),
        py::arg("wide_fit_size") = py::none(), py::arg("move_fraction") = py::none(), py::arg("theta") = py::none(), py::arg("scheme") = py::none(),
        py::arg("max_similar") = py::none(), py::arg("descriptor_frame") = py::none(),
        py::arg("threads") = py::none(), py::arg("progress") = py::none(), py::arg("return_statistics") = false,
        NLpy::smooth_doc);
  NLpy::bind_tiles(m);
  NLpy::bind_command_line(m);
}
