// Event coalescing (see event_log.h).
#include "rw/server/event_log.h"

#include <cassert>
#include <utility>

namespace rw::server {
namespace {

// A triple idle this many windows with nothing pending is forgotten (keeps
// the map small when keys come and go).
constexpr double kForgetWindows = 30.0;

}  // namespace

EventLog::EventLog(const Clock* clock, std::function<void(const EventRecord&)> sink,
                   double window_s)
    : clock_(clock), sink_(std::move(sink)), window_s_(window_s) {
  assert(window_s > 0.0);
}

void EventLog::Publish(Entry& entry, double now_s) {
  EventRecord out = entry.last;
  out.repeats = entry.pending;
  if (entry.pending > 1) {
    out.detail = "repeated " + std::to_string(entry.pending) + " times in the last " +
                 std::to_string(static_cast<int>(now_s - entry.last_published_s + 0.5)) +
                 " s: " + out.detail;
  }
  sink_(out);
  ++published_;
  entry.pending = 0;
  entry.last_published_s = now_s;
}

void EventLog::Report(EventSeverity severity, const std::string& source_topic,
                      const std::string& key, const std::string& message,
                      const std::string& detail, double sim_time_s) {
  const double now = clock_->NowS();
  Key k{source_topic, key, message};
  auto it = entries_.find(k);
  const bool first = it == entries_.end();
  if (first) it = entries_.emplace(std::move(k), Entry{}).first;
  Entry& e = it->second;
  e.last = EventRecord{severity, source_topic, key, message, detail, sim_time_s, 0};
  ++e.pending;
  if (first || now - e.last_published_s >= window_s_) {
    Publish(e, now);
  } else {
    ++coalesced_;
  }
}

void EventLog::Flush(double sim_time_s) {
  const double now = clock_->NowS();
  for (auto it = entries_.begin(); it != entries_.end();) {
    Entry& e = it->second;
    if (e.pending > 0 && now - e.last_published_s >= window_s_) {
      e.last.sim_time_s = sim_time_s;
      Publish(e, now);
    }
    if (e.pending == 0 && now - e.last_published_s >= kForgetWindows * window_s_) {
      it = entries_.erase(it);
    } else {
      ++it;
    }
  }
}

}  // namespace rw::server
