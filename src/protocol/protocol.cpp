#include "protocol/protocol.hpp"

#include "setup/protocol_presets.hpp"

namespace demcrete {

Protocol buildProtocol(const ProtocolConfig& c) {
  Protocol p;
  p.config = c;
  p.stages = c.type == "path" ? c.stages : presetStages(c);
  p.glueEnds = c.type == "path" ? c.glue_ends : c.type == "uniaxial-tension";
  return p;
}

}  // namespace demcrete
