#include "sim/link_loop.hpp"

#include <algorithm>

#if defined(_OPENMP)
#include <omp.h>
#else
inline int omp_get_max_threads() { return 1; }
inline int omp_get_num_threads() { return 1; }
inline int omp_get_thread_num() { return 0; }
#endif

#include "core/parallel.hpp"
#include "sim/link_chunk.hpp"

namespace demcrete {

void evaluateLinkChunkScalar(LinkChunk& c) {
  for (std::size_t k = c.begin; k < c.end; ++k) evaluateLinkScalar(c, k);
  c.counts.scalarLinks += c.end - c.begin;
}

namespace {

using ChunkFunction = void (*)(LinkChunk&);

ChunkFunction chunkFunction(SimdPath path, const LinkLaw& law) {
  // the lanes follow plastic unloading only
  if (law.normalLaw.unloading != CompactionUnloading::plastic) return evaluateLinkChunkScalar;
#if defined(__x86_64__)
  if (path == SimdPath::avx512) return evaluateLinkChunkAvx512;
  if (path == SimdPath::avx2) return evaluateLinkChunkAvx2;
#endif
  (void)path;
  return evaluateLinkChunkScalar;
}

// thread t takes the blocks [t nb / T, (t + 1) nb / T) of the nb blocks of links; a sphere
// that links of two threads touch is shared
void ensurePartition(Links& links, std::size_t spheres, int threads) {
  LinkPartition& part = links.partition;
  const std::size_t n = links.size();
  if (part.threads == threads && part.links == n && part.shared.size() == spheres &&
      part.a == links.a.data())
    return;
  part.threads = threads;
  part.links = n;
  part.a = links.a.data();
  const std::size_t blocks = (n + linkBlockSize - 1) / linkBlockSize, t = std::size_t(threads);
  part.begin.resize(t + 1);
  for (std::size_t i = 0; i <= t; ++i) part.begin[i] = std::min(n, i * blocks / t * linkBlockSize);
  part.queues.resize(t);
  part.shared.assign(spheres, 0);
  part.blockShared.assign(blocks, 0);
  if (threads == 1) return;
  std::vector<int> owner(spheres, -1);
  for (std::size_t thread = 0; thread < t; ++thread)
    for (std::size_t k = part.begin[thread]; k < part.begin[thread + 1]; ++k)
      for (const Index i : {links.a[k], links.b[k]}) {
        if (owner[i] < 0) owner[i] = int(thread);
        if (owner[i] != int(thread)) part.shared[i] = 1;
      }
  for (std::size_t k = 0; k < n; ++k)
    if (part.shared[links.a[k]] || part.shared[links.b[k]]) part.blockShared[k / linkBlockSize] = 1;
}

}  // namespace

LinkLoopCounts evaluateLinks(Links& links, const LinkLaw& law, Particles& p, double dt,
                             SimdPath path) {
  const ChunkFunction evaluateChunk = chunkFunction(path, law);
  const long n = long(links.size()), spheres = long(p.size());
  const int threads = n >= minParallelItems ? omp_get_max_threads() : 1;
  LinkLoopCounts total;
#pragma omp parallel num_threads(threads)
  {
#pragma omp single
    ensurePartition(links, std::size_t(spheres), omp_get_num_threads());
    // the forces start from zero (the gather adds contacts and plates after the links)
#pragma omp for schedule(static)
    for (long i = 0; i < spheres; ++i) {
      p.force[i] = {};
      p.torque[i] = {};
    }
    const LinkPartition& part = links.partition;
    const std::size_t t = std::size_t(omp_get_thread_num());
    std::vector<QueuedForce>& queue = links.partition.queues[t];
    queue.clear();
    LinkChunk chunk{links,
                    law,
                    p,
                    dt,
                    part.begin[t],
                    part.begin[t + 1],
                    part.threads > 1 ? part.shared.data() : nullptr,
                    &queue,
                    {}};
    evaluateChunk(chunk);
#pragma omp critical(demcrete_link_counts)
    {
      total.laneLinks += chunk.counts.laneLinks;
      total.scalarLinks += chunk.counts.scalarLinks;
    }
#pragma omp barrier
    // the shared spheres: every thread's queue in thread order, which is link order
#pragma omp single
    for (const std::vector<QueuedForce>& q : links.partition.queues)
      for (const QueuedForce& e : q) {
        if (e.sideB)
          p.force[e.sphere] += e.force;
        else
          p.force[e.sphere] -= e.force;
        p.torque[e.sphere] += e.torque;
      }
  }
  return total;
}

}  // namespace demcrete
