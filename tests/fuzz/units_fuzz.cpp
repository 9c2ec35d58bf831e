// Fuzz target: the unit strings of config values ("650 MPa", "0.1 1/s") in every dimension.
#include "fuzz_input.hpp"
#include "setup/units.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using demcrete::Dimension;
  const std::string_view text = demcrete::fuzz::text(data, size);
  for (Dimension d : {Dimension::none, Dimension::stress, Dimension::length, Dimension::angle,
                      Dimension::rotation, Dimension::density, Dimension::time, Dimension::rate,
                      Dimension::force, Dimension::stressRate, Dimension::speed}) {
    (void)demcrete::parseQuantity(text, d);
    (void)demcrete::baseUnit(d);
    (void)demcrete::unitsOf(d);
  }
  return 0;
}
