// demcrete: the command line. Each subcommand reads its config, runs, and writes its
// outputs atomically; any error is one line on stderr and exit status 2.
#include <chrono>
#include <cstdio>
#include <exception>
#include <string>
#include <thread>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "app/commands.hpp"
#include "app/completion.hpp"
#include "core/build_info.hpp"
#include "core/ranks.hpp"
#include "launch/launcher.hpp"
#include "setup/config_reader.hpp"

namespace {

// An error, in one line, exit status 2. On several ranks a rank that fails would leave the
// others waiting in a collective, so it ends the run: rank 0 says why at once; another rank
// waits a moment first (an error every rank finds, a config's, has ended the run from rank 0
// by then), then says it with its rank.
int failure(const char* what) {
  const demcrete::Ranks& ranks = demcrete::Ranks::world();
  if (ranks.size() > 1 && !ranks.root()) {
    std::this_thread::sleep_for(std::chrono::seconds(2));
    std::fprintf(stderr, "demcrete: error: rank %d: %s\n", ranks.rank(), what);
  } else {
    std::fprintf(stderr, "demcrete: error: %s\n", what);
  }
  if (ranks.size() == 1) return 2;
  std::fflush(stderr);
  ranks.abort(2);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"demcrete: discrete element simulation of concrete under extreme confinement"};
  app.require_subcommand(1);
  // the build record (docs/CLI.md): version, git commit, compiler, SIMD paths
  app.set_version_flag("--version", demcrete::buildInfoText(),
                       "print the version, git commit, compiler and SIMD paths, and exit");
  app.add_flag_callback(
      "--bash-completion",
      [&app] {
        std::fputs(demcrete::bashCompletion(app).c_str(), stdout);
        throw CLI::Success();
      },
      "print the bash completion script, and exit");

  std::string lawConfig, lawOut;
  CLI::App* law = app.add_subcommand(
      "law", "drive two spheres through a path of relative motions; write the law's response");
  law->add_option("config", lawConfig, "law config (TOML: [material], [pair], [[path]])")
      ->required();
  law->add_option("--out", lawOut, "output CSV file")->required();

  std::string packConfig, packOut, packExport, packImport;
  CLI::App* pack = app.add_subcommand(
      "pack", "generate a dense isotropic sample (or import one); print its JSON report");
  pack->add_option("config", packConfig, "pack config (TOML: [pack]); absent: the defaults");
  pack->add_option("--out", packOut, "sample file to write (demcrete sample format)")->required();
  pack->add_option("--export-text", packExport, "also write the spheres as 'x y z r' lines");
  pack->add_option("--import", packImport, "read the spheres from 'x y z r' text (or YADE's)");

  std::string runConfig, runOut;
  int runThreads = 0;
  CLI::App* run = app.add_subcommand(
      "run", "run a lab test (a paper preset or a loading path); write its curve and summary");
  run->add_option("config", runConfig,
                  "run config (TOML: [sample] or [pack], [material], [protocol], [simulation])")
      ->required();
  run->add_option("--out", runOut, "output folder (default out/run)");
  run->add_option("--threads", runThreads, "OpenMP threads");
  bool noPlot = false, resume = false;
  std::int64_t stopAtStep = 0;
  run->add_flag("--no-plot", noPlot, "do not make the plots (DIR/plots/) at the end");
  run->add_flag("--resume", resume, "continue from DIR/checkpoint (docs/RELIABILITY.md)");
  // a checkpoint at the end of step N, then stop as on SIGTERM: the split-run tests
  run->add_option("--stop-at-step", stopAtStep)->group("");

  std::string plotDir;
  CLI::App* plot = app.add_subcommand("plot", "plot a run folder into DIR/plots/ (PNG and SVG)");
  plot->add_option("dir", plotDir, "a folder written by demcrete run")->required();

  demcrete::FolderArgs campaign, calibrate, targets;
  CLI::App* campaignApp = demcrete::addFolderCommand(
      app, campaign, "campaign",
      "run a list of lab tests in parallel, on one sample or each on its own; write report.html",
      "campaign (TOML: the tables of run, [[test]]s)", "output folder (default out/campaign)",
      "tests at a time (default: one per core)");
  campaignApp
      ->add_option("--only", campaign.only,
                   "run only these tests (names, comma-separated); the report shows them")
      ->delimiter(',');
  CLI::App* calibrateApp = demcrete::addFolderCommand(
      app, calibrate, "calibrate",
      "fit the local parameters to lab targets, stage by stage; write calibrated.toml",
      "calibration (TOML: [pack] or [sample], [material], [targets], [stages.*])",
      "output folder (default out/calibration)", "simulations at a time (default: one per core)");
  CLI::App* targetsApp = demcrete::addFolderCommand(
      app, targets, "targets",
      "make calibration targets with the model from a calibration config's [material]",
      "calibration config (its [material] is the truth)", "output folder (default out/targets)",
      "simulations at a time (default: one per core)");

  demcrete::BenchSettings bench;
  CLI::App* benchCommand = app.add_subcommand(
      "bench", "time full steps on the paper's 10,000-sphere sample; print JSON");
  benchCommand->add_option("--steps", bench.steps, "steps to time");
  benchCommand->add_option("--threads", bench.threads, "OpenMP threads");
  benchCommand->add_option("--sample", bench.sample, "sample file (default: generate one)");
  benchCommand->add_option("--import", bench.importText, "spheres as 'x y z r' text (or YADE's)");
  benchCommand->add_option("--particles", bench.particles, "spheres of a generated sample");
  benchCommand->add_option("--seed", bench.seed, "seed of a generated sample");
  benchCommand->add_option("--mean-links", bench.meanLinks, "links per sphere (solves gamma)");
  benchCommand->add_option("--interaction-range", bench.interactionRange,
                           "gamma (instead of --mean-links)");
  benchCommand->add_option("--strain-rate", bench.strainRate, "affine axial compression [1/s]");
  benchCommand->add_option("--mesh-triangles", bench.meshTriangles,
                           "a fixed flat mesh plate of about N triangles on the sample's top");
  benchCommand->add_option("--rebalance-threshold", bench.rebalanceThreshold,
                           "on several ranks: move the cuts once the largest rank's work exceeds "
                           "the mean by this factor (1: at every rebuild; 0: never)");
  benchCommand->add_flag("--density-scaling", bench.densityScaling,
                         "scale each sphere's mass so that all are stable at the median step");

  CLI11_PARSE(app, argc, argv);
  try {
    if (law->parsed()) return demcrete::lawCommand(lawConfig, lawOut);
    if (pack->parsed()) return demcrete::packCommand(packConfig, packOut, packExport, packImport);
    if (run->parsed())
      return demcrete::runCommand(runConfig, runOut, runThreads, !noPlot, resume, stopAtStep);
    if (plot->parsed()) return demcrete::plotCommand(plotDir);
    if (campaignApp->parsed()) return demcrete::campaignCommand(campaign);
    if (calibrateApp->parsed()) return demcrete::calibrateCommand(calibrate);
    if (targetsApp->parsed()) return demcrete::targetsCommand(targets);
    if (benchCommand->parsed()) return demcrete::benchCommand(bench);
  } catch (const demcrete::Interrupted& e) {  // Slurm jobs were cancelled
    std::fprintf(stderr, "demcrete: error: %s\n", e.what());
    return 128 + e.signal;
  } catch (const std::exception& e) {
    return failure(e.what());
  }
  return 0;
}
