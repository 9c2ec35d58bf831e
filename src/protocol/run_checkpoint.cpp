#include "protocol/run_checkpoint.hpp"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <regex>

#include <fmt/format.h>

#include "core/hash.hpp"
#include "launch/installed_files.hpp"
#include "record/durable_file.hpp"

namespace demcrete {

namespace {

namespace fs = std::filesystem;

std::vector<std::string> sectionNames() {
  std::vector<std::string> names = {"identity"};
  for (const std::string& s : Simulation::stateSections()) names.push_back(s);
  for (const std::string& s : ProtocolRunner::stateSections()) names.push_back(s);
  names.push_back("outputs");
  return names;
}

template <class T>
std::uint64_t hashBits(T v, std::uint64_t h) {
  char bytes[sizeof v];
  std::memcpy(bytes, &v, sizeof v);
  return fnv1a(std::string_view(bytes, sizeof v), h);
}

std::string hex(std::uint64_t h) { return fmt::format("{:016x}", h); }

// "" when it fits, else what differs
std::string mismatch(const RunIdentity& found, const RunIdentity& expected) {
  auto differs = [](const char* what, std::uint64_t a, std::uint64_t b) {
    return fmt::format("written for another {} (its hash {}, this run's {})", what, hex(a), hex(b));
  };
  if (found.config != expected.config) return differs("config", found.config, expected.config);
  if (found.sample != expected.sample) return differs("sample", found.sample, expected.sample);
  if (found.build != expected.build)
    return differs("build of demcrete", found.build, expected.build);
  return "";
}

void writeEntries(ByteWriter& w, const Snapshots::Entries& entries) {
  w.list(entries, [&](const std::pair<double, std::string>& e) {
    w.f64(e.first);
    w.text(e.second);
  });
}

Snapshots::Entries readEntries(ByteReader& r) {
  return r.list<std::pair<double, std::string>>(16, [&] {
    const double time = r.f64();
    std::string file = r.text();
    // a snapshot file of the run's own folder, as Snapshots names them
    if (file.find("..") != std::string::npos || file.empty() || file.front() == '/')
      r.fail(fmt::format("snapshot file \"{}\": not in the run's folder", file));
    return std::pair{time, file};
  });
}

}  // namespace

std::uint64_t sampleHash(const Sample& s) {
  std::uint64_t h = fnvOffset;
  for (const Vec3* v : {&s.box.lo, &s.box.hi})
    for (double x : {v->x, v->y, v->z}) h = hashBits(x, h);
  h = hashBits(s.seed, h);
  h = hashBits(std::uint64_t(s.size()), h);
  for (std::size_t i = 0; i < s.size(); ++i) {
    for (double x : {s.position[i].x, s.position[i].y, s.position[i].z}) h = hashBits(x, h);
    h = hashBits(s.radius[i], h);
  }
  return h;
}

std::uint64_t programHash(const fs::path& program) { return fnv1a(readWholeFile(program)); }

std::uint64_t buildHash() {
  // the running executable's bits even when its file was replaced since it started
  static const std::uint64_t hash =
      programHash(codeIsExecutable() ? fs::path("/proc/self/exe") : codeFile());
  return hash;
}

fs::path checkpointFile(const fs::path& dir) { return dir / "checkpoint"; }

namespace {

// the checkpoint's sections in their order
void writeCheckpointSections(SectionWriter& sections, const RunIdentity& identity,
                             const Simulation& sim, const ProtocolRunner& runner,
                             const CheckpointOutputs& outputs) {
  ByteWriter& id = sections.add("identity");
  id.u64(identity.config);
  id.u64(identity.sample);
  id.u64(identity.build);
  id.i64(sim.steps());
  id.f64(sim.time());
  sim.writeState(sections);
  runner.writeState(sections);
  ByteWriter& out = sections.add("outputs");
  out.u64(outputs.curveLength);
  out.u64(outputs.curveHash);
  writeEntries(out, outputs.spheres);
  writeEntries(out, outputs.interactions);
  out.f64(outputs.wallSeconds);
  out.f64(outputs.initialTimeStep);
  out.list(outputs.cracks, [&](const BrokenLink& l) {
    out.i64(l.step);
    out.u32(l.a);
    out.u32(l.b);
    out.vec3(l.midpoint);
  });
}

}  // namespace

std::string checkpointBytes(const RunIdentity& identity, const Simulation& sim,
                            const ProtocolRunner& runner, const CheckpointOutputs& outputs) {
  SectionWriter sections;
  writeCheckpointSections(sections, identity, sim, runner, outputs);
  return sections.file(checkpointMagic, checkpointVersion);
}

std::uint64_t writeCheckpoint(const fs::path& file, const RunIdentity& identity,
                              const Simulation& sim, const ProtocolRunner& runner,
                              const CheckpointOutputs& outputs) {
  const WriteSections write = [&](SectionWriter& sections) {
    writeCheckpointSections(sections, identity, sim, runner, outputs);
  };
  const SectionLayout layout = measureSections(write);
  // on several ranks, the others send their parts to rank 0 for both of its passes
  if (!sim.domain().ranks->root()) {
    measureSections(write);
    return layout.fileBytes;
  }
  replaceKeepingPrevious(file, layout.fileBytes, [&](ByteSink& out) {
    writeSectionFile(out, checkpointMagic, checkpointVersion, layout, write);
  });
  return layout.fileBytes;
}

CheckpointReader::CheckpointReader(std::string_view bytes, bool checksums)
    : CheckpointReader(
          SectionReader(bytes, checkpointMagic, checkpointVersion, sectionNames(), checksums)) {}

CheckpointReader CheckpointReader::fromFile(const fs::path& file) {
  return CheckpointReader(
      SectionReader::fromFile(file, checkpointMagic, checkpointVersion, sectionNames()));
}

CheckpointReader::CheckpointReader(SectionReader sections) : sections_(std::move(sections)) {
  ByteReader id = sections_.next("identity");
  identity_.config = id.u64();
  identity_.sample = id.u64();
  identity_.build = id.u64();
  step_ = id.i64();
  time_ = id.f64();
  id.finish();
}

std::pair<std::uint64_t, std::uint64_t> CheckpointReader::curve() const {
  ByteReader out = sections_.section("outputs");
  const std::uint64_t length = out.u64();
  return {length, out.u64()};
}

void CheckpointReader::restore(Simulation& sim, ProtocolRunner& runner,
                               CheckpointOutputs& outputs) {
  sim.readState(sections_);
  if (sim.steps() != step_)
    throw FormatError(
        fmt::format("section 2 \"time loop\": step {}; the identity says {}", sim.steps(), step_));
  runner.readState(sections_);
  ByteReader out = sections_.next("outputs");
  outputs.curveLength = out.u64();
  outputs.curveHash = out.u64();
  outputs.spheres = readEntries(out);
  outputs.interactions = readEntries(out);
  outputs.wallSeconds = out.f64();
  outputs.initialTimeStep = out.f64();
  outputs.cracks = out.list<BrokenLink>(8 + 4 + 4 + 24, [&] {
    BrokenLink l;
    l.step = out.i64();
    l.a = out.u32();
    l.b = out.u32();
    l.midpoint = out.vec3();
    return l;
  });
  out.finish();
}

Resumed resumeCheckpoint(const fs::path& dir, const RunIdentity& identity, Simulation& sim,
                         ProtocolRunner& runner, CheckpointOutputs& outputs) {
  const fs::path main = checkpointFile(dir), previous = previousOf(main);
  std::vector<std::string> problems;
  for (const fs::path& file : {main, previous}) {
    std::error_code error;
    if (!fs::exists(file, error)) {
      if (file == main) problems.push_back(fmt::format("{}: missing", file.string()));
      continue;
    }
    try {
      CheckpointReader reader = CheckpointReader::fromFile(file);
      // another config, sample or build: refused, whatever the previous one holds
      if (const std::string why = mismatch(reader.identity(), identity); !why.empty())
        throw CheckpointError(fmt::format(
            "{}: section 1 \"identity\": {}; resume with the config, sample and build it was "
            "written with, or run without --resume",
            file.string(), why));
      reader.restore(sim, runner, outputs);
      Resumed r{file, reader.step(), {}};
      if (file == previous)
        r.warnings.push_back(fmt::format("{}; resumed from {} (step {}) instead", problems.front(),
                                         previous.string(), reader.step()));
      return r;
    } catch (const FormatError& e) {
      problems.push_back(fmt::format("{}: {}", file.string(), e.what()));
    } catch (const CheckpointError&) {
      throw;
    } catch (const std::runtime_error& e) {  // unreadable
      problems.push_back(e.what());
    }
  }
  if (problems.size() == 1 && problems.front() == fmt::format("{}: missing", main.string()))
    throw CheckpointError(fmt::format(
        "{}: no checkpoint to resume from; run without --resume to start the test", dir.string()));
  std::string all;
  for (const std::string& p : problems) all += (all.empty() ? "" : "; ") + p;
  throw CheckpointError(all + "; nothing run");
}

CheckpointInfo inspectCheckpoint(const fs::path& dir, const RunIdentity& identity) {
  CheckpointInfo info;
  const fs::path main = checkpointFile(dir);
  for (const fs::path& file : {main, previousOf(main)}) {
    std::error_code error;
    if (!fs::exists(file, error)) continue;
    info.found = true;
    try {
      const CheckpointReader reader = CheckpointReader::fromFile(file);
      info.problem = mismatch(reader.identity(), identity);
      info.step = reader.step();
      // whole: the run would resume from it, or refuse it; with curve.csv gone or changed
      // since, the resume would fail
      if (info.problem.empty()) try {
          const auto [length, hash] = reader.curve();
          AppendFile::check(dir / "curve.csv", length, hash);
        } catch (const std::runtime_error& e) {
          info.problem = e.what();
        }
      info.usable = info.problem.empty();
      return info;
    } catch (const std::runtime_error& e) {
      info.problem = e.what();
    }
  }
  return info;
}

void removeCheckpoints(const fs::path& dir) {
  std::error_code ignored;
  fs::remove(checkpointFile(dir), ignored);
  fs::remove(previousOf(checkpointFile(dir)), ignored);
}

void removeStaleTemporaries(const fs::path& dir) {
  static const std::regex temporary(R"(.*\.tmp([0-9]{1,9}))");
  for (const fs::path& folder : {dir, dir / "snapshots"}) {
    std::error_code error;
    for (const auto& entry : fs::directory_iterator(folder, error)) {
      const std::string name = entry.path().filename().string();
      std::smatch match;
      if (!entry.is_regular_file(error) || !std::regex_match(name, match, temporary)) continue;
      // a live process's (not this one's) may be being written
      const auto pid = ::pid_t(std::stol(match[1].str()));
      if (pid > 0 && pid != ::getpid() && (::kill(pid, 0) == 0 || errno == EPERM)) continue;
      fs::remove(entry.path(), error);
    }
  }
}

}  // namespace demcrete
