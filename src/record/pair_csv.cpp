#include "record/pair_csv.hpp"

#include <fmt/format.h>

#include "record/atomic_file.hpp"

namespace demcrete {

void writePairCsv(const std::filesystem::path& file, const std::vector<PairSample>& samples) {
  AtomicFile out(file);
  auto& s = out.stream();
  s << "step,D,eps,Fn,Fs,M,state,us,theta,Fs_t,M_b\n";
  for (const PairSample& p : samples)
    s << fmt::format(
        "{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{},{:.17g},{:.17g},{:.17g},{:.17g}\n", p.step,
        p.distance, p.strain, p.normalForce, p.shearForce, p.moment, name(p.state),
        p.shearDisplacement, p.rollAngle, p.shearAlongT, p.momentAlongB);
  out.commit();
}

}  // namespace demcrete
