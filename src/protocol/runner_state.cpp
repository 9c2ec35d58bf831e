// ProtocolRunner::writeState and readState: the runner's state as checkpoint sections
// (record/binary_sections.hpp), field by field.
#include <fmt/format.h>

#include "protocol/runner.hpp"
#include "protocol/stage_run.hpp"
#include "record/binary_sections.hpp"
#include "record/rank_parts.hpp"

namespace demcrete {

namespace {

// a row: step, 15 values, the counts, broken, unbalanced, the energy balance, the bodies'
// count (then their readings); its stage and rate factor
constexpr std::size_t rowBytes = 8 + 15 * 8 + allInteractionStates.size() * 8 + 8 + 8 +
                                 EnergyBalance::fields.size() * 8 + 8 + 8 + 8;
constexpr std::size_t stageLogBytes = 8 + 8 + 8 + 8 + 8 + 8 + readingBytes + 8;

void write(ByteWriter& w, const MacroState& m) {
  w.i64(m.step);
  w.f64(m.time);
  for (double v : m.strain) w.f64(v);
  w.f64(m.ev);
  w.f64(m.evSum);
  for (double v : m.stress) w.f64(v);
  w.f64(m.p);
  w.f64(m.q);
  for (double v : m.interiorStrain) w.f64(v);
  w.f64(m.evInterior);
  for (std::size_t v : m.counts) w.u64(v);
  w.u64(m.broken);
  w.f64(m.unbalanced);
  for (double EnergyBalance::*f : EnergyBalance::fields) w.f64(m.energy.*f);
  w.u64(m.bodies.size());
  for (const BodyReading& b : m.bodies) {
    for (const Vec3* v : {&b.position, &b.velocity, &b.force, &b.torque}) w.vec3(*v);
    w.f64(b.normalForce);
    w.f64(b.radius);
  }
}

MacroState readRow(ByteReader& r) {
  MacroState m;
  m.step = r.i64();
  m.time = r.f64();
  for (double& v : m.strain) v = r.f64();
  m.ev = r.f64();
  m.evSum = r.f64();
  for (double& v : m.stress) v = r.f64();
  m.p = r.f64();
  m.q = r.f64();
  for (double& v : m.interiorStrain) v = r.f64();
  m.evInterior = r.f64();
  for (std::size_t& v : m.counts) v = std::size_t(r.u64());
  m.broken = std::size_t(r.u64());
  m.unbalanced = r.f64();
  for (double EnergyBalance::*f : EnergyBalance::fields) m.energy.*f = r.f64();
  m.bodies.resize(r.count(4 * 24 + 2 * 8));
  for (BodyReading& b : m.bodies) {
    for (Vec3* v : {&b.position, &b.velocity, &b.force, &b.torque}) *v = r.vec3();
    b.normalForce = r.f64();
    b.radius = r.f64();
  }
  return m;
}

void write(ByteWriter& w, const StageLog& s) {
  w.text(s.name);
  w.i64(s.firstStep);
  w.i64(s.steps);
  w.text(s.stoppedBy);
  w.u64(s.firstRow);
  w.u64(s.rows);
  writeReading(w, s.start);
  w.f64(s.sense);
}

StageLog readStageLog(ByteReader& r) {
  StageLog s;
  s.name = r.text();
  s.firstStep = r.i64();
  s.steps = r.i64();
  s.stoppedBy = r.text();
  s.firstRow = std::size_t(r.u64());
  s.rows = std::size_t(r.u64());
  s.start = readReading(r);
  s.sense = r.f64();
  return s;
}

}  // namespace

const std::vector<std::string>& ProtocolRunner::stateSections() {
  static const std::vector<std::string> names = {"run log", "runner"};
  return names;
}

void ProtocolRunner::writeState(SectionWriter& out) const {
  // the log: what strains are measured from, the rows, the stages that ended
  ByteWriter& w = out.add("run log");
  const MacroReference& ref = log_.reference;
  for (int a : ref.axes) w.u8(std::uint8_t(a));
  for (double l : ref.length0) w.f64(l);
  // (the spheres' lists: each rank's own, in gid order; record/rank_parts.hpp)
  const Domain& d = sim_.domain();
  const std::uint32_t firstGid = d.firstGid[std::size_t(d.ranks->rank())];
  writeRankParts(w, *d.ranks, ref.position0.size(), [&](ByteWriter& part) {
    for (const Vec3& x : ref.position0) part.vec3(x);
  });
  writeRankParts(w, *d.ranks, ref.interior.size(), [&](ByteWriter& part) {
    for (const Index i : ref.interior) part.u32(firstGid + i);
  });
  for (bool f : ref.fromPlates) w.flag(f);
  w.u64(log_.rows.size());
  for (std::size_t k = 0; k < log_.rows.size(); ++k) {
    write(w, log_.rows[k]);
    w.u64(log_.rowStage[k]);
    w.f64(log_.rowRateFactor[k]);
  }
  w.list(log_.stages, [&](const StageLog& s) { write(w, s); });
  w.u64(log_.heldSpheres);
  w.f64(log_.rateFactorLowest);
  w.flag(log_.maxStepsReached);
  w.f64(log_.penetration);
  w.f64(log_.exitTime);

  // the stage under way
  ByteWriter& r = out.add("runner");
  r.u64(stage_);
  r.f64(factor_);
  r.i64(totalSteps_);
  r.flag(run_ != nullptr);
  if (run_) {
    write(r, stageLog_);
    run_->write(r);
  }
}

void ProtocolRunner::readState(SectionReader& in) {
  const std::size_t spheres = sim_.domain().spheres(), stages = protocol_.stages.size();
  ByteReader w = in.next("run log");
  RunLog log;
  MacroReference& ref = log.reference;
  for (int& a : ref.axes) a = w.below(3, "axis");
  for (double& l : ref.length0) l = w.f64();
  // the rank's own part, read as it passes (sim/simulation_state.cpp: the simulation has kept
  // its own spheres, a run of gids)
  const Domain& d = sim_.domain();
  const std::uint32_t first = d.firstGid[std::size_t(d.ranks->rank())];
  const std::uint32_t last = d.firstGid[std::size_t(d.ranks->rank()) + 1];
  const std::size_t referenced = w.count(24);
  if (referenced != spheres)
    w.fail(
        fmt::format("reference positions of {} spheres; this sample has {}", referenced, spheres));
  ref.position0.reserve(last - first);
  for (std::size_t g = 0; g < referenced; ++g) {
    const Vec3 x = w.vec3();
    if (g >= first && g < last) ref.position0.push_back(x);
  }
  ref.interiorSpheres = w.count(4);
  for (std::size_t k = 0; k < ref.interiorSpheres; ++k) {
    const Index i = w.u32();
    if (i >= spheres) w.fail(fmt::format("interior sphere {}: no such sphere", i));
    if (i >= first && i < last) ref.interior.push_back(i - first);
  }
  for (bool& f : ref.fromPlates) f = w.flag();
  ref.firstGid = d.firstGid;
  const std::size_t rows = w.count(rowBytes);
  for (std::size_t k = 0; k < rows; ++k) {
    log.rows.push_back(readRow(w));
    log.rowStage.push_back(std::size_t(w.u64()));
    log.rowRateFactor.push_back(w.f64());
    if (log.rowStage.back() >= stages)
      w.fail(
          fmt::format("row {} of stage {}; the protocol has {}", k, log.rowStage.back(), stages));
  }
  log.stages = w.list<StageLog>(stageLogBytes, [&] { return readStageLog(w); });
  // a stage that ended recorded its last step
  for (const StageLog& s : log.stages)
    if (s.firstRow > rows || s.rows > rows - s.firstRow || s.rows == 0)
      w.fail(fmt::format("stage \"{}\" with {} rows from row {}; the log has {}", s.name, s.rows,
                         s.firstRow, rows));
  log.heldSpheres = std::size_t(w.u64());
  log.rateFactorLowest = w.f64();
  log.maxStepsReached = w.flag();
  log.penetration = w.f64();
  log.exitTime = w.f64();
  w.finish();

  ByteReader r = in.next("runner");
  const std::size_t stage = std::size_t(r.u64());
  factor_ = r.f64();
  totalSteps_ = r.i64();
  const bool running = r.flag();
  if (stage > stages || log.stages.size() != stage ||
      running != (stage < stages && !log.maxStepsReached))
    r.fail(fmt::format("stage {} of {} with {} ended, {}", stage, stages, log.stages.size(),
                       running ? "under way" : "none under way"));
  stage_ = stage;
  log_ = std::move(log);
  run_.reset();
  if (running) {
    stageLog_ = readStageLog(r);
    if (stageLog_.firstRow > rows || stageLog_.firstStep < 0 || stageLog_.firstStep > sim_.steps())
      r.fail(
          fmt::format("stage \"{}\" under way from row {} and step {}; the log has {} rows, the "
                      "simulation is at step {}",
                      stageLog_.name, stageLog_.firstRow, stageLog_.firstStep, rows, sim_.steps()));
    run_ = std::make_unique<StageRun>(protocol_.stages[stage_], PlateReading{}, 0,
                                      settings_.speedRamp);
    run_->read(r);
  }
  r.finish();
}

}  // namespace demcrete
