#pragma once
// Loops over fewer items than this run on one thread: below it, the cost of waking and
// joining threads (large when cores are shared) exceeds the work. Results do not depend
// on it: every parallel loop writes only its own slots.
namespace demcrete {
inline constexpr long minParallelItems = 1024;
}
