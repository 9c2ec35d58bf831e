// The cylinder confined by a fluid pressure through a membrane (M1, model/membrane_boundary.hpp)
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <numbers>

#include "boundary/specimen_geometry.hpp"
#include "checkpoint_fixture.hpp"
#include "sim/membrane_loop.hpp"

namespace demcrete::test {
namespace {

ProtocolConfig membraneTriaxial(double confinement, double strainLimit) {
  ProtocolConfig c = protocolOf("triaxial");
  c.confinement = confinement;
  c.axial_strain_limit = strainLimit;
  return c;
}

ConfinementConfig withMembrane() {
  ConfinementConfig c;
  c.membrane = true;
  if (const char* k = std::getenv("EM_T")) c.stiffness = std::atof(k);
  return c;
}

TEST(MembraneRuns, Explore) {
  const ProtocolConfig c = membraneTriaxial(10e6, 2e-3);
  LabInMemory lab(c, Material{}, tinyCylinder(), 50, withMembrane(), c.confinement);
  const MembraneBoundary& m = *lab.sim().membrane;
  std::printf("nodes %zu radius %g dt %g\n", m.size(), m.membrane.nodeRadius, lab.sim().timeStep());
  lab.start();
  for (int k = 0; k < 30000 && !lab.runner().done(); ++k) {
    lab.runner().advance();
    if (k % 1000 == 0 || k < 5) {
      double vmax = 0, fmax = 0, rmin = 1, rmax = 0;
      for (std::size_t j = 0; j < m.size(); ++j) {
        vmax = std::max(vmax, norm(m.velocity[j]));
        fmax = std::max(fmax, norm(m.force[j]));
        const double r = std::hypot(m.position[j].x - 0.01, m.position[j].z - 0.01);
        rmin = std::min(rmin, r); rmax = std::max(rmax, r);
      }
      std::fprintf(stderr, "step %lld p %g vmax %g fmax %g r %g..%g contacts %zu mass %g\n",
                   (long long)lab.sim().steps(), m.pressure, vmax, fmax, rmin, rmax, m.contacts.size(), m.mass[100]);
    }
  }
  lab.runToEnd();
  const RunLog& log = lab.runner().log();
  for (std::size_t k = 0; k < log.rows.size(); k += log.rows.size() / 10 + 1)
    std::printf("row %zu s %g %g %g e %g %g R %g\n", k, log.rows[k].stress[0], log.rows[k].stress[1],
                log.rows[k].stress[2], log.rows[k].strain[0], log.rows[k].strain[1],
                log.rows[k].bodies[2].radius);
  std::printf("steps %lld dt %g contacts %zu\n", (long long)lab.sim().steps(), lab.sim().timeStep(),
              m.contacts.size());
}

}  // namespace
}  // namespace demcrete::test
