#pragma once
// numpy arrays of the library's vectors: read-only views that keep their owner (the Python
// object holding the vector) alive, read-only copies in sample order, and the interaction
// lists as dicts of arrays.
#include <cstdint>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "core/vec3.hpp"
#include "sim/simulation.hpp"

namespace demcrete::python {

namespace py = pybind11;

static_assert(sizeof(Vec3) == 3 * sizeof(double), "a Vec3 is three packed doubles");

// the array made read-only: a write raises, and numpy refuses to make it writeable again
py::array readOnly(py::array a);

// read-only views without a copy: (n, 3) for vectors, (n,) for scalars; `owner` is the
// array's base, kept alive as long as the array is
py::array viewOf(const std::vector<Vec3>& v, py::handle owner);
template <class T>
py::array viewOf(const std::vector<T>& v, py::handle owner) {
  return readOnly(
      py::array_t<T>({py::ssize_t(v.size())}, {py::ssize_t(sizeof(T))}, v.data(), owner));
}

// read-only copies in sample order: out[sampleIndex[k]] = v[k]
py::array sampleOrder(const std::vector<Vec3>& v, const std::vector<std::uint32_t>& sampleIndex);
py::array sampleOrder(const std::vector<double>& v, const std::vector<std::uint32_t>& sampleIndex);

// the links and the contact list of `sim` as dicts of new arrays (spheres by sample index):
// a, b, state (the code of model/interaction_state.hpp's order), broken, normal_force [N],
// shear_force [N], strain (compression positive), normal (unit, a to b)
py::dict linkArrays(const Simulation& sim);
py::dict contactArrays(const Simulation& sim);

}  // namespace demcrete::python
