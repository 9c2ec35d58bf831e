#include "sim/integrator.hpp"

#include <algorithm>

#include "core/parallel.hpp"
#include "model/link_states.hpp"

#if defined(_OPENMP)
#include <omp.h>
#endif

namespace demcrete {

void integrateChunkScalar(IntegratorChunk& c) {
  double translation[3 * linkBlockSize], rotation[3 * linkBlockSize];
  const bool count = c.dampingWork && c.damping != 0;
  for (std::size_t block = c.begin; block < c.end; block += linkBlockSize) {
    const std::size_t blockEnd = std::min(c.end, block + linkBlockSize);
    for (std::size_t i = block; i < blockEnd; ++i)
      integrateSphere(c.p, c.bodies, c.damping, c.dt, i,
                      count ? translation + 3 * (i - block) : nullptr,
                      count ? rotation + 3 * (i - block) : nullptr);
    if (count) addDampingWork(*c.dampingWork, translation, rotation, blockEnd - block, c.dt);
  }
}

void integrate(Particles& p, const std::vector<Body>& bodies, double damping, double dt,
               SimdPath path, ExactSum* dampingWork, std::size_t begin, std::size_t end) {
  end = std::min(end, p.size());
  const std::size_t n = end - begin;
  void (*chunkFunction)(IntegratorChunk&) = integrateChunkScalar;
#if defined(__x86_64__)
  if (path == SimdPath::avx512) chunkFunction = integrateChunkAvx512;
  if (path == SimdPath::avx2) chunkFunction = integrateChunkAvx2;
#endif
  (void)path;
#pragma omp parallel if (long(n) >= minParallelItems)
  {
#if defined(_OPENMP)
    const std::size_t t = std::size_t(omp_get_thread_num()), threads = omp_get_num_threads();
#else
    const std::size_t t = 0, threads = 1;
#endif
    // thread t takes a run of whole blocks of spheres
    const std::size_t blocks = (n + linkBlockSize - 1) / linkBlockSize;
    ExactSum mine;
    IntegratorChunk c{p,
                      bodies,
                      damping,
                      dt,
                      begin + std::min(n, t * blocks / threads * linkBlockSize),
                      begin + std::min(n, (t + 1) * blocks / threads * linkBlockSize),
                      dampingWork ? &mine : nullptr};
    chunkFunction(c);
    if (dampingWork) {
#pragma omp critical(demcrete_damping)
      dampingWork->add(mine);
    }
  }
}

}  // namespace demcrete
