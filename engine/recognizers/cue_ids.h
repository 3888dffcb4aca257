// Ids of the cues recognizers exchange through the knowledge repository (paper 3.4).
// The ground (support plane and up vector) is always known and is not a cue.
#pragma once

namespace fclass::cues {

/// The surface another part must hold up: a placeable's plate(s), pose and extent.
inline constexpr const char* kSupportedSurface = "supported_surface";
/// The part another part attaches to (a seat for a back, a body for a handle, an axis
/// for wings).
inline constexpr const char* kAttachment = "attachment";
/// Where a support-to-ground ends at the top: its contact points and height.
inline constexpr const char* kSupportTop = "support_top";
/// Where a support-to-ground stands on the ground beyond its seen parts (an unseen
/// base): footprint points (object frame, m).
inline constexpr const char* kSupportFootprint = "support_footprint";
/// The common normal of a pair of wings (for stabilizers perpendicular to it).
inline constexpr const char* kWingNormal = "wing_normal";

}  // namespace fclass::cues
