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
  for (std::size_t k = c.begin; k < c.end; ++k) {
    if (k % linkBlockSize == 0) {
      prefetchLinkStates(c, k + linkPrefetchDistance);
      if (c.prefetchPartners)
        prefetchLinkPartners(c, k + linkPrefetchDistance, k + linkPrefetchDistance + linkBlockSize);
    }
    evaluateLinkScalar(c, k);
  }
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

// chunk c takes the units [c nu / C, (c + 1) nu / C) of the nu units of linkChunkAlignment links
void ensurePartition(Links& links, std::size_t spheres, int chunks) {
  LinkPartition& part = links.partition;
  const std::size_t n = links.size();
  if (part.chunks == chunks && part.links == n && part.owner.size() == spheres &&
      part.a == links.a.data())
    return;
  part.chunks = chunks;
  part.links = n;
  part.a = links.a.data();
  const std::size_t blocks = (n + linkBlockSize - 1) / linkBlockSize, count = std::size_t(chunks);
  const std::size_t units = (n + linkChunkAlignment - 1) / linkChunkAlignment;
  part.begin.resize(count + 1);
  for (std::size_t c = 0; c <= count; ++c)
    part.begin[c] = std::min(n, c * units / count * linkChunkAlignment);
  part.queues.resize(count);
  part.owner.assign(spheres, LinkPartition::notOwned);
  std::vector<std::uint8_t> touched(spheres, 0);
  for (std::size_t c = 0; c < count; ++c)
    for (std::size_t k = part.begin[c]; k < part.begin[c + 1]; ++k)
      for (const Index i : {links.a[k], links.b[k]}) {
        if (!touched[i]) part.owner[i] = std::uint8_t(c);
        if (touched[i] && part.owner[i] != c) part.owner[i] = LinkPartition::notOwned;
        touched[i] = 1;
      }
  part.notOwnedSpheres.clear();
  for (std::size_t i = 0; i < spheres; ++i)
    if (part.owner[i] == LinkPartition::notOwned) part.notOwnedSpheres.push_back(Index(i));
  part.blockShared.assign(blocks, 0);
  for (std::size_t c = 0; c < count; ++c)
    for (std::size_t k = part.begin[c]; k < part.begin[c + 1]; ++k)
      if (part.owner[links.a[k]] != c || part.owner[links.b[k]] != c)
        part.blockShared[k / linkBlockSize] = 1;
}

}  // namespace

LinkLoopCounts evaluateLinks(Links& links, const LinkLaw& law, Particles& p, double dt,
                             SimdPath path, DissipationSums* dissipated, Index countedFrom) {
  const ChunkFunction evaluateChunk = chunkFunction(path, law);
  const std::size_t spheres = p.size();
  // one chunk per thread (at most notOwned of them), one chunk for few links
  const int chunks = long(links.size()) >= minParallelItems
                         ? std::min(omp_get_max_threads(), int(LinkPartition::notOwned))
                         : 1;
  ensurePartition(links, spheres, chunks);
  LinkPartition& part = links.partition;
  std::vector<LinkLoopCounts> counts(static_cast<std::size_t>(chunks));
  std::vector<DissipationSums> sums(static_cast<std::size_t>(chunks));
  // one parallel region, no barrier inside it: each chunk first zeroes the spheres it owns
#pragma omp parallel num_threads(chunks)
  for (int c = omp_get_thread_num(); c < chunks; c += omp_get_num_threads()) {
    if (chunks == 1) {
      std::fill(p.force.begin(), p.force.end(), Vec3{});
      std::fill(p.torque.begin(), p.torque.end(), Vec3{});
    } else {
      for (std::size_t i = 0; i < spheres; ++i)
        if (part.owner[i] == c) p.force[i] = p.torque[i] = {};
    }
    part.queues[std::size_t(c)].clear();
    LinkChunk chunk{links,
                    law,
                    p,
                    dt,
                    part.begin[std::size_t(c)],
                    part.begin[std::size_t(c) + 1],
                    std::uint8_t(c),
                    part.owner.data(),
                    part.blockShared.data(),
                    &part.queues[std::size_t(c)],
                    {},
                    countedFrom,
                    spheres >= partnerPrefetchSpheres,
                    {}};
    evaluateChunk(chunk);
    counts[std::size_t(c)] = chunk.counts;
    sums[std::size_t(c)] = chunk.dissipated;
  }
  // the spheres no chunk owns: from zero, every chunk's queue in chunk order (link order)
  for (const Index i : part.notOwnedSpheres) p.force[i] = p.torque[i] = {};
  for (const std::vector<QueuedForce>& queue : part.queues)
    for (const QueuedForce& e : queue) {
      if (e.sideB)
        p.force[e.sphere] += e.force;
      else
        p.force[e.sphere] -= e.force;
      p.torque[e.sphere] += e.torque;
    }
  // exact sums: the chunks' split changes nothing
  if (dissipated)
    for (const DissipationSums& s : sums) dissipated->add(s);
  LinkLoopCounts total;
  for (const LinkLoopCounts& c : counts) {
    total.laneLinks += c.laneLinks;
    total.scalarLinks += c.scalarLinks;
  }
  return total;
}

}  // namespace demcrete
