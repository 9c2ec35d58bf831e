#include "sim/integrator.hpp"

#include <algorithm>

#include "core/parallel.hpp"
#include "model/link_states.hpp"

#if defined(_OPENMP)
#include <omp.h>
#endif

namespace demcrete {

void integrate(Particles& p, const std::vector<Body>& bodies, double damping, double dt,
               SimdPath path) {
  const std::size_t n = p.size();
  void (*chunkFunction)(IntegratorChunk&) = nullptr;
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
    // thread t takes a run of whole blocks of spheres, so that lanes start aligned
    const std::size_t blocks = (n + linkBlockSize - 1) / linkBlockSize;
    IntegratorChunk c{p,
                      bodies,
                      damping,
                      dt,
                      std::min(n, t * blocks / threads * linkBlockSize),
                      std::min(n, (t + 1) * blocks / threads * linkBlockSize)};
    if (chunkFunction)
      chunkFunction(c);
    else
      for (std::size_t i = c.begin; i < c.end; ++i) integrateSphere(p, bodies, damping, dt, i);
  }
}

}  // namespace demcrete
