#include "sim/domain.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <span>
#include <stdexcept>

#include "detect/body_detection.hpp"
#include "detect/incidence.hpp"
#include "model/link_states.hpp"
#include "sim/sphere_record.hpp"

namespace demcrete {

namespace {

// a box around points, and whether a point is within `reach` of it
struct Bounds {
  Vec3 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
          std::numeric_limits<double>::infinity()};
  Vec3 hi = -1.0 * lo;
  void add(const Vec3& x) {
    lo = {std::min(lo.x, x.x), std::min(lo.y, x.y), std::min(lo.z, x.z)};
    hi = {std::max(hi.x, x.x), std::max(hi.y, x.y), std::max(hi.z, x.z)};
  }
  bool near(const Vec3& x, double reach) const {
    return x.x >= lo.x - reach && x.x <= hi.x + reach && x.y >= lo.y - reach &&
           x.y <= hi.y + reach && x.z >= lo.z - reach && x.z <= hi.z + reach;
  }
};

// the halo's margin over the farthest partner: the box test's rounding, many times over
constexpr double haloMargin = 1e-6;

// Cells of side at least the halo over every sphere, and the cells that hold each rank's own
// spheres (a bitset per rank): a sphere within the halo of one of rank r's lies in one of the
// 27 cells around a cell of r's, so only those spheres go to r (a box around a run of the
// Morton order can hold most of the sample)
class OwnCells {
 public:
  // most cells the grid takes (its side grows beyond the halo above it): 8 MB of bits a rank
  static constexpr std::uint64_t maxCells = std::uint64_t(1) << 26;

  OwnCells(const std::vector<double>& boxes, double halo, const Ranks& ranks) {
    lo_ = Vec3{1, 1, 1} * std::numeric_limits<double>::infinity();
    Vec3 hi = -1.0 * lo_;
    for (std::size_t r = 0; r < std::size_t(ranks.size()); ++r) {
      if (boxes[6 * r] > boxes[6 * r + 3]) continue;  // no sphere of its own
      lo_ = {std::min(lo_.x, boxes[6 * r]), std::min(lo_.y, boxes[6 * r + 1]),
             std::min(lo_.z, boxes[6 * r + 2])};
      hi = {std::max(hi.x, boxes[6 * r + 3]), std::max(hi.y, boxes[6 * r + 4]),
            std::max(hi.z, boxes[6 * r + 5])};
    }
    side_ = halo;
    const Vec3 extent = hi - lo_;
    for (;;) {
      for (int a = 0; a < 3; ++a)
        n_[a] =
            std::max<std::int64_t>(1, std::int64_t(std::floor(component(extent, a) / side_)) + 1);
      if (std::uint64_t(n_[0] * n_[1] * n_[2]) <= maxCells) break;
      side_ *= 2;
    }
    words_ = (std::size_t(n_[0] * n_[1] * n_[2]) + 63) / 64;
  }
  // the cell of x, each index in [0, n)
  std::array<std::int64_t, 3> cellOf(const Vec3& x) const {
    std::array<std::int64_t, 3> c;
    for (int a = 0; a < 3; ++a)
      c[std::size_t(a)] = std::clamp<std::int64_t>(
          std::int64_t(std::floor((component(x, a) - component(lo_, a)) / side_)), 0, n_[a] - 1);
    return c;
  }
  std::uint64_t index(std::int64_t x, std::int64_t y, std::int64_t z) const {
    return std::uint64_t((x * n_[1] + y) * n_[2] + z);
  }
  std::size_t words() const { return words_; }
  // rank r's bits in `all` (every rank's words, rank after rank): a cell near c holds one
  // of its own spheres
  bool near(const std::vector<std::uint64_t>& all, std::size_t r,
            const std::array<std::int64_t, 3>& c) const {
    const std::uint64_t* bits = all.data() + r * words_;
    for (std::int64_t x = std::max<std::int64_t>(0, c[0] - 1); x <= std::min(n_[0] - 1, c[0] + 1);
         ++x)
      for (std::int64_t y = std::max<std::int64_t>(0, c[1] - 1); y <= std::min(n_[1] - 1, c[1] + 1);
           ++y)
        for (std::int64_t z = std::max<std::int64_t>(0, c[2] - 1);
             z <= std::min(n_[2] - 1, c[2] + 1); ++z) {
          const std::uint64_t k = index(x, y, z);
          if (bits[k / 64] >> (k % 64) & 1) return true;
        }
    return false;
  }

 private:
  Vec3 lo_;
  double side_;
  std::array<std::int64_t, 3> n_{};
  std::size_t words_ = 0;
};

}  // namespace

int Domain::ownerOf(std::uint32_t g) const {
  return int(std::upper_bound(firstGid.begin(), firstGid.end(), g) - firstGid.begin()) - 1;
}

std::vector<std::uint32_t> evenSplit(std::size_t spheres, int ranks) {
  std::vector<std::uint32_t> first(std::size_t(ranks) + 1);
  for (int r = 0; r < ranks; ++r)
    first[std::size_t(r)] = std::uint32_t(spheres * std::size_t(r) / std::size_t(ranks) /
                                          linkBlockSize * linkBlockSize);
  first.back() = std::uint32_t(spheres);
  return first;
}

std::vector<std::uint32_t> localSpheres(const std::vector<Vec3>& position,
                                        const std::vector<std::uint32_t>& firstGid, int rank,
                                        double halo) {
  const std::uint32_t lo = firstGid[std::size_t(rank)], hi = firstGid[std::size_t(rank) + 1];
  Bounds own;
  for (std::uint32_t g = lo; g < hi; ++g) own.add(position[g]);
  std::vector<std::uint32_t> local;
  for (std::uint32_t g = 0; g < position.size(); ++g)
    if ((g >= lo && g < hi) || own.near(position[g], halo)) local.push_back(g);
  return local;
}

void keepOwnLinks(const Domain& d, Links& links) {
  std::size_t kept = 0;
  for (std::size_t k = 0; k < links.size(); ++k) {
    if (!d.owned(links.a[k]) && !d.owned(links.b[k])) continue;
    links.a[kept] = links.a[k];
    links.b[kept] = links.b[k];
    links.state.set(kept, links.state.get(k));
    links.results.normalForce[kept] = links.results.normalForce[k];
    links.results.state[kept] = links.results.state[k];
    ++kept;
  }
  links.a.resize(kept);
  links.b.resize(kept);
  links.state.resize(kept);
  links.results.resize(kept);
  links.partition = LinkPartition{};
}

double haloWidth(const Particles& p, const Links& links, double skin, const Ranks& ranks) {
  double largest = 0, longest = 0;
  for (double r : p.radius) largest = std::max(largest, r);
  for (std::size_t k = 0; k < links.size(); ++k)
    longest = std::max(longest, norm(p.position[links.b[k]] - p.position[links.a[k]]));
  const double width = std::max(2.0 * largest + skin, longest);
  return ranks.max(width) * (1.0 + haloMargin);
}

void refreshHalo(Domain& d, Particles& p, Links& links, Contacts& contacts,
                 BodyContacts& bodyContacts, std::vector<std::uint32_t>& perSphere, double halo,
                 MembraneContacts* membraneContacts) {
  const auto start = std::chrono::steady_clock::now();
  const Ranks& ranks = *d.ranks;
  const auto n = std::size_t(ranks.size()), me = std::size_t(ranks.rank());
  d.halo = halo;
  // every rank's box of its own spheres
  Bounds own;
  for (Index i = d.ownedBegin; i < d.ownedEnd; ++i) own.add(p.position[i]);
  const std::vector<double> boxes = ranks.allGather(
      std::vector<double>{own.lo.x, own.lo.y, own.lo.z, own.hi.x, own.hi.y, own.hi.z});
  // an own sphere goes to rank r if it is within the halo of r's box and in a cell next to
  // one of r's own (OwnCells), or if a link or a contact joins it to one of r's spheres (so
  // that every interaction finds both its spheres on both its ranks, at any step: a resume's
  // or a migration's refresh comes between two rebuilds)
  const OwnCells cells(boxes, halo, ranks);
  std::vector<std::uint64_t> mine(cells.words(), 0);
  std::vector<std::array<std::int64_t, 3>> cellOfOwn(d.ownedEnd - d.ownedBegin);
  for (Index i = d.ownedBegin; i < d.ownedEnd; ++i) {
    const std::array<std::int64_t, 3> c = cells.cellOf(p.position[i]);
    cellOfOwn[i - d.ownedBegin] = c;
    const std::uint64_t k = cells.index(c[0], c[1], c[2]);
    mine[k / 64] |= std::uint64_t(1) << (k % 64);
  }
  const std::vector<std::uint64_t> all = ranks.allGather(std::span<const std::uint64_t>(mine));
  std::vector<std::vector<std::uint8_t>> needed(n);
  for (std::size_t r = 0; r < n; ++r) {
    if (r == me) continue;
    needed[r].assign(d.ownedEnd - d.ownedBegin, 0);
    Bounds box;
    box.lo = {boxes[6 * r], boxes[6 * r + 1], boxes[6 * r + 2]};
    box.hi = {boxes[6 * r + 3], boxes[6 * r + 4], boxes[6 * r + 5]};
    if (box.lo.x > box.hi.x) continue;  // no sphere of its own
    for (Index i = d.ownedBegin; i < d.ownedEnd; ++i)
      needed[r][i - d.ownedBegin] =
          box.near(p.position[i], halo) && cells.near(all, r, cellOfOwn[i - d.ownedBegin]);
  }
  auto partners = [&](const std::vector<Index>& as, const std::vector<Index>& bs) {
    for (std::size_t k = 0; k < as.size(); ++k) {
      const Index a = as[k], b = bs[k];
      if (d.owned(a) && !d.owned(b)) needed[std::size_t(d.ownerOf(d.gid[b]))][a - d.ownedBegin] = 1;
      if (d.owned(b) && !d.owned(a)) needed[std::size_t(d.ownerOf(d.gid[a]))][b - d.ownedBegin] = 1;
    }
  };
  partners(links.a, links.b);
  partners(contacts.a, contacts.b);
  std::vector<std::string> send(n);
  for (std::size_t r = 0; r < n; ++r) {
    if (r == me) continue;
    for (Index i = d.ownedBegin; i < d.ownedEnd; ++i) {
      if (!needed[r][i - d.ownedBegin]) continue;
      putRaw(send[r], recordOf(p, d.gid[i], i));
    }
    d.haloBytesSent += send[r].size();
  }
  const std::vector<std::string> received = ranks.exchange(send);

  // the new local spheres: the ghosts of lower ranks, the own ones, the ghosts of higher ranks
  // (each rank's records in gid order, so all of them in gid order)
  Particles next;
  std::vector<std::uint32_t> nextGid, nextPerSphere;
  std::vector<Index> receiveBegin(n, 0), receiveEnd(n, 0);
  auto add = [&](const SphereRecord& s, std::uint32_t count) {
    nextGid.push_back(s.gid);
    append(next, s);
    nextPerSphere.push_back(count);
  };
  auto appendReceived = [&](std::size_t r) {
    receiveBegin[r] = Index(nextGid.size());
    const std::string& bytes = received[r];
    for (std::size_t at = 0; at < bytes.size();) add(takeRaw<SphereRecord>(bytes, at), 0);
    receiveEnd[r] = Index(nextGid.size());
  };
  for (std::size_t r = 0; r < me; ++r) appendReceived(r);
  const Index ownedBegin = Index(nextGid.size());
  for (Index i = d.ownedBegin; i < d.ownedEnd; ++i) {
    add(recordOf(p, d.gid[i], i), perSphere[i]);
    next.force.back() = p.force[i];
    next.torque.back() = p.torque[i];
  }
  const Index ownedEnd = Index(nextGid.size());
  for (std::size_t r = me + 1; r < n; ++r) appendReceived(r);

  // old local index -> new (gid order kept, so every sorted list stays sorted)
  constexpr Index gone = std::numeric_limits<Index>::max();
  std::vector<Index> renumber(p.size(), gone);
  for (std::size_t i = 0, j = 0; i < p.size(); ++i) {
    while (j < nextGid.size() && nextGid[j] < d.gid[i]) ++j;
    if (j < nextGid.size() && nextGid[j] == d.gid[i]) renumber[i] = Index(j);
  }
  for (std::size_t k = 0; k < links.size(); ++k) {
    links.a[k] = renumber[links.a[k]];
    links.b[k] = renumber[links.b[k]];
    if (links.a[k] == gone || links.b[k] == gone)
      throw std::logic_error("refreshHalo: a link's sphere left the halo");
  }
  links.partition = LinkPartition{};
  // a contact with no own sphere is no longer this rank's (another rank's alone)
  Contacts kept;
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    const Index a = renumber[contacts.a[k]], b = renumber[contacts.b[k]];
    if (a == gone || b == gone) continue;
    if (!(a >= ownedBegin && a < ownedEnd) && !(b >= ownedBegin && b < ownedEnd)) continue;
    kept.a.push_back(a);
    kept.b.push_back(b);
    kept.state.push_back(contacts.state[k]);
    const InteractionResults& from = contacts.results;
    InteractionResults& to = kept.results;
    to.forceOnB.push_back(from.forceOnB[k]);
    to.torqueOnA.push_back(from.torqueOnA[k]);
    to.torqueOnB.push_back(from.torqueOnB[k]);
    to.normalForce.push_back(from.normalForce[k]);
    to.state.push_back(from.state[k]);
  }
  contacts = std::move(kept);
  for (Index& a : bodyContacts.a) a = renumber[a];
  if (membraneContacts)
    for (Index& a : membraneContacts->a) a = renumber[a];

  p = std::move(next);
  // (a refresh may come between two rebuilds: a resume's, a migration's)
  contacts.incidence = buildIncidence(p.size(), contacts.a, contacts.b);
  bodyContacts.incidence = bodyIncidence(p.size(), bodyContacts.a);
  if (membraneContacts) membraneContacts->incidence = bodyIncidence(p.size(), membraneContacts->a);
  perSphere = std::move(nextPerSphere);
  d.gid = std::move(nextGid);
  d.ownedBegin = ownedBegin;
  d.ownedEnd = ownedEnd;
  d.receiveBegin = std::move(receiveBegin);
  d.receiveEnd = std::move(receiveEnd);
  d.sendTo.assign(n, {});
  for (std::size_t r = 0; r < n; ++r)
    for (Index i = 0; r != me && i < ownedEnd - ownedBegin; ++i)
      if (needed[r][i]) d.sendTo[r].push_back(ownedBegin + i);
  d.haloSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void exchangeGhosts(Domain& d, Particles& p) {
  if (!d.several()) return;
  const auto start = std::chrono::steady_clock::now();
  const auto n = std::size_t(d.ranks->size());
  std::vector<std::string> send(n);
  for (std::size_t r = 0; r < n; ++r) {
    std::string& out = send[r];
    out.reserve(d.sendTo[r].size() * 3 * sizeof(Vec3));
    for (const Index i : d.sendTo[r]) {
      putRaw(out, p.position[i]);
      putRaw(out, p.velocity[i]);
      putRaw(out, p.spin[i]);
    }
    d.ghostBytesSent += out.size();
  }
  std::vector<std::uint64_t> expected(n);
  for (std::size_t r = 0; r < n; ++r)
    expected[r] = std::uint64_t(d.receiveEnd[r] - d.receiveBegin[r]) * 3 * sizeof(Vec3);
  const std::vector<std::string> received = d.ranks->exchange(send, expected);
  for (std::size_t r = 0; r < n; ++r) {
    if (r == std::size_t(d.ranks->rank())) continue;
    const std::string& in = received[r];
    if (in.size() != std::size_t(d.receiveEnd[r] - d.receiveBegin[r]) * 3 * sizeof(Vec3))
      throw std::logic_error("exchangeGhosts: another count of ghosts than at the refresh");
    std::size_t at = 0;
    for (Index i = d.receiveBegin[r]; i < d.receiveEnd[r]; ++i) {
      p.position[i] = takeRaw<Vec3>(in, at);
      p.velocity[i] = takeRaw<Vec3>(in, at);
      p.spin[i] = takeRaw<Vec3>(in, at);
    }
  }
  d.haloSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void exchangeGhostBytes(const Domain& d, char* values, std::size_t itemBytes) {
  if (!d.several()) return;
  const auto n = std::size_t(d.ranks->size());
  std::vector<std::string> send(n);
  std::vector<std::uint64_t> expected(n, 0);
  for (std::size_t r = 0; r < n; ++r) {
    for (const Index i : d.sendTo[r]) send[r].append(values + i * itemBytes, itemBytes);
    if (r != std::size_t(d.ranks->rank()))
      expected[r] = std::uint64_t(d.receiveEnd[r] - d.receiveBegin[r]) * itemBytes;
  }
  const std::vector<std::string> received = d.ranks->exchange(send, expected);
  for (std::size_t r = 0; r < n; ++r)
    if (r != std::size_t(d.ranks->rank()) && !received[r].empty())
      std::memcpy(values + d.receiveBegin[r] * itemBytes, received[r].data(), received[r].size());
}

}  // namespace demcrete
