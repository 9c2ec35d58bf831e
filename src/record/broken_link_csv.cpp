#include "record/broken_link_csv.hpp"

#include <iterator>

#include <fmt/format.h>

namespace demcrete {

std::string brokenLinksCsv(const std::vector<BrokenLink>& links) {
  std::string out = "step,a,b,x,y,z\n";
  auto to = std::back_inserter(out);
  for (const BrokenLink& l : links)
    fmt::format_to(to, "{},{},{},{:.9g},{:.9g},{:.9g}\n", l.step, l.a, l.b, l.midpoint.x,
                   l.midpoint.y, l.midpoint.z);
  return out;
}

}  // namespace demcrete
