#pragma once
// Sample files. A sample is saved once and every test of a campaign starts from it, so the
// file keeps every bit: the demcrete sample format (version 1, text, SI units):
//
//     demcrete-sample 1
//     box LO_X LO_Y LO_Z HI_X HI_Y HI_Z
//     seed SEED                 (0: imported, not generated)
//     count N
//     X Y Z R                   (N rows, one per sphere, %.17g: round trips bit-exactly)
//     end
//
// Anything else is refused with one line naming the file and what is wrong: another
// version, a wrong count, a truncated file, a bad row. Plain text `x y z r` (one sphere a
// line) is the exchange format with other codes; import also reads YADE's SpherePack text
// ('#' comment lines, a fifth clumpId column that must be -1).
#include <filesystem>
#include <optional>
#include <stdexcept>

#include "model/sample.hpp"

namespace demcrete {

constexpr int sampleFormatVersion = 1;

class SampleFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// written to a temporary file and renamed (record/atomic_file.hpp)
void writeSample(const std::filesystem::path& file, const Sample& sample);
Sample readSample(const std::filesystem::path& file);

// `x y z r` per line, %.17g, no header
void exportSphereText(const std::filesystem::path& file, const Sample& sample);
// the box is the spheres' bounding box unless given; the seed is 0
Sample importSphereText(const std::filesystem::path& file, const std::optional<Box>& box = {});

}  // namespace demcrete
