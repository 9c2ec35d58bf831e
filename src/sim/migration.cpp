#include "sim/migration.hpp"

#include <algorithm>
#include <stdexcept>
#include <tuple>

#include "detect/body_detection.hpp"
#include "detect/incidence.hpp"
#include "model/link_states.hpp"
#include "sim/sphere_record.hpp"

namespace demcrete {

namespace {

// each own sphere's weight: one, and one per link or contact of its
std::vector<std::uint64_t> sphereWeights(const Domain& d, const Links& links,
                                         const Contacts& contacts) {
  std::vector<std::uint64_t> w(d.ownedEnd - d.ownedBegin, 1);
  auto add = [&](const std::vector<Index>& as, const std::vector<Index>& bs) {
    for (std::size_t k = 0; k < as.size(); ++k) {
      if (d.owned(as[k])) ++w[as[k] - d.ownedBegin];
      if (d.owned(bs[k])) ++w[bs[k] - d.ownedBegin];
    }
  };
  add(links.a, links.b);
  add(contacts.a, contacts.b);
  return w;
}

int ownerUnder(const std::vector<std::uint32_t>& firstGid, std::uint32_t g) {
  return int(std::upper_bound(firstGid.begin(), firstGid.end(), g) - firstGid.begin()) - 1;
}

// what moves, as raw bytes of one build (sim/sphere_record.hpp), padding zeroed
struct MovedSphere {
  SphereRecord record;
  Vec3 force, torque;
  std::uint32_t perSphere;
};
struct MovedLink {
  std::uint32_t a, b;  // gids
  LinkState state;
  double normalForce;
  InteractionState result;
};
struct MovedPair {
  std::uint32_t a, b;  // gids (b: the body, for a body contact)
  std::uint64_t feature;
  TangentialState state;
  Vec3 forceOnB, torqueOnA, torqueOnB;
  double normalForce;
  InteractionState result;
};

template <class T>
T zeroed() {
  T v;
  std::memset(static_cast<void*>(&v), 0, sizeof v);
  return v;
}

template <class List>
MovedPair movedPair(const List& list, std::size_t k, std::uint32_t a, std::uint32_t b,
                    std::uint64_t feature) {
  MovedPair m = zeroed<MovedPair>();
  m.a = a;
  m.b = b;
  m.feature = feature;
  m.state = list.state[k];
  m.forceOnB = list.results.forceOnB[k];
  m.torqueOnA = list.results.torqueOnA[k];
  m.torqueOnB = list.results.torqueOnB[k];
  m.normalForce = list.results.normalForce[k];
  m.result = list.results.state[k];
  return m;
}

// one rank's parcel: its new own spheres, the partners of their interactions, the
// interactions
struct Parcel {
  std::vector<MovedSphere> own;
  std::vector<Index> partners;  // local indices here; records when packed
  std::vector<SphereRecord> partnerRecords;
  std::vector<MovedLink> links;
  std::vector<MovedPair> contacts, bodyContacts, membraneContacts;
};

template <class T>
void putAll(std::string& out, const std::vector<T>& items) {
  putRaw(out, std::uint64_t(items.size()));
  if (!items.empty())
    out.append(reinterpret_cast<const char*>(items.data()), items.size() * sizeof(T));
}
template <class T>
void takeAll(const std::string& in, std::size_t& at, std::vector<T>& items) {
  const auto n = std::size_t(takeRaw<std::uint64_t>(in, at));
  if (n == 0) return;
  const std::size_t old = items.size();
  items.resize(old + n);
  std::memcpy(static_cast<void*>(items.data() + old), in.data() + at, n * sizeof(T));
  at += n * sizeof(T);
}

// the local index of gid g among the local spheres' gids (sorted)
Index localOf(const std::vector<std::uint32_t>& gid, std::uint32_t g) {
  const auto at = std::lower_bound(gid.begin(), gid.end(), g);
  if (at == gid.end() || *at != g)
    throw std::logic_error("migrate: an interaction's sphere did not come with it");
  return Index(at - gid.begin());
}

// a pair list from its moved records (sorted by gids), its spheres as local indices
template <class List>
void rebuildPairs(List& list, const std::vector<MovedPair>& moved,
                  const std::vector<std::uint32_t>& gid, bool spherePairs) {
  list = List{};
  list.results.resize(moved.size());
  for (std::size_t k = 0; k < moved.size(); ++k) {
    const MovedPair& m = moved[k];
    list.a.push_back(localOf(gid, m.a));
    list.b.push_back(spherePairs ? localOf(gid, m.b) : Index(m.b));
    list.state.push_back(m.state);
    list.results.forceOnB[k] = m.forceOnB;
    list.results.torqueOnA[k] = m.torqueOnA;
    list.results.torqueOnB[k] = m.torqueOnB;
    list.results.normalForce[k] = m.normalForce;
    list.results.state[k] = m.result;
  }
}

}  // namespace

std::uint64_t rankWork(const Domain& d, const Links& links, const Contacts& contacts) {
  std::uint64_t work = 0;
  for (const std::uint64_t w : sphereWeights(d, links, contacts)) work += w;
  return work;
}

double workImbalance(const Domain& d, const Links& links, const Contacts& contacts) {
  const std::uint64_t work = rankWork(d, links, contacts);
  const double largest = d.ranks->max(double(work));
  const double total = double(d.ranks->sum(std::int64_t(work)));
  return total > 0 ? largest * double(d.ranks->size()) / total : 1.0;
}

std::vector<std::uint32_t> balancedSplit(const Domain& d, const Links& links,
                                         const Contacts& contacts) {
  const Ranks& ranks = *d.ranks;
  const auto n = std::size_t(ranks.size()), me = std::size_t(ranks.rank());
  const std::vector<std::uint64_t> weight = sphereWeights(d, links, contacts);
  std::uint64_t mine = 0;
  for (const std::uint64_t w : weight) mine += w;
  // (integers below 2^53: exact as doubles)
  const std::vector<double> totals = ranks.allGather(std::vector<double>{double(mine)});
  std::uint64_t before = 0, total = 0;
  for (std::size_t r = 0; r < n; ++r) {
    if (r < me) before += std::uint64_t(totals[r]);
    total += std::uint64_t(totals[r]);
  }
  // cut k is the first block start whose weight before it reaches k / n of the total: found
  // by the rank of that block (the last rank's end included), as the start plus one
  const std::uint32_t first = d.firstGid[me], last = d.firstGid[me + 1];
  std::vector<std::uint64_t> found(n - 1, 0);
  for (std::uint32_t s = first; s < last; s += linkBlockSize) {
    for (std::size_t k = 1; k < n; ++k)
      if (found[k - 1] == 0 && before * n >= k * total) found[k - 1] = std::uint64_t(s) + 1;
    for (std::uint32_t g = s; g < std::min<std::uint32_t>(s + linkBlockSize, last); ++g)
      before += weight[g - first];
  }
  if (me + 1 == n)
    for (std::size_t k = 1; k < n; ++k)
      if (found[k - 1] == 0) found[k - 1] = std::uint64_t(last) + 1;
  const std::vector<std::uint64_t> all = ranks.allGather(std::span<const std::uint64_t>(found));
  // the first start found, each run at least one block, every run within the sample
  const auto spheres = std::uint32_t(d.spheres());
  std::vector<std::uint32_t> cut(n + 1, 0);
  cut[n] = spheres;
  for (std::size_t k = 1; k < n; ++k) {
    std::uint64_t start = 0;
    for (std::size_t r = 0; r < n && start == 0; ++r) start = all[r * (n - 1) + k - 1];
    const std::uint32_t lo = cut[k - 1] + std::uint32_t(linkBlockSize);
    const std::uint32_t hi = (spheres - std::uint32_t(linkBlockSize * (n - k))) /
                             std::uint32_t(linkBlockSize) * std::uint32_t(linkBlockSize);
    cut[k] = std::clamp(std::uint32_t(start - 1), lo, hi);
  }
  return cut;
}

std::size_t migrate(Domain& d, const std::vector<std::uint32_t>& firstGid, Particles& p,
                    Links& links, Contacts& contacts, BodyContacts& bodyContacts,
                    std::vector<std::uint32_t>& perSphere, MembraneContacts* membraneContacts) {
  const Ranks& ranks = *d.ranks;
  const auto n = std::size_t(ranks.size()), me = std::size_t(ranks.rank());
  auto owner = [&](Index i) { return std::size_t(ownerUnder(firstGid, d.gid[i])); };
  std::vector<Parcel> out(n);
  std::int64_t moved = 0;
  for (Index i = d.ownedBegin; i < d.ownedEnd; ++i) {
    MovedSphere s = zeroed<MovedSphere>();
    s.record = recordOf(p, d.gid[i], i);
    s.force = p.force[i];
    s.torque = p.torque[i];
    s.perSphere = perSphere[i];
    out[owner(i)].own.push_back(s);
    moved += owner(i) != me;
  }
  // an interaction goes to the owners of its spheres, with the partner each lacks
  auto sendPair = [&](Index a, Index b, auto&& add) {
    const std::size_t qa = owner(a), qb = owner(b);
    add(out[qa]);
    if (qb != qa) {
      add(out[qb]);
      out[qa].partners.push_back(b);
      out[qb].partners.push_back(a);
    }
  };
  for (std::size_t k = 0; k < links.size(); ++k) {
    if (!d.owned(links.a[k])) continue;
    MovedLink m = zeroed<MovedLink>();
    m.a = d.gid[links.a[k]];
    m.b = d.gid[links.b[k]];
    m.state = links.state.get(k);
    m.normalForce = links.results.normalForce[k];
    m.result = links.results.state[k];
    sendPair(links.a[k], links.b[k], [&](Parcel& to) { to.links.push_back(m); });
  }
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    if (!d.owned(contacts.a[k])) continue;
    const MovedPair m =
        movedPair(contacts, k, d.gid[contacts.a[k]], d.gid[contacts.b[k]], std::uint64_t(0));
    sendPair(contacts.a[k], contacts.b[k], [&](Parcel& to) { to.contacts.push_back(m); });
  }
  for (std::size_t k = 0; k < bodyContacts.size(); ++k) {
    if (!d.owned(bodyContacts.a[k])) continue;
    out[owner(bodyContacts.a[k])].bodyContacts.push_back(
        movedPair(bodyContacts, k, d.gid[bodyContacts.a[k]], bodyContacts.b[k],
                  bodyContacts.feature.empty() ? 0 : bodyContacts.feature[k]));
  }
  for (std::size_t k = 0; membraneContacts && k < membraneContacts->size(); ++k) {
    const MembraneContacts& list = *membraneContacts;
    if (!d.owned(list.a[k])) continue;
    out[owner(list.a[k])].membraneContacts.push_back(
        movedPair(list, k, d.gid[list.a[k]], list.b[k], std::uint64_t(0)));
  }
  // (from here on, each copy goes as soon as the next is made: the lists, the parcels, the
  // bytes sent and received; a rank holds at most about two copies of its part at a time)
  links = Links{};
  contacts = Contacts{};
  bodyContacts = BodyContacts{};
  if (membraneContacts) *membraneContacts = MembraneContacts{};
  std::vector<std::string> send(n);
  for (std::size_t q = 0; q < n; ++q) {
    Parcel& c = out[q];
    std::sort(c.partners.begin(), c.partners.end());
    c.partners.erase(std::unique(c.partners.begin(), c.partners.end()), c.partners.end());
    for (const Index i : c.partners) c.partnerRecords.push_back(recordOf(p, d.gid[i], i));
    auto bytes = [](const auto& items) { return 8 + items.size() * sizeof(items[0]); };
    send[q].reserve(bytes(c.own) + bytes(c.partnerRecords) + bytes(c.links) + bytes(c.contacts) +
                    bytes(c.bodyContacts) + bytes(c.membraneContacts));
    putAll(send[q], c.own);
    putAll(send[q], c.partnerRecords);
    putAll(send[q], c.links);
    putAll(send[q], c.contacts);
    putAll(send[q], c.bodyContacts);
    putAll(send[q], c.membraneContacts);
    d.haloBytesSent += q == me ? 0 : send[q].size();
    c = Parcel{};
  }
  std::vector<std::string> received = ranks.exchange(send);
  send = {};
  Parcel in;
  for (std::size_t r = 0; r < n; ++r) {
    std::size_t at = 0;
    takeAll(received[r], at, in.own);
    takeAll(received[r], at, in.partnerRecords);
    takeAll(received[r], at, in.links);
    takeAll(received[r], at, in.contacts);
    takeAll(received[r], at, in.bodyContacts);
    takeAll(received[r], at, in.membraneContacts);
    received[r] = std::string{};
  }

  // the local spheres in gid order: the own ones and, once each, the partners
  auto byGid = [](const auto& x, const auto& y) { return x.gid < y.gid; };
  std::vector<SphereRecord>& partners = in.partnerRecords;
  std::sort(partners.begin(), partners.end(), byGid);
  partners.erase(
      std::unique(partners.begin(), partners.end(),
                  [](const SphereRecord& x, const SphereRecord& y) { return x.gid == y.gid; }),
      partners.end());
  std::sort(in.own.begin(), in.own.end(),
            [](const MovedSphere& x, const MovedSphere& y) { return x.record.gid < y.record.gid; });
  Particles next;
  std::vector<std::uint32_t> gid, nextPerSphere;
  std::size_t o = 0, g = 0;
  Index ownedBegin = 0;
  while (o < in.own.size() || g < partners.size()) {
    if (o < in.own.size() && (g == partners.size() || in.own[o].record.gid < partners[g].gid)) {
      if (o == 0) ownedBegin = Index(gid.size());
      const MovedSphere& s = in.own[o++];
      gid.push_back(s.record.gid);
      append(next, s.record);
      next.force.back() = s.force;
      next.torque.back() = s.torque;
      nextPerSphere.push_back(s.perSphere);
    } else {
      gid.push_back(partners[g].gid);
      append(next, partners[g++]);
      nextPerSphere.push_back(0);
    }
  }
  const auto ownedEnd = Index(ownedBegin + in.own.size());
  if (in.own.size() != firstGid[me + 1] - firstGid[me] ||
      (!in.own.empty() && gid[ownedEnd - 1] != firstGid[me + 1] - 1))
    throw std::logic_error("migrate: the own spheres came with gaps or among others");

  // the interactions, sorted by their spheres' gids (the order of one rank)
  std::sort(in.links.begin(), in.links.end(), [](const MovedLink& x, const MovedLink& y) {
    return std::tie(x.a, x.b) < std::tie(y.a, y.b);
  });
  auto pairOrder = [](const MovedPair& x, const MovedPair& y) {
    return std::tie(x.a, x.b, x.feature) < std::tie(y.a, y.b, y.feature);
  };
  std::sort(in.contacts.begin(), in.contacts.end(), pairOrder);
  std::sort(in.bodyContacts.begin(), in.bodyContacts.end(), pairOrder);
  std::sort(in.membraneContacts.begin(), in.membraneContacts.end(), pairOrder);
  links = Links{};
  links.state.resize(in.links.size());
  links.results.resize(in.links.size());
  for (std::size_t k = 0; k < in.links.size(); ++k) {
    const MovedLink& m = in.links[k];
    links.a.push_back(localOf(gid, m.a));
    links.b.push_back(localOf(gid, m.b));
    links.state.set(k, m.state);
    links.results.normalForce[k] = m.normalForce;
    links.results.state[k] = m.result;
  }
  in.links = {};
  rebuildPairs(contacts, in.contacts, gid, true);
  in.contacts = {};
  contacts.incidence = buildIncidence(next.size(), contacts.a, contacts.b);
  rebuildPairs(bodyContacts, in.bodyContacts, gid, false);
  bodyContacts.feature.clear();
  for (const MovedPair& m : in.bodyContacts) bodyContacts.feature.push_back(m.feature);
  bodyContacts.incidence = bodyIncidence(next.size(), bodyContacts.a);
  if (membraneContacts) {
    rebuildPairs(*membraneContacts, in.membraneContacts, gid, false);
    membraneContacts->incidence = bodyIncidence(next.size(), membraneContacts->a);
  }

  p = std::move(next);
  perSphere = std::move(nextPerSphere);
  d.firstGid = firstGid;
  d.gid = std::move(gid);
  d.ownedBegin = ownedBegin;
  d.ownedEnd = ownedEnd;
  d.sendTo.assign(n, {});
  d.receiveBegin.assign(n, 0);
  d.receiveEnd.assign(n, 0);
  return std::size_t(ranks.sum(moved));
}

std::string moveOwnBytes(const Ranks& ranks, const std::vector<std::uint32_t>& from,
                         const std::vector<std::uint32_t>& to, std::string_view mine,
                         std::size_t itemBytes) {
  const auto n = std::size_t(ranks.size()), me = std::size_t(ranks.rank());
  std::vector<std::string> send(n);
  for (std::size_t q = 0; q < n; ++q) {
    const std::uint32_t lo = std::max(from[me], to[q]), hi = std::min(from[me + 1], to[q + 1]);
    if (lo < hi) send[q].assign(mine.substr((lo - from[me]) * itemBytes, (hi - lo) * itemBytes));
  }
  std::string out;
  for (const std::string& part : ranks.exchange(send)) out += part;
  if (out.size() != (to[me + 1] - to[me]) * itemBytes)
    throw std::logic_error("moveOwnBytes: another count of own values than the split's");
  return out;
}

}  // namespace demcrete
