// The station's live views (see views.h).
#include "views.h"

#include <algorithm>
#include <cstdio>

namespace rw::station {

core::Result<std::unique_ptr<Views>> StartViews(LiveModel* model, const ViewOptions& options) {
  auto views = std::make_unique<Views>();
  // The web view first: if it cannot listen, no terminal was taken over.
  if (options.web_port >= 0) {
    auto web = WebView::Start(model, options.web_bind, options.web_port);
    if (!web.ok()) return web.status();
    views->web = std::move(web.value());
    std::fprintf(stderr, "rotorwash-station: web view at %s\n", views->web->url().c_str());
    std::fflush(stderr);
  }
  if (options.terminal != ViewOptions::Terminal::kNone) {
    TermView::Mode mode = TermView::AutoMode();
    if (options.terminal == ViewOptions::Terminal::kScreen) mode = TermView::Mode::kScreen;
    if (options.terminal == ViewOptions::Terminal::kPlain) mode = TermView::Mode::kPlain;
    views->term = std::make_unique<TermView>(model, mode, stdout, options.plain_period_s);
  }
  return views;
}

bool ParseTerminalMode(const std::string& text, ViewOptions::Terminal* out) {
  if (text == "auto") *out = ViewOptions::Terminal::kAuto;
  else if (text == "screen") *out = ViewOptions::Terminal::kScreen;
  else if (text == "plain") *out = ViewOptions::Terminal::kPlain;
  else if (text == "none") *out = ViewOptions::Terminal::kNone;
  else return false;
  return true;
}

std::pair<double, double> PlannedSimSpan(const Script& script) {
  double t = script.start_time_s;
  if (script.clock != ClockMode::kDriven) return {t, t};
  for (const Step& s : script.steps) {
    if (s.kind == Step::Kind::kEnd) break;
    if (s.kind == Step::Kind::kAdvance) t += s.value;
    if (s.kind == Step::Kind::kUntil) t = std::max(t, s.value);
    if (s.kind == Step::Kind::kWait && s.wait.advance) {
      const double wall_rate = script.wall_rate_hz > 0 ? script.wall_rate_hz : script.rate_hz;
      t += s.wait.seconds * script.rate_hz / wall_rate;
    }
  }
  return {script.start_time_s, t};
}

}  // namespace rw::station
