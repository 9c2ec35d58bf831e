#include "detect/incidence.hpp"

namespace demcrete {

Incidence buildIncidence(std::size_t particles, const std::vector<Index>& a,
                         const std::vector<Index>& b) {
  Incidence inc;
  inc.offsets.assign(particles + 1, 0);
  for (std::size_t k = 0; k < a.size(); ++k) {
    ++inc.offsets[a[k] + 1];
    ++inc.offsets[b[k] + 1];
  }
  for (std::size_t i = 0; i < particles; ++i) inc.offsets[i + 1] += inc.offsets[i];
  inc.entries.resize(2 * a.size());
  std::vector<Index> fill(inc.offsets.begin(), inc.offsets.end() - 1);
  // increasing k: each sphere's entries come out sorted by interaction index
  for (std::size_t k = 0; k < a.size(); ++k) {
    inc.entries[fill[a[k]]++] = Index(2 * k);
    inc.entries[fill[b[k]]++] = Index(2 * k + 1);
  }
  return inc;
}

}  // namespace demcrete
