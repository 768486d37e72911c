#pragma once
// Physical constants shared by every layer (SI).
namespace qs {

// Gravity, m/s^2, along -z: the paper's value (Mansouri et al. 2009), the default of every scene.
inline constexpr double kGravity = 9.81;

}  // namespace qs
