#pragma once
// The one place where wire units (SI) become the paper's case-base units (cm, degrees).
// Case-bases keep the paper's units so that its thresholds (5 cm/deg, 25 %) mean what
// they say; nothing else in Tacit converts.

#include <numbers>

namespace tacit::units {

inline constexpr double kCmPerM = 100.0;
inline constexpr double kDegPerRad = 180.0 / std::numbers::pi;

inline constexpr double m_to_cm(double m) { return m * kCmPerM; }
inline constexpr double cm_to_m(double cm) { return cm / kCmPerM; }
inline constexpr double rad_to_deg(double rad) { return rad * kDegPerRad; }
inline constexpr double deg_to_rad(double deg) { return deg / kDegPerRad; }

}  // namespace tacit::units
