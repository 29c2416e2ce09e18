// Tests of SystemdNotifier (server/src/systemd_notify.cc) against a stand-in
// NOTIFY_SOCKET: an AF_UNIX datagram socket of the test, bound to a file path
// or to an abstract name ("@..."), in place of systemd's. READY=1, STATUS=,
// RELOADING=1 (with MONOTONIC_USEC), STOPPING=1 and WATCHDOG=1 must arrive as
// the datagrams sd_notify(3) documents; watchdog pings are rate limited to
// half of WATCHDOG_USEC, on virtual and on real time; without NOTIFY_SOCKET
// everything is a no-op.
#include "rw/server/systemd_notify.h"

#include <gtest/gtest.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <time.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace rw::server {
namespace {

using std::chrono::milliseconds;
using Clock = SystemdNotifier::Clock;

// The stand-in for systemd's notify socket. name starting with '@' binds an
// abstract socket (as sd_notify accepts), else a file path.
class NotifySocket {
 public:
  explicit NotifySocket(const std::string& name) : name_(name) {
    fd_ = socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    EXPECT_GE(fd_, 0) << std::strerror(errno);
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    EXPECT_LT(name.size(), sizeof(addr.sun_path));
    std::memcpy(addr.sun_path, name.data(), name.size());
    socklen_t len = static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + name.size());
    if (name[0] == '@') {
      addr.sun_path[0] = '\0';  // abstract namespace: no terminating NUL counted
    } else {
      unlink(name.c_str());
      len += 1;
    }
    EXPECT_EQ(bind(fd_, reinterpret_cast<sockaddr*>(&addr), len), 0)
        << name << ": " << std::strerror(errno);
  }
  ~NotifySocket() {
    close(fd_);
    if (name_[0] != '@') unlink(name_.c_str());
  }

  // Returns the next datagram, or nothing after timeout.
  std::optional<std::string> Receive(milliseconds timeout = milliseconds(2000)) {
    pollfd p{fd_, POLLIN, 0};
    if (poll(&p, 1, static_cast<int>(timeout.count())) != 1) return std::nullopt;
    char buf[4096];
    const ssize_t n = recv(fd_, buf, sizeof(buf), 0);
    if (n < 0) return std::nullopt;
    return std::string(buf, static_cast<size_t>(n));
  }

 private:
  std::string name_;
  int fd_ = -1;
};

// Each test starts with NOTIFY_SOCKET, WATCHDOG_USEC and WATCHDOG_PID unset and
// gets them back as they were afterwards.
class SystemdNotifyTest : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const char* name : kVars) {
      const char* v = std::getenv(name);
      if (v != nullptr) saved_[name] = v;
      unsetenv(name);
    }
  }
  void TearDown() override {
    for (const char* name : kVars) {
      auto it = saved_.find(name);
      if (it != saved_.end()) {
        setenv(name, it->second.c_str(), 1);
      } else {
        unsetenv(name);
      }
    }
  }

  // A socket path unique to this process in the temp directory.
  static std::string TempSocketPath() {
    return (std::filesystem::temp_directory_path() /
            ("rw_notify_test_" + std::to_string(getpid()) + ".sock"))
        .string();
  }

  static void SetWatchdog(std::chrono::microseconds period, pid_t pid) {
    setenv("WATCHDOG_USEC", std::to_string(period.count()).c_str(), 1);
    setenv("WATCHDOG_PID", std::to_string(pid).c_str(), 1);
  }

  static constexpr const char* kVars[] = {"NOTIFY_SOCKET", "WATCHDOG_USEC", "WATCHDOG_PID"};
  std::map<std::string, std::string> saved_;
};

uint64_t MonotonicUsec() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<uint64_t>(ts.tv_sec) * 1000000u + static_cast<uint64_t>(ts.tv_nsec) / 1000u;
}

TEST_F(SystemdNotifyTest, NoOpWithoutNotifySocket) {
  SetWatchdog(std::chrono::seconds(5), getpid());  // ignored without a socket
  SystemdNotifier notifier;
  EXPECT_FALSE(notifier.enabled());
  EXPECT_EQ(notifier.WatchdogPeriod().count(), 0);
  EXPECT_TRUE(notifier.Ready().ok());
  EXPECT_TRUE(notifier.Status("idle").ok());
  EXPECT_TRUE(notifier.Reloading().ok());
  EXPECT_TRUE(notifier.Stopping().ok());
  bool sent = true;
  EXPECT_TRUE(notifier.Watchdog(&sent).ok());
  EXPECT_FALSE(sent);
}

TEST_F(SystemdNotifyTest, StateChangesArriveAsDatagramsOnPathSocket) {
  const std::string path = TempSocketPath();
  NotifySocket listener(path);
  setenv("NOTIFY_SOCKET", path.c_str(), 1);
  SystemdNotifier notifier;
  ASSERT_TRUE(notifier.enabled());
  EXPECT_EQ(notifier.WatchdogPeriod().count(), 0);  // no WATCHDOG_USEC

  ASSERT_TRUE(notifier.Ready().ok());
  EXPECT_EQ(listener.Receive(), "READY=1");

  // A newline would start a new assignment in the datagram: sent as a space.
  ASSERT_TRUE(notifier.Status("17.2 Hz, real-time fraction 0.41\n2 aircraft").ok());
  EXPECT_EQ(listener.Receive(), "STATUS=17.2 Hz, real-time fraction 0.41 2 aircraft");

  const uint64_t before = MonotonicUsec();
  ASSERT_TRUE(notifier.Reloading().ok());
  const uint64_t after = MonotonicUsec();
  const std::optional<std::string> reloading = listener.Receive();
  ASSERT_TRUE(reloading.has_value());
  const std::string prefix = "RELOADING=1\nMONOTONIC_USEC=";
  ASSERT_EQ(reloading->substr(0, prefix.size()), prefix) << *reloading;
  const uint64_t stamp = std::stoull(reloading->substr(prefix.size()));
  EXPECT_GE(stamp, before);
  EXPECT_LE(stamp, after);

  ASSERT_TRUE(notifier.Ready().ok());  // the reload is done
  EXPECT_EQ(listener.Receive(), "READY=1");

  ASSERT_TRUE(notifier.Stopping().ok());
  EXPECT_EQ(listener.Receive(), "STOPPING=1");

  // A watchdog ping without WATCHDOG_USEC is not sent.
  bool sent = true;
  EXPECT_TRUE(notifier.Watchdog(&sent).ok());
  EXPECT_FALSE(sent);
  EXPECT_EQ(listener.Receive(milliseconds(50)), std::nullopt);
}

TEST_F(SystemdNotifyTest, AbstractSocketName) {
  const std::string name = "@rw_notify_test_" + std::to_string(getpid());
  NotifySocket listener(name);
  setenv("NOTIFY_SOCKET", name.c_str(), 1);
  SystemdNotifier notifier;
  ASSERT_TRUE(notifier.enabled());
  ASSERT_TRUE(notifier.Ready().ok());
  EXPECT_EQ(listener.Receive(), "READY=1");
  ASSERT_TRUE(notifier.Stopping().ok());
  EXPECT_EQ(listener.Receive(), "STOPPING=1");
}

TEST_F(SystemdNotifyTest, UnreachableSocketIsAnErrorNamingIt) {
  setenv("NOTIFY_SOCKET", "/nonexistent-dir/notify.sock", 1);
  SystemdNotifier notifier;
  ASSERT_TRUE(notifier.enabled());
  const core::Status status = notifier.Ready();
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("READY=1"), std::string::npos) << status.message();
  EXPECT_NE(status.message().find("/nonexistent-dir/notify.sock"), std::string::npos)
      << status.message();
}

TEST_F(SystemdNotifyTest, WatchdogPeriodFromEnvironment) {
  const std::string path = TempSocketPath();
  NotifySocket listener(path);
  setenv("NOTIFY_SOCKET", path.c_str(), 1);

  SetWatchdog(std::chrono::seconds(5), getpid());
  EXPECT_EQ(SystemdNotifier().WatchdogPeriod(), std::chrono::seconds(5));

  // WATCHDOG_USEC alone (no WATCHDOG_PID) applies too.
  unsetenv("WATCHDOG_PID");
  EXPECT_EQ(SystemdNotifier().WatchdogPeriod(), std::chrono::seconds(5));

  // Meant for another process (a parent that exec'd us without clearing it).
  SetWatchdog(std::chrono::seconds(5), getpid() == 1 ? 2 : 1);
  SystemdNotifier other;
  EXPECT_EQ(other.WatchdogPeriod().count(), 0);
  bool sent = true;
  EXPECT_TRUE(other.Watchdog(&sent).ok());
  EXPECT_FALSE(sent);
  EXPECT_EQ(listener.Receive(milliseconds(50)), std::nullopt);
}

TEST_F(SystemdNotifyTest, WatchdogRateLimitedToHalfPeriodOnVirtualTime) {
  const std::string path = TempSocketPath();
  NotifySocket listener(path);
  setenv("NOTIFY_SOCKET", path.c_str(), 1);
  SetWatchdog(std::chrono::seconds(1), getpid());
  SystemdNotifier notifier;
  ASSERT_EQ(notifier.WatchdogPeriod(), std::chrono::seconds(1));

  // (virtual time since t0 in ms, ping expected): the first call pings, then
  // one ping per 500 ms (half the period) at most, measured from the last ping.
  const Clock::time_point t0 = Clock::now();
  const std::vector<std::pair<int, bool>> calls = {
      {0, true},    {1, false},   {499, false}, {500, true},  {600, false},
      {999, false}, {1000, true}, {1700, true}, {2199, false}, {2200, true}};
  int expected_pings = 0;
  for (const auto& [ms, expect_sent] : calls) {
    bool sent = !expect_sent;
    ASSERT_TRUE(notifier.WatchdogAt(t0 + milliseconds(ms), &sent).ok());
    EXPECT_EQ(sent, expect_sent) << "at " << ms << " ms";
    if (expect_sent) ++expected_pings;
  }
  for (int i = 0; i < expected_pings; ++i) EXPECT_EQ(listener.Receive(), "WATCHDOG=1");
  EXPECT_EQ(listener.Receive(milliseconds(50)), std::nullopt);
}

TEST_F(SystemdNotifyTest, ConcurrentWatchdogCallsPingOnce) {
  const std::string path = TempSocketPath();
  NotifySocket listener(path);
  setenv("NOTIFY_SOCKET", path.c_str(), 1);
  SetWatchdog(std::chrono::seconds(10), getpid());
  SystemdNotifier notifier;
  const Clock::time_point now = Clock::now();
  std::atomic<int> sent_count{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&] {
      for (int i = 0; i < 1000; ++i) {
        bool sent = false;
        EXPECT_TRUE(notifier.WatchdogAt(now, &sent).ok());
        if (sent) sent_count.fetch_add(1);
      }
    });
  }
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(sent_count.load(), 1);
  EXPECT_EQ(listener.Receive(), "WATCHDOG=1");
  EXPECT_EQ(listener.Receive(milliseconds(50)), std::nullopt);
}

TEST_F(SystemdNotifyTest, WatchdogPingsAtConfiguredPeriodInRealTime) {
  // A frame loop at 500 Hz calls Watchdog() every frame for 1.3 s with a
  // 400 ms WatchdogSec. Pings must come at least 200 ms apart (half the
  // period, less 5 ms for the receiving thread's wake-up) and never more than
  // the period apart (else systemd would have killed us): at most 7 pings
  // (t = 0, 0.2, ..., 1.2 s), at least 4 even on a loaded machine.
  const std::string path = TempSocketPath();
  NotifySocket listener(path);
  setenv("NOTIFY_SOCKET", path.c_str(), 1);
  const auto period = milliseconds(400);
  SetWatchdog(period, getpid());
  SystemdNotifier notifier;
  ASSERT_EQ(notifier.WatchdogPeriod(), period);

  std::atomic<bool> done{false};
  std::vector<Clock::time_point> arrivals;
  std::thread receiver([&] {
    while (!done.load()) {
      const std::optional<std::string> d = listener.Receive(milliseconds(20));
      if (!d.has_value()) continue;
      arrivals.push_back(Clock::now());
      EXPECT_EQ(*d, "WATCHDOG=1");
    }
  });
  const Clock::time_point start = Clock::now();
  Clock::time_point next = start;
  while (Clock::now() - start < milliseconds(1300)) {
    ASSERT_TRUE(notifier.Watchdog().ok());
    next += milliseconds(2);
    std::this_thread::sleep_until(next);
  }
  std::this_thread::sleep_for(milliseconds(100));  // let the last ping arrive
  done = true;
  receiver.join();

  ASSERT_GE(arrivals.size(), 4u);
  EXPECT_LE(arrivals.size(), 7u);
  for (size_t i = 1; i < arrivals.size(); ++i) {
    const auto gap = std::chrono::duration_cast<milliseconds>(arrivals[i] - arrivals[i - 1]);
    EXPECT_GE(gap.count(), period.count() / 2 - 5) << "ping " << i;
    EXPECT_LT(gap.count(), period.count()) << "ping " << i;
  }
}

}  // namespace
}  // namespace rw::server
