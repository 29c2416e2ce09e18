// EventLog coalescing on a fake clock: the first report of a (topic, key,
// problem) is published at once, repeats within the 1 s window are counted,
// and at most one event per window carries the count.
#include "rw/server/event_log.h"

#include <gtest/gtest.h>

#include <vector>

namespace {

using rw::server::EventLog;
using rw::server::EventRecord;
using rw::server::EventSeverity;
using rw::server::FakeClock;

struct Fixture {
  FakeClock clock{100.0};
  std::vector<EventRecord> sent;
  EventLog log{&clock, [this](const EventRecord& e) { sent.push_back(e); }, 1.0};
  void Bad(const std::string& key = "box1", const std::string& problem = "mass_kg must be > 0") {
    log.Report(EventSeverity::kWarning, "rotorwash/object_spec", key, problem, "detail", 0.0);
  }
};

TEST(EventLogTest, FirstReportIsPublishedAtOnce) {
  Fixture f;
  f.Bad();
  ASSERT_EQ(f.sent.size(), 1u);
  EXPECT_EQ(f.sent[0].key, "box1");
  EXPECT_EQ(f.sent[0].source_topic, "rotorwash/object_spec");
  EXPECT_EQ(f.sent[0].repeats, 1u);
}

TEST(EventLogTest, ThirtyHertzRepeatsGiveOneEventPerSecondWithTheCount) {
  Fixture f;
  // 10 s of the same bad sample at 30 Hz, flushing every frame as the daemon does.
  for (int i = 0; i < 300; ++i) {
    f.Bad();
    f.log.Flush(0.0);
    f.clock.Advance(1.0 / 30.0);
  }
  // One at once, then one per second: 10 or 11 events, never 300.
  EXPECT_GE(f.sent.size(), 10u);
  EXPECT_LE(f.sent.size(), 11u);
  f.clock.Advance(2.0);
  f.log.Flush(0.0);  // The count of the last window.
  std::uint64_t total = 0;
  for (const EventRecord& e : f.sent) total += e.repeats;
  EXPECT_EQ(total, 300u);  // Every report is counted in exactly one event.
  EXPECT_NE(f.sent[1].detail.find("repeated"), std::string::npos);
}

TEST(EventLogTest, DifferentKeysOrProblemsAreNotCoalesced) {
  Fixture f;
  f.Bad("box1");
  f.Bad("box2");
  f.Bad("box1", "friction must be >= 0");
  EXPECT_EQ(f.sent.size(), 3u);
}

TEST(EventLogTest, PendingCountIsFlushedAfterTheWindow) {
  Fixture f;
  f.Bad();
  f.clock.Advance(0.1);
  f.Bad();
  f.Bad();
  EXPECT_EQ(f.sent.size(), 1u);
  EXPECT_EQ(f.log.coalesced(), 2u);
  f.clock.Advance(0.5);
  f.log.Flush(1.0);
  EXPECT_EQ(f.sent.size(), 1u);  // Still inside the window.
  f.clock.Advance(0.5);
  f.log.Flush(2.0);
  ASSERT_EQ(f.sent.size(), 2u);
  EXPECT_EQ(f.sent[1].repeats, 2u);
  EXPECT_EQ(f.sent[1].sim_time_s, 2.0);
  f.clock.Advance(5.0);
  f.log.Flush(3.0);
  EXPECT_EQ(f.sent.size(), 2u);  // Nothing pending: nothing more.
}

TEST(EventLogTest, ARepeatAfterAQuietWindowIsPublishedAtOnce) {
  Fixture f;
  f.Bad();
  f.clock.Advance(1.5);
  f.Bad();
  ASSERT_EQ(f.sent.size(), 2u);
  EXPECT_EQ(f.sent[1].repeats, 1u);
}

}  // namespace
