// Fuzz target: sample files (setup/sample_file.hpp), the demcrete format and the `x y z r`
// text (YADE's too). Only SampleFileError may come out, and a sample read must be whole.
#include "fuzz_input.hpp"
#include "setup/sample_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string file = demcrete::fuzz::asFile(data, size);
  try {
    const demcrete::Sample s = demcrete::readSample(file);
    if (s.position.size() != s.radius.size()) __builtin_trap();
  } catch (const demcrete::SampleFileError&) {
  }
  try {
    const demcrete::Sample s = demcrete::importSphereText(file);
    if (s.position.size() != s.radius.size() || s.size() == 0) __builtin_trap();
  } catch (const demcrete::SampleFileError&) {
  }
  return 0;
}
