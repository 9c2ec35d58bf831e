#pragma once
// InteractionState: what the law says an interaction is doing (SPEC section 4.5).
#include <array>
#include <cstdint>
#include <string_view>

namespace demcrete {

enum class InteractionState : std::uint8_t {
  tension,               // intact link, Fn < 0, never past its tensile peak
  softening,             // intact link, Fn < 0, past its peak
  compressionLinear,     // intact link, Fn >= 0, eps <= eps_max
  compressionHardening,  // intact link, Fn >= 0, eps > eps_max (envelope or unloading line)
  contact,               // frictional contact with overlap
  broken,                // a link that broke, its spheres apart
  none,                  // a contact pair apart
};

inline constexpr std::array<InteractionState, 7> allInteractionStates = {
    InteractionState::tension,
    InteractionState::softening,
    InteractionState::compressionLinear,
    InteractionState::compressionHardening,
    InteractionState::contact,
    InteractionState::broken,
    InteractionState::none};

constexpr std::string_view name(InteractionState s) {
  switch (s) {
    case InteractionState::tension: return "tension";
    case InteractionState::softening: return "softening";
    case InteractionState::compressionLinear: return "compression-linear";
    case InteractionState::compressionHardening: return "compression-hardening";
    case InteractionState::contact: return "contact";
    case InteractionState::broken: return "broken";
    case InteractionState::none: return "none";
  }
  return "?";
}

}  // namespace demcrete
