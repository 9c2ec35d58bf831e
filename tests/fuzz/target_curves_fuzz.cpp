// Fuzz target: calibration target curves (calibrate/target_curves.hpp): the CSV reader, then
// what a calibration computes from a hydrostatic or a triaxial curve. Only ConfigError may
// come out.
#include "calibrate/target_curves.hpp"
#include "fuzz_input.hpp"
#include "setup/config_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const demcrete::CurveTable t = demcrete::readCurveTable(demcrete::fuzz::asFile(data, size));
    if (t.has("ev") && t.has("p")) {
      const demcrete::HydrostaticCurve c = demcrete::hydrostaticLoading(t);
      (void)demcrete::hydrostaticRmsError(c, c);
      (void)demcrete::meanPressureAt(c, c);
    }
    if (t.has("eps1") && t.has("eps2") && t.has("s1") && t.has("confinement"))
      (void)demcrete::triaxialTransition(t);
  } catch (const demcrete::ConfigError&) {
  }
  return 0;
}
