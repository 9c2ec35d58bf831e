// The checkpoint's records of the links and pairs (sim/pair_records.hpp) read whole or as a
// rank's run (KeptRun: the pairs whose sphere a is in the run, what a resume on several ranks
// keeps): the run's records come back bit for bit, the others are checked all the same, and
// the incidence is built only for a whole list. The resumes themselves on 2-4 ranks are
// ctest cli.ranks (tests/regression/ranks_cli.sh).
#include <gtest/gtest.h>

#include <cstring>

#include "core/random.hpp"
#include "sim/pair_records.hpp"

namespace demcrete {
namespace {

using namespace records;

// links (a, a + 1) and (a, a + 3) over 32 spheres, every field of their states set
Links someLinks() {
  Random random(5);
  auto value = [&] { return random.uniform(-1, 1); };
  auto vec = [&] { return Vec3{value(), value(), value()}; };
  Links links;
  for (Index a = 0; a + 3 < 32; ++a)
    for (const Index step : {1u, 3u}) {
      links.a.push_back(a);
      links.b.push_back(a + step);
    }
  links.state.resize(links.size());
  links.results.resize(links.size());
  for (std::size_t k = 0; k < links.size(); ++k) {
    LinkState s;
    s.normal = {value(), value(), value(), value(), value(), value()};
    s.tangential = {vec(), vec(), value(), vec()};
    s.broken = k % 5 == 0;
    links.state.set(k, s);
    links.results.normalForce[k] = value();
    links.results.state[k] = InteractionState(k % 4);
  }
  return links;
}

std::string linkSection(const Links& links) {
  ByteWriter w;
  w.u64(links.size());
  for (std::size_t k = 0; k < links.size(); ++k)
    writeLinkRecord(w, links, k, links.a[k], links.b[k]);
  return w.bytes();
}

bool sameBits(double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; }

void expectSameLink(const Links& x, std::size_t k, const Links& y, std::size_t j) {
  EXPECT_EQ(x.a[k], y.a[j]);
  EXPECT_EQ(x.b[k], y.b[j]);
  const LinkState s = x.state.get(k), t = y.state.get(j);
  ByteWriter one, two;
  write(one, s);
  write(two, t);
  EXPECT_EQ(one.bytes(), two.bytes()) << "link " << k;
  EXPECT_TRUE(sameBits(x.results.normalForce[k], y.results.normalForce[j]));
  EXPECT_EQ(x.results.state[k], y.results.state[j]);
}

TEST(PairRecords, ARunOfLinksKeepsThoseOfItsSpheresAOnly) {
  const Links links = someLinks();
  const std::string bytes = linkSection(links);
  Links whole;
  ByteReader all(bytes, "links");
  readLinks(all, whole, 32);
  ASSERT_EQ(whole.size(), links.size());
  for (std::size_t k = 0; k < links.size(); ++k) expectSameLink(whole, k, links, k);

  Links part;
  ByteReader run(bytes, "links");
  readLinks(run, part, 32, KeptRun{8, 16});
  std::size_t j = 0;
  for (std::size_t k = 0; k < links.size(); ++k)
    if (links.a[k] >= 8 && links.a[k] < 16) {
      ASSERT_LT(j, part.size());
      expectSameLink(part, j++, links, k);
    }
  EXPECT_EQ(j, part.size());
  EXPECT_EQ(part.size(), 16u);  // two links per sphere a of the run
}

TEST(PairRecords, ARunStillChecksTheRecordsOutsideIt) {
  Links links = someLinks();
  // a pair out of order, far after the run
  std::swap(links.b[40], links.b[41]);
  const std::string bytes = linkSection(links);
  Links part;
  ByteReader run(bytes, "links");
  EXPECT_THROW(readLinks(run, part, 32, KeptRun{0, 8}), FormatError);
  // and a pair beyond the spheres, before it
  links = someLinks();
  links.b[2] = 40;
  const std::string beyond = linkSection(links);
  ByteReader again(beyond, "links");
  EXPECT_THROW(readLinks(again, part, 32, KeptRun{16, 24}), FormatError);
}

TEST(PairRecords, ARunOfPairsKeepsItsOwnAndLeavesTheIncidenceToBeBuilt) {
  Random random(3);
  Contacts contacts;
  for (Index a = 0; a + 2 < 24; ++a) {
    contacts.a.push_back(a);
    contacts.b.push_back(a + 2);
    contacts.state.push_back({{random.uniform(-1, 1), 0, 0}, {}, random.uniform(-1, 1), {}});
  }
  contacts.results.resize(contacts.size());
  for (std::size_t k = 0; k < contacts.size(); ++k)
    contacts.results.normalForce[k] = random.uniform(-1, 1);
  ByteWriter w;
  w.u64(contacts.size());
  for (std::size_t k = 0; k < contacts.size(); ++k)
    writePairRecord(w, contacts, k, contacts.a[k], contacts.b[k]);
  auto any = [](Index, std::uint64_t) { return true; };

  Contacts whole, part;
  ByteReader all(w.bytes(), "contacts");
  readPairs(all, whole, 24, 24, true, tangentialBytes, nullptr, any);
  EXPECT_EQ(whole.size(), contacts.size());
  EXPECT_FALSE(whole.incidence.offsets.empty());
  ByteReader run(w.bytes(), "contacts");
  readPairs(run, part, 24, 24, true, tangentialBytes, nullptr, any, KeptRun{4, 12});
  ASSERT_EQ(part.size(), 8u);
  EXPECT_TRUE(part.incidence.offsets.empty());
  for (std::size_t j = 0; j < part.size(); ++j) {
    EXPECT_EQ(part.a[j], 4 + j);
    EXPECT_EQ(part.b[j], 6 + j);
    EXPECT_TRUE(sameBits(part.state[j].shear.x, contacts.state[4 + j].shear.x));
    EXPECT_TRUE(sameBits(part.state[j].twisting, contacts.state[4 + j].twisting));
    EXPECT_TRUE(sameBits(part.results.normalForce[j], contacts.results.normalForce[4 + j]));
  }
}

// body contacts (a, body a % 3) with features a % 2 and a % 2 + 2, written as a section
std::string bodyContactSection(const BodyContacts& list, const std::vector<std::uint64_t>& f) {
  ByteWriter w;
  w.u64(list.size());
  for (std::size_t k = 0; k < list.size(); ++k)
    writePairRecord(w, list, k, list.a[k], list.b[k], &f);
  return w.bytes();
}

TEST(PairRecords, ARunOfBodyContactsKeepsTheirFeaturesAndChecksTheOthers) {
  BodyContacts list;
  std::vector<std::uint64_t> features;
  for (Index a = 0; a < 24; ++a)
    for (const std::uint64_t f : {std::uint64_t(a % 2), std::uint64_t(a % 2 + 2)}) {
      list.a.push_back(a);
      list.b.push_back(a % 3);
      list.state.push_back({{0.5 * a, 0, 0}, {}, double(f), {}});
      features.push_back(f);
    }
  list.results.resize(list.size());
  auto fits = [](Index, std::uint64_t f) { return f < 4; };
  BodyContacts part;
  std::vector<std::uint64_t> kept;
  const std::string bytes = bodyContactSection(list, features);
  ByteReader run(bytes, "body contacts");
  readPairs(run, part, 24, 3, false, tangentialBytes, &kept, fits, KeptRun{8, 12});
  ASSERT_EQ(part.size(), 8u);
  ASSERT_EQ(kept.size(), 8u);
  for (std::size_t j = 0; j < part.size(); ++j) {
    EXPECT_EQ(part.a[j], 8 + j / 2);
    EXPECT_EQ(part.b[j], (8 + j / 2) % 3);
    EXPECT_EQ(kept[j], features[16 + j]);
    EXPECT_EQ(part.state[j].twisting, double(features[16 + j]));
  }
  // the features of one pair out of order, outside the run: refused all the same
  std::swap(features[40], features[41]);
  const std::string swapped = bodyContactSection(list, features);
  ByteReader again(swapped, "body contacts");
  EXPECT_THROW(readPairs(again, part, 24, 3, false, tangentialBytes, &kept, fits, KeptRun{8, 12}),
               FormatError);
}

TEST(PairRecords, ARunOfPairsStillChecksTheOrderOutsideIt) {
  Contacts contacts;
  for (Index a = 0; a + 2 < 24; ++a)
    for (const Index step : {1u, 2u}) {
      contacts.a.push_back(a);
      contacts.b.push_back(a + step);
      contacts.state.push_back({});
    }
  contacts.results.resize(contacts.size());
  // two pairs of sphere 18 out of order, far after the run; then sphere 2's, before it
  for (const std::size_t k : {36u, 4u}) {
    Contacts swapped = contacts;
    std::swap(swapped.b[k], swapped.b[k + 1]);
    ByteWriter w;
    w.u64(swapped.size());
    for (std::size_t j = 0; j < swapped.size(); ++j)
      writePairRecord(w, swapped, j, swapped.a[j], swapped.b[j]);
    Contacts part;
    ByteReader run(w.bytes(), "contacts");
    EXPECT_THROW(readPairs(
                     run, part, 24, 24, true, tangentialBytes, nullptr,
                     [](Index, std::uint64_t) { return true; }, KeptRun{8, 12}),
                 FormatError)
        << "pair " << k;
  }
}

}  // namespace
}  // namespace demcrete
