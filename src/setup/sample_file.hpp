#pragma once
// Sample files. A sample is saved once and every test of a campaign starts from it, so the
// file keeps every bit: the demcrete sample format (text, SI units):
//
//     demcrete-sample 2
//     box LO_X LO_Y LO_Z HI_X HI_Y HI_Z    (a cylinder's or disc's: its bounding box)
//     shape KIND [AXIS DIAMETER LENGTH]     (box; cylinder or disc, axis x, y or z)
//     seed SEED                 (0: imported, not generated)
//     count N
//     X Y Z R                   (N rows, one per sphere, %.17g: round trips bit-exactly)
//     end
//
// Version 1 is the same without the shape line (a box). A box is written as version 1,
// the same bytes as before shapes came, so that older files and their copies agree; a
// cylinder or disc as version 2. Both versions are read.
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

constexpr int sampleFormatVersion = 2;     // the newest, read and written
constexpr int boxSampleFormatVersion = 1;  // a box's: no shape line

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
