#include "arrays.hpp"

#include "sim/interaction_forces.hpp"

namespace demcrete::python {

namespace {

// the columns both interaction lists share, filled from one list
template <class List, class Broken, class RestLength>
py::dict interactionArrays(const List& list, const Particles& p, Broken broken,
                           RestLength restLength) {
  const py::ssize_t n = py::ssize_t(list.size());
  py::array_t<std::int64_t> a(n), b(n);
  py::array_t<std::uint8_t> state(n);
  py::array_t<bool> isBroken(n);
  py::array_t<double> normalForce(n), shearForce(n), strain(n), normal({n, py::ssize_t(3)});
  auto A = a.mutable_unchecked<1>();
  auto B = b.mutable_unchecked<1>();
  auto S = state.mutable_unchecked<1>();
  auto K = isBroken.mutable_unchecked<1>();
  auto Fn = normalForce.mutable_unchecked<1>();
  auto Fs = shearForce.mutable_unchecked<1>();
  auto E = strain.mutable_unchecked<1>();
  auto N = normal.mutable_unchecked<2>();
  for (py::ssize_t k = 0; k < n; ++k) {
    const Index i = list.a[k], j = list.b[k];
    A(k) = p.sampleIndex[i];
    B(k) = p.sampleIndex[j];
    S(k) = std::uint8_t(list.results.state[k]);
    K(k) = broken(std::size_t(k));
    // the shear force as the snapshots give it: the force on b less its part along n
    const Vec3 branch = p.position[j] - p.position[i];
    const double distance = norm(branch);
    const Vec3 u = (1.0 / distance) * branch;
    const Vec3 f = forceOnB(list, std::size_t(k));
    Fn(k) = list.results.normalForce[k];
    Fs(k) = norm(f - dot(f, u) * u);
    const double rest = restLength(std::size_t(k), i, j);
    E(k) = (rest - distance) / rest;
    N(k, 0) = u.x;
    N(k, 1) = u.y;
    N(k, 2) = u.z;
  }
  py::dict d;
  d["a"] = a;
  d["b"] = b;
  d["state"] = state;
  d["broken"] = isBroken;
  d["normal_force"] = normalForce;
  d["shear_force"] = shearForce;
  d["strain"] = strain;
  d["normal"] = normal;
  return d;
}

}  // namespace

py::array readOnly(py::array a) {
  a.attr("setflags")(py::arg("write") = false);
  return a;
}

py::array viewOf(const std::vector<Vec3>& v, py::handle owner) {
  const auto size = py::ssize_t(sizeof(double));
  return readOnly(py::array_t<double>({py::ssize_t(v.size()), py::ssize_t(3)}, {3 * size, size},
                                      &v.data()->x, owner));
}

py::array sampleOrder(const std::vector<Vec3>& v, const std::vector<std::uint32_t>& sampleIndex) {
  py::array_t<double> out({py::ssize_t(v.size()), py::ssize_t(3)});
  double* data = out.mutable_data();
  for (std::size_t k = 0; k < v.size(); ++k) {
    double* row = data + 3 * std::size_t(sampleIndex[k]);
    row[0] = v[k].x;
    row[1] = v[k].y;
    row[2] = v[k].z;
  }
  return readOnly(out);
}

py::array sampleOrder(const std::vector<double>& v, const std::vector<std::uint32_t>& sampleIndex) {
  py::array_t<double> out(py::ssize_t(v.size()));
  double* data = out.mutable_data();
  for (std::size_t k = 0; k < v.size(); ++k) data[sampleIndex[k]] = v[k];
  return readOnly(out);
}

py::dict linkArrays(const Simulation& sim) {
  const Links& links = sim.links;
  return interactionArrays(
      links, sim.particles, [&](std::size_t k) { return links.state.broken(k); },
      [&](std::size_t k, Index, Index) { return links.state.get(k).normal.dEq; });
}

py::dict contactArrays(const Simulation& sim) {
  const Particles& p = sim.particles;
  return interactionArrays(
      sim.contacts, p, [](std::size_t) { return false; },
      [&](std::size_t, Index i, Index j) { return p.radius[i] + p.radius[j]; });
}

}  // namespace demcrete::python
