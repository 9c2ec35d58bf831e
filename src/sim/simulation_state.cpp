// Simulation::writeState and readState: the state of the time loop as checkpoint sections
// (record/binary_sections.hpp), each field written on its own so that a change of layout
// in memory (LinkState, say) changes nothing in the file.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "detect/body_detection.hpp"
#include "detect/cell_grid.hpp"
#include "detect/incidence.hpp"
#include "record/binary_sections.hpp"
#include "record/rank_parts.hpp"
#include "sim/migration.hpp"
#include "sim/pair_records.hpp"
#include "sim/simulation.hpp"
#include "sim/stored_sphere.hpp"

namespace demcrete {

namespace {

using namespace records;

constexpr std::size_t sphereBytes = 5 * vec3Bytes + 4 * 8 + 4 + 1 + 4;
constexpr std::size_t quaternionBytes = 4 * 8;
// its servo's response: four doubles, a count and a flag
constexpr std::size_t servoResponseBytes = 4 * 8 + 8 + 1;
constexpr std::size_t bodyBytes =
    2 + 7 * vec3Bytes + 6 * 8 + 1 + 1 + 1 + 8 + servoResponseBytes + 4 + quaternionBytes;
constexpr std::size_t poseBytes = 2 * vec3Bytes + 2 * 8 + quaternionBytes + 1;

void write(ByteWriter& w, const Quaternion& q) {
  for (double c : {q.w, q.x, q.y, q.z}) w.f64(c);
}

Quaternion readQuaternion(ByteReader& r) {
  Quaternion q;
  q.w = r.f64();
  q.x = r.f64();
  q.y = r.f64();
  q.z = r.f64();
  return q;
}

// the ledger's sums, in the order of the checkpoint's section "energy"
template <class Ledger>
auto ledgerSums(Ledger& l) {
  return std::array{&l.work,          &l.workIn,  &l.law.friction,      &l.law.rolling,
                    &l.law.softening, &l.damping, &l.compactionRemoved, &l.softeningRemoved};
}

}  // namespace

const std::vector<std::string>& Simulation::stateSections() {
  static const std::vector<std::string> names = {"time loop", "bodies",   "particles",
                                                 "links",     "contacts", "body contacts",
                                                 "detection", "membrane", "energy"};
  return names;
}

void Simulation::writeState(SectionWriter& out) const {
  // the time step, its schedule and the counters
  ByteWriter& t = out.add("time loop");
  t.f64(dt_);
  t.f64(criticalTimeStep_);
  t.f64(time_);
  t.i64(steps_);
  t.u64(timeStepReductions_);
  t.u64(removedLinks_);
  t.u64(initialLinks_);
  t.flag(anyHeld_);
  t.u8(std::uint8_t(loadingAxis_));
  t.f64(scaling_.maxFactor);
  t.f64(scaling_.meanFactor);

  // the bodies, their controls and the servo
  ByteWriter& w = out.add("bodies");
  w.u64(bodies.size());
  for (std::size_t n = 0; n < bodies.size(); ++n) {
    const Body& b = bodies[n];
    w.u8(std::uint8_t(b.shape));
    w.u8(std::uint8_t(int(b.goal) + 1));
    for (const Vec3* v :
         {&b.position, &b.normal, &b.velocity, &b.angularVelocity, &b.force, &b.torque})
      w.vec3(*v);
    w.f64(b.radius);
    w.f64(b.length);
    w.f64(b.radialVelocity);
    w.f64(b.friction);
    w.f64(b.normalForce);
    w.f64(b.stiffness);
    w.flag(b.inside);
    w.flag(b.active);
    w.u8(std::uint8_t(bodyControls[n].mode));
    w.f64(bodyControls[n].target);
    const ServoResponse& seen = servoResponse[n];
    for (double v : {seen.pushed, seen.gained, seen.lastForce, seen.lastPush}) w.f64(v);
    w.i64(seen.measured);
    w.flag(seen.feeding);
    w.u32(b.mesh);
    write(w, b.orientation);
    w.vec3(b.angularMomentum);
  }
  w.f64(servo.gain);
  w.f64(servo.maxSpeed);

  // the lists over the spheres and interactions: each rank's own, in gid order
  // (record/rank_parts.hpp)
  const Domain& dom = domain_;
  auto distributed = [&](ByteWriter& w, std::size_t mine, auto writeMine) {
    writeRankParts(w, *dom.ranks, mine, writeMine);
  };
  const Index own = dom.ownedEnd - dom.ownedBegin;
  // the interactions whose sphere a is the rank's own, with their spheres' gids
  auto ownInteractions = [&](const auto& a, std::size_t& count) {
    std::size_t first = a.size(), last = 0;
    for (std::size_t k = 0; k < a.size(); ++k)
      if (dom.owned(a[k])) {
        first = std::min(first, k);
        last = k + 1;
      }
    count = first < last ? last - first : 0;
    return first;
  };

  // the spheres, velocities and spins at the last half step
  ByteWriter& s = out.add("particles");
  const Particles& p = particles;
  distributed(s, own, [&](ByteWriter& w) {
    for (std::size_t i = dom.ownedBegin; i < dom.ownedEnd; ++i) {
      for (const Vec3* v : {&p.position[i], &p.velocity[i], &p.spin[i], &p.force[i], &p.torque[i]})
        w.vec3(*v);
      w.f64(p.radius[i]);
      w.f64(p.mass[i]);
      w.f64(p.inertia[i]);
      w.f64(p.densityScale[i]);
      w.u32(p.sampleIndex[i]);
      w.u8(std::uint8_t(p.heldBy[i]));
      w.u32(removedPerSphere_[i]);
    }
  });

  // (an interaction's a is its owner's: those of one rank are a run of the sorted list)
  std::size_t count = 0;
  std::size_t first = ownInteractions(links.a, count);
  distributed(out.add("links"), count, [&](ByteWriter& w) {
    for (std::size_t k = first; k < first + count; ++k)
      writeLinkRecord(w, links, k, dom.gid[links.a[k]], dom.gid[links.b[k]]);
  });
  first = ownInteractions(contacts.a, count);
  distributed(out.add("contacts"), count, [&](ByteWriter& w) {
    for (std::size_t k = first; k < first + count; ++k)
      writePairRecord(w, contacts, k, dom.gid[contacts.a[k]], dom.gid[contacts.b[k]]);
  });
  // (a body contact's b is its body)
  first = ownInteractions(bodyContacts.a, count);
  distributed(out.add("body contacts"), count, [&](ByteWriter& w) {
    for (std::size_t k = first; k < first + count; ++k)
      writePairRecord(w, bodyContacts, k, dom.gid[bodyContacts.a[k]], bodyContacts.b[k],
                      &bodyContacts.feature);
  });

  // what detection measures staleness from
  ByteWriter& d = out.add("detection");
  distributed(d, own, [&](ByteWriter& w) {
    for (std::size_t i = dom.ownedBegin; i < dom.ownedEnd; ++i)
      w.vec3(detection_.positionsAtBuild()[i]);
  });
  auto writePose = [&](const BodyPose& pose) {
    d.vec3(pose.position);
    d.vec3(pose.normal);
    d.f64(pose.radius);
    d.f64(pose.reach);
    write(d, pose.orientation);
    d.flag(pose.active);
  };
  d.list(detection_.bodyPosesAtBuild(), writePose);
  d.list(detection_.bodyPosesAtBodyBuild(), writePose);
  d.f64(detection_.spheresMovedAtBodyBuild());
  d.u64(detection_.rebuilds());

  // the membrane, if any: its nodes, the pressure, its contacts, its nodes at the last build
  ByteWriter& m = out.add("membrane");
  m.flag(membrane.has_value());
  if (membrane) {
    const MembraneBoundary& b = *membrane;
    m.u64(b.size());
    for (std::size_t j = 0; j < b.size(); ++j) {
      for (const Vec3* v : {&b.position[j], &b.velocity[j], &b.force[j], &b.positionAtBuild[j]})
        m.vec3(*v);
      m.f64(b.mass[j]);
    }
    m.f64(b.pressure);
    m.f64(b.volume);
    // (its contacts: each rank's own spheres', in gid order)
    first = ownInteractions(b.contacts.a, count);
    distributed(m, count, [&](ByteWriter& w) {
      for (std::size_t k = first; k < first + count; ++k)
        writePairRecord(w, b.contacts, k, dom.gid[b.contacts.a[k]], b.contacts.b[k]);
    });
  }

  // the energy balance's ledger (sim/energy_ledger.hpp): exact sums as their digits
  ByteWriter& e = out.add("energy");
  const EnergyLedger ledger = energyLedger();
  e.flag(ledger.started);
  e.f64(ledger.initial);
  e.f64(ledger.workAhead);
  for (const ExactSum* sum : ledgerSums(ledger)) {
    e.flag(sum->invalid());
    for (const std::int64_t digit : sum->canonical()) e.i64(digit);
  }
}

// every count and index is checked against what this simulation, built from the same config
// and sample, has: its spheres, its bodies (each of its shape and goal), its link count
void Simulation::readState(SectionReader& in) {
  // On several ranks, each rank owns the run of an even split of the gids, whatever split wrote
  // the file: it keeps the spheres of its run, the interactions of their spheres a, and those
  // interactions' partners b, and checks everything else as it passes; then the interactions
  // go to the owners of their partners too and the halo is drawn (keepOwnPart). So what a
  // rank keeps of the file is its part, whatever the file's size (it still reads all of it).
  const bool several = domain_.several();
  KeptRun run;
  if (several) {
    domain_.firstGid = evenSplit(domain_.spheres(), domain_.ranks->size());
    const auto me = std::size_t(domain_.ranks->rank());
    run = {domain_.firstGid[me], domain_.firstGid[me + 1]};
  }
  ByteReader t = in.next("time loop");
  const double dt = t.f64();
  criticalTimeStep_ = t.f64();
  time_ = t.f64();
  const std::int64_t steps = t.i64();
  timeStepReductions_ = std::size_t(t.u64());
  const std::uint64_t removed = t.u64(), initial = t.u64();
  anyHeld_ = t.flag();
  loadingAxis_ = t.below(3, "loading axis");
  scaling_.maxFactor = t.f64();
  scaling_.meanFactor = t.f64();
  if (!(dt > 0) || !std::isfinite(dt) || steps < 0)
    t.fail(fmt::format("dt {} at step {}: not a time step", dt, steps));
  if (initial != initialLinks_ || removed > initial)
    t.fail(fmt::format("{} links at the start, {} removed; this sample has {} links", initial,
                       removed, initialLinks_));
  t.finish();
  dt_ = dt;
  steps_ = steps;
  removedLinks_ = std::size_t(removed);

  ByteReader w = in.next("bodies");
  const std::size_t bodyCount = w.count(bodyBytes);
  if (bodyCount != bodies.size())
    w.fail(fmt::format("{} bodies; this simulation has {}", bodyCount, bodies.size()));
  std::vector<Body> readBodies(bodyCount);
  std::vector<BodyControl> controls(bodyCount);
  std::vector<ServoResponse> response(bodyCount);
  for (std::size_t n = 0; n < bodyCount; ++n) {
    Body& b = readBodies[n];
    // from the config, as every constant
    b.name = bodies[n].name;
    b.nose = bodies[n].nose;
    b.freedom = bodies[n].freedom;
    b.mass = bodies[n].mass;
    b.axialInertia = bodies[n].axialInertia;
    b.transverseInertia = bodies[n].transverseInertia;
    b.shape = BodyShape(w.below(bodyShapeCount, "body shape"));
    b.goal = BodyGoal(int(w.below(std::uint8_t(BodyGoal::radial) + 2, "body goal")) - 1);
    if (b.shape != bodies[n].shape || b.goal != bodies[n].goal)
      w.fail(
          fmt::format("body {} of shape {} and goal {}; this simulation's is of shape {} and "
                      "goal {}",
                      n, int(b.shape), int(b.goal), int(bodies[n].shape), int(bodies[n].goal)));
    for (Vec3* v : {&b.position, &b.normal, &b.velocity, &b.angularVelocity, &b.force, &b.torque})
      *v = w.vec3();
    // a plane keeps its side of the specimen (the geometry tells its pair by it)
    if (b.shape == BodyShape::plane && b.goal != BodyGoal::none && b.goal != BodyGoal::radial &&
        !((component(b.normal, int(b.goal)) < 0) == (component(bodies[n].normal, int(b.goal)) < 0)))
      w.fail(fmt::format("body {}: its normal points to the other side of the specimen", n));
    b.radius = w.f64();
    b.length = w.f64();
    b.radialVelocity = w.f64();
    b.friction = w.f64();
    b.normalForce = w.f64();
    b.stiffness = w.f64();
    b.inside = w.flag();
    b.active = w.flag();
    controls[n].mode = BodyControl::Mode(w.below(3, "body control"));
    controls[n].target = w.f64();
    ServoResponse& seen = response[n];
    for (double* v : {&seen.pushed, &seen.gained, &seen.lastForce, &seen.lastPush}) *v = w.f64();
    seen.measured = w.i64();
    if (seen.measured < 0)
      w.fail(fmt::format("body {}: its servo measured {} steps", n, seen.measured));
    seen.feeding = w.flag();
    b.mesh = w.u32();
    if (b.mesh != bodies[n].mesh)
      w.fail(fmt::format("body {} of mesh {}; this simulation's is of mesh {}", n, b.mesh,
                         bodies[n].mesh));
    b.orientation = readQuaternion(w);
    b.angularMomentum = w.vec3();
  }
  servo.gain = w.f64();
  servo.maxSpeed = w.f64();
  w.finish();
  bodies = std::move(readBodies);
  bodyControls = std::move(controls);
  servoResponse = std::move(response);

  ByteReader s = in.next("particles");
  const std::size_t n = s.count(sphereBytes);
  if (n != domain_.spheres())
    s.fail(fmt::format("{} spheres; this sample has {}", n, domain_.spheres()));
  Particles& p = particles;
  holdSpheres(p, removedPerSphere_, several ? run.to - run.from : n);
  std::uint64_t removedEnds = 0;
  for (std::size_t g = 0; g < n; ++g) {
    const StoredSphere r = readSphere(s, g, bodies.size());
    removedEnds += r.removed;
    if (run.keeps(std::uint32_t(g))) put(p, removedPerSphere_, g - run.from, r);
  }
  if (removedEnds != 2 * removedLinks_)
    s.fail(
        fmt::format("{} ends of removed links; {} links were removed", removedEnds, removedLinks_));
  s.finish();

  ByteReader l = in.next("links");
  readLinks(l, links, n, run);
  const auto linksRead = std::size_t(domain_.ranks->sum(std::int64_t(links.size())));
  if (linksRead + removedLinks_ != initialLinks_)
    l.fail(fmt::format("{} links and {} removed; this sample has {}", linksRead, removedLinks_,
                       initialLinks_));
  ByteReader c = in.next("contacts");
  readPairs(
      c, contacts, n, n, true, tangentialBytes, nullptr, [](Index, std::uint64_t) { return true; },
      run);
  ByteReader pc = in.next("body contacts");
  std::vector<std::uint64_t> features;
  readPairs(
      pc, bodyContacts, n, bodies.size(), false, tangentialBytes, &features,
      [&](Index body, std::uint64_t key) {
        const Body& b = bodies[body];
        return b.shape == BodyShape::mesh ? validFeature(meshes_[b.mesh], key) : key == 0;
      },
      run);
  bodyContacts.feature = std::move(features);
  if (several) holdPartners(in);

  ByteReader d = in.next("detection");
  // (on several ranks, the run's)
  const std::size_t atBuild = d.count(vec3Bytes);
  std::vector<Vec3> positions;
  positions.reserve(several ? run.to - run.from : atBuild);
  for (std::size_t g = 0; g < atBuild; ++g) {
    const Vec3 x = d.vec3();
    if (run.keeps(std::uint32_t(g))) positions.push_back(x);
  }
  auto readPose = [&] {
    BodyPose pose;
    pose.position = d.vec3();
    pose.normal = d.vec3();
    pose.radius = d.f64();
    pose.reach = d.f64();
    pose.orientation = readQuaternion(d);
    pose.active = d.flag();
    return pose;
  };
  std::vector<BodyPose> poses = d.list<BodyPose>(poseBytes, readPose);
  std::vector<BodyPose> bodyPoses = d.list<BodyPose>(poseBytes, readPose);
  const double spheresMoved = d.f64();
  const std::size_t rebuilds = std::size_t(d.u64());
  if (atBuild != n || poses.size() != bodies.size() || bodyPoses.size() != bodies.size())
    d.fail(fmt::format(
        "positions of {} spheres and {} bodies ({} at the body contacts' build) at the last "
        "build; allowed: {} and {}",
        atBuild, poses.size(), bodyPoses.size(), n, bodies.size()));
  if (!(spheresMoved >= 0))
    d.fail(
        fmt::format("spheres moved {} m at the body contacts' build; allowed: >= 0", spheresMoved));
  d.finish();

  ByteReader m = in.next("membrane");
  if (m.flag() != membrane.has_value())
    m.fail(membrane ? "no membrane; this simulation has one"
                    : "a membrane; this simulation has none");
  if (membrane) {
    MembraneBoundary& b = *membrane;
    const std::size_t nodes = m.count(4 * vec3Bytes + 8);
    if (nodes != b.size())
      m.fail(fmt::format("{} membrane nodes; this simulation's membrane has {}", nodes, b.size()));
    b.positionAtBuild.resize(nodes);
    for (std::size_t j = 0; j < nodes; ++j) {
      for (Vec3* v : {&b.position[j], &b.velocity[j], &b.force[j], &b.positionAtBuild[j]})
        *v = m.vec3();
      b.mass[j] = m.f64();
    }
    b.pressure = m.f64();
    b.volume = m.f64();
    readPairs(
        m, b.contacts, n, nodes, false, tangentialBytes, nullptr,
        [](Index, std::uint64_t) { return true; }, run);
    // (sphere a is of the run: the first local spheres)
    for (Index& a : b.contacts.a) a -= run.from;
  } else {
    m.finish();
  }

  ByteReader e = in.next("energy");
  energy_.started = e.flag();
  energy_.initial = e.f64();
  energy_.workAhead = e.f64();
  for (ExactSum* sum : ledgerSums(energy_)) {
    const bool invalid = e.flag();
    std::array<std::int64_t, ExactSum::digits> digits{};
    for (std::int64_t& d : digits) d = e.i64();
    if (!ExactSum::isCanonical(digits)) e.fail("an energy sum's digits are not canonical");
    *sum = ExactSum::fromCanonical(digits, invalid);
  }
  e.finish();

  if (several) {
    keepOwnPart();
    // (what staleness is measured from: the own spheres', still those of the run, and the
    // ghosts' from their owners)
    std::vector<Vec3> kept(domain_.gid.size());
    for (Index i = domain_.ownedBegin; i < domain_.ownedEnd; ++i)
      kept[i] = positions[domain_.gid[i] - run.from];
    positions = {};
    exchangeGhostValues(domain_, kept);
    positions = std::move(kept);
    // the ledger's dissipations: rank 0 holds the whole, the others none of it
    if (!domain_.ranks->root())
      for (ExactSum* sum :
           {&energy_.law.friction, &energy_.law.rolling, &energy_.law.softening, &energy_.damping,
            &energy_.compactionRemoved, &energy_.softeningRemoved})
        *sum = ExactSum{};
  }
  detection_.restore(std::move(positions), std::move(poses), std::move(bodyPoses), spheresMoved,
                     rebuilds);
}

void Simulation::holdPartners(SectionReader& in) {
  // the partners b of the interactions kept that are not of the run (b > a, so after it),
  // found on a second pass over the spheres, which stops at the last of them
  const auto me = std::size_t(domain_.ranks->rank());
  const std::uint32_t from = domain_.firstGid[me], to = domain_.firstGid[me + 1];
  std::vector<std::uint32_t> partners;
  for (const std::vector<Index>* b : {&links.b, &contacts.b})
    for (const Index g : *b)
      if (g >= to) partners.push_back(g);
  std::sort(partners.begin(), partners.end());
  partners.erase(std::unique(partners.begin(), partners.end()), partners.end());
  const Index own = to - from;
  Particles& p = particles;
  holdSpheres(p, removedPerSphere_, own + partners.size());
  ByteReader s = in.section("particles");
  const std::size_t n = s.count(sphereBytes);
  std::size_t next = 0;
  for (std::size_t g = 0; g < n && next < partners.size(); ++g) {
    const StoredSphere r = readSphere(s, g, bodies.size());
    if (g == partners[next]) put(p, removedPerSphere_, own + next++, r);
  }
  // the local spheres in gid order: the run, then the partners
  domain_.gid.resize(own + partners.size());
  for (Index i = 0; i < own; ++i) domain_.gid[i] = from + i;
  std::copy(partners.begin(), partners.end(), domain_.gid.begin() + own);
  domain_.ownedBegin = 0;
  domain_.ownedEnd = own;
  auto local = [&](Index g) {
    return g < to ? g - from
                  : own + Index(std::lower_bound(partners.begin(), partners.end(), g) -
                                partners.begin());
  };
  for (std::vector<Index>* v : {&links.a, &links.b, &contacts.a, &contacts.b, &bodyContacts.a})
    for (Index& i : *v) i = local(i);
}

void Simulation::keepOwnPart() {
  MembraneContacts* onMembrane = membrane ? &membrane->contacts : nullptr;
  migrate(domain_, domain_.firstGid, particles, links, contacts, bodyContacts, removedPerSphere_,
          onMembrane);
  refreshHalo(domain_, particles, links, contacts, bodyContacts, removedPerSphere_,
              haloWidth(particles, links, detection_.skin(), *domain_.ranks), onMembrane);
  detection_.setRanks(*domain_.ranks, domain_.ownedBegin, domain_.ownedEnd);
}

}  // namespace demcrete
