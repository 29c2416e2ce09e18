// The web view (see web_view.h).
#include "web_view.h"

#include <httplib.h>

#include <chrono>
#include <cstdlib>

#include "web_json.h"

namespace rw::station {

// The page, web/index.html, compiled in by CMake (web_page.cc in the build tree).
extern const char* const kWebPageTemplate;

namespace {

// The placeholder of the page that the hazard colours replace.
constexpr const char* kColorsPlaceholder = "/*RW_HAZARD_COLORS*/[]";
// Longest an event stream waits for a change before it sends a comment line
// (and notices that the view stops).
constexpr auto kIdle = std::chrono::milliseconds(1000);
// The longest max_s a client may ask for (s).
constexpr double kMaxStreamS = 3600.0;
// The reconnection delay the stream asks a browser for (ms).
constexpr int kRetryMs = 1000;

}  // namespace

std::string WebPage() {
  std::string page = kWebPageTemplate;
  const size_t at = page.find(kColorsPlaceholder);
  if (at != std::string::npos) page.replace(at, std::string(kColorsPlaceholder).size(), HazardColorsJson());
  return page;
}

struct WebView::Impl {
  LiveModel* model = nullptr;
  httplib::Server server;
  std::thread thread;
  std::atomic<bool> stop{false};
  std::string page;
};

std::string WebView::url() const { return "http://" + bind_ + ":" + std::to_string(port_) + "/"; }

core::Result<std::unique_ptr<WebView>> WebView::Start(LiveModel* model, const std::string& bind, int port) {
  if (port < 0 || port > 65535) {
    return core::Status::Error("--web: port " + std::to_string(port) + " is not in 0..65535");
  }
  std::unique_ptr<WebView> self(new WebView);
  self->impl_ = std::make_unique<Impl>();
  self->bind_ = bind;
  Impl* impl = self->impl_.get();
  impl->model = model;
  impl->page = WebPage();
  impl->server.new_task_queue = [] { return new httplib::ThreadPool(kMaxClients); };
  impl->server.Get("/", [impl](const httplib::Request&, httplib::Response& res) {
    res.set_header("Cache-Control", "no-cache");
    res.set_content(impl->page, "text/html; charset=utf-8");
  });
  impl->server.Get("/state.json", [impl](const httplib::Request&, httplib::Response& res) {
    res.set_header("Cache-Control", "no-cache");
    res.set_content(SnapshotJson(impl->model->Snapshot(), true), "application/json");
  });
  impl->server.Get("/events", [impl](const httplib::Request& req, httplib::Response& res) {
    using Clock = std::chrono::steady_clock;
    struct Stream {
      uint64_t seen = 0, grid_sent = 0;
      Clock::time_point last_sent{};
      Clock::time_point end = Clock::time_point::max();
      bool started = false;
    };
    auto stream = std::make_shared<Stream>();
    if (req.has_param("max_s")) {
      const std::string text = req.get_param_value("max_s");
      char* end = nullptr;
      const double max_s = std::strtod(text.c_str(), &end);
      if (text.empty() || *end != '\0' || !(max_s > 0 && max_s <= kMaxStreamS)) {
        res.status = 400;
        res.set_content("max_s must be a number of seconds in (0, 3600], got \"" + text + "\"\n",
                        "text/plain");
        return;
      }
      stream->end = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(max_s));
    }
    res.set_header("Cache-Control", "no-cache");
    res.set_chunked_content_provider("text/event-stream", [impl, stream](size_t, httplib::DataSink& sink) {
      if (!stream->started) {
        stream->started = true;
        const std::string retry = "retry: " + std::to_string(kRetryMs) + "\n\n";
        return sink.write(retry.data(), retry.size());
      }
      const auto min_gap = std::chrono::milliseconds(1000 / kMaxMessagesPerSecond);
      const auto wait_until = stream->last_sent + min_gap;
      while (!impl->stop && Clock::now() < wait_until) std::this_thread::sleep_for(min_gap / 4);
      const uint64_t v = impl->model->WaitForChange(stream->seen, kIdle);
      if (impl->stop || Clock::now() >= stream->end) {
        sink.done();
        return true;
      }
      std::string msg;
      if (v == stream->seen) {
        msg = ": idle\n\n";
      } else {
        const LiveSnapshot s = impl->model->Snapshot();
        const bool with_grid = s.grid_version != stream->grid_sent;
        stream->seen = s.version;
        stream->grid_sent = s.grid_version;
        stream->last_sent = Clock::now();
        msg = "data: " + SnapshotJson(s, with_grid) + "\n\n";
      }
      return sink.write(msg.data(), msg.size());
    });
  });
  const int bound = port == 0 ? impl->server.bind_to_any_port(bind)
                              : (impl->server.bind_to_port(bind, port) ? port : -1);
  if (bound < 0) {
    return core::Status::Error("--web: cannot listen on " + bind + ":" + std::to_string(port) +
                               " (address not local, or port in use?)");
  }
  self->port_ = bound;
  impl->thread = std::thread([impl] { impl->server.listen_after_bind(); });
  // Stop is only heard once the server runs: wait for it (a few ms).
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (!impl->server.is_running() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return self;
}

WebView::~WebView() {
  if (impl_ == nullptr) return;
  impl_->stop = true;
  impl_->server.stop();
  if (impl_->thread.joinable()) impl_->thread.join();
}

}  // namespace rw::station
