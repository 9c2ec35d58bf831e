// demcrete run CONFIG.toml [--out DIR] [--threads N] [--no-plot] [--resume]: one lab test
// (protocol/lab_test.hpp) with a progress line; prints the summary JSON on stdout, or, when
// a signal stopped it, where its checkpoint is (exit status 4).
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <functional>

#include <fmt/format.h>

#include "app/commands.hpp"
#include "core/ranks.hpp"
#include "protocol/lab_test.hpp"
#include "setup/run_config.hpp"

namespace demcrete {

namespace {

using Clock = std::chrono::steady_clock;

// a one-line status on a terminal, plain log lines every 10 s otherwise
class ProgressPrinter {
 public:
  ProgressPrinter() : terminal_(isatty(fileno(stderr)) != 0), last_(Clock::now()) {}

  void operator()(const Progress& p) {
    const auto now = Clock::now();
    const double since = std::chrono::duration<double>(now - last_).count();
    const bool edge = p.stageDone || p.state->step == firstStep(p);
    if (!edge && since < (terminal_ ? 0.2 : 10.0)) return;
    last_ = now;
    const MacroState& m = *p.state;
    constexpr int width = 20;
    const int done = static_cast<int>(p.fraction * width);
    const std::string line = fmt::format(
        "stage {}/{} {:<21} [{}{}] {:3.0f} %  step {:>8}  eps1 {:+.4f} %  s1 {:8.2f} MPa  p "
        "{:7.2f} MPa  q {:8.2f} MPa  broken {}",
        p.stage + 1, p.stages, *p.stageName, std::string(done, '#'), std::string(width - done, '.'),
        100 * p.fraction, m.step, 100 * m.strain[0], m.stress[0] / 1e6, m.p / 1e6, m.q / 1e6,
        m.broken);
    if (terminal_)
      std::fprintf(stderr, "\r%s%s", line.c_str(), p.stageDone ? "\n" : "");
    else
      std::fprintf(stderr, "%s%s\n", line.c_str(), p.stageDone ? "  (stage done)" : "");
  }

 private:
  std::int64_t firstStep(const Progress& p) {
    if (p.stage != stage_) {
      stage_ = p.stage;
      first_ = p.state->step;
    }
    return first_;
  }
  bool terminal_;
  Clock::time_point last_;
  std::size_t stage_ = std::size_t(-1);
  std::int64_t first_ = 0;
};

}  // namespace

int runCommand(const std::string& config, const std::string& out, int threads, bool plot,
               bool resume, std::int64_t stopAtStep) {
  LabTestOptions options;
  if (!out.empty()) options.out = out;
  options.threads = threads;
  options.plot = plot;
  options.resume = resume;
  options.stopAtStep = stopAtStep;
  ProgressPrinter printer;
  options.progress = std::ref(printer);
  options.log = [](const std::string& line) {
    std::fprintf(stderr, "demcrete: %s\n", line.c_str());
  };
  const LabTest test = runLabTest(readRunConfig(config), options);
  // on several ranks rank 0 says what is said (the others return the same status)
  const bool says = Ranks::world().root();
  if (test.interrupted) {
    if (says) std::fprintf(stderr, "\ndemcrete: %s\n", interruptedMessage(test).c_str());
    return exitInterrupted;
  }
  // (its warnings were told as they came, through options.log)
  if (says) fmt::print("{}\n", test.summary.dump(2));
  std::fflush(stdout);
  if (!test.finished()) {
    if (says) std::fprintf(stderr, "demcrete: error: %s\n", maxStepsMessage(test).c_str());
    return exitMaxSteps;
  }
  return 0;
}

}  // namespace demcrete
