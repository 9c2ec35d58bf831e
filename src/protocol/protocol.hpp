#pragma once
// A protocol is data: an ordered list of stages (model/stage.hpp), each with a goal for
// the axial platens and one for each lateral direction, and its stop tests. The paper's
// lab tests are presets that expand into such lists (setup/protocol_presets.hpp); a
// `type = "path"` config gives its own. The runner (protocol/runner.hpp) carries them out.
#include <vector>

#include "model/stage.hpp"
#include "setup/protocol_config.hpp"

namespace demcrete {

struct Protocol {
  ProtocolConfig config;      // what it was built from
  std::vector<Stage> stages;  // in order
  bool glueEnds = false;      // the end layers are glued to the platens (config.held_layer)
};

// the config's stages: a path's own, or a preset's expansion of its settings
Protocol buildProtocol(const ProtocolConfig& config);

}  // namespace demcrete
