// The daemon's event log: every rejected input and every condition an
// integrator must see becomes a ServerEvent, with repeats coalesced so that
// a station repeating the same bad sample at 30 Hz cannot flood the event
// topic: the first report of a (topic, key, problem) is published at once;
// later ones within window_s are counted, and at most one event per window
// carries the count ("repeated N times").
//
// Thread safety: not thread safe; the frame thread owns it (DDS listener
// threads hand their events to the frame thread first).
#ifndef RW_SERVER_EVENT_LOG_H_
#define RW_SERVER_EVENT_LOG_H_

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <tuple>

#include "rw/server/clock.h"

namespace rw::server {

// Severity of an event (ICD Severity).
enum class EventSeverity { kInfo, kWarning, kError };

// One event, before it is put on the wire (strings are cut to the ICD
// bounds there: message 64, detail 256 characters).
struct EventRecord {
  EventSeverity severity = EventSeverity::kInfo;
  std::string source_topic;  // ICD topic of the offending input, or "".
  std::string key;           // Offending instance key, or "".
  std::string message;       // The problem, short (the coalescing key).
  std::string detail;        // The whole explanation.
  double sim_time_s = 0.0;   // Site time of the report (s).
  std::uint64_t repeats = 0; // Reports of the same problem coalesced into this event.
};

class EventLog {
 public:
  // sink publishes one event; clock gives the coalescing time; window_s > 0.
  EventLog(const Clock* clock, std::function<void(const EventRecord&)> sink,
           double window_s = 1.0);

  // Reports one occurrence: published now if it is the first of its
  // (source_topic, key, message) or the last event of that triple is at
  // least window_s old (then carrying the repeats counted since); else
  // counted.
  void Report(EventSeverity severity, const std::string& source_topic, const std::string& key,
              const std::string& message, const std::string& detail, double sim_time_s);

  // Publishes the counts of triples whose window has passed with repeats
  // pending (call once per frame), and forgets triples idle for long.
  void Flush(double sim_time_s);

  // Events published so far (for status and tests).
  std::uint64_t published() const { return published_; }
  // Reports coalesced (counted, not published on their own) so far.
  std::uint64_t coalesced() const { return coalesced_; }

 private:
  struct Entry {
    double last_published_s = 0.0;
    std::uint64_t pending = 0;  // Reports since the last published event.
    EventRecord last;           // The latest report (its detail is what a summary repeats).
  };
  using Key = std::tuple<std::string, std::string, std::string>;

  void Publish(Entry& entry, double now_s);

  const Clock* clock_;
  std::function<void(const EventRecord&)> sink_;
  double window_s_;
  std::map<Key, Entry> entries_;
  std::uint64_t published_ = 0;
  std::uint64_t coalesced_ = 0;
};

}  // namespace rw::server

#endif  // RW_SERVER_EVENT_LOG_H_
