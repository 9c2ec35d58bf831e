#pragma once
// The four lab tests of the paper (SPEC section 7) as presets: each expands into the stage
// list of a loading path (model/stage.hpp), which config.resolved.toml shows and which,
// written out as `type = "path"`, gives bitwise the same run.
//   uniaxial-compression  compression: axial strain rate, lateral plates removed, until past
//                         the peak or the axial strain limit
//   uniaxial-tension      tension: the same pulling (the end layers glued to the platens)
//   brazilian             splitting: a disc compressed across its diameter as in
//                         uniaxial compression (every lateral plate removed)
//   hydrostatic           hydrostatic: every plate to p_max at pressure_rate; unloading to
//                         0 when asked
//   triaxial              hydrostatic to the confinement (when > 0), deviatoric (axial
//                         strain rate or stress rate, the confinement held), and with unload
//                         the axial stress back to the confinement, then everything to 0
#include <vector>

#include "model/stage.hpp"
#include "setup/protocol_config.hpp"

namespace demcrete {

std::vector<Stage> presetStages(const ProtocolConfig& c);

}  // namespace demcrete
