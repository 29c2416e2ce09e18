// The web view: an HTTP server (cpp-httplib) for an instructor's browser.
//   GET /            the page (web/index.html, compiled in): the hazard map
//                    on a canvas in the colours of hazard_colors.h, aircraft,
//                    objects, cables and persons moving on it, the status,
//                    the progress and the latest events
//   GET /state.json  the live model now, grid included (web_json.h)
//   GET /events      Server-Sent Events: one `data:` message per change of
//                    the model (at most kMaxMessagesPerSecond per client; the
//                    grid only when it changed since that client's last
//                    message), a comment line every second when idle; the
//                    stream first asks for a 1 s reconnection delay
//                    (`retry:`); with ?max_s=S (0 < S <= 3600) it ends after
//                    S seconds and the browser reconnects (a headless
//                    browser's virtual time only runs between streams)
// Anything else is 404; only GET and HEAD are served. It binds to
// 127.0.0.1 unless told another address.
//
// Thread safety: the server runs its own threads (one per client, up to
// kMaxClients at once); Start and Stop are called from one thread.
#ifndef RW_STATION_WEB_VIEW_H_
#define RW_STATION_WEB_VIEW_H_

#include <atomic>
#include <memory>
#include <string>
#include <thread>

#include "live_model.h"
#include "rw/core/status.h"

namespace rw::station {

class WebView {
 public:
  static constexpr int kMaxMessagesPerSecond = 10;
  static constexpr int kMaxClients = 32;

  // Listens on bind:port (port 0: any free port) and serves model (which
  // must outlive the view). Fails naming the address if it cannot listen.
  static core::Result<std::unique_ptr<WebView>> Start(LiveModel* model, const std::string& bind, int port);
  // Stops serving: open event streams end within a second.
  ~WebView();
  WebView(const WebView&) = delete;
  WebView& operator=(const WebView&) = delete;

  // Returns the port listened on.
  int port() const { return port_; }
  // Returns the page's address, e.g. "http://127.0.0.1:8080/".
  std::string url() const;

 private:
  WebView() = default;
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string bind_;
  int port_ = 0;
};

// Returns the page served at / (web/index.html with the hazard colours put in).
std::string WebPage();

}  // namespace rw::station

#endif  // RW_STATION_WEB_VIEW_H_
