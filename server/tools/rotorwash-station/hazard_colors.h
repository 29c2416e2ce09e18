// The colours and glyphs of the hazard index 0..3 (ICD HazardGrid.index,
// PersonnelHazard.index), one table for the terminal and the web view, so
// that both show the same map.
//
// Plain constants; thread safe.
#ifndef RW_STATION_HAZARD_COLORS_H_
#define RW_STATION_HAZARD_COLORS_H_

#include <array>

namespace rw::station {

struct HazardColor {
  const char* name;      // What the index means, for legends.
  const char* hex;       // sRGB, "#rrggbb" (the web view's fill).
  int r, g, b;           // The same colour, 0..255 (the terminal's approximation).
  char glyph;            // The terminal map's character (readable without colour).
};

// Index 0 no hazard .. 3 severe: green, yellow, orange, red.
inline constexpr std::array<HazardColor, 4> kHazardColors = {{
    {"none", "#2e7d32", 0x2e, 0x7d, 0x32, '.'},
    {"low", "#fbc02d", 0xfb, 0xc0, 0x2d, ':'},
    {"moderate", "#ef6c00", 0xef, 0x6c, 0x00, '+'},
    {"severe", "#c62828", 0xc6, 0x28, 0x28, '#'},
}};

}  // namespace rw::station

#endif  // RW_STATION_HAZARD_COLORS_H_
