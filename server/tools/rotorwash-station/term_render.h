// The terminal view's renderer: turns a LiveSnapshot into a screen of text
// with one colour code per character, and into plain status lines, with no
// terminal in it (term_view.h puts the frame on a screen; the test compares
// the text).
//
// The screen (width x height characters):
//   row 0      the server status (state, frame, sim time, rate, real-time
//              fraction, overruns, counts)
//   row 1      the progress bar of a driven script (or the sim time)
//   rows 2..   the hazard map on the left (x to the right, y up; a character
//              is twice as tall as wide, so it covers sy metres by sy / 2;
//              it shows the worst index of the grid cells whose centres it
//              covers, or of the cell under its centre when zoomed in),
//              with markers: H aircraft, O object moving, o object at rest,
//              P person, ~ cable node; the objects, persons and aircraft
//              tables on the right
//   then       the legend (glyph, index, force range), the events heading
//              with the markers' legend, the latest events.
//
// Pure functions; thread safe.
#ifndef RW_STATION_TERM_RENDER_H_
#define RW_STATION_TERM_RENDER_H_

#include <string>
#include <vector>

#include "live_model.h"

namespace rw::station {

// Colour codes of TextFrame::color.
inline constexpr char kColorDefault = ' ';
inline constexpr char kColorTitle = 't';    // Headings (bold).
inline constexpr char kColorWarning = 'w';  // WARNING events, DEGRADED / STOPPING state.
inline constexpr char kColorError = 'e';    // ERROR events, no server.
inline constexpr char kColorGood = 'g';     // RUNNING.
// '0'..'3': a map character on the background of that hazard index.

// A rendered screen: height lines of exactly width characters each, and
// their colour codes in the same shape.
struct TextFrame {
  int width = 0, height = 0;
  std::vector<std::string> text;
  std::vector<std::string> color;
  // Returns the text, lines joined by '\n', trailing blanks trimmed.
  std::string Text() const;
  // Returns the colour codes of rows [row0, row0 + n), cols [col0, col0 + m),
  // one string per row.
  std::vector<std::string> ColorBlock(int row0, int col0, int n, int m) const;
};

// Where the map lies on the screen and in the site frame.
struct MapGeometry {
  int row0 = 2, col0 = 0;  // Top-left character of the map.
  int rows = 0, cols = 0;  // Characters used.
  double x0 = 0.0;         // Site x of the map's left edge (m).
  double y1 = 0.0;         // Site y of the map's top edge (m).
  double sx = 1.0;         // Metres per character column.
  double sy = 2.0;         // Metres per character row (= 2 sx).
};

// Returns the map's geometry for a screen of width x height (the layout
// above): the grid's extent, or the markers' (10 m around them, at least
// 20 m), or 60 x 60 m around the origin, scaled to fit.
MapGeometry MapLayout(const LiveSnapshot& s, int width, int height);

// Renders the whole screen. REQUIRES: width >= 20, height >= 8.
TextFrame RenderScreen(const LiveSnapshot& s, int width, int height);

// Returns the progress bar in exactly width characters, e.g.
// "[=========>          ]  45% sim 12.3 / 27.0 s"; or the sim time when
// no plan is known.
std::string ProgressText(const LiveProgress& p, int width);

// Returns one line summing up the snapshot, for a log or a pipe: state,
// sim time, rate, real-time fraction, overruns, grid (worst index, cells at
// each index), objects (moving), persons (worst index), events, progress.
std::string PlainStatusLine(const LiveSnapshot& s);

// Returns one line for an event: "event [sim 1.25 s] WARNING object_spec
// box9: message (detail)".
std::string PlainEventLine(const LiveEvent& e);

}  // namespace rw::station

#endif  // RW_STATION_TERM_RENDER_H_
