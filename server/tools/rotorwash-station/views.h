// The station's live views, for every subcommand that shows a federation
// (`run`, and any that only watches): the terminal view (term_view.h) and
// the web view (web_view.h) over one LiveModel.
//
//   rw::station::LiveModel model;
//   StationDds::Options dds_options;  dds_options.live = &model;
//   auto views = rw::station::StartViews(&model, view_options);
//   ... run ...; model.SetFinished();  views.value().reset();  // stops both
//
// Thread safety: start and stop from one thread; the views run their own.
#ifndef RW_STATION_VIEWS_H_
#define RW_STATION_VIEWS_H_

#include <memory>
#include <string>
#include <utility>

#include "live_model.h"
#include "rw/core/status.h"
#include "script.h"
#include "term_view.h"
#include "web_view.h"

namespace rw::station {

struct ViewOptions {
  enum class Terminal {
    kAuto,    // kScreen if stdout is a terminal, else kPlain.
    kScreen,  // Redrawn in place (falls back to plain lines without a usable terminal).
    kPlain,   // Status lines and events.
    kNone,    // Nothing on stdout.
  };
  Terminal terminal = Terminal::kAuto;
  double plain_period_s = 1.0;   // Seconds between plain status lines.
  int web_port = -1;             // -1: no web view; 0: any free port.
  std::string web_bind = "127.0.0.1";  // Address the web view listens on.
};

// The running views; destroying it stops them (the terminal is restored).
struct Views {
  std::unique_ptr<TermView> term;  // Null with Terminal::kNone.
  std::unique_ptr<WebView> web;    // Null without a web port.
};

// Starts the views on model (which must outlive them). Fails if the web view
// cannot listen (the message names the address); then nothing is started.
// The web view's address goes to stderr.
core::Result<std::unique_ptr<Views>> StartViews(LiveModel* model, const ViewOptions& options);

// Parses a --view value ("auto", "screen", "plain", "none"); false if it is
// none of them.
bool ParseTerminalMode(const std::string& text, ViewOptions::Terminal* out);

// Returns the sim-time span (s) a driven script plans to cover: from its
// start time through its advance / until steps and the `seconds` of waits
// that keep ticking (at rate_hz / wall_rate_hz sim seconds per wall second);
// {start, start} for a realtime script.
std::pair<double, double> PlannedSimSpan(const Script& script);

}  // namespace rw::station

#endif  // RW_STATION_VIEWS_H_
