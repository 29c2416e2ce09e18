// The terminal view: the live model redrawn in place on the terminal with
// ncurses (the screen of term_render.h, in the hazard colours of
// hazard_colors.h), or, when stdout is not a terminal (CI, a pipe), plain
// lines: one status line per period when something changed, and every new
// event.
//
// Thread safety: the view runs its own thread; construct and destroy it from
// one thread. While a screen is up, other writes to the terminal (the
// player's messages on stderr) are painted over at the next full repaint.
#ifndef RW_STATION_TERM_VIEW_H_
#define RW_STATION_TERM_VIEW_H_

#include <atomic>
#include <cstdio>
#include <thread>

#include "live_model.h"

namespace rw::station {

class TermView {
 public:
  enum class Mode {
    kScreen,  // ncurses, redrawn in place.
    kPlain,   // Lines on out.
  };
  // Returns kScreen if stdout is a terminal, else kPlain.
  static Mode AutoMode();

  // Starts showing model (which must outlive the view). kScreen falls back
  // to kPlain (with a note on stderr) if ncurses cannot use the terminal.
  // period_s: seconds between plain lines, and the screen's longest wait
  // between redraws.
  TermView(LiveModel* model, Mode mode, std::FILE* out = stdout, double period_s = 1.0);
  // Stops: restores the terminal and prints a last status line.
  ~TermView();
  TermView(const TermView&) = delete;
  TermView& operator=(const TermView&) = delete;

  // Returns the mode in use.
  Mode mode() const { return mode_; }

 private:
  void RunScreen();
  void RunPlain();
  // Prints the events after the last one printed, and a status line.
  void PrintPlain(const LiveSnapshot& s);

  LiveModel* model_;
  Mode mode_;
  std::FILE* out_;
  double period_s_;
  std::atomic<bool> stop_{false};
  uint64_t printed_events_ = 0;  // seq of the last event printed (view thread, then ~TermView).
  std::thread thread_;
};

}  // namespace rw::station

#endif  // RW_STATION_TERM_VIEW_H_
