#pragma once
// The Python scripts behind the plots and reports (scripts/plot_run.py, scripts/report.py,
// scripts/calibration_report.py), run with Debian's /usr/bin/python3 and matplotlib.
// DEMCRETE_PYTHON and DEMCRETE_SCRIPTS override the interpreter and the scripts folder (else
// the installed or build tree's share/demcrete/scripts: launch/installed_files.hpp).
// Each throws std::runtime_error when the script cannot run or fails.
#include <string>

namespace demcrete {

// the plots of a run folder (DIR/plots/)
void plotRun(const std::string& dir);

// DIR/report.html of a campaign folder
void makeReport(const std::string& dir);

// DIR/report.html of a calibration folder
void makeCalibrationReport(const std::string& dir);

}  // namespace demcrete
