// The commands as calls: run_test (`demcrete run`), run_campaign, calibrate and
// make_targets, each from a TOML file's path or a dict, through the same library calls as
// the command line; and the OpenMP thread count.
#include <omp.h>
#include <stdlib.h>

#include <exception>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "calibrate/calibration.hpp"
#include "campaign/campaign.hpp"
#include "config_table.hpp"
#include "core/ranks.hpp"
#include "errors.hpp"
#include "protocol/lab_test.hpp"
#include "protocol/run_outputs.hpp"
#include "setup/config_reader.hpp"

namespace demcrete::python {

namespace {

namespace fs = std::filesystem;

// what run_test returns
struct TestResult {
  py::dict summary, curve;
  py::object out;  // the results' folder, or None
  bool finished = true;
  py::list warnings;
};

// a scratch folder for a run whose files nobody asked for, removed with it
class ScratchFolder {
 public:
  ScratchFolder() {
    std::string pattern = (fs::temp_directory_path() / "demcrete-run-XXXXXX").string();
    if (!mkdtemp(pattern.data())) throw std::runtime_error("run_test: no temporary folder");
    path_ = pattern;
  }
  ~ScratchFolder() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// curve.csv's columns at full precision: integers for the counts, the stage's name as text
py::dict curveColumns(const Protocol& protocol, const RunLog& log,
                      const std::vector<Body>& bodies) {
  const std::size_t rows = log.rows.size();
  const std::vector<CurveValue> names = curveValues(MacroState{}, 1, bodies);
  std::vector<std::vector<double>> values(names.size(), std::vector<double>(rows));
  py::list stage;
  for (std::size_t k = 0; k < rows; ++k) {
    const std::vector<CurveValue> v = curveValues(log.rows[k], log.rowRateFactor[k], bodies);
    for (std::size_t i = 0; i < v.size(); ++i) values[i][k] = v[i].value;
    stage.append(protocol.stages[log.rowStage[k]].name);
  }
  const py::object array = py::module_::import("numpy").attr("array");
  py::dict curve;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i == 2) curve["stage"] = array(stage, py::arg("dtype") = "str");
    if (names[i].digits == 0) {
      py::array_t<std::int64_t> column{py::ssize_t(rows)};
      for (std::size_t k = 0; k < rows; ++k) column.mutable_at(k) = std::int64_t(values[i][k]);
      curve[py::str(names[i].name)] = column;
    } else {
      curve[py::str(names[i].name)] = py::array_t<double>(py::ssize_t(rows), values[i].data());
    }
  }
  return curve;
}

py::dict progressDict(const Progress& p) {
  py::dict d;
  d["stage"] = p.stage + 1;
  d["stages"] = p.stages;
  d["name"] = p.stageName ? *p.stageName : std::string();
  d["fraction"] = p.fraction;
  d["stage_done"] = p.stageDone;
  const MacroState& m = *p.state;
  d["step"] = m.step;
  d["eps1"] = m.strain[0];
  d["s1"] = m.stress[0];
  d["p"] = m.p;
  d["q"] = m.q;
  d["broken"] = m.broken;
  return d;
}

TestResult runTest(py::handle config, py::object out, std::optional<int> threads,
                   std::optional<bool> plot, py::object progress, bool resume) {
  const ConfigSource source = configOf(config, "run_test config");
  RunConfig c = source.isFile ? readRunConfig(source.file) : readRunTable(source.root, source.dir);
  LabTestOptions options;
  options.ranks = &Ranks::self();  // one rank, even in a script started by mpirun
  options.threads = threads.value_or(0);
  options.plot = plot.value_or(!out.is_none());
  // OUT/checkpoint of an earlier run_test: its identity names this module's build, so only
  // this module continues it (`demcrete run --resume` refuses it as another build's)
  options.resume = resume;
  std::optional<ScratchFolder> scratch;
  if (out.is_none()) {
    if (options.plot)
      throw ConfigError("run_test plot = True: without out= there is nowhere to put the plots");
    if (resume)
      throw ConfigError("run_test resume = True: without out= there is no checkpoint to resume");
    scratch.emplace();
    options.out = scratch->path();
    c.snapshots = false;       // nobody would see them
    c.checkpointInterval = 0;  // nor resume from them
  } else {
    options.out = pathOf(out);
  }
  // Ctrl-C is Python's (KeyboardInterrupt at the next row), not the CLI's checkpoint-and-stop
  options.handleSignals = false;
  // at each recorded row: Ctrl-C, and the caller's progress function
  options.progress = [&progress](const Progress& p) {
    py::gil_scoped_acquire gil;
    checkSignals();
    if (!progress.is_none()) progress(progressDict(p));
  };

  std::optional<LabTest> test;
  {
    py::gil_scoped_release release;
    test = runLabTest(c, options);
  }
  TestResult r;
  r.summary = objectOf(test->summary);
  r.curve = curveColumns(test->protocol, test->log, test->bodies);
  r.out = out.is_none() ? py::object(py::none()) : py::str(fs::absolute(options.out).string());
  r.finished = test->finished();
  for (const std::string& w : test->warnings) r.warnings.append(w);
  if (!r.finished) {
    const std::string message = maxStepsMessage(*test);
    r.warnings.append(message);
    if (PyErr_WarnEx(PyExc_RuntimeWarning, message.c_str(), 1) != 0) throw py::error_already_set();
  }
  return r;
}

// thrown through the library when the caller's log function raised, to stop the command;
// not a std::exception, so that no `catch (const std::exception&)` takes it for a failure
struct LogRaised {};

// the log of a long command: stderr, or the caller's function (a line at a time). The
// library copies and drops the log with the GIL released, so the function is held where
// only the GIL's holder touches it. Its first exception is kept, the command stopped by
// LogRaised (where a line is logged during unwinding: dropped, the command goes on), and
// raised again by raiseLogError once the command has returned; later lines are dropped.
class PythonLog {
 public:
  explicit PythonLog(py::object function)
      : state_(new State{std::move(function), std::nullopt}, [](State* s) {
          py::gil_scoped_acquire gil;
          delete s;
        }) {}

  MessageLog log() const {
    if (state_->function.is_none()) return logToStderr;
    return [state = state_](const std::string& line) {
      {
        py::gil_scoped_acquire gil;
        if (!state->error) {
          try {
            state->function(line);
            return;
          } catch (py::error_already_set& e) {
            state->error = e;
          }
        }
      }
      if (std::uncaught_exceptions() == 0) throw LogRaised{};
    };
  }

  // after the command (with the GIL): the log function's exception, unchanged
  void raiseLogError() const {
    if (state_->error) throw *state_->error;
  }

 private:
  struct State {
    py::object function;
    std::optional<py::error_already_set> error;
  };
  std::shared_ptr<State> state_;
};

toml::table launcherOf(py::object launcher) {
  return launcher.is_none() ? toml::table{} : tableOf(launcher, "launcher");
}

}  // namespace

void addCommands(py::module_& m) {
  py::class_<TestResult>(m, "Result", "What run_test returns.")
      .def_readonly("summary", &TestResult::summary, "summary.json, as a dict")
      .def_readonly("curve", &TestResult::curve,
                    "curve.csv's columns as numpy arrays (full precision; the counts as "
                    "integers, stage as text), in its order")
      .def_readonly("out", &TestResult::out, "the results' folder, or None")
      .def_readonly("finished", &TestResult::finished,
                    "False when a stage ended at max_steps (the CLI's exit status 3)")
      .def_readonly("warnings", &TestResult::warnings, "what went wrong without spoiling it")
      .def("__repr__", [](const TestResult& r) {
        return "demcrete.Result(" + py::repr(r.summary["protocol"]).cast<std::string>() +
               ", state_hash=" + py::repr(r.summary["state_hash"]).cast<std::string>() + ")";
      });

  m.def("run_test", &runTest, py::arg("config"), py::arg("out") = py::none(), py::kw_only(),
        py::arg("threads") = py::none(), py::arg("plot") = py::none(),
        py::arg("progress") = py::none(), py::arg("resume") = false,
        R"(One lab test, what `demcrete run` does: run_test(config, out=None, *, threads=None,
plot=None, progress=None, resume=False) -> Result.

config: the path of a run config (TOML), or a dict of its tables (relative paths from the
current folder). out: the folder for curve.csv, summary.json, config.resolved.toml, the
snapshots, OUT/checkpoint every [output] checkpoint_interval and (plot, default True with
out) the plots; None: no files (no snapshots, no checkpoints). threads: OpenMP threads (set
for the process). progress(dict) is called at each recorded row. Ctrl-C (KeyboardInterrupt)
or an exception of progress stops the test at a recorded row: summary.json and
config.resolved.toml are not written, but curve.csv up to that row, the snapshots so far
(and their .pvd) and the last checkpoint stay in OUT. resume=True continues from OUT's
checkpoint, one written by run_test of this module's build, to the bits of a test never
stopped. A stage that ends at max_steps gives Result.finished False and a RuntimeWarning.)");

  m.def(
      "run_campaign",
      [](py::handle config, py::object out, int jobs, py::object launcher, py::object log) {
        const ConfigSource source = configOf(config, "run_campaign config");
        CampaignOptions options;
        if (!out.is_none()) options.out = pathOf(out);
        options.jobs = jobs;
        options.launcher = launcherOf(launcher);
        const PythonLog pythonLog(log);
        options.log = pythonLog.log();
        CampaignOutcome outcome;
        try {
          py::gil_scoped_release release;
          outcome = source.isFile
                        ? runCampaign(source.file, options)
                        : runCampaignTable(source.root, source.dir, source.source, options);
        } catch (const LogRaised&) {
        }
        pythonLog.raiseLogError();
        py::dict d;
        d["report"] = outcome.report.string();
        d["tests"] = outcome.tests;
        d["failed"] = outcome.failed;
        return d;
      },
      py::arg("config"), py::arg("out") = py::none(), py::kw_only(), py::arg("jobs") = 0,
      py::arg("launcher") = py::none(), py::arg("log") = py::none(),
      R"(A campaign, what `demcrete campaign` does -> {"report", "tests", "failed"}.

config: a campaign file's path or a dict; out: its folder (default out/campaign); jobs:
tests at a time (0: one per core); launcher: [launcher] keys that win over the config's
(type = "slurm", partition, ...); log(line): where its lines go (default stderr; an
exception it raises stops the campaign, its runs too, and propagates once it has stopped).
The tests run as `demcrete run` processes of the built binary ($DEMCRETE_PROGRAM).)");

  auto calibration = [](auto fromFile, auto fromTable) {
    return [fromFile, fromTable](py::handle config, py::object out, int jobs, py::object launcher,
                                 py::object log) {
      const ConfigSource source = configOf(config, "calibration config");
      CalibrationOptions options;
      if (!out.is_none()) options.out = pathOf(out);
      options.jobs = jobs;
      options.launcher = launcherOf(launcher);
      const PythonLog pythonLog(log);
      options.log = pythonLog.log();
      fs::path result;
      try {
        py::gil_scoped_release release;
        result = source.isFile ? fromFile(source.file, options)
                               : fromTable(source.root, source.dir, source.source, options);
      } catch (const LogRaised&) {
      }
      pythonLog.raiseLogError();
      return result.string();
    };
  };
  m.def("calibrate",
        calibration(
            [](const fs::path& f, const CalibrationOptions& o) { return runCalibration(f, o); },
            [](const toml::table& t, const fs::path& d, const std::string& s,
               const CalibrationOptions& o) { return runCalibrationTable(t, d, s, o); }),
        py::arg("config"), py::arg("out") = py::none(), py::kw_only(), py::arg("jobs") = 0,
        py::arg("launcher") = py::none(), py::arg("log") = py::none(),
        R"(A calibration, what `demcrete calibrate` does -> the path of calibrated.toml.

Arguments as run_campaign's (out default out/calibration); Material(file=result) reads it.)");
  m.def("make_targets",
        calibration(
            [](const fs::path& f, const CalibrationOptions& o) { return makeModelTargets(f, o); },
            [](const toml::table& t, const fs::path& d, const std::string& s,
               const CalibrationOptions& o) { return makeModelTargetsTable(t, d, s, o); }),
        py::arg("config"), py::arg("out") = py::none(), py::kw_only(), py::arg("jobs") = 0,
        py::arg("launcher") = py::none(), py::arg("log") = py::none(),
        R"(Targets from the model, what `demcrete targets` does -> the path of targets.toml.)");

  m.def(
      "set_threads",
      [](int n) {
        if (n <= 0) throw ConfigError(fmt::format("set_threads {}: allowed: an integer > 0", n));
        omp_set_num_threads(n);
      },
      py::arg("n"), "the OpenMP threads of every later step (the results are the same bits)");
  m.def(
      "threads", [] { return omp_get_max_threads(); }, "the OpenMP threads steps run on");
}

}  // namespace demcrete::python
