#pragma once
// A list of a file's section spread over the ranks of a run (core/ranks.hpp): its length,
// the total over the ranks, then each rank's own items in rank order, which is gid order
// (sim/domain.hpp). One rank writes its items straight to the section; several send theirs
// to rank 0, one rank after the other, so that the file and the state hash have the bytes
// of the same run on one rank. A collective: every rank calls it, in the same order.
#include <cstdint>
#include <string_view>

#include "core/ranks.hpp"
#include "record/binary_sections.hpp"

namespace demcrete {

template <class WriteMine>
void writeRankParts(ByteWriter& w, const Ranks& ranks, std::size_t mine, WriteMine writeMine) {
  w.u64(std::uint64_t(ranks.sum(std::int64_t(mine))));
  if (ranks.size() == 1) {
    writeMine(w);
    return;
  }
  ByteWriter part;
  writeMine(part);
  ranks.gatherToRoot(part.bytes(), [&](std::string_view bytes) { w.raw(bytes); });
}

}  // namespace demcrete
